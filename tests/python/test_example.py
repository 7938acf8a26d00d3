"""examples/python/line_map.py runs end to end on data/planes and writes its histogram."""

import runpy
import sys

import pytest

from conftest import SOURCE_DIR


def test_line_map_example(planes_input, tmp_path, capsys, monkeypatch):
    pytest.importorskip("matplotlib")
    output = tmp_path / "dqr.png"
    monkeypatch.setattr(sys, "argv", ["line_map.py", "--input", str(planes_input), "--output", str(output)])
    with pytest.raises(SystemExit) as exit_info:
        runpy.run_path(str(SOURCE_DIR / "examples" / "python" / "line_map.py"), run_name="__main__")
    assert exit_info.value.code == 0
    printed = capsys.readouterr().out
    assert "lines matched 40 / 40" in printed
    assert output.stat().st_size > 1000 and output.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
