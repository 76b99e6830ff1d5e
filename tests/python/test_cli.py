"""The command line: demo, simulate, errors."""

import errno
import json
import os
import shutil
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

import pytest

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


def test_simulate_reports_the_floors_force_beside_the_environments(tmp_path, capsys):
    # Over the carpets the environment (free) pushes nothing; the floor's steps do.
    assert main(["simulate", "carpet_steps", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    summary = json.loads((tmp_path / "carpet_steps.json").read_text())
    assert summary["peak_wheel_force_N"] == 0.0
    assert summary["peak_floor_horizontal_force_N"] > 20.0
    assert summary["peak_floor_normal_force_N"] > 150.0  # about the robot's weight, and more at the edges
    assert (f"peak floor force {summary['peak_floor_horizontal_force_N']:.1f} N horizontal, "
            f"{summary['peak_floor_normal_force_N']:.1f} N normal") in out


def test_demo_released_upright_reports_no_energy_error_and_no_nan(tmp_path, capsys):
    # Released exactly upright nothing moves: the error relative to the peak kinetic energy (0)
    # was 0/0, a NaN and a NumPy warning.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["demo", "--out", str(tmp_path), "--tilt", "0", "--duration", "0.5"]) == 0
    out = capsys.readouterr().out
    assert "relative to the peak kinetic energy: 0.00e+00" in out and "nan" not in out


@pytest.mark.parametrize("arguments, message", [
    (["animate", "--fps", "0"], "fps must be a finite number in (0, "),
    (["animate", "--speed", "nan"], "speed must be a finite number > 0, got nan"),
    (["animate", "--out", "run.png"], "path must end in .gif, got 'run.png'"),
    (["demo", "--tilt", "2.0"], "tilt must be a finite angle"),
    (["demo", "--duration", "-1"], "duration"),
])
def test_bad_options_are_refused_before_any_run(arguments, message, tmp_path, monkeypatch, capsys):
    # Checked first: a bad option used to surface only after the simulation it was for.
    import twowheel.simulation

    def no_run(*args, **kwargs):
        raise AssertionError("simulated before checking the options")

    monkeypatch.setattr(twowheel.simulation, "simulate", no_run)
    monkeypatch.chdir(tmp_path)
    assert main(arguments + (["--out", str(tmp_path)] if arguments[0] == "demo" else [])) == 2
    assert message in capsys.readouterr().err


def test_every_command_that_takes_a_scenario_takes_a_shipped_scenarios_name(tmp_path, capsys):
    assert main(["export", "--format", "mjcf", "--scenario", "carpet_steps", "--out", str(tmp_path / "r.xml")]) == 0
    assert "<mujoco" in (tmp_path / "r.xml").read_text()
    assert main(["animate", "paper_force_injection", "--duration", "0.2", "--fps", "5",
                 "--out", str(tmp_path / "p.gif")]) == 0
    assert (tmp_path / "p.gif").read_bytes()[:3] == b"GIF"
    capsys.readouterr()
    assert main(["export", "--format", "urdf", "--scenario", "no_such_scenario", "--out", str(tmp_path / "x")]) == 2
    assert "no_such_scenario: no such file, nor a shipped scenario's name" in capsys.readouterr().err


@pytest.mark.parametrize("arguments, message", [
    (["study", "--heights", "4,-4"], "--heights must be carpet heights in mm, finite and > 0, got -4"),
    (["study", "--heights", "nan"], "--heights must be carpet heights in mm, finite and > 0, got nan"),
    (["tune", "carpet_steps", "--height", "-1"], "--height must be carpet heights in mm, finite and > 0, got -1"),
])
def test_carpet_heights_are_refused_in_the_millimetres_typed(arguments, message, tmp_path, capsys):
    # They were refused after the conversion, in metres: "heights must be ... > 0 m, got -0.004".
    assert main(arguments + ["--out", str(tmp_path / ("t.toml" if arguments[0] == "tune" else "s"))]) == 2
    assert message in capsys.readouterr().err


def test_simulate_takes_a_duration(tmp_path, capsys):
    assert main(["simulate", "carpet_steps", "--duration", "0.5", "--out", str(tmp_path)]) == 0
    assert json.loads((tmp_path / "carpet_steps.json").read_text())["duration_s"] == 0.5
    assert main(["simulate", "carpet_steps", "--duration", "-1", "--out", str(tmp_path)]) == 2
    assert "duration" in capsys.readouterr().err


def test_demo_rejects_a_bad_tilt_with_a_message(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--tilt", "2.0"]) == 2
    assert "tilt must be a finite angle with |tilt| < pi/2 rad, got 2.0" in capsys.readouterr().err


COMMANDS = ("demo", "simulate", "reproduce", "study", "tune", "animate", "export", "fit-friction")


def test_help_lists_every_command_and_each_commands_help_prints(capsys):
    # argparse formats help texts with %: a bare "95 % intervals" was a TypeError on --help.
    with pytest.raises(SystemExit) as exit_info:
        main(["--help"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    for command in COMMANDS:
        assert command in out
    assert "pass rates with 95 % intervals" in " ".join(out.split())  # as wrapped
    for command in COMMANDS:
        with pytest.raises(SystemExit) as exit_info:
            main([command, "--help"])
        assert exit_info.value.code == 0, command
        assert capsys.readouterr().out.startswith(f"usage: twowheel {command}"), command


def test_python_dash_m_twowheel_is_the_command():
    completed = subprocess.run([sys.executable, "-m", "twowheel", "--version"], capture_output=True, text=True,
                               check=True)
    assert completed.stdout.startswith("twowheel ")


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


# --- errors from the file system: one line naming the path, exit status 2 (issue 17, item 6) --
# Each runs the command line in a subprocess, as a user would, and reads its stderr whole.
FRICTION_CSV = "velocity,torque\n-2,-1.5\n-1,-1.3\n-0.5,-1.2\n0.5,1.2\n1,1.3\n2,1.5\n"


def run_cli(*arguments, cwd):
    return subprocess.run([sys.executable, "-m", "twowheel.cli", *map(str, arguments)],
                          capture_output=True, text=True, cwd=cwd, timeout=600,
                          env={**os.environ, "MPLBACKEND": "Agg"})


def assert_one_line_error(completed, command, *fragments):
    err = completed.stderr
    assert completed.returncode == 2, (completed.returncode, completed.stdout, err)
    assert "Traceback" not in err and err.count("\n") == 1, err
    assert err.startswith(f"twowheel {command}: error: "), err
    for fragment in fragments:
        assert str(fragment) in err, (fragment, err)


@pytest.fixture
def short_toml(tmp_path):
    path = tmp_path / "short.toml"
    path.write_text("[simulation]\nduration = 0.1\n")
    return path


@pytest.fixture
def friction_csv(tmp_path):
    path = tmp_path / "stand.csv"
    path.write_text(FRICTION_CSV)
    return path


@pytest.fixture
def unwritable_folder(tmp_path):
    """A folder in which no file can be created, also for root (which chmod does not stop)."""
    folder = tmp_path / "read-only"
    folder.mkdir()
    folder.chmod(0o555)
    candidates = [folder, Path("/sys/kernel")]
    try:
        for candidate in candidates:
            try:
                with tempfile.TemporaryFile(dir=candidate):
                    pass
            except OSError:
                yield candidate
                return
        pytest.skip("no folder here refuses new files (root without a read-only /sys)")
    finally:
        folder.chmod(0o755)


@pytest.mark.parametrize("command", ["simulate", "demo", "reproduce"])
def test_an_output_folder_that_is_a_file_is_named(tmp_path, short_toml, command):
    taken = tmp_path / "taken"
    taken.write_text("not a folder")
    arguments = [short_toml] if command == "simulate" else []
    completed = run_cli(command, *arguments, "--out", taken, cwd=tmp_path)
    assert_one_line_error(completed, command, taken, "not a folder")
    assert taken.read_text() == "not a folder"
    # A folder below a file: the error names the folder asked for.
    completed = run_cli(command, *arguments, "--out", taken / "sub", cwd=tmp_path)
    assert_one_line_error(completed, command, taken / "sub", "Not a directory")


def test_an_output_folder_that_is_not_writable_is_named(tmp_path, short_toml, unwritable_folder):
    completed = run_cli("simulate", short_toml, "--out", unwritable_folder, cwd=tmp_path)
    assert_one_line_error(completed, "simulate", unwritable_folder)
    assert "denied" in completed.stderr.lower() or "read-only" in completed.stderr.lower()
    gif = unwritable_folder / "run.gif"
    completed = run_cli("animate", short_toml, "--out", gif, cwd=tmp_path)
    assert_one_line_error(completed, "animate", unwritable_folder)


def test_a_figure_or_gif_path_that_is_a_folder_is_named(tmp_path, short_toml, friction_csv):
    folder = tmp_path / "fit.png"
    folder.mkdir()
    completed = run_cli("fit-friction", friction_csv, "--plot", folder, cwd=tmp_path)
    assert_one_line_error(completed, "fit-friction", folder, "is a folder")
    gif = tmp_path / "run.gif"
    gif.mkdir()
    completed = run_cli("animate", short_toml, "--out", gif, cwd=tmp_path)
    assert_one_line_error(completed, "animate", gif, "is a folder")


@pytest.mark.parametrize("command", ["simulate", "animate", "fit-friction"])
def test_a_missing_input_is_named(tmp_path, command):
    missing = tmp_path / "nowhere" / ("data.csv" if command == "fit-friction" else "run.toml")
    completed = run_cli(command, missing, cwd=tmp_path)
    assert_one_line_error(completed, command, missing)
    if command == "simulate":  # a missing file, not an unknown shipped scenario
        assert_one_line_error(completed, command, "no such file")
        assert_one_line_error(run_cli(command, "run.toml", cwd=tmp_path), command, "run.toml: no such file")


def test_the_figure_format_is_the_files_own_suffix(tmp_path, friction_csv):
    # The folder's dot is not the file's suffix: "run.v2/fit" is a PNG called "fit".
    completed = run_cli("fit-friction", friction_csv, "--plot", "run.v2/fit", cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    assert (tmp_path / "run.v2" / "fit").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    completed = run_cli("fit-friction", friction_csv, "--plot", "run.v2/fit.svg", cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    assert b"<svg" in (tmp_path / "run.v2" / "fit.svg").read_bytes()[:500]
    completed = run_cli("fit-friction", friction_csv, "--plot", "out.d/fit.xyz", cwd=tmp_path)
    assert_one_line_error(completed, "fit-friction", "fit.xyz", "unknown figure format 'xyz'")
    assert not (tmp_path / "out.d").exists(), "nothing is written for a refused figure"
    # PGF goes through TeX: without it the refusal comes before the work, in one line.
    import matplotlib

    if shutil.which(matplotlib.rcParams["pgf.texsystem"]) is None:
        completed = run_cli("fit-friction", friction_csv, "--plot", "fit.pgf", cwd=tmp_path)
        assert_one_line_error(completed, "fit-friction", "fit.pgf", "needs")


def test_an_os_error_during_the_run_is_one_line_naming_the_target(monkeypatch, capsys):
    # os.replace(temporary, target) fails naming both: the message names the user's target.
    from twowheel import cli

    def fails(args):
        raise IsADirectoryError(errno.EISDIR, "Is a directory", "/out/.fit.png.x.tmp", None, "/out/fit.png")

    monkeypatch.setattr(cli, "_demo", fails)  # build_parser binds the handler when main calls it
    assert cli.main(["demo"]) == 2
    assert capsys.readouterr().err == "twowheel demo: error: /out/fit.png: Is a directory\n"
