"""Line mapping on a Dask cluster, bit for bit the map `plucker map-lines` makes on one machine.

Detection of each image and matching of each image against its neighbours run as Dask tasks; track
building, ml triangulation, refinement and outlier removal run on the client (the C++ MapLinesJob,
plugins/steps/plucker/steps/map_lines_job.h). Tasks and results are bytes made and read by plucker's own
C++ code; the client merges them by IMAGE_ID and image pair, never in the order they complete, so the
map does not depend on the number of workers, on which worker ran what, or on a worker lost mid-run
(Dask runs its tasks again elsewhere; a task is a pure function of its bytes).

    from dask.distributed import Client, LocalCluster
    import plucker, plucker.distributed

    model = plucker.Reconstruction.read("sparse/0")
    with Client(LocalCluster(n_workers=2, threads_per_worker=1)) as client:
        result = plucker.distributed.map_lines(model, "images", client)   # model now holds the map
    print(result.summary())

Command line (the output rules of `plucker map-lines`: lock, checks before any work, one-unit write):

    python -m plucker.distributed map-lines --scheduler tcp://HOST:8786 --input sparse/0 --images images --output lines
    python -m plucker.distributed map-lines --local 2 --input sparse/0 --images images --output lines

Workers need plucker installed (the same build as the client: tasks name the version) and, unless
--ship-images / ship_images=True sends each image's bytes with its task, the images folder at the
same path. Needs the optional extra `distributed` (pip install ".[distributed]").
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time
import uuid

from . import _ext

log = logging.getLogger("plucker.distributed")

__all__ = ["map_lines", "main"]


# glibc's mallopt parameter M_MMAP_THRESHOLD, and the value glibc's own adaptive threshold stops at on
# 64-bit systems (DEFAULT_MMAP_THRESHOLD_MAX).
_M_MMAP_THRESHOLD = -3
_MMAP_THRESHOLD_BYTES = 32 << 20
_worker_tuned = False


def _tune_worker():
    """Makes a worker process run plucker's tasks as fast as one process does (once per process).

    - One thread for OpenCV's own loops. A Dask worker's parallelism is its threads (one per core here);
      Dask sets OMP_NUM_THREADS=1 for that reason, but OpenCV's loops run on a TBB pool of one thread per
      core, so two workers on two cores ran four busy threads. The results do not depend on it.
    - glibc's heap for image-sized buffers again. A Dask nanny starts its worker with
      MALLOC_TRIM_THRESHOLD_=65536 (distributed's nanny.pre-spawn-environ), so that freed memory goes
      back to the system; setting that threshold also freezes glibc's mmap threshold at 128 KiB, and
      every larger buffer (an image, its resampling maps, the detectors' pyramids: several MiB per image)
      became a fresh mmap, its pages faulted in and zeroed, unmapped when freed. Detection took 2.2x as
      long on a worker as in one process (10.9 s against 5.0 s, the simulated 1,000 images of
      docs/distributed.md). Raising only the mmap threshold gives the speed back and keeps the nanny's
      trimming: what is freed at the top of the heap still returns to the system. Outside glibc
      nothing is changed.
    """
    global _worker_tuned
    if _worker_tuned:
        return
    _worker_tuned = True
    _ext.set_opencv_threads(1)
    try:
        import ctypes

        ctypes.CDLL(None).mallopt(_M_MMAP_THRESHOLD, _MMAP_THRESHOLD_BYTES)
    except (OSError, AttributeError):  # not glibc
        pass


def _detect(tasks):
    """A worker's detection tasks, one image each (module level, so that workers import it by name)."""
    _tune_worker()
    return [_ext.run_detection_task(task) for task in tasks]


def _match(tasks):
    """A worker's matching tasks, one image's pairs each."""
    _tune_worker()
    return [_ext.run_matching_task(task) for task in tasks]


# Tasks submitted ahead of the results: enough to keep every worker busy, few enough that the scheduler
# never holds a whole large model's task bytes at once (a matching task is ~1 MiB for 1536 × 1024 images).
_IN_FLIGHT_PER_WORKER = 4
_MIN_IN_FLIGHT = 16
# Images per Dask task: one, unless there are many more images than workers, when a task takes a run of
# consecutive images, so that Dask's cost per task (a few ms of scheduler and client time) stays small
# beside the work (~1 ms per small image); about this many tasks per worker.
_TASKS_PER_WORKER = 16


def _run_tasks(client, function, ids, tasks, stage, token):
    """Runs the tasks on the cluster; returns the results by id.

    Tasks go in batches of consecutive ids (one per Dask task when the images are few); keys name the
    stage, the first image, the batch's size and the run (readable on the dashboard). Batches are
    submitted as results come back, a bounded number ahead. A batch whose worker dies is run again by
    the scheduler on another worker (distributed's allowed-failures): its bytes stay in the graph for
    that, rather than being scattered to one worker and lost with it. A task that raises is not retried
    (the error is the task's, not the worker's). Any exception, Ctrl-C included, cancels every task.
    """
    import dask
    from distributed import as_completed

    workers = max(1, len(client.scheduler_info().get("workers", {})))
    size = max(1, -(-len(ids) // (_TASKS_PER_WORKER * workers)))
    batches = [(ids[i:i + size], tasks[i:i + size]) for i in range(0, len(ids), size)]
    window = max(_MIN_IN_FLIGHT, _IN_FLIGHT_PER_WORKER * workers)
    batch_of, submitted, results = {}, [], {}
    done, last = 0, 0.0

    def submit(b):
        batch_ids, batch_tasks = batches[b]
        key = f"plucker-{stage.replace(' ', '-')}-{batch_ids[0]}+{len(batch_ids)}-{token}"
        future = client.submit(function, batch_tasks, key=key, pure=False, retries=0)
        batch_of[future.key] = batch_ids
        submitted.append(future)
        return future

    # The warning about large graphs is for data that could be loaded by the tasks; ours is the task.
    with dask.config.set({"distributed.admin.large-graph-warning-threshold": "1TiB"}):
        try:
            running = as_completed([submit(b) for b in range(min(window, len(batches)))], with_results=True)
            next_batch = min(window, len(batches))
            for future, batch_results in running:
                if future.status != "finished":  # cancelled (a lost scheduler) is yielded, not raised
                    future.result()
                    raise RuntimeError(f"task {future.key} ended as {future.status}")
                for image_id, result in zip(batch_of[future.key], batch_results):
                    results[image_id] = result
                future.release()
                if next_batch < len(batches):
                    running.add(submit(next_batch))
                    next_batch += 1
                done += len(batch_results)
                now = time.monotonic()
                if done == len(ids) or now - last > 1.0:
                    log.info("%s %d/%d", stage, done, len(ids))
                    last = now
        except BaseException:
            try:
                client.cancel(submitted)
            except Exception:  # noqa: BLE001 - the scheduler may be the thing that was lost
                pass
            raise
    return results


def map_lines(model, images_dir, client, options=None, *, image_maps_dir=None, ship_images=False, progress=None,
              on_stage=None, stats=None):
    """Maps the lines of `model` (in place) on the cluster of `client`, as plucker.map_lines does.

    model: a posed plucker.Reconstruction (cameras, images, points); its segments2D and lines3D are
      replaced by the detected and mapped ones, exactly as map_lines / `plucker map-lines` leave them.
    images_dir: the images folder as the workers see it (and the client, which checks it; with
      ship_images the client reads each file and sends its bytes with the task).
    client: a dask.distributed.Client.
    options: a dict of MapLinesJob's keyword arguments (map_lines' own: detector, min_length_px,
      max_segments, max_image_size, subpixel, edge_samples, matching (a LineMatchingOptions), max_segment_error_px,
      num_threads (the client's threads for refinement); and max_line_length_fraction,
      min_line_plane_angle_deg, max_image_pixels).
    image_maps_dir: a directory holding image_maps.txt (e.g. the model's), as map_lines takes it.
    progress, on_stage: as map_lines' (for the client's stages: triangulation, refinement).
    stats: a dict that receives what the run cost: wall seconds of each stage ("detect", "prepare": the
      client's merge of the detections, views and neighbours, "match", "finish": tracks, ml and
      refinement on the client) and the bytes of every task and result ("detection_task_bytes",
      "detection_result_bytes", "matching_task_bytes", "matching_result_bytes": lists, by IMAGE_ID).

    Returns the LineMapResult map_lines returns (warnings name the skipped images). ModelError as
    map_lines raises it; the cluster's errors (a lost scheduler, a task that raised) as Dask raises them.
    """
    stats = {} if stats is None else stats
    clock = time.perf_counter
    job = _ext.MapLinesJob(model, str(images_dir), image_maps_dir=None if image_maps_dir is None else str(image_maps_dir),
                           **dict(options or {}))
    token = uuid.uuid4().hex[:8]
    start = clock()
    ids = job.image_ids()
    tasks = [job.detection_task(image_id, ship_images) for image_id in ids]
    detections = _run_tasks(client, _detect, ids, tasks, "detect lines", token)
    stats["detect"] = clock() - start
    stats["detection_task_bytes"] = [len(task) for task in tasks]
    stats["detection_result_bytes"] = [len(detections[image_id]) for image_id in ids]
    start = clock()
    for image_id in sorted(detections):  # by IMAGE_ID, not by completion
        job.add_detection(detections[image_id])
    del detections, tasks
    job.prepare_matching()
    stats["prepare"] = clock() - start
    for skipped in job.skipped:
        log.warning("skipped %s", skipped)
    start = clock()
    ids = job.matching_image_ids()
    tasks = [job.matching_task(image_id) for image_id in ids]
    matches = _run_tasks(client, _match, ids, tasks, "match lines", token)
    stats["match"] = clock() - start
    stats["matching_task_bytes"] = [len(task) for task in tasks]
    stats["matching_result_bytes"] = [len(matches[image_id]) for image_id in ids]
    start = clock()
    for image_id in sorted(matches):
        job.add_matching(matches[image_id])
    del matches, tasks
    result = job.finish(model, progress=progress, on_stage=on_stage)
    stats["finish"] = clock() - start
    return result


# ---- The command line

def _parser():
    parser = argparse.ArgumentParser(prog="python -m plucker.distributed",
                                     description="plucker's steps on a Dask cluster.")
    commands = parser.add_subparsers(dest="command", required=True)
    p = commands.add_parser("map-lines", help="map-lines with detection and matching on the cluster's workers",
                            description="`plucker map-lines` with detection and matching as Dask tasks; the "
                            "output is the CLI's, byte for byte.")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler, e.g. tcp://HOST:8786")
    where.add_argument("--local", metavar="N", type=int, help="a LocalCluster of N worker processes, one thread each")
    p.add_argument("--input", required=True, metavar="DIR", help="the input model directory (read, never written)")
    p.add_argument("--images", required=True, metavar="DIR", help="the model's images, at this path on every worker")
    p.add_argument("--output", required=True, metavar="DIR",
                   help="the output model directory; must be empty or absent unless --overwrite")
    p.add_argument("--format", default="txt", choices=["txt", "bin"], help="the COLMAP layout of the written model")
    p.add_argument("--overwrite", action="store_true", help="replace a non-empty output directory (as a whole)")
    p.add_argument("--ship-images", action="store_true",
                   help="send each image's bytes with its task (workers without the images folder)")
    p.add_argument("--timeout", type=float, default=10.0, metavar="S", help="seconds to reach the scheduler, and to reach it again when the connection drops")
    p.add_argument("--quiet", action="store_true", help="no progress or summary (warnings still print)")
    # map-lines' options (plucker map-lines --help), unset ones at the C++ defaults.
    g = p.add_argument_group("map-lines' options")
    g.add_argument("--detector")
    g.add_argument("--min-length", type=float, dest="min_length_px")
    g.add_argument("--max-segments", type=int)
    g.add_argument("--max-image-size", type=int)
    g.add_argument("--max-megapixels", type=int)
    g.add_argument("--subpixel", action="store_true", default=None)
    g.add_argument("--edge-samples", type=int, dest="edge_samples")
    g.add_argument("--max-segment-error", type=float, dest="max_segment_error_px")
    g.add_argument("--max-line-length", type=float, dest="max_line_length_fraction")
    g.add_argument("--min-line-plane-angle", type=float, dest="min_line_plane_angle_deg")
    g.add_argument("--threads", type=int, dest="num_threads", help="the client's threads (refinement)")
    m = p.add_argument_group("line matching (LineMatchingOptions)")
    for flag, field, kind in _MATCHING_FLAGS:
        m.add_argument(flag, type=kind, dest="matching_" + field)
    m.add_argument("--polarity", action="store_true", default=None, dest="matching_use_polarity")
    return parser


_MATCHING_FLAGS = [
    ("--neighbors", "num_neighbors", int),
    ("--min-overlap", "min_overlap", float),
    ("--min-plane-angle", "min_plane_angle_deg", float),
    ("--support-distance", "support_distance_px", float),
    ("--support-views", "min_support_views", int),
    ("--margin", "uniqueness_margin", float),
    ("--max-descriptor-distance", "max_descriptor_distance", int),
    ("--max-track-error", "max_track_reprojection_px", float),
    ("--min-views", "min_track_views", int),
]


def _job_options(args):
    import plucker

    options = {}
    for name in ("detector", "min_length_px", "max_segments", "max_image_size", "subpixel", "edge_samples",
                 "max_segment_error_px",
                 "max_line_length_fraction", "min_line_plane_angle_deg", "num_threads"):
        value = getattr(args, name)
        if value is not None:
            options[name] = value
    if args.max_megapixels is not None:
        options["max_image_pixels"] = args.max_megapixels << 20
    matching = {field: getattr(args, "matching_" + field) for _, field, _ in _MATCHING_FLAGS
                if getattr(args, "matching_" + field) is not None}
    if args.matching_use_polarity:
        matching["use_polarity"] = True
    if matching:
        options["matching"] = plucker.LineMatchingOptions(**matching)
    return options


class _Failure(Exception):
    """A message for the user; exit code 1."""


def _connect(args):
    """A Client for --scheduler or --local; _Failure naming the scheduler when it cannot be reached."""
    try:
        from distributed import Client, LocalCluster
    except ImportError as error:
        raise _Failure(f"Dask is not installed ({error}): pip install \"plucker[distributed]\"") from error
    if args.local is not None:
        if args.local < 1:
            raise _Failure("--local: at least one worker")
        cluster = LocalCluster(n_workers=args.local, threads_per_worker=1, processes=True, dashboard_address=":0")
        return Client(cluster), cluster
    try:
        return Client(args.scheduler, timeout=args.timeout), None
    except (OSError, TimeoutError, ValueError) as error:
        raise _Failure(f"cannot reach the Dask scheduler at {args.scheduler} ({type(error).__name__}: {error})") from error


def _dashboard(client):
    """The dashboard's address; served when the scheduler has bokeh (the `distributed` extra brings it)."""
    import importlib.util

    link = client.dashboard_link
    return link if importlib.util.find_spec("bokeh") else f"{link} (if the scheduler has bokeh)"


def _lost_scheduler(client, error):
    """Whether `error` came from losing the scheduler (the client is no longer running then)."""
    text = f"{type(error).__name__}: {error}"
    return client.status != "running" or "scheduler-connection-lost" in text or "CommClosedError" in text


def _map_lines_command(args):
    import plucker

    name = "plucker.distributed map-lines"
    # The CLI's order: output rules, the input read and checked, the images folder; then the cluster.
    try:
        output = _ext.open_map_lines_output(args.input, args.images, args.output, format=args.format,
                                            overwrite=args.overwrite)
        model = output.model
        options = _job_options(args)
        # Options checked (and the job built) before the cluster is asked for anything.
        _ext.MapLinesJob(model, args.images, image_maps_dir=args.input, **options)
    except (plucker.ModelError, ValueError, TypeError) as error:
        raise _Failure(str(error)) from error
    if model.segments2D and not args.quiet:
        print(f"map-lines: the input's {len(model.segments2D)} segments and {len(model.lines3D)} lines are "
              "replaced by the detected and mapped ones", file=sys.stderr)
    client, cluster = _connect(args)
    where = args.scheduler or f"a LocalCluster of {args.local} workers"
    try:
        workers = len(client.scheduler_info().get("workers", {}))
        if not args.quiet:
            print(f"{name}: {where}, {workers} workers; dashboard {_dashboard(client)}", file=sys.stderr)
        if workers == 0:
            log.warning("the scheduler has no workers yet: the tasks wait for one")
        try:
            # The workers' working directory is not the client's: they get the folder's absolute path.
            images = os.path.abspath(args.images)
            result = map_lines(model, images, client, options, image_maps_dir=args.input,
                               ship_images=args.ship_images, progress=None if not args.quiet else (lambda *a: None))
        except plucker.ModelError as error:
            raise _Failure(str(error)) from error
        except KeyboardInterrupt:
            raise
        except Exception as error:  # the cluster's: a lost scheduler, a task that raised
            if _lost_scheduler(client, error):
                raise _Failure(f"lost the Dask scheduler at {where} mid-run; nothing was written") from error
            raise _Failure(f"the run on {where} failed ({type(error).__name__}: {error}); nothing was written") from error
    finally:
        try:
            client.close()
            if cluster is not None:
                cluster.close()
        except Exception:  # noqa: BLE001 - closing a lost connection
            pass
    for warning in result.warnings:
        print(f"{name}: {warning}", file=sys.stderr)
    if not args.quiet:
        print(result.summary(), file=sys.stderr, end="")
    try:
        output.write(model, result)
    except plucker.ModelError as error:
        raise _Failure(str(error)) from error
    finally:
        output.release()
    skipped = result.images_skipped
    if skipped:
        print(f"{name}: {skipped} of {len(model.images)} images were skipped (above); the map was built from the "
              "others", file=sys.stderr)
        return 1
    return 0


def main(argv=None):
    args = _parser().parse_args(argv)
    # plucker's stages and progress on stderr; of Dask's own log only its warnings (a LocalCluster's
    # scheduler and workers would log every connection).
    logging.basicConfig(level=logging.WARNING, format="%(message)s")
    logging.getLogger("plucker").setLevel(logging.WARNING if args.quiet else logging.INFO)
    logging.getLogger("distributed").setLevel(logging.WARNING)
    try:
        return _map_lines_command(args)
    except _Failure as failure:
        print(f"plucker.distributed {args.command}: {failure}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"plucker.distributed {args.command}: interrupted; the tasks were cancelled, nothing was written",
              file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
