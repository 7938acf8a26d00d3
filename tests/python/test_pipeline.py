"""The pipeline steps give the C++ command line's models and evaluation, bit for bit."""

import json

import numpy as np
import pytest

import plucker


def test_triangulate_equals_the_cli(planes_input, cli, tmp_path):
    cli("triangulate", "--input", planes_input, "--output", tmp_path / "cpp", "--quiet")
    model = plucker.Reconstruction.read(str(planes_input))
    report = plucker.triangulate(model)  # ml lines, trifocal points: the CLI's defaults
    assert (report.lines_triangulated, report.line_tracks) == (40, 40)
    assert (report.points_triangulated, report.point_tracks) == (200, 200)
    assert model == plucker.Reconstruction.read(str(tmp_path / "cpp"))


def test_refine_equals_the_cli(planes_input, cli, tmp_path):
    cli("triangulate", "--input", planes_input, "--output", tmp_path / "tri", "--lines", "opta", "--quiet")
    cli("refine", "--input", tmp_path / "tri", "--output", tmp_path / "cpp", "--threads", "1", "--quiet")
    model = plucker.Reconstruction.read(str(tmp_path / "tri"))
    options = plucker.BundleAdjustmentOptions(constant_poses=True, constant_intrinsics=True, num_threads=1)
    summary = plucker.refine(model, options)
    assert summary.num_lines == 40 and summary.final_cost <= summary.initial_cost
    assert summary.final_rms_line_px < summary.initial_rms_line_px
    assert model == plucker.Reconstruction.read(str(tmp_path / "cpp"))


def test_refine_intrinsics_granularity_equals_the_cli(planes_input, cli, tmp_path):
    """COLMAP's intrinsics granularity: --refine-intrinsics (focal + extra parameters, principal point
    held) is refine_focal_length and refine_extra_params, and --refine-principal-point alone is
    refine_principal_point alone."""
    cli("triangulate", "--input", planes_input, "--output", tmp_path / "tri", "--lines", "opta", "--quiet")
    start = plucker.Reconstruction.read(str(tmp_path / "tri"))
    cases = [
        (["--refine-intrinsics"], dict(refine_focal_length=True, refine_extra_params=True)),
        (["--refine-principal-point"], dict(refine_principal_point=True)),
    ]
    for flags, options in cases:
        out = tmp_path / flags[0].lstrip("-")
        cli("refine", "--input", tmp_path / "tri", "--output", out, "--threads", "1", "--quiet", *flags)
        model = start.copy()
        plucker.refine(model, plucker.BundleAdjustmentOptions(constant_poses=True, num_threads=1, **options))
        assert model == plucker.Reconstruction.read(str(out)), flags
        for camera_id, camera in start.cameras.items():
            assert camera.model == "PINHOLE"  # fx fy cx cy
            before, after = camera.params, model.cameras[camera_id].params
            moved = before != after
            if flags == ["--refine-intrinsics"]:
                assert moved[:2].any() and not moved[2:].any(), (before, after)  # focal moved, principal point held
            else:
                assert moved[2:].any() and not moved[:2].any(), (before, after)  # only the principal point


def test_default_options_are_the_cli_refines(planes_input, cli, tmp_path):
    """One set of defaults: BundleAdjustmentOptions() and refine(model) are `plucker refine` without
    flags (points and lines refined, poses and intrinsics held), and each flag is one attribute."""
    defaults = plucker.BundleAdjustmentOptions()
    assert defaults.constant_poses and not defaults.constant_intrinsics
    assert not (defaults.refine_focal_length or defaults.refine_principal_point or defaults.refine_extra_params)
    assert (defaults.loss, defaults.num_threads, defaults.linear_solver) == ("auto", 0, "auto")
    assert plucker.BundleAdjustmentOptions(loss="huber").constant_poses  # keywords go over the same defaults
    # A model whose poses and intrinsics a refinement would move: the simulated pose noise of `demo`.
    estimate, _ = plucker.simulate(pose_noise_deg=1.0, pose_noise_frac=0.005, seed=2)
    plucker.triangulate(estimate)
    estimate.write(str(tmp_path / "tri"))
    start = plucker.Reconstruction.read(str(tmp_path / "tri"))
    cases = [
        ([], {}),
        (["--refine-poses"], dict(constant_poses=False)),
        (["--refine-focal"], dict(refine_focal_length=True)),
        (["--refine-poses", "--refine-intrinsics"],
         dict(constant_poses=False, refine_focal_length=True, refine_extra_params=True)),
    ]
    for flags, options in cases:
        out = tmp_path / ("cli" + "".join(flags))
        cli("refine", "--input", tmp_path / "tri", "--output", out, "--threads", "1", "--quiet", *flags)
        model = start.copy()
        plucker.refine(model, plucker.BundleAdjustmentOptions(num_threads=1, **options))
        assert model == plucker.Reconstruction.read(str(out)), flags
        if not flags:
            assert all((model.images[i].cam_from_world.translation == im.cam_from_world.translation).all()
                       for i, im in start.images.items())  # poses held
            same = start.copy()
            plucker.refine(same)  # options=None: the same defaults (on all cores: Ceres' sums may differ)
            np.testing.assert_allclose(same.lines3D_coords(), model.lines3D_coords(), rtol=0, atol=1e-9)
        else:
            assert model != start


