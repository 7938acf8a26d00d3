"""The hybrid benchmark's hand-over to LIMAP (tools/bench/hybrid/pinhole_undistortion.py), checked against
SIMPLE_RADIAL's projection written out here: after the conversion every observation is where the
pinhole part of the camera sees its 3D point (skipped without pycolmap)."""

import sys

import numpy as np
import pytest

from conftest import SOURCE_DIR

pycolmap = pytest.importorskip("pycolmap", minversion="4.0")
sys.path.insert(0, str(SOURCE_DIR / "tools" / "bench" / "hybrid"))
from pinhole_undistortion import undistort_to_pinhole  # noqa: E402

F, CX, CY, K = 500.0, 320.0, 240.0, -0.2


def simple_radial(point):
    """SIMPLE_RADIAL's pixel of a camera-frame point: f (1 + k r^2) (x, y) / z + (cx, cy)."""
    normalized = point[:2] / point[2]
    return F * (1.0 + K * normalized @ normalized) * normalized + np.array([CX, CY])


def pinhole(point):
    return F * point[:2] / point[2] + np.array([CX, CY])


def test_points_and_segment_ends_land_where_the_pinhole_sees_them(tmp_path):
    # Identity pose, so world = camera frame; points across the image, out to its corners.
    points = [np.array([x, y, z]) for x, y, z in [(0.1, 0.2, 2.0), (-0.6, -0.4, 1.5), (0.8, 0.55, 2.2),
                                                   (-0.9, 0.7, 2.4), (0.0, 0.0, 3.0)]]
    (tmp_path / "cameras.txt").write_text(f"1 SIMPLE_RADIAL 640 480 {F} {CX} {CY} {K}\n")
    observations = " ".join(f"{u} {v} {i + 1}" for i, (u, v) in enumerate(simple_radial(p) for p in points))
    (tmp_path / "images.txt").write_text(f"1 1 0 0 0 0 0 0 1 a.png\n{observations}\n")
    (tmp_path / "points3D.txt").write_text(
        "".join(f"{i + 1} {p[0]} {p[1]} {p[2]} 0 0 0 0 1 {i}\n" for i, p in enumerate(points)))
    reconstruction = pycolmap.Reconstruction(str(tmp_path))
    ends = (points[1], points[2])
    segments = {1: {7: (*simple_radial(ends[0]), *simple_radial(ends[1]))}}

    assert undistort_to_pinhole(reconstruction, segments) == 1

    camera = reconstruction.cameras[1]
    assert str(camera.model).split(".")[-1] == "SIMPLE_PINHOLE"
    np.testing.assert_allclose(camera.params, [F, CX, CY])
    image = reconstruction.images[1]
    for point2d, point in zip(image.points2D, points):
        np.testing.assert_allclose(point2d.xy, pinhole(point), atol=1e-6)
    # The distortion is large enough for the check to mean something: the corners move by 11 px.
    assert max(np.linalg.norm(simple_radial(p) - pinhole(p)) for p in points) > 5.0
    np.testing.assert_allclose(segments[1][7], [*pinhole(ends[0]), *pinhole(ends[1])], atol=1e-6)
    # A pinhole camera is left as it is.
    assert undistort_to_pinhole(reconstruction, segments) == 0
