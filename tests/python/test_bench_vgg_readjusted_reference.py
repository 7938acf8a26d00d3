"""The house's second reference (tools/bench/hybrid/vgg_readjusted_reference.py) on a synthetic VGG set
whose cameras are known: the poses it writes, with the cameras' own K, project every 3D point onto its
corners, so the RQ decomposition and the mirroring are right; views marked -1 or * carry no
observation."""

import os
import sys

import numpy as np

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "tools" / "bench" / "hybrid"))
import colmap_model  # noqa: E402
import vgg_readjusted_reference as reference  # noqa: E402


def _rotation(rng):
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def _synthetic_vgg(root, rng, mirrored):
    """Ten cameras looking at points near the origin, written as VGG writes them: P = K [R | t] of a
    world mirrored (z -> -z) when `mirrored`, so that det(P[:, :3]) < 0 as in VGG's house."""
    (root / "2D").mkdir()
    (root / "3D").mkdir()
    flip = np.diag([1.0, 1.0, -1.0]) if mirrored else np.eye(3)
    points = rng.uniform(-1, 1, size=(40, 3))
    truth = []
    rows = [[] for _ in points]
    for i in range(10):
        K = np.array([[650.0 + 5 * i, 3.0, 390.0 + i], [0.0, 640.0, 280.0], [0.0, 0.0, 1.0]])
        R = _rotation(rng)
        t = np.array([0.0, 0.0, 6.0])  # every point in front
        P = 2.5 * K @ np.hstack([R @ flip, t[:, None]])  # VGG's matrices carry an arbitrary scale
        np.savetxt(root / "3D" / ("house.%03d.P" % i), P)
        x = (K @ (R @ points.T + t[:, None])).T
        corners = x[:, :2] / x[:, 2:]
        order = rng.permutation(len(points))
        # VGG writes pixels with the first pixel centre at (0, 0), half a pixel off COLMAP's
        np.savetxt(root / "2D" / ("house.%03d.corners" % i), corners[order] - 0.5)
        position = np.argsort(order)
        for p in range(len(points)):
            rows[p].append("-1" if (p + i) % 4 == 0 else ("*" if (p + i) % 7 == 0 else str(position[p])))
        truth.append((K, R, t, corners))
    np.savetxt(root / "3D" / "house.p3d", (flip @ points.T).T)
    with open(root / "2D" / "house.nview-corners", "w") as f:
        f.write("\n".join(" ".join(r) for r in rows) + "\n")
    return points, truth


def test_the_written_poses_project_the_points_onto_their_corners(tmp_path):
    for mirrored in (True, False):
        root = tmp_path / ("mirrored" if mirrored else "plain")
        root.mkdir()
        points, truth = _synthetic_vgg(root, np.random.default_rng(7), mirrored)
        images, num_points, observations, was_mirrored, focal = reference.write_model(str(root), str(root / "out"))
        assert (images, num_points, was_mirrored) == (10, 40, mirrored)
        expected = sum(1 for p in range(40) for i in range(10) if (p + i) % 4 != 0 and (p + i) % 7 != 0)
        assert observations == expected
        assert abs(focal - np.mean([0.5 * (K[0, 0] + K[1, 1]) for K, _, _, _ in truth])) < 1e-9

        model = colmap_model.read_model(str(root / "out"))
        assert model.cameras[1].model == "SIMPLE_RADIAL"
        written = np.loadtxt(root / "out" / "points3D.txt", usecols=(0, 1, 2, 3))
        xyz = {int(r[0]): r[1:] for r in written}
        with open(root / "out" / "images.txt") as f:
            lines = f.read().splitlines()
        for i, (K, R, t, corners) in enumerate(truth):
            header, observed = lines[2 * i].split(), lines[2 * i + 1].split()
            R_written = colmap_model.quaternion_to_rotation([float(v) for v in header[1:5]])
            t_written = np.array([float(v) for v in header[5:8]])
            assert np.allclose(R_written @ R_written.T, np.eye(3), atol=1e-12)
            assert np.linalg.det(R_written) > 0
            for k in range(0, len(observed), 3):
                xy = np.array([float(observed[k]), float(observed[k + 1])])
                X = xyz[int(observed[k + 2])]
                x = K @ (R_written @ X + t_written)
                assert x[2] > 0
                assert np.linalg.norm(x[:2] / x[2] - xy) < 1e-4


def test_a_resample_draws_tracks_with_replacement(tmp_path):
    _synthetic_vgg(tmp_path, np.random.default_rng(3), True)
    reference.write_model(str(tmp_path), str(tmp_path / "a"), resample=1)
    reference.write_model(str(tmp_path), str(tmp_path / "b"), resample=1)
    reference.write_model(str(tmp_path), str(tmp_path / "c"), resample=2)
    read = lambda d: (tmp_path / d / "points3D.txt").read_text()  # noqa: E731
    assert read("a") == read("b") and read("a") != read("c")
    xyz = np.loadtxt(tmp_path / "a" / "points3D.txt", usecols=(1, 2, 3))
    assert len(np.unique(xyz, axis=0)) < len(xyz)  # some track drawn twice


def test_line_tracks_keep_vgg_s_rows_and_duplicates(tmp_path):
    (tmp_path / "2D").mkdir()
    for i in range(10):
        # three segments per view, VGG's pixels (the first pixel centre at (0, 0)), two extra columns
        np.savetxt(tmp_path / "2D" / ("house.%03d.lines" % i),
                   [[10.0 * k, i, 10.0 * k + 5, i + 50, 1.0, 2.0] for k in range(3)])
    rows = [["0"] * 10, ["1", "-1"] + ["1"] * 8, ["0"] + ["*"] * 9]  # row 3 reuses row 1's segment in view 0
    with open(tmp_path / "2D" / "house.nview-lines", "w") as f:
        f.write("\n".join(" ".join(r) for r in rows) + "\n")
    (tmp_path / "model").mkdir()
    written, tracks = reference.write_line_tracks(str(tmp_path), str(tmp_path / "model"))
    assert (written, tracks) == (31, 3)
    got = {}
    for line in (tmp_path / "model" / "lines2D.txt").read_text().splitlines():
        if line.startswith("#"):
            continue
        image, segment, x1, y1, x2, y2, track = line.split()
        got[(int(image), int(segment))] = (float(x1), float(y1), int(track))
    assert got[(1, 0)] == (0.5, 0.5, 1) and got[(1, 1)][2] == 2 and got[(1, 2)][2] == -1
    assert got[(2, 1)][2] == -1  # row 2 has -1 in view 1
    assert got[(1, 10000)] == (0.5, 0.5, 3)  # the duplicate: the same segment, a new id, the other row
    assert sum(1 for t in got.values() if t[2] == 1) == 10
