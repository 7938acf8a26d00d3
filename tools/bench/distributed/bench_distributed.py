#!/usr/bin/env python3
"""plucker.distributed on a LocalCluster of 1 and 2 single-threaded worker processes, in one run.

    python tools/bench/distributed/bench_distributed.py --input SPARSE --images IMAGES [--image-maps DIR]
    python tools/bench/distributed/bench_distributed.py --simulate 1000 --work /tmp/sim1000

For each worker count: a LocalCluster (n_workers=N, threads_per_worker=1, processes; started and warmed
up, every worker having imported plucker, before the clock starts), then plucker.distributed.map_lines
--repeats times; per stage the best wall time: detection (tasks made, run, gathered), the client's
merge of the detections (views, neighbours), matching, and the client's finish (tracks, consolidation,
ml, refinement); the bytes of every task and result; the client's peak resident memory (VmHWM, the
whole process: model, detections, views; before the one-process run). The map of every run is checked
to be the one-process plucker.map_lines map, bit for bit. Prints a markdown table and the ratio 2 workers / 1 worker on
detection + matching (the stages the workers run), beside what two processes of pure CPU work gain on
the machine at that moment (its ceiling for the ratio; 0.5 on two free cores).

--simulate N: the "volume" scene with N views (640 × 480 px), 25 N lines and 20 N points, each kept in
its 8 nearest views, rendered to PGM images in --work (once; reused when there).
"""

import argparse
import pathlib
import sys
import time

import numpy as np

import plucker
import plucker.distributed
from distributed import Client, LocalCluster


def render(width, height, segments, half_width=1.5):
    """Dark anti-aliased strokes on a light image (as tests/python/test_detection.py), per stroke's box."""
    image = np.full((height, width), 230.0)
    for p1, p2 in segments:
        lo = np.floor(np.minimum(p1, p2) - 4).astype(int).clip(0)
        hi = np.ceil(np.maximum(p1, p2) + 4).astype(int)
        hi = np.minimum(hi, [width, height])
        ys, xs = np.mgrid[lo[1]:hi[1], lo[0]:hi[0]] + 0.5
        d = p2 - p1
        t = np.clip(((xs - p1[0]) * d[0] + (ys - p1[1]) * d[1]) / d.dot(d), 0.0, 1.0)
        distance = np.hypot(xs - (p1[0] + t * d[0]), ys - (p1[1] + t * d[1]))
        box = image[lo[1]:hi[1], lo[0]:hi[0]]
        image[lo[1]:hi[1], lo[0]:hi[0]] = np.minimum(box, 230.0 - 200.0 * np.clip(half_width + 0.5 - distance, 0, 1))
    return image.astype(np.uint8)


def simulated(views, work):
    work = pathlib.Path(work)
    if not (work / "input" / "images.txt").exists():
        model, reference = plucker.simulate(scene="volume", views=views, lines=25 * views, points=20 * views,
                                            noise_px=0.0, width=640, height=480, focal=500, max_line_track=8,
                                            max_point_track=8)
        (work / "images").mkdir(parents=True, exist_ok=True)
        by_image = {}
        for (image_id, _), s in reference.segments2D.items():
            by_image.setdefault(image_id, []).append((s.p1, s.p2))
        for image_id, image in reference.images.items():
            camera = reference.cameras[image.camera_id]
            pixels = render(camera.width, camera.height, by_image.get(image_id, []))
            (work / "images" / image.name).write_bytes(f"P5 {camera.width} {camera.height} 255\n".encode() +
                                                       pixels.tobytes())
        model.segments2D.clear()
        model.lines3D.clear()
        model.write(str(work / "input"))
    return work / "input", work / "images", None


def spin(_=None):
    """A fixed amount of pure CPU work (no memory traffic to speak of)."""
    total = 0
    for i in range(10_000_000):
        total += i
    return total


def machine_ceiling():
    """Wall time of two spins in two processes at once over one spin alone: 0.5 on two free cores.

    The best ratio any 2-worker run can reach on this machine at this moment (shared cores, other
    processes), measured in the same run as the figures it qualifies.
    """
    from multiprocessing import Pool

    with Pool(2) as pool:
        pool.map(spin, range(2))  # started and warm
        start = time.perf_counter()
        pool.map(spin, range(1))
        one = time.perf_counter() - start
        start = time.perf_counter()
        pool.map(spin, range(2))
        two = time.perf_counter() - start
    return two / (2 * one)


