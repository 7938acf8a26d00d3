#!/usr/bin/env python3
"""The peer of the hybrid benchmark: LIMAP 2.0's point + line bundle adjustment (pylimap) on a plucker map.

    limap_hybrid_ba.py --model MAP --output OUT [--no-lines] [--threads N]

MAP is a plucker model directory with lines (`plucker map-lines` writes one: cameras.txt, images.txt,
points3D.txt, lines2D.txt, lines3D.txt). Its cameras, points, segments, lines and tracks are handed to
LIMAP as they are. LIMAP refines poses, focal length and principal point, points and (unless
--no-lines) lines, with its own defaults: the plain loss on points, Cauchy (1 px) on lines, each line
observation weighted by its length / 60 px, COLMAP's gauge (two cameras' frames).

LIMAP 2.0 projects lines through pinhole cameras only ("Camera model not supported for line
projection" for SIMPLE_RADIAL): a distorted camera is first replaced by its pinhole part, and every
point and segment endpoint of its images undistorted with the model's distortion (as COLMAP's
image_undistorter does to images; pinhole_undistortion.py). The distortion is then held at the input's
value, for the points-only run too, so that the two runs differ by the lines alone; plucker's runs
refine it. OUT gets the refined COLMAP model (text), for compare_cameras.py, and
OUT/limap_summary.json (residuals, iterations, time).

Needs a Python with pylimap 2.0 (and so pycolmap 4.2): `pip install pylimap` in a venv, passed to run.sh
with --limap-python. Exit 77 when pylimap cannot be imported.
"""
import argparse
import json
import pathlib
import sys
import time

try:
    import numpy as np
    import pycolmap
    import limap.estimators.bundle_adjustment as limap_ba
    import limap.scene as limap_scene
    from limap._limap import _geometry as limap_geometry

    from line_cost_shift import read_lines
    from pinhole_undistortion import undistort_to_pinhole
except ImportError as error:  # not installed: the benchmark leaves the peer out
    print(f"limap_hybrid_ba.py: SKIP: pylimap is not importable here ({error})", file=sys.stderr)
    sys.exit(77)


def read_line_files(model_dir):
    """{image_id: {segment_id: (x1, y1, x2, y2)}} and [(line3d_id, p1, p2, track)] from lines2D.txt and
    lines3D.txt, through the benchmark's own reader of them (line_cost_shift.read_lines)."""
    by_key, by_id = read_lines(str(model_dir))
    segments = {}
    for (image_id, segment_id), (p1, p2) in by_key.items():
        segments.setdefault(image_id, {})[segment_id] = (*p1, *p2)
    lines = [(line_id, p1, p2, track) for line_id, (_, _, p1, p2, track) in by_id.items()]
    return segments, lines


def add_segments(structure, segments, image_ids):
    """Each image's segments as its Structure2d (LIMAP's adjuster wants one per image, lines or not);
    returns {image_id: {segment_id: index in it}} (indices in segment-id order)."""
    index = {}
    for image_id in image_ids:
        by_id = segments.get(image_id, {})
        ids = sorted(by_id)
        index[image_id] = {segment_id: k for k, segment_id in enumerate(ids)}
        lines2d = [
            limap_geometry.Line2d(np.array(by_id[s][:2]), np.array(by_id[s][2:])) for s in ids
        ]
        structure.add_structure2d(image_id, limap_scene.Structure2d(lines2d, [], limap_scene.Wireframe2d()))
    return index


def add_lines(structure, index, lines):
    """Each line with its track; returns the number of line observations."""
    observations = 0
    for line_id, p1, p2, track in lines:
        structure.add_line3D(line_id, limap_geometry.Line3d(p1, p2))
        for image_id, segment_id in track:
            element = pycolmap.TrackElement(image_id, index[image_id][segment_id])
            structure.add_line_observation(line_id, element)
            observations += 1
    return observations


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", required=True, type=pathlib.Path)
    parser.add_argument("--output", required=True, type=pathlib.Path)
    parser.add_argument("--no-lines", action="store_true", help="points only (LIMAP's adjuster, no line)")
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    reconstruction = pycolmap.Reconstruction(str(args.model))
    segments, all_lines = read_line_files(args.model)
    undistorted_cameras = undistort_to_pinhole(reconstruction, segments)
    holistic = limap_scene.HolisticReconstruction(reconstruction)
    structure = holistic.structure_recon
    config = limap_ba.PointLineBundleAdjustmentConfig()
    for image_id in reconstruction.reg_image_ids():
        config.add_image(image_id)
    for point_id in reconstruction.point3D_ids():
        config.add_variable_point(point_id)
    index = add_segments(structure, segments, reconstruction.reg_image_ids())
    line_observations = 0
    lines = []
    if not args.no_lines:
        lines = all_lines
        line_observations = add_lines(structure, index, lines)
        for line_id, _, _, _ in lines:
            config.add_variable_line(line_id)
    config.fix_gauge(pycolmap.BundleAdjustmentGauge.TWO_CAMS_FROM_WORLD)

    options = limap_ba.PointLineBundleAdjustmentOptions()
    options.refine_focal_length = True
    options.refine_principal_point = True
    options.refine_extra_params = False  # pinhole cameras (above): nothing to refine
    options.refine_lines = not args.no_lines
    options.print_summary = False
    options.ceres.solver_options.num_threads = args.threads

    start = time.perf_counter()
    adjuster = limap_ba.create_point_line_bundle_adjuster(options, config, holistic)
    summary = adjuster.solve()
    seconds = time.perf_counter() - start

    args.output.mkdir(parents=True, exist_ok=True)
    holistic.point_recon.write_text(str(args.output))
    report = {
        "limap": "pylimap 2.0, PointLineBundleAdjuster",
        "lines": len(lines),
        "line_observations": line_observations,
        "points": reconstruction.num_points3D(),
        "cameras_undistorted_to_pinhole": undistorted_cameras,
        "seconds": seconds,
        "summary": str(summary.BriefReport()) if hasattr(summary, "BriefReport") else str(summary),
    }
    (args.output / "limap_summary.json").write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    print(json.dumps({k: v for k, v in report.items() if k != "summary"}))


if __name__ == "__main__":
    main()
