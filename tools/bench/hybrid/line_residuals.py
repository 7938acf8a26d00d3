#!/usr/bin/env python3
"""How well a model's cameras explain its own observations, and what its segments' edge samples say
about the lens (numpy only).

    line_residuals.py MODEL [--cameras-from REFERENCE --plucker BIN --work DIR] [--json OUT]

MODEL is a plucker model in the text layout (cameras.txt, images.txt, points3D.txt, lines2D.txt,
lines3D.txt, optionally lines2D_samples.txt). With --cameras-from, its observations (keypoints, point
tracks, segments, line tracks, edge samples) are first put under REFERENCE's cameras and poses (images
paired by NAME; e.g. a scene's ground truth), and `BIN triangulate` rebuilds the points and lines there
(in DIR/triangulated): the residuals then say how well the reference explains the images.

Reported, in pixels:
  points     RMS reprojection error of the keypoints;
  endpoints  RMS distance of the segments' endpoints to the image of their 3D line (the projected line,
             followed through the distortion);
  samples    the same for the edge samples; their mean signed residual, positive away from the principal
             point (outward_px); and their bow (bow_px): over the segments with 3 samples or more, the mean
             of the middle sample's outward residual minus the mean of the first and last one's. A straight
             3D line whose image the camera model bends wrongly shows as a bow ≠ 0 (> 0: the image bulges
             outwards of the model's, as barrel distortion that the model lacks makes it): the plumb-line
             evidence;
  polarity   the samples' and the endpoints' mean offset towards their segment's brighter side (the
             detector orients segments darker side left of p1 → p2).
Camera models: SIMPLE_PINHOLE, PINHOLE, SIMPLE_RADIAL, RADIAL. Residuals above 3 px (4 px for points)
are left out of the means as outliers, and counted.
"""

import argparse
import json
import os
import subprocess
import sys

import numpy as np

import colmap_model


def _rows(path):
    with open(path, "r", encoding="utf-8") as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                yield line.split()


class Observations:
    """A text model's keypoints, segments, samples, points and lines, beside its cameras and poses."""

    def __init__(self, path):
        model = colmap_model.read_model(path)
        self.cameras, self.images = model.cameras, model.images
        self.keypoints = {}  # image_id -> [(x, y, point3D_id)]
        with open(os.path.join(path, "images.txt"), "r", encoding="utf-8") as f:
            lines = [line for line in f if not line.startswith("#")]
        for i in range(0, len(lines) - 1, 2):
            image_id = int(lines[i].split()[0])
            v = lines[i + 1].split()
            self.keypoints[image_id] = [(float(v[j]), float(v[j + 1]), int(v[j + 2])) for j in range(0, len(v), 3)]
        self.points = {int(f[0]): np.array([float(x) for x in f[1:4]]) for f in _rows(os.path.join(path, "points3D.txt"))}
        self.segments = {(int(f[0]), int(f[1])): (np.array([float(f[2]), float(f[3])]), np.array([float(f[4]), float(f[5])]))
                         for f in _rows(os.path.join(path, "lines2D.txt"))}
        self.samples = {}
        samples = os.path.join(path, "lines2D_samples.txt")
        if os.path.isfile(samples):
            for f in _rows(samples):
                n = int(f[2])
                self.samples[(int(f[0]), int(f[1]))] = np.array([float(x) for x in f[3:3 + 2 * n]]).reshape(n, 2)
        self.lines = {}  # line3D_id -> (p1, p2, track)
        for f in _rows(os.path.join(path, "lines3D.txt")):
            track = [(int(f[i]), int(f[i + 1])) for i in range(14, len(f), 2)]
            self.lines[int(f[0])] = (np.array([float(x) for x in f[7:10]]), np.array([float(x) for x in f[10:13]]), track)


def project(camera, image, X):
    """Pixels of world points X (N, 3) in `image`, and which are in front of it."""
    Xc = X @ image.rotation().T + image.tvec
    front = Xc[:, 2] > 1e-12
    x = Xc[:, :2] / np.where(front, Xc[:, 2], 1.0)[:, None]
    fx, fy, cx, cy, extra = camera.intrinsics()
    r2 = (x ** 2).sum(axis=1)
    if camera.model in ("SIMPLE_PINHOLE", "PINHOLE"):
        factor = np.ones_like(r2)
    elif camera.model == "SIMPLE_RADIAL":
        factor = 1.0 + extra[0] * r2
    elif camera.model == "RADIAL":
        factor = 1.0 + extra[0] * r2 + extra[1] * r2 * r2
    else:
        raise SystemExit("line_residuals.py: camera model %s is not supported" % camera.model)
    return np.stack([fx * x[:, 0] * factor + cx, fy * x[:, 1] * factor + cy], axis=1), front


def _line_image(obs, p1, p2, image):
    """The image of the 3D line through p1, p2, as a dense polyline over half its length beyond each end."""
    t = np.linspace(-0.5, 1.5, 2001)
    curve, front = project(obs.cameras[image.camera_id], image, p1 + t[:, None] * (p2 - p1))
    return curve[front]


def _signed_distance(curve, p):
    """p's distance to the polyline, along the normal at its nearest vertex, and that unit normal."""
    j = int(np.argmin(((curve - p) ** 2).sum(axis=1)))
    j = min(max(j, 1), len(curve) - 2)
    tangent = curve[j + 1] - curve[j - 1]
    tangent /= np.linalg.norm(tangent)
    normal = np.array([-tangent[1], tangent[0]])
    return float((p - curve[j]) @ normal), normal


