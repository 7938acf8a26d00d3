"""What the steps say while they run: progress callables, the "plucker" logger, the on_stage hook and
plucker.view.StageRecorder's timeline; and the command line's progress in a log file (no carriage
returns). The stage names and summaries are checked against what the C++ command line prints."""

import logging
import os
import pathlib
import subprocess

import numpy as np
import pytest

import plucker

from conftest import SOURCE_DIR

SHARED = pathlib.Path(os.environ.get("PLUCKER_SHARED_DIR", SOURCE_DIR.parent / "shared"))
HOUSE = SHARED / "data" / "vgg" / "model_house"
needs_mapping = pytest.mark.skipif(
    not hasattr(plucker, "map_lines"), reason="plucker built without OpenCV (map_lines needs plugins/opencv)"
)


def plucker_messages(caplog):
    return [r.getMessage() for r in caplog.records if r.name == "plucker" and r.levelno == logging.INFO]


def test_steps_log_their_stages_and_summary_as_the_cli_prints_them(planes_input, tmp_path, cli):
    model = plucker.Reconstruction.read(planes_input)
    with caplog_at_info() as caplog:
        plucker.triangulate(model)
    messages = plucker_messages(caplog)
    # One line per stage, ending at its total: the stages the CLI's progress names.
    stage_lines = [m for m in messages if m.startswith("triangulate: triangulate ")]
    assert [m.split()[1:4] for m in stage_lines] == [
        ["triangulate", "points", f"{len(model.points3D)}/{len(model.points3D)}"],
        ["triangulate", "lines", f"{len(model.lines3D)}/{len(model.lines3D)}"],
    ]
    # The summary is the CLI's, line for line.
    printed = cli("triangulate", "--input", planes_input, "--output", tmp_path / "t").stderr.splitlines()
    summary = [m[len("triangulate: ") :] for m in messages if m not in stage_lines]
    assert summary and all(line in printed for line in summary), (summary, printed)


class caplog_at_info:
    """The "plucker" logger's records at INFO (pytest's caplog, without its fixture scoping)."""

    def __enter__(self):
        self.records = []
        self.handler = logging.Handler()
        self.handler.emit = self.records.append
        self.logger = logging.getLogger("plucker")
        self.level = self.logger.level
        self.logger.addHandler(self.handler)
        self.logger.setLevel(logging.INFO)
        return self

    def __exit__(self, *exc):
        self.logger.removeHandler(self.handler)
        self.logger.setLevel(self.level)


def test_nothing_is_logged_below_the_loggers_level(planes_input):
    model = plucker.Reconstruction.read(planes_input)
    logger = logging.getLogger("plucker")
    records = []
    handler = logging.Handler()
    handler.emit = records.append
    logger.addHandler(handler)
    previous = logger.level
    logger.setLevel(logging.WARNING)
    try:
        plucker.triangulate(model)
    finally:
        logger.removeHandler(handler)
        logger.setLevel(previous)
    assert records == []


def test_a_progress_callable_sees_every_stage_in_order(planes_input):
    model = plucker.Reconstruction.read(planes_input)
    calls = []
    plucker.triangulate(model, progress=lambda stage, done, total: calls.append((stage, done, total)))
    stages = [c[0] for c in calls]
    assert stages == sorted(stages, key=["triangulate points", "triangulate lines"].index)
    for name, count in (("triangulate points", len(model.points3D)), ("triangulate lines", len(model.lines3D))):
        mine = [c for c in calls if c[0] == name]
        assert mine[-1] == (name, count, count)
        assert all(0 <= done <= total for _, done, total in mine)
        assert [done for _, done, _ in mine] == sorted(done for _, done, _ in mine)
    refine_calls = []
    options = plucker.BundleAdjustmentOptions(constant_poses=False)
    summary = plucker.refine(model, options, progress=lambda *call: refine_calls.append(call))
    # The solver's iterations, out of the iteration limit; the last one is the summary's.
    assert refine_calls and all(stage == "refine" for stage, _, _ in refine_calls)
    assert refine_calls[-1][1] == summary.iterations


def test_an_exception_in_a_hook_is_raised_after_the_step(planes_input):
    model = plucker.Reconstruction.read(planes_input)
    calls = []

    def progress(stage, done, total):
        calls.append(stage)
        raise KeyError("stop")

    with pytest.raises(KeyError, match="stop"):
        plucker.triangulate(model, progress=progress)
    assert calls == ["triangulate points"]  # not called again once it raised
    assert len(model.lines3D) > 0  # the step itself ran to its end
    with pytest.raises(ZeroDivisionError):
        plucker.triangulate(model, on_stage=lambda stage, m: 1 / 0)
    with pytest.raises(TypeError):
        plucker.triangulate(model, progress=42)  # not callable: raised at its first call, after the step


