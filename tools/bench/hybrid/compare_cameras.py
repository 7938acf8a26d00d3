#!/usr/bin/env python3
"""Compare an estimated COLMAP model's cameras with a reference's (ground truth), numpy only.

Images are paired by NAME. The estimate's camera centres are aligned to the reference's by the
least-squares similarity (Umeyama 1991: X_ref ≈ s R X_est + t); then, per paired image,

  centre error   |s R C_est + t − C_ref|                       (reference units)
  rotation error angle of R_est Rᵀ R_refᵀ                       (degrees; R_* = cam_from_world, so
                                                                R_est Rᵀ is the estimate's camera
                                                                rotation in the reference's frame)

with RMS / median / max over the paired images. Also the rotation errors with their common part
removed (`rotation_offset_free_deg`): E_i = R_est_i Rᵀ R_ref_iᵀ is a rotation of camera i's frame; a
principal point that one side has wrong for every image (a camera's cy off by Δ tilts every view by
atan(Δ / f)) makes every E_i the same rotation T, which aligning the centres cannot remove. T is the
chordal mean of the E_i (the rotation nearest Σ E_i) and the offset-free error of image i is the angle
of Tᵀ E_i; `rotation_offset_deg` is T's angle. The intrinsics of both sides are summarised
(focal lengths, principal point, distortion) so that a run can say where each ends.

    compare_cameras.py --reference DIR --estimate DIR [--scale 1000] [--json FILE] [--no-align]

`--scale` multiplies every length in the report (1000: metres to millimetres).
"""

import argparse
import json
import sys

import numpy as np

import colmap_model


def umeyama(source, target, with_scale=True):
    """The similarity (s, R, t) minimising Σ |target_i − (s R source_i + t)|² (Umeyama 1991,
    Eqs. 34–43). source, target: (N, 3), N >= 3 not all collinear for a unique rotation."""
    source = np.asarray(source, dtype=float)
    target = np.asarray(target, dtype=float)
    if source.shape != target.shape or source.ndim != 2 or source.shape[1] != 3:
        raise ValueError("umeyama: source and target must both be (N, 3)")
    n = source.shape[0]
    if n < 3:
        raise ValueError("umeyama: needs at least 3 point pairs, got %d" % n)
    mean_source = source.mean(axis=0)
    mean_target = target.mean(axis=0)
    x = source - mean_source
    y = target - mean_target
    variance_source = (x * x).sum() / n
    covariance = y.T @ x / n  # Σ_xy of the paper (target × source)
    U, D, Vt = np.linalg.svd(covariance)
    S = np.eye(3)
    if np.linalg.det(U) * np.linalg.det(Vt) < 0:
        S[2, 2] = -1.0
    R = U @ S @ Vt
    s = float(np.trace(np.diag(D) @ S) / variance_source) if with_scale else 1.0
    if not np.isfinite(s) or s <= 0:
        raise ValueError("umeyama: degenerate source (all centres coincide?)")
    t = mean_target - s * R @ mean_source
    return s, R, t


def rotation_angle_deg(R):
    """The angle of a rotation matrix, in degrees, accurate near 0 (from the skew part and the
    trace together, not arccos of the trace alone)."""
    skew = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return float(np.degrees(np.arctan2(0.5 * np.linalg.norm(skew), 0.5 * (np.trace(R) - 1.0))))


def common_rotation(rotations):
    """The rotation nearest (Frobenius) the sum of the given ones: their chordal L2 mean."""
    U, _, Vt = np.linalg.svd(np.sum(rotations, axis=0))
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
    return U @ D @ Vt


def _stats(values):
    values = np.asarray(values, dtype=float)
    if values.size == 0:
        return {"rms": None, "median": None, "max": None, "mean": None}
    return {"rms": float(np.sqrt(np.mean(values ** 2))), "median": float(np.median(values)),
            "max": float(values.max()), "mean": float(values.mean())}


def intrinsics_summary(model, names=None):
    """Per camera (of the images named, all when None): model, size, fx, fy, cx, cy, extra
    parameters; and the mean fx, fy, cx, cy over the images (weighted by image)."""
    images = [im for im in model.images.values() if names is None or im.name in names]
    cameras = sorted({im.camera_id for im in images})
    per_camera = []
    for camera_id in cameras:
        camera = model.cameras[camera_id]
        fx, fy, cx, cy, extra = camera.intrinsics()
        per_camera.append({"camera_id": camera_id, "model": camera.model, "width": camera.width,
                           "height": camera.height, "fx": float(fx), "fy": float(fy), "cx": float(cx),
                           "cy": float(cy), "extra": [float(v) for v in extra]})
    by_id = {c["camera_id"]: c for c in per_camera}
    mean = {}
    for key in ("fx", "fy", "cx", "cy"):
        values = [by_id[im.camera_id][key] for im in images]
        mean[key] = float(np.mean(values)) if values else None
        mean[key + "_spread"] = float(np.max(values) - np.min(values)) if values else None
    return {"cameras": per_camera, "mean": mean}


