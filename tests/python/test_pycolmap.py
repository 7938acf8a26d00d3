"""Round trips through pycolmap 4.x (skipped without pycolmap)."""

import numpy as np
import pytest

import plucker

pycolmap = pytest.importorskip("pycolmap", minversion="4.0")


def test_round_trip_equals_the_model(planes_reference):
    model = plucker.Reconstruction.read(str(planes_reference))
    rec = plucker.to_pycolmap(model)
    assert rec.num_reg_images() == 8 and rec.num_points3D() == 200
    # pycolmap has no lines: they come back from the model itself.
    assert plucker.from_pycolmap(rec, lines=model) == model
    points_only = model.copy()
    points_only.segments2D.clear()
    points_only.lines3D.clear()
    assert plucker.from_pycolmap(plucker.to_pycolmap(points_only)) == points_only


def test_pycolmap_projects_as_plucker(planes_reference):
    model = plucker.Reconstruction.read(str(planes_reference))
    rec = plucker.to_pycolmap(model)
    for image_id, image in model.images.items():
        P = model.cameras[image.camera_id].calibration_matrix() @ image.cam_from_world.matrix()
        for p2d in image.points2D[:5]:
            if not p2d.has_point3D:
                continue
            X = model.points3D[p2d.point3D_id].xyz
            expected = P @ np.append(X, 1.0)
            projected = rec.image(image_id).project_point(X)
            np.testing.assert_allclose(projected, expected[:2] / expected[2], atol=1e-9)


def test_pycolmap_model_written_by_colmap_reads_back(planes_reference, tmp_path):
    rec = plucker.to_pycolmap(plucker.Reconstruction.read(str(planes_reference)))
    rec.write_text(str(tmp_path))
    reread = plucker.Reconstruction.read(str(tmp_path))
    assert reread.images == plucker.from_pycolmap(rec).images
