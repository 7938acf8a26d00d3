#!/usr/bin/env python3
"""pycolmap's bundle adjustment on a COLMAP model, for plucker_ba_bench (tools/bench/ba/plucker_ba_bench.cc).

    pycolmap_ba.py INPUT_DIR OUTPUT_DIR [--threads N] [--function-tolerance X] [--gradient-tolerance X]
                   [--parameter-tolerance X] [--max-iterations N]

Poses and points free, intrinsics fixed, trivial loss, COLMAP's gauge (first pose and one coordinate of a
second), pycolmap's automatic linear solver choice. Prints one JSON line: build+solve wall time, Ceres' own
times, iterations, final cost. pycolmap is not a plucker dependency: install it into a benchmark-only
virtual environment (docs/ceres.md). Without it this prints a line starting with SKIPPED and exits 0.
"""
import argparse
import json
import sys
import time


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("input")
    parser.add_argument("output")
    parser.add_argument("--threads", type=int, default=-1)
    parser.add_argument("--function-tolerance", type=float, default=1e-6)
    parser.add_argument("--gradient-tolerance", type=float, default=1e-10)
    parser.add_argument("--parameter-tolerance", type=float, default=1e-8)
    parser.add_argument("--max-iterations", type=int, default=100)
    args = parser.parse_args()
    try:
        import pycolmap
    except ImportError:
        print("SKIPPED: pycolmap is not importable by %s" % sys.executable)
        return 0

    reconstruction = pycolmap.Reconstruction(args.input)
    options = pycolmap.BundleAdjustmentOptions()
    options.refine_focal_length = False
    options.refine_principal_point = False
    options.refine_extra_params = False
    options.print_summary = False
    solver = options.ceres.solver_options
    solver.function_tolerance = args.function_tolerance
    solver.gradient_tolerance = args.gradient_tolerance
    solver.parameter_tolerance = args.parameter_tolerance
    solver.max_num_iterations = args.max_iterations
    solver.num_threads = args.threads
    config = pycolmap.BundleAdjustmentConfig()
    for image_id in reconstruction.reg_image_ids():
        config.add_image(image_id)
    config.fix_gauge(pycolmap.BundleAdjustmentGauge.TWO_CAMS_FROM_WORLD)

    start = time.perf_counter()
    adjuster = pycolmap.create_default_bundle_adjuster(options, config, reconstruction)
    built = time.perf_counter()
    summary = adjuster.solve()
    done = time.perf_counter()
    reconstruction.write(args.output)

    result = {"version": pycolmap.__version__, "build_s": built - start, "wall_s": done - start}
    ceres_summary = getattr(summary, "ceres_summary", None) or summary
    steps = [getattr(ceres_summary, k, None) for k in ("num_successful_steps", "num_unsuccessful_steps")]
    if None not in steps:
        result["num_iterations"] = steps[0] + steps[1]
    for key in ("num_successful_steps", "total_time_in_seconds", "final_cost",
                "initial_cost", "linear_solver_type_used", "termination_type"):
        value = getattr(ceres_summary, key, None)
        if value is not None:
            result[key] = value if isinstance(value, (int, float)) else str(value)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
