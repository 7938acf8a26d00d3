"""triangulate_point and triangulate_points: an independent scene, statuses, and the C++ results bit
for bit."""

import numpy as np
import pytest

import plucker
from test_lines import look_at, project


def scene(rng, views=4):
    cameras = np.array([look_at(np.array([6 * np.cos(a), 6 * np.sin(a), 1.0]), np.zeros(3))
                        for a in np.linspace(0, 1.5, views)])
    return cameras, np.tile([640.0, 480.0], (views, 1))


@pytest.mark.parametrize("method", ["trifocal", "dlt", "ml", "trifocal-dense"])
def test_noise_free_points_are_recovered(method):
    rng = np.random.default_rng(1)
    cameras, sizes = scene(rng)
    X = rng.normal(scale=0.5, size=3)
    observations = np.array([project(P, X) for P in cameras])
    result = plucker.triangulate_point(cameras, observations, sizes, method=method)
    assert result.ok, result.message
    np.testing.assert_allclose(result.point, X, atol=1e-9)
    assert result.reprojection_errors.shape == (4,)
    assert result.reprojection_errors.max() < 1e-6


def test_statuses_and_errors():
    rng = np.random.default_rng(2)
    cameras, sizes = scene(rng)
    X = np.array([0.1, 0.2, 0.3])
    observations = np.array([project(P, X) for P in cameras])
    observations[1, 0] = np.inf
    bad = plucker.triangulate_point(cameras, observations, sizes)
    assert bad.status == "failed" and bad.point is None and "1" in bad.message
    with pytest.raises(ValueError, match=r"observations: expected shape \(N, 2\)"):
        plucker.triangulate_point(cameras, observations[:3], sizes)
    with pytest.raises(ValueError, match="unknown point triangulation method"):
        plucker.triangulate_point(cameras, observations, sizes, method="best")


def test_batch_equals_scalar_bit_for_bit():
    rng = np.random.default_rng(3)
    cameras, sizes = scene(rng, views=5)
    X = rng.normal(scale=0.5, size=(400, 3))
    observations = np.array([[project(P, x) for P in cameras] for x in X]) + rng.normal(scale=0.5, size=(400, 5, 2))
    one = plucker.triangulate_points(cameras, observations, sizes, num_threads=1)
    two = plucker.triangulate_points(cameras, observations, sizes, num_threads=2)
    np.testing.assert_array_equal(one.points, two.points)
    assert one.ok.all()
    for i in (0, 17, 399):
        scalar = plucker.triangulate_point(cameras, observations[i], sizes)
        np.testing.assert_array_equal(scalar.point, one.points[i])
        np.testing.assert_array_equal(scalar.reprojection_errors, one.reprojection_errors[i])


def test_point_track_views_reproduce_the_cpp_triangulation(planes_input, cli, tmp_path):
    out = tmp_path / "points"
    cli("triangulate", "--input", planes_input, "--output", out, "--lines", "opta", "--points", "trifocal", "--quiet")
    cpp = plucker.Reconstruction.read(str(out))
    model = plucker.Reconstruction.read(str(planes_input))
    assert len(cpp.points3D) == 200
    for point3D_id, point in cpp.points3D.items():
        cameras, sizes, observations = plucker.point_track_views(model, point3D_id)
        result = plucker.triangulate_point(cameras, observations, sizes, method="trifocal")
        np.testing.assert_array_equal(result.point, point.xyz)
