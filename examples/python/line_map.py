#!/usr/bin/env python3
"""Read a COLMAP model, triangulate its lines, refine, evaluate, and plot the per-line d_QR histogram.

    pip install ".[examples]"          # from the repository root: plucker and matplotlib
    python examples/python/line_map.py --input data/planes/input --output planes_dqr.png

The histogram needs matplotlib, which plucker itself does not: the `examples` extra of pyproject.toml
([project.optional-dependencies]) installs it.

The input is a plucker model directory (COLMAP cameras/images/points3D plus lines2D.txt whose
LINE3D_IDs group segments into tracks). The reference defaults to INPUT/../reference, as for
`plucker run`; without one the script stops after refinement.
"""

import argparse
import pathlib
import sys

import numpy as np

import plucker


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--input", type=pathlib.Path, default=pathlib.Path("data/planes/input"))
    parser.add_argument("--reference", type=pathlib.Path, help="default: INPUT/../reference")
    parser.add_argument("--output", type=pathlib.Path, default=pathlib.Path("line_dqr.png"), help="the histogram (PNG)")
    parser.add_argument("--lines", default="ml", choices=plucker.line_methods())
    args = parser.parse_args(argv)

    model = plucker.Reconstruction.read(str(args.input))
    print(f"read {model}")

    report = plucker.triangulate(model, lines=args.lines)
    print(f"triangulated {report.lines_triangulated} of {report.line_tracks} line tracks with {args.lines}, "
          f"{report.points_triangulated} of {report.point_tracks} points")
    for message in report.lines_skipped:
        print(f"  skipped {message}")

    # Poses and intrinsics as given (COLMAP's), points and lines refined: the CLI's `refine` defaults.
    summary = plucker.refine(model, plucker.BundleAdjustmentOptions(constant_poses=True, constant_intrinsics=True))
    print(summary.report(), end="")

    reference_dir = args.reference or args.input.parent / "reference"
    if not (reference_dir / "cameras.txt").exists() and not (reference_dir / "cameras.bin").exists():
        print(f"no reference model at {reference_dir}: nothing to evaluate")
        return 0
    evaluation = plucker.evaluate(plucker.Reconstruction.read(str(reference_dir)), model)
    lines = evaluation["lines"]
    print(f"lines matched {lines['count']} / {lines['reference_count']}: RMS d_QR {lines['rms_qr']:.3e} rad, "
          f"median angle {lines['median_angle_deg']:.3f} deg, "
          f"reprojection {evaluation['reprojection']['lines_rms_px']:.3f} px")

    import matplotlib  # noqa: PLC0415 (only this step needs it)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    d_qr = np.array([line["d_qr"] for line in lines["per_line"]])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.hist(d_qr, bins=20, color="tab:blue", edgecolor="white")
    ax.axvline(lines["rms_qr"], color="tab:red", label=f"RMS {lines['rms_qr']:.2e}")
    ax.set_xlabel("d_QR to the reference line (rad)")
    ax.set_ylabel("lines")
    ax.set_title(f"{args.input}: {lines['count']} lines ({args.lines}, refined)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
