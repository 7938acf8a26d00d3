"""match_lines, map_lines and the other tools' line maps: the CLI's results bit for bit, and bad input."""

import os
import pathlib

import numpy as np
import pytest

import plucker

from conftest import SOURCE_DIR

SHARED = pathlib.Path(os.environ.get("PLUCKER_SHARED_DIR", SOURCE_DIR.parent / "shared"))
HOUSE = SHARED / "data" / "vgg" / "model_house"


def untracked(model):
    """The model as match_lines expects it: its segments in no track, no 3D lines."""
    for segment in model.segments2D.values():
        segment.line3D_id = plucker.INVALID_LINE3D_ID
    model.lines3D.clear()
    return model


def read_line_matches(path):
    rows = [line.split() for line in path.read_text().splitlines() if line and not line.startswith("#")]
    return np.array(rows, dtype=float).reshape(-1, 10)


@pytest.mark.parametrize("polarity", [False, True])
def test_match_lines_is_the_clis(planes_input, tmp_path, cli, polarity):
    model = untracked(plucker.Reconstruction.read(str(planes_input)))
    model.write(str(tmp_path / "in"))
    cli("match-lines", "--input", tmp_path / "in", "--output", tmp_path / "out", "--quiet",
        *(["--polarity"] if polarity else []))
    options = plucker.LineMatchingOptions(num_threads=1, use_polarity=polarity)
    assert options.use_polarity == polarity
    result = plucker.match_lines(model, options=options)
    assert result.tracks > 0
    expected = plucker.Reconstruction.read(str(tmp_path / "out"))
    assert {k: s.line3D_id for k, s in model.segments2D.items()} == \
        {k: s.line3D_id for k, s in expected.segments2D.items()}
    assert len(model.lines3D) == 0
    np.testing.assert_array_equal(result.matches, read_line_matches(tmp_path / "out" / "line_matches.txt"))


def test_match_lines_options_and_bad_input(planes_input):
    model = untracked(plucker.Reconstruction.read(str(planes_input)))
    with pytest.raises(TypeError, match="LineMatchingOptions: no option 'min_overlapp'"):
        plucker.LineMatchingOptions(min_overlapp=0.3)
    options = plucker.LineMatchingOptions(min_overlap=0.3, min_track_views=4)
    assert options.min_overlap == 0.3 and options.min_track_views == 4
    with pytest.raises(ValueError, match=r"descriptors: expected shape \(\d+, 32\)"):
        plucker.match_lines(model, np.zeros((3, 32), np.uint8))
    # Stricter rules, fewer tracks: the options reach the matcher. A track in all 8 images: the planes'
    # perturbed cameras fit their points to ~5 px, so the gates widen (model_accuracy.h) and every
    # track of 3 or more views already reaches 6.
    loose = plucker.match_lines(untracked(plucker.Reconstruction.read(str(planes_input)))).tracks
    strict = plucker.match_lines(model, options=plucker.LineMatchingOptions(min_track_views=8)).tracks
    assert strict < loose


def test_line_maps_round_trip_and_are_the_clis(planes_reference, tmp_path, cli):
    model = plucker.Reconstruction.read(str(planes_reference))
    for suffix in ("ply", "obj"):
        path = tmp_path / f"lines.{suffix}"
        plucker.export_line_map(model, str(path), points=True)
        cli("export", "--input", planes_reference, "--output", tmp_path / f"cli.{suffix}", "--points", "--quiet")
        assert path.read_bytes() == (tmp_path / f"cli.{suffix}").read_bytes()
        back = plucker.import_line_map(str(path))
        assert sorted(back.lines3D.keys()) == sorted(model.lines3D.keys())
        for line_id, line in model.lines3D.items():
            np.testing.assert_allclose(back.lines3D[line_id].p1, line.p1, rtol=0, atol=1e-12)
            np.testing.assert_allclose(back.lines3D[line_id].p2, line.p2, rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="format"):
        plucker.export_line_map(model, str(tmp_path / "lines.txt"))
    with pytest.raises(plucker.ModelError, match="missing.ply"):
        plucker.import_line_map(str(tmp_path / "missing.ply"))


@pytest.mark.skipif(not hasattr(plucker, "map_lines"), reason="plucker built without OpenCV (map_lines needs plugins/opencv and plugins/steps)")
def test_map_lines_on_the_vgg_house_is_the_clis(tmp_path, cli):
    if not (HOUSE / "images").is_dir():
        pytest.skip(f"the VGG model house is not at {HOUSE} (set PLUCKER_SHARED_DIR)")
    cli("import-vgg", "--input", HOUSE, "--output", tmp_path / "vgg", "--quiet")
    source = tmp_path / "vgg" / "input"
    cli("map-lines", "--input", source, "--images", HOUSE / "images", "--output", tmp_path / "cli", "--quiet")
    model = plucker.Reconstruction.read(str(source))
    result = plucker.map_lines(model, str(HOUSE / "images"), image_maps_dir=str(source), num_threads=2)
    expected = plucker.Reconstruction.read(str(tmp_path / "cli"))
    assert result.lines == len(model.lines3D) == len(expected.lines3D) > 100
    assert result.rms_px < 0.6
    assert result.descriptors.shape == (len(model.segments2D), 32)
    for line_id, line in expected.lines3D.items():
        np.testing.assert_array_equal(model.lines3D[line_id].p1, line.p1)
        np.testing.assert_array_equal(model.lines3D[line_id].p2, line.p2)
    assert {k: s.line3D_id for k, s in model.segments2D.items()} == \
        {k: s.line3D_id for k, s in expected.segments2D.items()}
    with pytest.raises(plucker.ModelError, match="no-such-folder"):
        plucker.map_lines(plucker.Reconstruction.read(str(source)), str(tmp_path / "no-such-folder"))
