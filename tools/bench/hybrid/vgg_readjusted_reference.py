#!/usr/bin/env python3
"""A second reference for the VGG house's cameras: VGG's own corner tracks re-adjusted under one
lens-aware camera, numpy only (the adjustment is COLMAP's `bundle_adjuster`, run by the caller).

Why: VGG's cameras are ten independent 3×4 matrices. Their intrinsics differ from image to image
(focal lengths 594–666 px, principal points 387–493 px in x) and none models the lens's barrel
distortion (k ≈ −0.13 in every COLMAP model of these images), so a rotation taken from them absorbs
the intrinsics' scatter: every estimate's rotation error against them grows along the turntable from
~5° to ~12° (docs/ceres.md). They cannot judge a change of 0.2°.

What this writes: a COLMAP text model (cameras.txt, images.txt, points3D.txt) with
  - one SIMPLE_RADIAL camera for all ten images (768 × 576; f the mean of VGG's, the principal point at
    the image centre, k = 0: starting values only);
  - each image's pose from VGG's P = K [R | t] (RQ decomposition; the world mirrored, z → −z, when
    VGG's cameras are, as `plucker import-vgg` does);
  - VGG's 672 corner tracks (house.nview-corners, house.###.corners: Harris corners, subpixel) as the
    observations, VGG's 3D points (house.p3d) as their starting positions.
`colmap bundle_adjuster` with the focal length, the principal point and k freed then gives cameras
that explain VGG's hand-checked correspondences under the lens model the images need. Those
correspondences share nothing with SIFT, COLMAP's matcher or plucker's line maps; what the reference
shares with the estimates is the camera model (SIMPLE_RADIAL) and the images.

    vgg_readjusted_reference.py --vgg DIR/model_house --output DIR [--resample SEED] [--model RADIAL]
    vgg_readjusted_reference.py --vgg DIR/model_house --output MODEL --line-tracks

`--line-tracks` adds VGG's annotated segments and line tracks to a text model of the house, so that
`plucker triangulate` gives VGG's lines under the adjusted cameras: a judge of line tracks built like
VGG's but with a lens-aware camera (plucker_line_bench house --judge).

`--resample SEED` draws the 672 tracks with replacement (a bootstrap sample; a track drawn twice
becomes two points): the spread of the adjusted cameras over such samples is how far the reference's
own sampling moves it.
"""

import argparse
import os
import sys

import numpy as np

import colmap_model

WIDTH, HEIGHT = 768, 576
# VGG's first pixel centre is at (0, 0), COLMAP's at (0.5, 0.5) (plugins/vgg/plucker/vgg/vgg_import.h).
VGG_TO_COLMAP_PIXELS = 0.5
NAMES = ["house.%03d" % i for i in range(10)]


def rq(A):
    """A = K R with K upper triangular (positive diagonal) and R orthonormal."""
    flip = np.flipud(np.eye(3))
    Q, U = np.linalg.qr((flip @ A).T)
    K = flip @ U.T @ flip
    R = flip @ Q.T
    signs = np.diag(np.sign(np.diag(K)))
    return K @ signs, signs @ R


def row_entries(row):
    """(view, feature index) of one row of an n-view match file; views without one are skipped (the
    README says *, the house's files have -1)."""
    for view, entry in enumerate(row[: len(NAMES)]):
        if entry != "*" and int(entry) >= 0:
            yield view, int(entry)


def read_rows(path):
    with open(path) as f:
        return [line.split() for line in f if line.strip()]


def read_cameras(vgg, names):
    """Per image (K, R, t) with R a rotation, and whether the world had to be mirrored."""
    Ps = [np.array(read_rows(os.path.join(vgg, "3D", n + ".P")), dtype=float) for n in names]
    mirror = np.linalg.det(Ps[0][:, :3]) < 0
    flip = np.diag([1.0, 1.0, -1.0, 1.0]) if mirror else np.eye(4)
    cameras = []
    for name, P in zip(names, Ps):
        P = P @ flip
        if np.linalg.det(P[:, :3]) < 0:
            raise ValueError("%s.P: mirrored unlike the first view" % name)
        K, R = rq(P[:, :3])
        scale = K[2, 2]  # > 0: keeps the sign of the depths
        K, P = K / scale, P / scale
        t = np.linalg.solve(K, P[:, 3])
        cameras.append((K, R, t))
    return cameras, mirror


