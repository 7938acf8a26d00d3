"""Reconstruction: model files in and out (bit for bit), elements as objects and arrays, errors."""

import filecmp
import shutil

import numpy as np
import pytest

import plucker


def test_read_write_round_trips_byte_for_byte(planes_input, tmp_path):
    model = plucker.Reconstruction.read(str(planes_input))
    assert repr(model) == "Reconstruction(cameras=8, images=8, points3D=200, segments2D=319, lines3D=0)"
    model.write(str(tmp_path / "txt"))
    for name in ("cameras.txt", "images.txt", "points3D.txt", "lines2D.txt"):
        assert filecmp.cmp(planes_input / name, tmp_path / "txt" / name, shallow=False), name
    model.write(str(tmp_path / "bin"), format="bin")
    assert plucker.Reconstruction.read(str(tmp_path / "bin")) == model
    assert plucker.Reconstruction.read(str(tmp_path / "txt")) == model


def test_paths_may_be_pathlib_paths(planes_input, planes_reference, tmp_path):
    """Every path argument takes an os.PathLike as well as a str (issue 26)."""
    model = plucker.Reconstruction.read(planes_input)  # a pathlib.Path
    assert model == plucker.Reconstruction.read(str(planes_input))
    model.write(tmp_path / "out")
    assert plucker.Reconstruction.read(tmp_path / "out") == model
    reference = plucker.Reconstruction.read(planes_reference)
    plucker.export_line_map(reference, tmp_path / "lines.ply")
    assert len(plucker.import_line_map(tmp_path / "lines.ply").lines3D) == len(reference.lines3D)


def test_elements_are_views_and_arrays_follow_id_order(planes_reference):
    model = plucker.Reconstruction.read(str(planes_reference))
    camera = model.cameras[1]
    assert camera.model == "PINHOLE" and camera.params.shape == (4,)
    np.testing.assert_array_equal(camera.calibration_matrix()[2], [0, 0, 1])
    model.cameras[1].width = 2000
    assert model.cameras[1].width == 2000
    ids = model.line3D_ids()
    assert list(ids) == sorted(model.lines3D.keys())
    coords = model.lines3D_coords()
    assert coords.shape == (40, 6)
    np.testing.assert_array_equal(coords[3], model.lines3D[int(ids[3])].line.coords)
    assert model.lines3D_endpoints().shape == (40, 2, 3)
    assert model.points3D_xyz().shape == (200, 3)
    P = model.projection_matrices()
    image = model.images[1]
    X = model.points3D[int(model.point3D_ids()[0])].xyz
    expected = model.cameras[image.camera_id].calibration_matrix() @ image.cam_from_world.matrix() @ np.append(X, 1)
    np.testing.assert_allclose(P[0] @ np.append(X, 1), expected, rtol=1e-14)
    segment_ids = model.segments2D_ids()
    assert segment_ids.shape == (len(model.segments2D), 3)
    key = (int(segment_ids[0, 0]), int(segment_ids[0, 1]))
    np.testing.assert_array_equal(model.segments2D_endpoints()[0, 0], model.segments2D[key].p1)
    copy = model.copy()
    assert copy == model
    copy.points3D[int(model.point3D_ids()[0])].error = 123.0
    assert copy != model


def test_bad_files_raise_model_error_naming_file_and_line(planes_input, tmp_path):
    broken = tmp_path / "broken"
    shutil.copytree(planes_input, broken)
    lines = (broken / "cameras.txt").read_text().splitlines()
    row = next(i for i, line in enumerate(lines) if not line.startswith("#"))
    lines[row] = lines[row].replace("PINHOLE", "FISHEYE42")
    (broken / "cameras.txt").write_text("\n".join(lines) + "\n")
    with pytest.raises(plucker.ModelError, match=rf"cameras.txt:{row + 1}: .*FISHEYE42"):
        plucker.Reconstruction.read(str(broken))
    with pytest.raises(plucker.ModelError, match="not a COLMAP model"):
        plucker.Reconstruction.read(str(tmp_path / "nothing"))


def test_invalid_models_are_refused_before_writing(planes_input, tmp_path):
    model = plucker.Reconstruction.read(str(planes_input))
    first = int(model.point3D_ids()[0])
    model.points3D[first].xyz = np.array([np.nan, 0.0, 0.0])
    with pytest.raises(plucker.ModelError, match=f"point.*{first}"):
        model.write(str(tmp_path / "out"))
    assert not (tmp_path / "out" / "points3D.txt").exists()
    with pytest.raises(ValueError, match="format"):
        model.write(str(tmp_path / "out"), format="ply")
    with pytest.raises(ValueError, match="unknown camera model"):
        model.cameras[1].model = "FISHEYE42"
