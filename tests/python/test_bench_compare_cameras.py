"""The hybrid benchmark's camera comparison (tools/bench/hybrid/compare_cameras.py): the rotation error
without its common part. An estimate whose every camera is tilted by one rotation T in its own frame
(what a principal point wrong for every image does) reads T's angle as rotation error, and zero once
the common offset is removed; a single camera's own error survives the removal."""

import sys

import numpy as np

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "tools" / "bench" / "hybrid"))
import colmap_model  # noqa: E402
import compare_cameras  # noqa: E402


def _axis_angle(axis, degrees):
    axis = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    half = np.radians(degrees) / 2
    return colmap_model.quaternion_to_rotation([np.cos(half), *(np.sin(half) * axis)])


def _model(rotations, centres):
    cameras = {1: colmap_model.Camera(1, "PINHOLE", 800, 600, [700, 700, 400, 300])}
    images = {}
    for i, (R, C) in enumerate(zip(rotations, centres)):
        images[i + 1] = colmap_model.Image(i + 1, colmap_model.rotation_to_quaternion(R), -R @ C, 1, "im%02d" % i)
    return colmap_model.Model(cameras, images, 0)


def _turntable(n=10):
    """Cameras on a circle of radius 3 about the z axis, each looking at the origin."""
    rotations, centres = [], []
    for i in range(n):
        angle = 2 * np.pi * i / n
        C = np.array([3 * np.cos(angle), 3 * np.sin(angle), 1.0])
        forward = -C / np.linalg.norm(C)
        right = np.cross(forward, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        rotations.append(np.vstack([right, down, forward]))  # rows: the camera's axes in the world
        centres.append(C)
    return rotations, centres


def test_a_tilt_common_to_every_camera_is_the_offset_and_leaves_no_error():
    rotations, centres = _turntable()
    T = _axis_angle([1.0, 0.2, 0.0], 2.0)
    report = compare_cameras.compare(_model(rotations, centres), _model([T @ R for R in rotations], centres))
    assert report["center"]["max"] < 1e-9
    assert abs(report["rotation_deg"]["rms"] - 2.0) < 1e-9
    assert abs(report["rotation_offset_deg"] - 2.0) < 1e-9
    assert report["rotation_offset_free_deg"]["max"] < 1e-9


def test_one_camera_s_own_error_survives_the_offset_s_removal():
    rotations, centres = _turntable()
    T = _axis_angle([1.0, 0.0, 0.0], 2.0)
    tilted = [T @ R for R in rotations]
    tilted[0] = _axis_angle([0.0, 1.0, 0.0], 1.0) @ tilted[0]
    report = compare_cameras.compare(_model(rotations, centres), _model(tilted, centres))
    per = {p["name"]: p["rotation_offset_free_deg"] for p in report["per_image"]}
    # the mean of ten rotations, one of them 1 degree away, is 0.1 degree towards it
    assert abs(per["im00"] - 0.9) < 0.01
    assert all(abs(per["im%02d" % i] - 0.1) < 0.01 for i in range(1, 10))
    assert report["rotation_deg"]["max"] > 2.0
