#!/usr/bin/env python3
"""The Python package's overhead over the C++ it calls, measured in one run beside plucker_bench.

    python tools/bench/python/bench_python.py --bench build/bin/plucker_bench [--tracks 10000]

1. Runs `plucker_bench --benchmark_filter=BM_LineTriangulation/(lin|lina|opta)/6` (the C++ per-line
   figure: the 64 tracks of the paper's scene, 6 views, 20 points per view, σ = 1 px), best of
   --repeats repetitions like every Python figure here.
2. Times plucker.triangulate_lines over `--tracks` tracks of the same scene and noise (the first 64 are
   the benchmark's; paper_line_tracks), on 1 thread and on all hardware threads: per-line time and
   its ratio to the C++ figure.
3. Per-call overhead of the scalar forms: triangulate_line cycling over the benchmark's 64 tracks
   minus the batch's per-line time; triangulate_point likewise (5 views); d_qr / d_euclid on two
   PluckerLines minus their vectorised per-element time; PluckerLine construction.
Prints markdown tables: best of --repeats runs; CPU time of the calling thread for everything compared
with the C++ (Google Benchmark's cpu_time), wall time for the threaded runs and their speed-up.
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

import plucker


def cpp_figures(bench, methods, repeats):
    """Seconds per line of plucker_bench, the best of `repeats` repetitions (as the Python figures)."""
    pattern = "BM_LineTriangulation/(" + "|".join(methods) + ")/6$"
    out = subprocess.run([bench, f"--benchmark_filter={pattern}", "--benchmark_format=json",
                          "--benchmark_min_time=0.2", f"--benchmark_repetitions={repeats}"],
                         check=True, capture_output=True, text=True).stdout
    figures = {}
    for entry in json.loads(out)["benchmarks"]:
        if entry.get("run_type") == "aggregate":
            continue
        method = entry["name"].split("/")[1]
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[entry["time_unit"]]
        figures[method] = min(figures.get(method, float("inf")), entry["cpu_time"] * scale)
    return figures


def best_of(repeats, function, clock=time.thread_time):
    """The best of `repeats` runs. CPU time of this thread by default: the figures compared with the C++
    one (Google Benchmark's cpu_time) run on the calling thread, and on a shared machine CPU time is far
    less disturbed by other processes than wall time. Threaded runs are timed by the wall clock."""
    times = []
    for _ in range(repeats):
        start = clock()
        function()
        times.append(clock() - start)
    return min(times)


def per_call(repeats, calls, function):
    return best_of(repeats, lambda: [function() for _ in range(calls)]) / calls


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", default="build/bin/plucker_bench")
    parser.add_argument("--tracks", type=int, default=10000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--methods", default="lin,lina,opta")
    args = parser.parse_args()
    methods = args.methods.split(",")
    threads = os.cpu_count() or 1

    cpp = cpp_figures(args.bench, methods, args.repeats)
    cameras, sizes, observations, _ = plucker.paper_line_tracks(views=6, tracks=args.tracks)

    print(f"plucker {plucker.__version__}, {args.tracks} tracks x 6 views x 20 points, best of {args.repeats}; "
          f"{threads} hardware threads\n")
    print(f"| method | C++ plucker_bench (CPU) | Python batch, 1 thread (CPU) | ratio | 1 thread (wall) | "
          f"{threads} threads (wall) | speed-up | scalar triangulate_line (CPU) | per-call overhead |")
    print("|---|---|---|---|---|---|---|---|---|")
    for method in methods:
        one = best_of(args.repeats, lambda: plucker.triangulate_lines(cameras, sizes, observations, method=method,
                                                                     num_threads=1)) / args.tracks
        one_wall = best_of(args.repeats, lambda: plucker.triangulate_lines(cameras, sizes, observations, method=method,
                                                                          num_threads=1), time.perf_counter) / args.tracks
        many = best_of(args.repeats, lambda: plucker.triangulate_lines(cameras, sizes, observations, method=method,
                                                                      num_threads=threads), time.perf_counter) / args.tracks
        # Cycling over the benchmark's 64 tracks, as plucker_bench does.
        tracks = [observations[i] for i in range(64)]
        scalar = per_call(args.repeats, 30, lambda: [plucker.triangulate_line(cameras, sizes, t, method=method)
                                                     for t in tracks]) / len(tracks)
        print(f"| {method} | {cpp[method] * 1e6:.2f} µs | {one * 1e6:.2f} µs | {one / cpp[method]:.2f}x | "
              f"{one_wall * 1e6:.2f} µs | {many * 1e6:.2f} µs | {one_wall / many:.2f}x | {scalar * 1e6:.2f} µs | "
              f"{(scalar - one) * 1e6:.2f} µs |")

    # Points: 5 views of the same cameras.
    rng = np.random.default_rng(1)
    X = rng.uniform(-0.5, 0.5, size=(args.tracks, 3))
    P = cameras[:5]
    homogeneous = np.einsum("vij,tj->tvi", P, np.hstack([X, np.ones((args.tracks, 1))]))
    points = homogeneous[..., :2] / homogeneous[..., 2:] + rng.normal(scale=1.0, size=(args.tracks, 5, 2))
    batch = best_of(args.repeats, lambda: plucker.triangulate_points(P, points, sizes[:5], num_threads=1)) / args.tracks
    first = [points[i] for i in range(64)]
    scalar = per_call(args.repeats, 30, lambda: [plucker.triangulate_point(P, x, sizes[:5]) for x in first]) / len(first)
    a = plucker.PluckerLine.from_points([0, 0, 0], [1, 0, 0])
    b = plucker.PluckerLine.from_points([0, 1, 0], [0, 1, 1])
    lines_a = np.tile(a.coords, (args.tracks, 1))
    lines_b = np.tile(b.coords, (args.tracks, 1))
    d_qr_batch = best_of(args.repeats, lambda: plucker.d_qr(lines_a, lines_b)) / args.tracks
    d_qr_scalar = per_call(args.repeats, 20000, lambda: plucker.d_qr(a, b))
    d_e_batch = best_of(args.repeats, lambda: plucker.d_euclid(lines_a, lines_b)) / args.tracks
    d_e_scalar = per_call(args.repeats, 20000, lambda: plucker.d_euclid(a, b))
    x, y = np.zeros(3), np.ones(3)
    construct = per_call(args.repeats, 20000, lambda: plucker.PluckerLine.from_points(x, y))
    print("\n| scalar call | per call | vectorised, per element | overhead |")
    print("|---|---|---|---|")
    print(f"| triangulate_point (trifocal, 5 views) | {scalar * 1e6:.2f} µs | {batch * 1e6:.2f} µs | {(scalar - batch) * 1e6:.2f} µs |")
    print(f"| d_qr(PluckerLine, PluckerLine) | {d_qr_scalar * 1e6:.2f} µs | {d_qr_batch * 1e6:.3f} µs | {(d_qr_scalar - d_qr_batch) * 1e6:.2f} µs |")
    print(f"| d_euclid(PluckerLine, PluckerLine) | {d_e_scalar * 1e6:.2f} µs | {d_e_batch * 1e6:.3f} µs | {(d_e_scalar - d_e_batch) * 1e6:.2f} µs |")
    print(f"| PluckerLine.from_points(ndarray, ndarray) | {construct * 1e6:.2f} µs | | |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
