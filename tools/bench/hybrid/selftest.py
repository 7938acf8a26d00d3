#!/usr/bin/env python3
"""Checks of the benchmark's own arithmetic (numpy only): run before trusting its numbers.

    selftest.py [--reference DIR]

1. Umeyama recovers a known similarity exactly, and compare() reports zero error for a model that
   is the reference moved by a similarity (poses as COLMAP stores them), non-zero for a perturbed one.
2. Quaternion <-> rotation round trips.
3. With --reference (a model written by strecha_reference.py or any COLMAP model), the same
   similarity test on its real cameras, through the text writer and reader.
Prints "N passed, N failed".
"""

import argparse
import os
import sys
import tempfile

import numpy as np

import colmap_model
import compare_cameras

PASSED = []
FAILED = []


def check(name, ok, detail=""):
    (PASSED if ok else FAILED).append(name)
    print("%s %s %s" % ("ok  " if ok else "FAIL", name, detail))


def random_rotation(rng):
    q = rng.normal(size=4)
    return colmap_model.quaternion_to_rotation(q / np.linalg.norm(q))


def moved(model, s, R, t):
    """The same cameras in a world X' = s R X + t: C' = s R C + t, R_cam' = R_cam Rᵀ, t' = −R_cam' C'."""
    images = []
    for im in model.images.values():
        R_cam = im.rotation() @ R.T
        C = s * R @ im.center() + t
        images.append(colmap_model.Image(im.image_id, colmap_model.rotation_to_quaternion(R_cam),
                                         -R_cam @ C, im.camera_id, im.name))
    return images


def similarity_case(name, reference, rng):
    s, R, t = 3.7, random_rotation(rng), rng.normal(size=3) * 10
    with tempfile.TemporaryDirectory() as tmp:
        colmap_model.write_model_text(tmp, list(reference.cameras.values()), moved(reference, s, R, t))
        estimate = colmap_model.read_model(tmp)
        report = compare_cameras.compare(reference, estimate, scale=1000.0)
    check(name + ": centre error 0 after a similarity", report["center"]["max"] < 1e-6,
          "(max %.3g)" % report["center"]["max"])
    check(name + ": rotation error 0 after a similarity", report["rotation_deg"]["max"] < 1e-7,
          "(max %.3g deg)" % report["rotation_deg"]["max"])
    check(name + ": alignment scale 1/s", abs(report["alignment"]["scale"] * s - 1) < 1e-9)
    # one camera rotated by 1 degree about its own axis: that camera shows 1 degree, the others 0
    images = moved(reference, s, R, t)
    first = images[0]
    Rx = colmap_model.quaternion_to_rotation([np.cos(np.radians(0.5)), np.sin(np.radians(0.5)), 0, 0])
    R_cam = Rx @ first.rotation()
    C = first.center()
    images[0] = colmap_model.Image(first.image_id, colmap_model.rotation_to_quaternion(R_cam), -R_cam @ C,
                                   first.camera_id, first.name)
    with tempfile.TemporaryDirectory() as tmp:
        colmap_model.write_model_text(tmp, list(reference.cameras.values()), images)
        report = compare_cameras.compare(reference, colmap_model.read_model(tmp))
    per = {p["name"]: p["rotation_deg"] for p in report["per_image"]}
    check(name + ": a 1 degree rotation of one camera reads 1 degree", abs(per[first.name] - 1.0) < 1e-6,
          "(%.9f)" % per[first.name])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(7)

    source = rng.normal(size=(12, 3))
    R, s, t = random_rotation(rng), 0.42, np.array([1.0, -2.0, 3.0])
    target = (s * (R @ source.T)).T + t
    s2, R2, t2 = compare_cameras.umeyama(source, target)
    check("umeyama recovers s, R, t", abs(s2 - s) < 1e-12 and np.abs(R2 - R).max() < 1e-12
          and np.abs(t2 - t).max() < 1e-12)

    for _ in range(50):
        Rr = random_rotation(rng)
        q = colmap_model.rotation_to_quaternion(Rr)
        if np.abs(colmap_model.quaternion_to_rotation(q) - Rr).max() > 1e-12:
            check("quaternion round trip", False)
            break
    else:
        check("quaternion round trip (50 rotations)", True)

    cameras = [colmap_model.Camera(1, "PINHOLE", 100, 100, [100, 100, 50, 50])]
    images = []
    for i in range(8):
        Rc = random_rotation(rng)
        C = rng.normal(size=3) * 5
        images.append(colmap_model.Image(i + 1, colmap_model.rotation_to_quaternion(Rc), -Rc @ C, 1, "im%d" % i))
    with tempfile.TemporaryDirectory() as tmp:
        colmap_model.write_model_text(tmp, cameras, images)
        synthetic = colmap_model.read_model(tmp)
    similarity_case("synthetic", synthetic, rng)
    if args.reference:
        similarity_case(os.path.basename(os.path.normpath(args.reference)),
                        colmap_model.read_model(args.reference), rng)
    print("%d passed, %d failed" % (len(PASSED), len(FAILED)))
    return 1 if FAILED else 0


if __name__ == "__main__":
    sys.exit(main())
