"""PluckerLine, triangulate_line and triangulate_lines: conventions, independent checks, and the C++
results bit for bit."""

import numpy as np
import pytest

import plucker


def test_from_points_follows_the_convention():
    # (m; d) = (x × y ; y − x): through (0,0,1) and (1,0,1), moment (0,1,0), direction (1,0,0).
    line = plucker.PluckerLine.from_points([0, 0, 1], [1, 0, 1])
    np.testing.assert_array_equal(line.moment, [0, 1, 0])
    np.testing.assert_array_equal(line.direction, [1, 0, 0])
    np.testing.assert_array_equal(line.coords, [0, 1, 0, 1, 0, 0])
    np.testing.assert_allclose(line.closest_point, [0, 0, 1])
    same = plucker.PluckerLine([0, 2, 0], [2, 0, 0])
    assert plucker.d_qr(line, same) == 0.0


def test_transform_matches_transformed_points():
    rng = np.random.default_rng(1)
    for _ in range(50):
        x, y = rng.normal(size=3), rng.normal(size=3)
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        w, a, b, c = q
        R = np.array([[1 - 2 * (b * b + c * c), 2 * (a * b - c * w), 2 * (a * c + b * w)],
                      [2 * (a * b + c * w), 1 - 2 * (a * a + c * c), 2 * (b * c - a * w)],
                      [2 * (a * c - b * w), 2 * (b * c + a * w), 1 - 2 * (a * a + b * b)]])
        s, t = 0.5 + rng.random(), rng.normal(size=3)
        moved = plucker.PluckerLine.from_points(x, y).transform(rotation=R, scale=s, translation=t)
        expected = plucker.PluckerLine.from_points(s * R @ x + t, s * R @ y + t).normalized()
        assert plucker.d_euclid(moved, expected) < 1e-12


@pytest.mark.parametrize("bad", [[0, 0, 0], [np.nan, 0, 0]])
def test_bad_lines_raise(bad):
    with pytest.raises(ValueError):
        plucker.PluckerLine(bad, bad)
    with pytest.raises(ValueError, match="direction: expected shape \\(3,\\), got \\(2,\\)"):
        plucker.PluckerLine([0, 0, 1], [1, 0])


