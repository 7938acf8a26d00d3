"""The hybrid benchmark's residual check (tools/bench/hybrid/line_residuals.py) on simulated truth: under
the exact cameras every residual is zero and the edge samples show no bow; under cameras that miss the
lens's barrel distortion (k set to 0) the samples bow as a straight 3D line's image does under barrel
distortion: the middle of a segment outwards of its ends."""

import os
import sys

import pytest

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "tools" / "bench" / "hybrid"))
import line_residuals  # noqa: E402


@pytest.fixture(scope="module")
def simulated(cli, tmp_path_factory):
    root = tmp_path_factory.mktemp("residuals")
    cli("simulate", "--quiet", "--camera", "SIMPLE_RADIAL", "--noise", "0", "--segment-samples", "5", "--output",
        root / "sim")
    return root


def test_exact_cameras_explain_every_observation(simulated):
    result = line_residuals.analyse(line_residuals.Observations(str(simulated / "sim" / "reference")))
    assert result["points"]["count"] > 1000 and result["samples"]["count"] > 1000
    for kind in ("points", "endpoints", "samples"):
        assert result[kind]["rms_px"] < 0.01, (kind, result[kind])
        assert result[kind]["outliers"] == 0
    assert result["samples"]["segments_with_bow"] > 100
    assert abs(result["samples"]["bow_px"]) < 0.001 and abs(result["samples"]["outward_px"]) < 0.001


def _without_distortion(obs):
    for camera in obs.cameras.values():
        assert camera.model == "SIMPLE_RADIAL" and camera.params[3] < 0.0  # the simulator's barrel lens
        camera.params[3] = 0.0
    return obs


def test_cameras_that_miss_the_distortion_leave_the_samples_bowed(simulated):
    # The true lines under cameras without the barrel distortion: every observation lies inside the
    # straight image of its line (barrel pulls points towards the centre, the more the farther out), the
    # ends of a segment more than its middle, so that the middle bulges outwards relative to the ends.
    obs = _without_distortion(line_residuals.Observations(str(simulated / "sim" / "reference")))
    samples = line_residuals.analyse(obs)["samples"]
    assert samples["outward_px"] < -0.1 and samples["bow_px"] > 0.005, samples


def test_under_other_cameras_the_lines_are_triangulated_there(simulated, cli, tmp_path):
    # The same cameras as a reference model: the observations are re-triangulated under them, the points
    # no longer fit exactly, and the samples still bow outwards in the middle of their segments.
    reference = simulated / "sim" / "reference"
    undistorted = tmp_path / "k0"
    undistorted.mkdir()
    rows = []
    for line in (reference / "cameras.txt").read_text().splitlines():
        v = line.split()
        rows.append(line if line.startswith("#") else " ".join(v[:7] + ["0"]))
    (undistorted / "cameras.txt").write_text("\n".join(rows) + "\n")
    (undistorted / "images.txt").write_text((reference / "images.txt").read_text())
    (undistorted / "points3D.txt").write_text("")
    plucker = os.environ["PLUCKER_CLI"]  # the cli fixture has checked it
    path = line_residuals.under_cameras(str(reference), str(undistorted), plucker, str(tmp_path / "work"))
    result = line_residuals.analyse(line_residuals.Observations(path))
    assert result["points"]["rms_px"] > 0.01 and result["endpoints"]["rms_px"] > 0.01, result
    assert result["samples"]["bow_px"] > 0.005, result["samples"]