def test_on_stage_gets_a_copy_of_the_model_after_each_step(planes_input):
    model = plucker.Reconstruction.read(planes_input)
    seen = []
    plucker.triangulate(model, on_stage=lambda stage, m: seen.append((stage, m)))
    assert [stage for stage, _ in seen] == ["triangulated"]
    copy = seen[0][1]
    assert sorted(copy.lines3D.keys()) == sorted(model.lines3D.keys())
    line_id = next(iter(model.lines3D.keys()))
    np.testing.assert_array_equal(copy.lines3D[line_id].p1, model.lines3D[line_id].p1)
    copy.lines3D.clear()  # the step's copy, not the caller's model
    assert len(model.lines3D) > 0
    plucker.refine(model, on_stage=lambda stage, m: seen.append((stage, m)))
    assert [stage for stage, _ in seen] == ["triangulated", "refined"]


@pytest.fixture(scope="module")
def house_input(tmp_path_factory):
    if not (HOUSE / "images").is_dir():
        pytest.skip(f"the VGG model house is not at {HOUSE} (set PLUCKER_SHARED_DIR)")
    cli_path = os.environ.get("PLUCKER_CLI", "")
    if not cli_path:
        pytest.skip("PLUCKER_CLI does not name the plucker executable (CTest's python_package_test sets it)")
    out = tmp_path_factory.mktemp("house") / "vgg"
    subprocess.run([cli_path, "import-vgg", "--input", str(HOUSE), "--output", str(out), "--quiet"], check=True)
    return out / "input"


@needs_mapping
def test_map_lines_stages_are_the_clis_and_its_snapshots_the_pipeline(house_input, tmp_path):
    # The CLI's progress with stderr to a file: whole lines, never a carriage return.
    log = tmp_path / "map-lines.log"
    with open(log, "wb") as stderr:
        status = subprocess.run(
            [os.environ["PLUCKER_CLI"], "map-lines", "--input", str(house_input), "--images", str(HOUSE / "images"),
             "--output", str(tmp_path / "cli")],
            stderr=stderr,
            stdout=subprocess.DEVNULL,
        ).returncode
    assert status == 0, log.read_text()
    text = log.read_bytes()
    assert b"\r" not in text
    cli_stages = []
    for line in text.decode().splitlines():
        words = line.split()
        # "detect lines 10/10  0.4 s": a stage, its count, its time.
        if len(words) >= 4 and "/" in words[-3] and words[-1] == "s":
            stage = " ".join(words[:-3])
            if not cli_stages or cli_stages[-1] != stage:
                cli_stages.append(stage)

    model = plucker.Reconstruction.read(house_input)
    calls, snapshots = [], []
    plucker.map_lines(
        model,
        HOUSE / "images",
        image_maps_dir=house_input,
        progress=lambda stage, done, total: calls.append(stage),
        on_stage=lambda stage, m: snapshots.append((stage, m)),
    )
    stages = [s for i, s in enumerate(calls) if i == 0 or calls[i - 1] != s]
    assert stages == cli_stages
    assert stages[:3] == ["detect lines", "match lines", "triangulate lines"]
    assert [s for s, _ in snapshots] == ["detected", "matched", "triangulated", "refined"]
    detected, matched, triangulated, refined = (m for _, m in snapshots)
    assert len(detected.lines3D) == 0 and all(s.line3D_id == plucker.INVALID_LINE3D_ID for s in detected.segments2D.values())
    assert sorted(detected.segments2D.keys()) == sorted(model.segments2D.keys())
    assert len(matched.lines3D) == 0 and any(s.line3D_id != plucker.INVALID_LINE3D_ID for s in matched.segments2D.values())
    assert len(triangulated.lines3D) > 0
    assert sorted(refined.lines3D.keys()) == sorted(model.lines3D.keys())
    for line_id, line in model.lines3D.items():
        np.testing.assert_array_equal(refined.lines3D[line_id].p1, line.p1)


@needs_mapping
def test_stage_recorder_puts_map_lines_on_the_timeline(house_input, tmp_path):
    pytest.importorskip("rerun", reason="rerun-sdk is not installed (pip install .[viz])")
    import plucker.view
    from test_view import write_recording

    model = plucker.Reconstruction.read(house_input)

    def log():
        recorder = plucker.view.StageRecorder()
        plucker.map_lines(model, HOUSE / "images", image_maps_dir=house_input, on_stage=recorder)
        return recorder

    recorder, recording = write_recording(tmp_path / "stages.rrd", log)
    assert list(recorder.views) == list(plucker.view.STAGES)
    index = {name: plucker.view.STAGES.index(name) for name in plucker.view.STAGES}
    assert "/lines" not in recording.static  # on the timeline
    with_lines = {t["stage"]: len(c["LineStrips3D:strips"]) for t, c in recording.timed["/lines"] if c.get("LineStrips3D:strips")}
    assert set(with_lines) == {index["triangulated"], index["refined"]}
    assert with_lines[index["refined"]] == len(model.lines3D) == recorder.views["refined"].lines
    assert with_lines[index["triangulated"]] == recorder.views["triangulated"].lines
    # Every stage has each image's segments (all detected ones, in their stage's colours).
    image = next(iter(model.images.values()))
    import rerun as rr

    path = "/camera/" + rr.escape_entity_path_part(image.name) + "/image/segments"
    segment_stages = {t["stage"] for t, c in recording.timed[path] if c.get("LineStrips2D:strips")}
    assert segment_stages == set(index.values())
    with pytest.raises(ValueError, match="color"):
        plucker.view.StageRecorder(color="rainbow")
