"""The command line: the demo runs, writes its figure and reports the fall."""

import shutil
import subprocess

from twowheel.cli import main


def test_demo_writes_its_figure_and_reports_the_fall(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--tilt", "0.05"]) == 0
    out = capsys.readouterr().out
    assert "reached the horizontal at t =" in out
    figure = tmp_path / "demo_free_fall.png"
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob(".*.tmp")), "a temporary file was left behind"


def test_demo_rejects_a_bad_tilt_with_a_message(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--tilt", "2.0"]) == 2
    assert "tilt must be a finite angle with |tilt| < pi/2 rad, got 2.0" in capsys.readouterr().err


def test_the_console_script_is_installed():
    exe = shutil.which("twowheel")
    assert exe is not None
    result = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True)
    assert result.stdout.startswith("twowheel ")
