#!/usr/bin/env python3
"""Which lines hold the cameras: each line's cost under two camera sets (numpy only).

    line_cost_shift.py compare --from DIR --to DIR [--ids FILE] [--top N]
    line_cost_shift.py truth-in-frame --estimate DIR --reference DIR --output DIR

`compare` reads two text models that share their line tracks (lines3D.txt, lines2D.txt: the same
LINE3D_IDs and segments, e.g. a map and the same map re-fitted with other cameras held) and prints,
per line, the sum of its squared endpoint residuals in each, the total change, how few lines carry
it, and the lines that grow most (track length, 3D length / scene diagonal). `--ids` reports the
lines listed in FILE (one id per line) apart from the others.

`truth-in-frame` writes a copy of --estimate whose cameras and poses are the reference's (ground
truth: PINHOLE per image), moved into the estimate's frame by the inverse of the similarity that
aligns the estimate's centres to the reference's (compare_cameras.umeyama): re-fit its lines and
points with the cameras held (`plucker triangulate`, then `plucker refine` without --refine-*) to see
what the observations cost at the truth.

The residual is computed here, not by plucker, so that the benchmark does not judge plucker by
plucker: each observed endpoint is undistorted to normalised coordinates (SIMPLE_PINHOLE, PINHOLE,
SIMPLE_RADIAL, RADIAL; fixed-point iteration), the line's image is l = R·m + t × R·d
(cam_from_world, Plücker (m; d) in the world frame) and the residual is the endpoint's distance to
it in the camera's pinhole image, pixels — the same convention as plucker's line residual
(plugins/ceres/plucker/ceres/cost_functions.h). Points are not read.
"""

import argparse
import os
import shutil
import sys

import numpy as np

import colmap_model
import compare_cameras


def _rows(path):
    with open(path, "r", encoding="utf-8") as f:
        return [line.split() for line in f if line.strip() and not line.startswith("#")]


def read_lines(model_dir):
    """segments {(image_id, segment_id): (p1, p2)}, lines {id: (m, d, p1, p2, track)}."""
    segments = {(int(r[0]), int(r[1])): (np.array(r[2:4], float), np.array(r[4:6], float))
                for r in _rows(os.path.join(model_dir, "lines2D.txt"))}
    lines = {}
    for r in _rows(os.path.join(model_dir, "lines3D.txt")):
        v = np.array(r[1:13], float)
        track = list(zip(map(int, r[14::2]), map(int, r[15::2])))
        lines[int(r[0])] = (v[0:3], v[3:6], v[6:9], v[9:12], track)
    return segments, lines


def normalized(camera, pixel):
    """Undistorted normalised coordinates of a pixel (COLMAP's pixel frame)."""
    fx, fy, cx, cy, extra = camera.intrinsics()
    distorted = (np.asarray(pixel, float) - (cx, cy)) / (fx, fy)
    if camera.model in ("SIMPLE_PINHOLE", "PINHOLE"):
        return distorted
    if camera.model not in ("SIMPLE_RADIAL", "RADIAL"):
        raise ValueError("camera %d: model %s is not supported here" % (camera.camera_id, camera.model))
    k1, k2 = extra[0], (extra[1] if len(extra) > 1 else 0.0)
    u = distorted.copy()
    for _ in range(100):  # u·(1 + k1 r² + k2 r⁴) = distorted; converges fast for |k r²| << 1
        r2 = u @ u
        u = distorted / (1.0 + k1 * r2 + k2 * r2 * r2)
    return u


def segment_residuals(model, line, segment, image_id):
    """The two endpoints' signed distances to the projected line, pinhole pixels."""
    m, d = line[0], line[1]
    image = model.images[image_id]
    camera = model.cameras[image.camera_id]
    R = image.rotation()
    l = R @ m + np.cross(image.tvec, R @ d)
    fx, fy, _, _, _ = camera.intrinsics()
    scale = 1.0 / np.hypot(l[0] / fx, l[1] / fy)
    return [scale * (l[0] * u[0] + l[1] * u[1] + l[2]) for u in (normalized(camera, p) for p in segment)]


def line_costs(model_dir):
    """{line id: (Σ r², track length, 3D length)} and the scene diagonal (middle 98 % of the points)."""
    model = colmap_model.read_model(model_dir)
    segments, lines = read_lines(model_dir)
    costs = {}
    for line_id, line in lines.items():
        total = sum(r * r for image_id, segment_id in line[4]
                    for r in segment_residuals(model, line, segments[(image_id, segment_id)], image_id))
        costs[line_id] = (total, len(line[4]), float(np.linalg.norm(line[3] - line[2])))
    points = np.array([r[1:4] for r in _rows(os.path.join(model_dir, "points3D.txt"))], float)
    diagonal = float(np.linalg.norm(np.percentile(points, 99, axis=0) - np.percentile(points, 1, axis=0))) \
        if len(points) >= 10 else float("nan")
    return costs, diagonal