def write_model(vgg, output, resample=None, model="SIMPLE_RADIAL"):
    """Writes the starting model to `output`; returns (images, points, observations, mirrored, f)."""
    cameras, mirror = read_cameras(vgg, NAMES)
    corners = [np.array(read_rows(os.path.join(vgg, "2D", n + ".corners")), dtype=float)[:, :2] + VGG_TO_COLMAP_PIXELS
               for n in NAMES]
    tracks = read_rows(os.path.join(vgg, "2D", "house.nview-corners"))
    points = np.array(read_rows(os.path.join(vgg, "3D", "house.p3d")), dtype=float)
    if len(tracks) != len(points):
        raise ValueError("house.nview-corners has %d rows, house.p3d %d" % (len(tracks), len(points)))
    if mirror:
        points[:, 2] = -points[:, 2]
    if resample is not None:
        drawn = np.random.default_rng(resample).integers(0, len(tracks), len(tracks))
        tracks = [tracks[i] for i in drawn]
        points = points[drawn]

    # Observations per image: (x, y, point id); a point id per track row, from 1.
    observations = [[] for _ in NAMES]
    point_tracks = {}
    for row_index, row in enumerate(tracks):
        point_id = row_index + 1
        for view, k in row_entries(row):
            xy = corners[view][k]
            point_tracks.setdefault(point_id, []).append((view + 1, len(observations[view])))
            observations[view].append((xy[0], xy[1], point_id))

    os.makedirs(output, exist_ok=True)
    focal = float(np.mean([0.5 * (K[0, 0] + K[1, 1]) for K, _, _ in cameras]))
    with open(os.path.join(output, "cameras.txt"), "w") as f:
        f.write("# VGG's corner tracks under one %s camera (starting values)\n" % model)
        extra = {"SIMPLE_RADIAL": " 0", "RADIAL": " 0 0"}[model]
        f.write("1 %s %d %d %.6f %.6f %.6f%s\n" % (model, WIDTH, HEIGHT, focal, WIDTH / 2, HEIGHT / 2, extra))
    with open(os.path.join(output, "images.txt"), "w") as f:
        for i, (name, (K, R, t)) in enumerate(zip(NAMES, cameras)):
            q = colmap_model.rotation_to_quaternion(R)
            pose = " ".join("%.17g" % v for v in list(q) + list(t))
            f.write("%d %s 1 %s.pgm\n" % (i + 1, pose, name))
            f.write(" ".join("%.6f %.6f %d" % o for o in observations[i]) + "\n")
    with open(os.path.join(output, "points3D.txt"), "w") as f:
        for point_id, track in sorted(point_tracks.items()):
            X = points[point_id - 1]
            elements = " ".join("%d %d" % e for e in track)
            f.write("%d %.17g %.17g %.17g 0 0 0 0 %s\n" % (point_id, X[0], X[1], X[2], elements))
    return len(NAMES), len(point_tracks), sum(len(o) for o in observations), mirror, focal


def write_line_tracks(vgg, model_dir):
    """Writes model_dir/lines2D.txt: VGG's annotated segments (house.###.lines, in COLMAP's pixels) with
    the track of each row of house.nview-lines as its LINE3D_ID (the row's index + 1). A segment that a
    second row uses too (VGG's duplicate rows) is written again with a new SEGMENT_ID (10000 + n), as
    `plucker import-vgg` does, so that the judge merges the two rows into one label. Returns
    (segments, tracks)."""
    segments = [np.array(read_rows(os.path.join(vgg, "2D", n + ".lines")), dtype=float)[:, :4] + VGG_TO_COLMAP_PIXELS
                for n in NAMES]
    rows = read_rows(os.path.join(vgg, "2D", "house.nview-lines"))
    track_of = [dict() for _ in NAMES]  # per view: segment index -> LINE3D_ID
    extra = [[] for _ in NAMES]  # per view: (segment index, LINE3D_ID) of second uses
    for row_index, row in enumerate(rows):
        for view, k in row_entries(row):
            if k in track_of[view]:
                extra[view].append((k, row_index + 1))
            else:
                track_of[view][k] = row_index + 1
    written = 0
    with open(os.path.join(model_dir, "lines2D.txt"), "w") as f:
        f.write("# VGG's annotated segments and line tracks (house.nview-lines), COLMAP's pixels\n")
        for view in range(len(NAMES)):
            for k, (x1, y1, x2, y2) in enumerate(segments[view]):
                f.write("%d %d %.6f %.6f %.6f %.6f %d\n" % (view + 1, k, x1, y1, x2, y2, track_of[view].get(k, -1)))
                written += 1
            for n, (k, track) in enumerate(extra[view]):
                x1, y1, x2, y2 = segments[view][k]
                f.write("%d %d %.6f %.6f %.6f %.6f %d\n" % (view + 1, 10000 + n, x1, y1, x2, y2, track))
                written += 1
    return written, len(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--vgg", required=True, help="VGG's model_house folder (2D/, 3D/)")
    parser.add_argument("--output", required=True, help="folder for the COLMAP text model (created)")
    parser.add_argument("--resample", type=int, help="seed of a bootstrap sample of the tracks")
    parser.add_argument("--model", default="SIMPLE_RADIAL", choices=["SIMPLE_RADIAL", "RADIAL"],
                        help="the camera model of the re-adjustment (RADIAL: k1 and k2)")
    parser.add_argument("--line-tracks", action="store_true",
                        help="write only lines2D.txt (VGG's segments and line tracks) into --output, an "
                             "existing text model of the house (say the adjusted reference, converted)")
    args = parser.parse_args()
    for needed in ("2D", "3D"):
        if not os.path.isdir(os.path.join(args.vgg, needed)):
            sys.exit("vgg_readjusted_reference.py: --vgg %s has no %s/ folder (VGG's model_house)" % (args.vgg, needed))
    if args.line_tracks:
        print("vgg_readjusted_reference: %d segments, %d line tracks" % write_line_tracks(args.vgg, args.output))
        return 0
    summary = write_model(args.vgg, args.output, args.resample, args.model)
    print("vgg_readjusted_reference: %d images, %d points, %d observations, mirrored %s, start f %.1f px" % summary)


if __name__ == "__main__":
    sys.exit(main())
