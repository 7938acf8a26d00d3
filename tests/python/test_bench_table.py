"""The hybrid benchmark's table (tools/bench/hybrid/table.py): one row per configuration run, with the
rotation error's common offset and its per-camera rest beside the RMS when the report has them."""

import csv
import json
import sys

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "tools" / "bench" / "hybrid"))
import table  # noqa: E402


def _report(center_rms, rotation_rms, offset=None, offset_free_rms=None):
    report = {
        "paired": 3,
        "center": {"rms": center_rms, "median": center_rms, "max": center_rms},
        "rotation_deg": {"rms": rotation_rms, "median": rotation_rms},
        "intrinsics": {"estimate": {"mean": {"fx": 1000.0, "cx": 500.0, "cy": 400.0},
                                    "cameras": [{"extra": [-0.01]}]}},
    }
    if offset is not None:
        report["rotation_offset_deg"] = offset
        report["rotation_offset_free_deg"] = {"rms": offset_free_rms}
    return report


def _write_run(work, folder, report):
    run = work / "castle-P30" / "runs" / folder
    run.mkdir(parents=True)
    (run / "compare_out.json").write_text(json.dumps(report))


def test_rows_carry_the_rotation_offset_and_its_rest(tmp_path):
    _write_run(tmp_path, "g_run_images", _report(45.0, 0.101, offset=0.053, offset_free_rms=0.086))
    # A report from before compare_cameras.py split the rotation error: the columns stay empty.
    _write_run(tmp_path, "h_run_no_images", _report(54.6, 0.111))
    table.main(["--work", str(tmp_path), "--scenes", "castle-P30"])

    with open(tmp_path / "results.csv", encoding="utf-8") as f:
        rows = {row["config"]: row for row in csv.DictReader(f)}
    assert float(rows["g"]["rot_offset_deg"]) == 0.053
    assert float(rows["g"]["rot_offset_free_rms_deg"]) == 0.086
    assert rows["h"]["rot_offset_deg"] == "" and rows["h"]["rot_offset_free_rms_deg"] == ""
    assert float(rows["g"]["center_rms"]) == 45.0

    md = (tmp_path / "results.md").read_text(encoding="utf-8")
    g_line = next(line for line in md.splitlines() if line.startswith("| g |"))
    assert "| 0.053 + 0.086 |" in g_line
    header = next(line for line in md.splitlines() if line.startswith("| | configuration"))
    assert header.count("|") == g_line.count("|")