def look_at(center, target, focal=800.0, width=640, height=480):
    z = target - center
    z /= np.linalg.norm(z)
    x = np.cross([0.0, 0.0, 1.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    K = np.array([[focal, 0, width / 2], [0, focal, height / 2], [0, 0, 1]])
    return K @ np.hstack([R, (-R @ center)[:, None]])


def project(P, X):
    x = P @ np.append(X, 1.0)
    return x[:2] / x[2]


def synthetic_track(rng, views=5, points=6, noise=0.0):
    """An independent scene: cameras on a circle looking at a random segment near the origin."""
    a, b = rng.normal(scale=0.5, size=3), rng.normal(scale=0.5, size=3)
    cameras = []
    for k in range(views):
        angle = 2 * np.pi * k / views + 0.3 * rng.random()
        center = np.array([6 * np.cos(angle), 6 * np.sin(angle), 1.0 + rng.random()])
        cameras.append(look_at(center, np.zeros(3)))
    cameras = np.array(cameras)
    observations = np.array([[project(P, a + s * (b - a)) for s in np.linspace(0, 1, points)] for P in cameras])
    observations += rng.normal(scale=noise, size=observations.shape)
    sizes = np.tile([640.0, 480.0], (views, 1))
    return cameras, sizes, observations, plucker.PluckerLine.from_points(a, b).normalized()


@pytest.mark.parametrize("method", ["opta", "lina", "lin", "ml", "opta-enum"])
def test_noise_free_tracks_give_the_true_line(method):
    rng = np.random.default_rng(2)
    for views in (2, 3, 6):
        cameras, sizes, observations, truth = synthetic_track(rng, views=views)
        result = plucker.triangulate_line(cameras, sizes, observations, method=method)
        assert result.ok, result.message
        assert result.status == "ok"
        assert plucker.d_qr(result.line, truth) < 1e-8
        # The list-of-arrays form is the same call.
        again = plucker.triangulate_line(cameras, sizes, list(observations), method=method)
        np.testing.assert_array_equal(again.line.coords, result.line.coords)


def test_bad_tracks_have_a_status_not_an_exception():
    rng = np.random.default_rng(3)
    cameras, sizes, observations, _ = synthetic_track(rng, views=4)
    one_view = plucker.triangulate_line(cameras[:1], sizes[:1], observations[:1])
    assert one_view.status == "failed" and one_view.line is None and one_view.message
    observations = observations.copy()
    observations[2, 1, 0] = np.nan
    nan_view = plucker.triangulate_line(cameras, sizes, observations)
    assert nan_view.status == "failed" and "2" in nan_view.message
    point_view = observations.copy()
    point_view[1] = point_view[1, 0]  # view 1 saw the line as a point
    degenerate = plucker.triangulate_line(cameras, sizes, np.nan_to_num(point_view))
    assert not degenerate.ok and "1" in degenerate.message


def test_malformed_arguments_raise_value_error():
    rng = np.random.default_rng(4)
    cameras, sizes, observations, _ = synthetic_track(rng, views=3)
    with pytest.raises(ValueError, match=r"cameras: expected shape \(N, 3, 4\), got \(3, 4, 3\)"):
        plucker.triangulate_line(cameras.transpose(0, 2, 1), sizes, observations)
    with pytest.raises(ValueError, match="image_sizes"):
        plucker.triangulate_line(cameras, sizes[:2], observations)
    with pytest.raises(ValueError, match=r"observations\[1\]: expected shape \(K, 2\)"):
        plucker.triangulate_line(cameras, sizes, [observations[0], observations[1, :, :1], observations[2]])
    with pytest.raises(ValueError, match="unknown line triangulation method 'optb'"):
        plucker.triangulate_line(cameras, sizes, observations, method="optb")
    with pytest.raises(ValueError, match=r"observations: expected shape \(T, V, K, 2\)"):
        plucker.triangulate_lines(cameras, sizes, observations)


def batch_of_tracks(count=300, views=5, seed=5):
    rng = np.random.default_rng(seed)
    tracks = [synthetic_track(rng, views=views, noise=0.5) for _ in range(count)]
    cameras = np.array([t[0] for t in tracks])
    sizes = np.array([t[1] for t in tracks])
    observations = np.array([t[2] for t in tracks])
    return cameras, sizes, observations


@pytest.mark.parametrize("method", ["opta", "lina", "ml"])
def test_batch_equals_the_scalar_form_bit_for_bit_on_any_thread_count(method):
    cameras, sizes, observations = batch_of_tracks()
    observations[7, 2, 3] = np.nan  # one bad track: reported, the rest completes
    one = plucker.triangulate_lines(cameras, sizes, observations, method=method, num_threads=1)
    two = plucker.triangulate_lines(cameras, sizes, observations, method=method, num_threads=2)
    np.testing.assert_array_equal(one.lines, two.lines)
    np.testing.assert_array_equal(one.algebraic_cost, two.algebraic_cost)
    assert not one.ok[7] and one.status[7] == 2 and "2" in one.messages[7]
    assert np.isnan(one.lines[7]).all()
    assert one.ok.sum() == len(one) - 1
    for i in (0, 1, 150, 299):
        scalar = plucker.triangulate_line(cameras[i], sizes[i], observations[i], method=method)
        np.testing.assert_array_equal(scalar.line.coords, one.lines[i])
        assert scalar.algebraic_cost == one.algebraic_cost[i]
        assert scalar.duality_gap == one.duality_gap[i]


def test_batch_with_shared_cameras():
    rng = np.random.default_rng(6)
    cameras, sizes, _, _ = synthetic_track(rng, views=4)
    tracks = []
    truths = []
    for _ in range(20):
        a, b = rng.normal(scale=0.5, size=3), rng.normal(scale=0.5, size=3)
        tracks.append([[project(P, a + s * (b - a)) for s in (0.0, 1.0)] for P in cameras])
        truths.append(plucker.PluckerLine.from_points(a, b).coords)
    batch = plucker.triangulate_lines(cameras, sizes, np.array(tracks))
    assert batch.ok.all()
    assert (plucker.d_qr(batch.lines, np.array(truths)) < 1e-8).all()


def test_line_track_views_reproduce_the_cpp_triangulation(planes_input, cli, tmp_path):
    """The CLI's triangulate (C++) and triangulate_line on the same track's views: the same line, bit for bit."""
    for method in ("opta", "lina", "ml"):
        out = tmp_path / method
        cli("triangulate", "--input", planes_input, "--output", out, "--lines", method, "--points", "none", "--quiet")
        cpp = plucker.Reconstruction.read(str(out))
        model = plucker.Reconstruction.read(str(planes_input))
        assert len(cpp.lines3D) == 40
        for line3D_id, line in cpp.lines3D.items():
            result = plucker.triangulate_line(*plucker.line_track_views(model, line3D_id), method=method)
            np.testing.assert_array_equal(result.line.coords, line.line.coords)


def test_other_dtypes_are_converted_to_float64_and_complex_is_refused():
    """float32, integer and Fortran-ordered arrays give exactly what their float64 values give (the
    docstrings say they are converted); complex arrays are a TypeError, not silently truncated."""
    cameras, image_sizes, observations, _ = plucker.paper_line_tracks(views=4, tracks=3)
    cameras32 = cameras.astype(np.float32)
    pixels = np.round(observations)  # integer pixel positions
    sizes = image_sizes.astype(np.int32)
    expected = plucker.triangulate_lines(cameras32.astype(np.float64), image_sizes, pixels)
    for given in (
        (cameras32, sizes, pixels.astype(np.int64)),
        (np.asfortranarray(cameras32), image_sizes.astype(np.uint16), pixels.astype(np.int32)),
        (cameras32.tolist(), sizes.tolist(), pixels.astype(np.int16)),
    ):
        batch = plucker.triangulate_lines(*given)
        np.testing.assert_array_equal(batch.ok, expected.ok)
        np.testing.assert_array_equal(batch.lines, expected.lines)  # bit for bit
    one = plucker.triangulate_line(cameras32, sizes, pixels[0].astype(np.int64))
    assert one.line.coords.tolist() == plucker.triangulate_line(
        cameras32.astype(np.float64), image_sizes, pixels[0]
    ).line.coords.tolist()
    a = np.array([[0.0, 0.0, 1.0, 1.0, 0.0, 0.0]])
    assert plucker.d_qr(a.astype(np.float32), a.astype(np.int8)) == plucker.d_qr(a, a)
    with pytest.raises(TypeError):
        plucker.d_qr(a.astype(np.complex128), a)
    with pytest.raises(TypeError):
        plucker.triangulate_lines(cameras.astype(np.complex64), image_sizes, observations)
    assert "complex arrays are refused" in plucker.triangulate_lines.__doc__
    assert "float32" in plucker.d_qr.__doc__