def peak_rss_mib():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return float("nan")


def kib(values):
    return f"{np.mean(values) / 1024:.1f} / {np.max(values) / 1024:.1f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--input")
    parser.add_argument("--images")
    parser.add_argument("--image-maps", help="a directory with image_maps.txt (VGG imports)")
    parser.add_argument("--simulate", type=int, metavar="N")
    parser.add_argument("--work", default="/tmp/plucker-bench-distributed")
    parser.add_argument("--workers", default="1,2")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--ship-images", action="store_true")
    args = parser.parse_args()
    if args.simulate:
        start = time.perf_counter()
        input_dir, images, maps = simulated(args.simulate, args.work)
        print(f"simulated model and images in {args.work}: {time.perf_counter() - start:.1f} s", file=sys.stderr)
    else:
        input_dir, images, maps = pathlib.Path(args.input), pathlib.Path(args.images), args.image_maps
    model = plucker.Reconstruction.read(str(input_dir))
    print(f"{input_dir}: {len(model.images)} images, {len(model.points3D)} points", file=sys.stderr)

    ceiling = [machine_ceiling()]
    rows = []
    first_map = None
    for n in [int(w) for w in args.workers.split(",")]:
        with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            client.run(lambda: __import__("plucker._ext"))  # warm: every worker has imported plucker
            best = {}
            for _ in range(args.repeats):
                mapped = model.copy()
                stats = {}
                plucker.distributed.map_lines(mapped, images, client, {"num_threads": 1}, image_maps_dir=maps,
                                              ship_images=args.ship_images, stats=stats, progress=lambda *a: None)
                if first_map is None:
                    first_map = mapped
                assert mapped == first_map, "two cluster runs differ"
                del mapped
                for stage in ("detect", "prepare", "match", "finish"):
                    best[stage] = min(best.get(stage, float("inf")), stats[stage])
            rows.append((n, best, stats, peak_rss_mib()))
        print(f"{n} workers done", file=sys.stderr)
    ceiling.append(machine_ceiling())

    # The one-process map (all stages on one thread), which every cluster run must equal; after the
    # cluster runs, so that the client's peak memory above is theirs.
    expected = model.copy()
    start = time.perf_counter()
    one = plucker.map_lines(expected, str(images), image_maps_dir=maps, num_threads=1, progress=lambda *a: None)
    one_process = time.perf_counter() - start
    assert first_map == expected, "the cluster's map differs from map_lines'"
    print(f"map_lines, one process, one thread: {one_process:.2f} s; {one.lines} lines; the cluster's map is "
          "the same", file=sys.stderr)

    print(f"\n{input_dir} ({len(model.images)} images; {one.segments} segments, {one.lines} lines); "
          f"one process, one thread: {one_process:.2f} s\n")
    print("| workers | detection s | matching s | detection + matching s | client merge s | client finish s | "
          "peak client RSS MiB |")
    print("|---|---|---|---|---|---|---|")
    for n, best, _, rss in rows:
        print(f"| {n} | {best['detect']:.2f} | {best['match']:.2f} | {best['detect'] + best['match']:.2f} | "
              f"{best['prepare']:.2f} | {best['finish']:.2f} | {rss:.0f} |")
    if len(rows) >= 2:
        first, last = rows[0][1], rows[-1][1]
        ratio = (last["detect"] + last["match"]) / (first["detect"] + first["match"])
        print(f"\n{rows[-1][0]} workers / {rows[0][0]} worker, detection + matching: {ratio:.2f} (this machine's "
              f"ceiling for two processes, pure CPU work, before and after: {ceiling[0]:.2f}, {ceiling[1]:.2f}; "
              "0.50 on two free cores)")
    stats = rows[-1][2]
    print("\n| task | count | task KiB mean / max | result KiB mean / max |")
    print("|---|---|---|---|")
    print(f"| detection{' (shipped images)' if args.ship_images else ''} | {len(stats['detection_task_bytes'])} | "
          f"{kib(stats['detection_task_bytes'])} | {kib(stats['detection_result_bytes'])} |")
    print(f"| matching | {len(stats['matching_task_bytes'])} | {kib(stats['matching_task_bytes'])} | "
          f"{kib(stats['matching_result_bytes'])} |")


if __name__ == "__main__":
    main()