def compare(args):
    before, diagonal = line_costs(args.from_dir)
    after, _ = line_costs(args.to_dir)
    ids = sorted(set(before) & set(after))
    a = np.array([before[i][0] for i in ids])
    b = np.array([after[i][0] for i in ids])
    change = b - a
    residuals = 2 * sum(before[i][1] for i in ids)  # two endpoints per segment
    print("%d lines in both; Σ r² %.1f -> %.1f (change %+.1f); RMS %.4f -> %.4f px"
          % (len(ids), a.sum(), b.sum(), change.sum(), np.sqrt(a.sum() / residuals), np.sqrt(b.sum() / residuals)))
    order = np.argsort(-change)
    grown = np.cumsum(change[order])
    for k in (10, 30, 100, 300):
        if k <= len(ids):
            print("  the %d lines that grow most: %+.1f (%.0f %% of the change)"
                  % (k, grown[k - 1], 100 * grown[k - 1] / change.sum() if change.sum() else float("nan")))
    print("  lines that shrink: %d; that grow: %d" % ((change < 0).sum(), (change > 0).sum()))
    if args.ids:
        chosen = {int(x) for x in open(args.ids, encoding="utf-8").read().split()}
        mask = np.array([i in chosen for i in ids])
        print("  listed (%d): %.1f -> %.1f (%+.1f); the others: %.1f -> %.1f (%+.1f)"
              % (mask.sum(), a[mask].sum(), b[mask].sum(), change[mask].sum(), a[~mask].sum(), b[~mask].sum(),
                 change[~mask].sum()))
    print("  %8s %5s %10s %10s %12s" % ("line", "views", "Σ r² from", "Σ r² to", "length/diag"))
    for j in order[:args.top]:
        i = ids[j]
        print("  %8d %5d %10.2f %10.2f %12.3f" % (i, before[i][1], a[j], b[j], before[i][2] / diagonal))
    return 0


def truth_in_frame(args):
    estimate = colmap_model.read_model(args.estimate)
    reference = colmap_model.read_model(args.reference)
    ref_by_name = reference.images_by_name()
    names = sorted(set(ref_by_name) & {im.name for im in estimate.images.values()})
    est_by_name = estimate.images_by_name()
    s, R, t = compare_cameras.umeyama(np.array([est_by_name[n].center() for n in names]),
                                      np.array([ref_by_name[n].center() for n in names]))
    if os.path.exists(args.output):
        raise ValueError("%s exists" % args.output)
    shutil.copytree(args.estimate, args.output)
    cameras, out = [], []
    with open(os.path.join(args.estimate, "images.txt"), "r", encoding="utf-8") as f:
        text = [line.rstrip("\n") for line in f]
    data = [k for k, line in enumerate(text) if line and not line.startswith("#")]
    for k, line in enumerate(text):
        if k in data[0::2]:
            items = line.split()
            ref = ref_by_name.get(items[9])
            if ref is None:
                raise ValueError("image %s is not in the reference" % items[9])
            # X_cam = R_ref (s R X + t) + t_ref, so in the estimate's frame (divided by s):
            R_ref = ref.rotation()
            rotation = R_ref @ R
            translation = (R_ref @ t + ref.tvec) / s
            camera = reference.cameras[ref.camera_id]
            fx, fy, cx, cy, _ = camera.intrinsics()
            cameras.append("%s PINHOLE %d %d %.17g %.17g %.17g %.17g" % (items[0], camera.width, camera.height,
                                                                          fx, fy, cx, cy))
            items[1:8] = ["%.17g" % v for v in (*colmap_model.rotation_to_quaternion(rotation), *translation)]
            items[8] = items[0]  # one camera per image
            line = " ".join(items)
        out.append(line)
    with open(os.path.join(args.output, "images.txt"), "w", encoding="utf-8") as f:
        f.write("\n".join(out) + "\n")
    with open(os.path.join(args.output, "cameras.txt"), "w", encoding="utf-8") as f:
        f.write("# Camera list with one line of data per camera:\n# Number of cameras: %d\n" % len(cameras))
        f.write("\n".join(cameras) + "\n")
    print("wrote %s (similarity scale %.6g)" % (args.output, s))
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("compare", help="each line's cost under two camera sets")
    c.add_argument("--from", dest="from_dir", required=True)
    c.add_argument("--to", dest="to_dir", required=True)
    c.add_argument("--ids", help="a file of line ids to report apart")
    c.add_argument("--top", type=int, default=10)
    t = sub.add_parser("truth-in-frame", help="the reference's cameras in the estimate's frame")
    t.add_argument("--estimate", required=True)
    t.add_argument("--reference", required=True)
    t.add_argument("--output", required=True)
    args = parser.parse_args(argv)
    try:
        return compare(args) if args.command == "compare" else truth_in_frame(args)
    except (colmap_model.ModelError, ValueError, OSError, KeyError) as error:
        print("line_cost_shift: %s" % error, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
