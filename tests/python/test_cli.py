"""The command line: demo, simulate, errors."""

import json
import shutil
import subprocess

from twowheel.cli import main


def test_demo_runs_the_paper_scenario_and_the_fall(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--tilt", "0.05"]) == 0
    out = capsys.readouterr().out
    assert "Scenario 'paper'" in out and "the robot stayed up" in out
    assert "reaches the horizontal at t =" in out
    for name in ("demo_free_fall.png", "demo_paper_scenario.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    summary = json.loads((tmp_path / "demo_paper_scenario.json").read_text())
    assert summary["fell"] is False and summary["peak_wheel_force_N"] > 10
    assert not list(tmp_path.glob(".*.tmp")), "a temporary file was left behind"


def test_simulate_runs_a_scenario_file(tmp_path, capsys):
    scenario = tmp_path / "short.toml"
    scenario.write_text("[simulation]\nduration = 0.5\n")
    assert main(["simulate", str(scenario), "--out", str(tmp_path / "out")]) == 0
    assert "Scenario 'short'" in capsys.readouterr().out
    assert json.loads((tmp_path / "out" / "short.json").read_text())["duration_s"] == 0.5
    bad = tmp_path / "bad.toml"
    bad.write_text("[robot]\nbody_mass = -1\n")
    assert main(["simulate", str(bad)]) == 2
    assert "bad.toml, line 2: robot.body_mass" in capsys.readouterr().err


def test_demo_rejects_a_bad_tilt_with_a_message(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--tilt", "2.0"]) == 2
    assert "tilt must be a finite angle with |tilt| < pi/2 rad, got 2.0" in capsys.readouterr().err


def test_the_console_script_is_installed():
    exe = shutil.which("twowheel")
    assert exe is not None
    result = subprocess.run([exe, "--version"], capture_output=True, text=True, check=True)
    assert result.stdout.startswith("twowheel ")


def test_animate_writes_a_gif_of_a_scenario_file(tmp_path, capsys):
    from PIL import Image

    scenario = tmp_path / "carpet.toml"
    scenario.write_text('[[floor]]\nkind = "step"\nstart = 0.2\nheight = 0.005\n\n[simulation]\nduration = 1.0\n')
    out = tmp_path / "carpet.gif"
    assert main(["animate", str(scenario), "--out", str(out), "--fps", "5"]) == 0
    assert "animation:" in capsys.readouterr().out
    with Image.open(out) as gif:
        assert gif.format == "GIF" and gif.n_frames == 6
    assert oct(out.stat().st_mode & 0o777) != oct(0o600), "written with mkstemp's private mode"
    assert main(["animate", str(scenario), "--out", str(tmp_path / "x.gif"), "--fps", "-1"]) == 2
    assert "fps" in capsys.readouterr().err