def analyse(obs):
    point_residuals = []
    for image_id, keypoints in obs.keypoints.items():
        tracked = [(x, y, p) for x, y, p in keypoints if p != -1 and p in obs.points]
        if not tracked:
            continue
        image = obs.images[image_id]
        uv, front = project(obs.cameras[image.camera_id], image, np.array([obs.points[p] for _, _, p in tracked]))
        point_residuals.append(np.linalg.norm(np.array([[x, y] for x, y, _ in tracked]) - uv, axis=1)[front])
    endpoints, endpoint_bright, samples, sample_bright, outward_offsets, bows = [], [], [], [], [], []
    for p1, p2, track in obs.lines.values():
        for image_id, segment_id in track:
            image = obs.images[image_id]
            curve = _line_image(obs, p1, p2, image)
            if len(curve) < 3:
                continue
            a, b = obs.segments[(image_id, segment_id)]
            along = (b - a) / np.linalg.norm(b - a)
            bright = np.array([-along[1], along[0]])  # the right of a -> b: the brighter side
            fx, fy, cx, cy, _ = obs.cameras[image.camera_id].intrinsics()
            outward = (a + b) / 2 - np.array([cx, cy])
            for p in (a, b):
                r, normal = _signed_distance(curve, p)
                endpoints.append(abs(r))
                endpoint_bright.append(r if normal @ bright > 0 else -r)
            profile = []  # (fraction along a -> b, residual outwards)
            for p in obs.samples.get((image_id, segment_id), []):
                r, normal = _signed_distance(curve, p)
                samples.append(abs(r))
                sample_bright.append(r if normal @ bright > 0 else -r)
                profile.append((float((p - a) @ (b - a) / ((b - a) @ (b - a))), r if normal @ outward > 0 else -r))
            outward_offsets.extend(r for _, r in profile)
            if len(profile) >= 3 and all(abs(r) < 3.0 for _, r in profile):
                profile.sort()
                middle = min(profile, key=lambda item: abs(item[0] - 0.5))[1]
                bows.append(middle - (profile[0][1] + profile[-1][1]) / 2)
    return summarise(np.concatenate(point_residuals) if point_residuals else np.zeros(0), np.array(endpoints),
                     np.array(endpoint_bright), np.array(samples), np.array(sample_bright),
                     np.array(outward_offsets), np.array(bows))


def _rms(values, limit):
    kept = values[values < limit]
    return {"count": int(len(values)), "outliers": int(len(values) - len(kept)),
            "rms_px": float(np.sqrt((kept ** 2).mean())) if len(kept) else 0.0}


def _mean(values):
    kept = values[np.abs(values) < 3.0]
    return float(kept.mean()) if len(kept) else 0.0


def summarise(points, endpoints, endpoint_bright, samples, sample_bright, outward_offsets, bows):
    return {
        "points": _rms(points, 4.0),
        "endpoints": _rms(endpoints, 3.0),
        "samples": dict(_rms(samples, 3.0), outward_px=_mean(outward_offsets), segments_with_bow=int(len(bows)),
                        bow_px=float(bows.mean()) if len(bows) else 0.0),
        "polarity": {"endpoints_towards_bright_px": _mean(endpoint_bright),
                     "samples_towards_bright_px": _mean(sample_bright)},
    }


def under_cameras(model, reference, plucker, work):
    """MODEL's observations under REFERENCE's cameras and poses, triangulated there by plucker."""
    ref = colmap_model.read_model(reference)
    by_name = ref.images_by_name()
    target = os.path.join(work, "model")
    os.makedirs(target, exist_ok=True)
    with open(os.path.join(model, "images.txt"), "r", encoding="utf-8") as f:
        lines = [line for line in f if not line.startswith("#")]
    with open(os.path.join(target, "images.txt"), "w", encoding="utf-8") as out:
        for i in range(0, len(lines) - 1, 2):
            v = lines[i].split()
            if v[9] not in by_name:
                raise SystemExit("line_residuals.py: image %s is not in %s" % (v[9], reference))
            r = by_name[v[9]]
            out.write("%s %s %d %s\n" % (v[0], " ".join(repr(float(x)) for x in list(r.qvec) + list(r.tvec)),
                                         r.camera_id, v[9]))
            out.write(lines[i + 1])
    with open(os.path.join(target, "cameras.txt"), "w", encoding="utf-8") as out:
        for c in ref.cameras.values():
            out.write("%d %s %d %d %s\n" % (c.camera_id, c.model, c.width, c.height, " ".join(repr(float(x)) for x in c.params)))
    for name in ("points3D.txt", "lines2D.txt", "lines3D.txt", "lines2D_samples.txt"):
        source = os.path.join(model, name)
        if os.path.isfile(source):
            with open(source, "rb") as f, open(os.path.join(target, name), "wb") as out:
                out.write(f.read())
    triangulated = os.path.join(work, "triangulated")
    subprocess.run([plucker, "triangulate", "--quiet", "--overwrite", "--input", target, "--output", triangulated],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return triangulated


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("model")
    parser.add_argument("--cameras-from", metavar="REFERENCE")
    parser.add_argument("--plucker", default="build/bin/plucker")
    parser.add_argument("--work", metavar="DIR", help="where --cameras-from builds its model (required with it)")
    parser.add_argument("--json", metavar="OUT")
    args = parser.parse_args(argv)
    path = args.model
    if args.cameras_from:
        if not args.work:
            parser.error("--cameras-from needs --work DIR")
        path = under_cameras(args.model, args.cameras_from, args.plucker, args.work)
    result = analyse(Observations(path))
    result["model"] = path
    print(json.dumps(result, indent=2))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