def test_evaluate_returns_the_cli_json(planes_input, planes_reference, cli, tmp_path):
    cli("triangulate", "--input", planes_input, "--output", tmp_path / "est", "--quiet")
    reference = plucker.Reconstruction.read(str(planes_reference))
    estimate = plucker.Reconstruction.read(str(tmp_path / "est"))
    cases = [("world", "cameras", "auto"), ("normalized", "none", "ids"), ("world", "points", "geometric")]
    for frame, align, match in cases:
        out = tmp_path / f"{frame}-{align}-{match}.json"
        cli("evaluate", "--reference", planes_reference, "--estimate", tmp_path / "est", "--frame", frame,
            "--align", align, "--match", match, "--json", out)
        expected = json.loads(out.read_text())
        evaluation = plucker.evaluate(reference, estimate, frame=frame, align=align, match=match)
        assert evaluation == expected  # same keys, same nesting, the same doubles
        assert list(evaluation) == list(expected)  # in the same order
    assert len(plucker.evaluate(reference, estimate)["lines"]["per_line"]) == 40


def test_evaluate_against_a_surface_returns_the_cli_json(planes_reference, cli, tmp_path):
    # The planes scene's two walls (x = 0 and y = 0 over [0, 2]^2) as a mesh: the reference lines lie on it.
    walls = tmp_path / "walls.obj"
    walls.write_text("v 0 0 0\nv 0 2 0\nv 0 2 2\nv 0 0 2\nv 2 0 0\nv 2 0 2\nf 1 2 3\nf 1 3 4\nf 1 5 6\nf 1 6 4\n")
    reference = plucker.Reconstruction.read(str(planes_reference))
    out = tmp_path / "surface.json"
    cli("evaluate", "--estimate", planes_reference, "--reference-mesh", walls, "--unit", "mm", "--tau", "1,5",
        "--json", out)
    expected = json.loads(out.read_text())
    evaluation = plucker.evaluate(None, reference, reference_mesh=str(walls), unit="mm", tau=[1, 5])
    assert evaluation == expected
    surface = evaluation["lines"]["surface"]
    total = sum(line["length"] for line in surface["per_line"] if line["kept"])
    assert surface["recall"] == pytest.approx([total, total], abs=1e-9)
    assert surface["precision"] == [1.0, 1.0]
    # With the reference model too: the whole document, lines.surface last in lines.
    both = plucker.evaluate(reference, reference, reference_points=str(walls), tau=[0.01])
    assert list(both["lines"])[-1] == "surface"
    assert both["lines"]["surface"]["reference"] == "points"
    with pytest.raises(ValueError, match="reference_points or reference_mesh"):
        plucker.evaluate(None, reference)
    with pytest.raises(ValueError, match="not both"):
        plucker.evaluate(None, reference, reference_points=str(walls), reference_mesh=str(walls))
    with pytest.raises(plucker.ModelError, match="not a .ply or .obj file"):
        plucker.evaluate(None, reference, reference_mesh=str(tmp_path / "walls.off"))


def test_errors_are_exceptions_with_the_cpp_message():
    model, _ = plucker.simulate(lines=5, points=20)
    with pytest.raises(ValueError, match="unknown line triangulation method 'best'"):
        plucker.triangulate(model, lines="best")
    plucker.triangulate(model, lines="opta")
    first = int(model.point3D_ids()[0])
    model.points3D[first].xyz = np.array([np.nan, 0.0, 0.0])
    with pytest.raises(plucker.ModelError, match=f"point3D {first}: non-finite"):
        plucker.refine(model)
    with pytest.raises(ValueError, match="coordinates are not finite"):
        plucker.PluckerLine([np.nan, 0, 0], [1, 0, 0])
    with pytest.raises(ValueError, match="frame"):
        plucker.evaluate(model, model, frame="camera")
    with pytest.raises(ValueError, match="match"):
        plucker.evaluate(model, model, match="nearest")
    lines, _ = plucker.simulate(lines=5, points=20)
    no_lines = lines.copy()  # its tracks are not triangulated: no lines3D
    plucker.triangulate(lines, lines="opta")
    with pytest.raises(plucker.ModelError, match="the estimate has no 3D lines"):
        plucker.evaluate(lines, no_lines, match="geometric")
    with pytest.raises(ValueError, match="--views"):
        plucker.simulate(views=1)


def test_simulated_pipeline_recovers_the_scene():
    estimate, reference = plucker.simulate(seed=3)
    plucker.triangulate(estimate)
    plucker.refine(estimate, plucker.BundleAdjustmentOptions(constant_poses=True, constant_intrinsics=True))
    evaluation = plucker.evaluate(reference, estimate)
    assert evaluation["lines"]["count"] == 40
    assert evaluation["lines"]["rms_qr"] < 0.05
    assert evaluation["reprojection"]["lines_rms_px"] < 1.0