def compare(reference, estimate, scale=1.0, align=True):
    """The report as a dict (see the module docstring); lengths multiplied by `scale`."""
    ref_by_name = reference.images_by_name()
    est_by_name = estimate.images_by_name()
    names = sorted(set(ref_by_name) & set(est_by_name))
    missing = sorted(set(ref_by_name) - set(est_by_name))
    extra = sorted(set(est_by_name) - set(ref_by_name))
    if len(names) < 3:
        raise ValueError("only %d images pair by name (need 3): reference %s, estimate %s"
                         % (len(names), reference.path, estimate.path))
    ref_centers = np.array([ref_by_name[n].center() for n in names])
    est_centers = np.array([est_by_name[n].center() for n in names])
    if align:
        s, R_align, t = umeyama(est_centers, ref_centers)
    else:
        s, R_align, t = 1.0, np.eye(3), np.zeros(3)
    aligned = (s * (R_align @ est_centers.T)).T + t
    center_errors = np.linalg.norm(aligned - ref_centers, axis=1) * scale
    errors = [est_by_name[n].rotation() @ R_align.T @ ref_by_name[n].rotation().T for n in names]
    rotation_errors = [rotation_angle_deg(E) for E in errors]
    offset = common_rotation(errors)
    offset_free_errors = [rotation_angle_deg(offset.T @ E) for E in errors]
    centroid = ref_centers.mean(axis=0)
    scene_scale = float(np.sqrt(np.mean(np.sum((ref_centers - centroid) ** 2, axis=1)))) * scale
    return {
        "reference": reference.path,
        "estimate": estimate.path,
        "paired": len(names),
        "missing_in_estimate": missing,
        "extra_in_estimate": extra,
        "aligned": bool(align),
        "alignment": {"scale": float(s), "rotation": R_align.tolist(), "translation": t.tolist()},
        "scene_scale": scene_scale,
        "center": _stats(center_errors),
        "rotation_deg": _stats(rotation_errors),
        "rotation_offset_deg": rotation_angle_deg(offset),
        "rotation_offset_free_deg": _stats(offset_free_errors),
        "per_image": [{"name": n, "center_error": float(c), "rotation_deg": float(r),
                       "rotation_offset_free_deg": float(o)}
                      for n, c, r, o in zip(names, center_errors, rotation_errors, offset_free_errors)],
        "intrinsics": {"reference": intrinsics_summary(reference, set(names)),
                       "estimate": intrinsics_summary(estimate, set(names))},
        "num_points3D": estimate.num_points3D,
    }


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--reference", required=True, help="the ground-truth model directory")
    parser.add_argument("--estimate", required=True, help="the model directory to judge")
    parser.add_argument("--scale", type=float, default=1.0,
                        help="multiply every reported length by this (1000: metres to mm)")
    parser.add_argument("--json", help="write the report here")
    parser.add_argument("--no-align", action="store_true", help="compare in the given frames")
    parser.add_argument("--per-image", action="store_true", help="print one line per image")
    args = parser.parse_args(argv)
    try:
        report = compare(colmap_model.read_model(args.reference), colmap_model.read_model(args.estimate),
                         scale=args.scale, align=not args.no_align)
    except (colmap_model.ModelError, ValueError, OSError) as error:
        print("compare_cameras: %s" % error, file=sys.stderr)
        return 1
    c, r = report["center"], report["rotation_deg"]
    print("%d images paired (%d of the reference missing in the estimate)"
          % (report["paired"], len(report["missing_in_estimate"])))
    print("centre error: RMS %.6g  median %.6g  max %.6g" % (c["rms"], c["median"], c["max"]))
    print("rotation error (deg): RMS %.6g  median %.6g  max %.6g" % (r["rms"], r["median"], r["max"]))
    o = report["rotation_offset_free_deg"]
    print("rotation error without the common offset of %.6g deg: RMS %.6g  median %.6g  max %.6g"
          % (report["rotation_offset_deg"], o["rms"], o["median"], o["max"]))
    if args.per_image:
        for item in report["per_image"]:
            print("  %-24s %12.6g %10.5f" % (item["name"], item["center_error"], item["rotation_deg"]))
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
