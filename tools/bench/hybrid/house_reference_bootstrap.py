#!/usr/bin/env python3
"""Judge house estimates against VGG's corner tracks re-adjusted under one SIMPLE_RADIAL camera
(vgg_readjusted_reference.py), and against bootstrap samples of those tracks, numpy only.

For the full set of tracks and for each of `--samples` resamples (seeds 1…N): the starting model is
written, `colmap bundle_adjuster` frees the focal length, the principal point and k, and every
estimate is compared with the result (compare_cameras.compare). Printed: the reference's intrinsics
per sample, each estimate's centre and rotation RMS (and the rotation RMS without the common
camera-frame offset that the reference's uncertain principal point puts into every view,
compare_cameras.py), and for a pair `--ratio A/B` the ratio of A's errors to B's over the samples
(median, range, in how many A is better). The spread over samples is how far the reference's own
sampling moves the verdict.

    house_reference_bootstrap.py --vgg DIR/model_house --work DIR --estimate h=DIR --estimate g=DIR
                                 [--samples 30] [--ratio g/h] [--colmap colmap] [--model RADIAL]
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys

import colmap_model
import compare_cameras
import vgg_readjusted_reference


def adjust(colmap, vgg, folder, seed, model):
    """The re-adjusted reference of one sample (seed None: every track) in folder/out."""
    shutil.rmtree(folder, ignore_errors=True)
    vgg_readjusted_reference.write_model(vgg, os.path.join(folder, "in"), seed, model)
    os.makedirs(os.path.join(folder, "out"))
    log = os.path.join(folder, "bundle_adjuster.log")
    with open(log, "w") as f:
        subprocess.run([colmap, "bundle_adjuster", "--input_path", os.path.join(folder, "in"), "--output_path",
                        os.path.join(folder, "out"), "--BundleAdjustment.refine_focal_length", "1",
                        "--BundleAdjustment.refine_principal_point", "1", "--BundleAdjustment.refine_extra_params",
                        "1", "--BundleAdjustment.max_num_iterations", "200"],
                       stdout=f, stderr=subprocess.STDOUT, check=True,
                       env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
    return colmap_model.read_model(os.path.join(folder, "out"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vgg", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--estimate", action="append", required=True, help="NAME=MODEL_DIR")
    parser.add_argument("--samples", type=int, default=30)
    parser.add_argument("--ratio", action="append", default=[], help="A/B: A's errors over B's")
    parser.add_argument("--colmap", default="colmap")
    parser.add_argument("--model", default="SIMPLE_RADIAL", choices=["SIMPLE_RADIAL", "RADIAL"],
                        help="the reference's camera model")
    args = parser.parse_args()
    if shutil.which(args.colmap) is None:
        sys.exit("house_reference_bootstrap.py: %s is not on PATH (COLMAP adjusts the reference)" % args.colmap)
    for needed in ("2D/house.nview-corners", "3D/house.p3d"):
        if not os.path.isfile(os.path.join(args.vgg, needed)):
            sys.exit("house_reference_bootstrap.py: no %s under --vgg %s" % (needed, args.vgg))
    estimates = {}
    for e in args.estimate:
        name, _, path = e.partition("=")
        estimates[name] = colmap_model.read_model(path)

    results = []  # per sample: {name: (centre RMS, rotation RMS, offset-free rotation RMS)}
    for seed in [None] + list(range(1, args.samples + 1)):
        label = "all" if seed is None else "s%d" % seed
        reference = adjust(args.colmap, args.vgg, os.path.join(args.work, label), seed, args.model)
        camera = list(reference.cameras.values())[0]
        errors = {}
        for name, estimate in estimates.items():
            report = compare_cameras.compare(reference, estimate)
            errors[name] = (report["center"]["rms"], report["rotation_deg"]["rms"],
                            report["rotation_offset_free_deg"]["rms"])
        if seed is not None:
            results.append(errors)
        print("%-4s f %.1f cx %.1f cy %.1f k %s | %s" % (
            label, *camera.params[:3], " ".join("%.3f" % k for k in camera.params[3:]), " ".join("%s %.5f / %.3f° (%.3f°)" % (n, *errors[n]) for n in estimates)), flush=True)

    for ratio in args.ratio:
        a, _, b = ratio.partition("/")
        for index, what in ((0, "centres"), (1, "rotations"), (2, "rotations without the common offset")):
            values = [r[a][index] / r[b][index] for r in results]
            print("%s %s: median %.3f (%.3f–%.3f); %s better in %d of %d samples" % (
                ratio, what, statistics.median(values), min(values), max(values), a,
                sum(v < 1 for v in values), len(values)))


if __name__ == "__main__":
    sys.exit(main())
