"""Files: malformed TOML and CSV never crash and name the file, the line and the key; every
file the package writes goes through _files.atomic_path, so an interrupted write leaves no
partial file."""

import re
from pathlib import Path

import pytest

import twowheel as tw
from twowheel import friction
from twowheel._files import atomic_path

PACKAGE = Path(tw.__file__).parent


@pytest.mark.parametrize(
    ("text", "line", "key"),
    [
        ("[robot]\nbody_mass = = 3\n", 2, None),                 # syntax error
        ("[robot]\nbody_mass = 3.0\nbody_mass = 4.0\n", 3, None),  # duplicate key
        ("[robot\n", 1, None),                                    # unclosed header
        ('name = "unterminated\n', 1, None),
        ("[simulation]\ninitial_q = [0, 0, 0, 0,\n", None, None),  # unclosed array
        ("[controller]\n\n\nsample_time = true\n", 4, "controller.sample_time"),
        ("[environment]\ntype = 3\n", 2, "environment.type"),
        ("floor = [1, 2]\n", 1, "floor"),
        ("\x00\x01binary", None, None),
    ],
)
def test_malformed_toml_names_the_file_and_line(tmp_path, text, line, key):
    path = tmp_path / "broken.toml"
    path.write_text(text)
    with pytest.raises(tw.ScenarioFileError) as info:
        tw.load_scenario(path)
    message = str(info.value)
    assert message.startswith(str(path)), message
    if line is not None:
        assert re.search(rf"line {line}\b", message), message
    if key is not None:
        assert key in message, message


def test_a_file_that_is_not_utf8_is_a_scenario_file_error(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(b'name = "caf\xe9"\n')
    with pytest.raises(tw.ScenarioFileError, match=str(path)):
        tw.load_scenario(path)


@pytest.mark.parametrize(
    ("text", "line", "key"),
    [
        ("velocity,torque\n1.0,2.0\n2.0,abc\n", 3, "torque"),
        ("velocity,torque\n1.0,2.0\n2.0,nan\n", 3, "torque"),
        ("velocity,torque\n1.0,2.0\ninf,2.0\n", 3, "velocity"),
        ("velocity,torque\n1.0,2.0\n3.0\n", 3, None),              # a short row
        ("velocity,torque\n1.0,2.0,3.0\n", 2, None),               # a long row
        ("speed,torque\n1.0,2.0\n", 1, "velocity"),                # missing column
        ("velocity,torque\n", None, None),                         # header only
        ("", None, None),                                          # empty
        ('velocity,torque\n"1.0,2.0\n', 2, None),                  # unterminated quote
        ("time,velocity,torque\n0,1,1\n0,1,1\n", None, "time"),    # time not increasing
    ],
)
def test_malformed_csv_names_the_file_line_and_column(tmp_path, text, line, key):
    path = tmp_path / "log.csv"
    path.write_text(text)
    with pytest.raises(friction.FrictionDataError) as info:
        friction.load_friction_data(path)
    message = str(info.value)
    assert message.startswith(str(path)), message
    if line is not None:
        assert f"line {line}" in message, message
    if key is not None:
        assert key in message, message


def test_a_binary_csv_is_a_friction_data_error(tmp_path):
    path = tmp_path / "log.csv"
    path.write_bytes(b"\xff\xfe\x00velocity")
    with pytest.raises(friction.FrictionDataError, match=re.escape(str(path))):
        friction.load_friction_data(path)


WRITERS = re.compile(r"\.(savefig|write_text|write_bytes|to_csv|to_json|to_parquet|savez\w*)\(|json\.dump\(|open\([^)]*['\"][wax]b?['\"]")


def test_every_file_the_package_writes_goes_through_atomic_path():
    offenders = []
    for source in PACKAGE.rglob("*.py"):
        lines = source.read_text(encoding="utf-8").splitlines()
        for number, text in enumerate(lines, 1):
            if not WRITERS.search(text) or text.lstrip().startswith("#"):
                continue
            # The write must target the temporary path of an enclosing `with atomic_path(...)`.
            context = "\n".join(lines[max(0, number - 4):number])
            if not (re.search(r"with atomic_path\(.*\) as (\w+)", context) and re.search(r"\(\s*tmp\b|\btmp\.\w+\(", text)):
                offenders.append(f"{source.relative_to(PACKAGE)}:{number}: {text.strip()}")
    assert not offenders, "\n".join(offenders)


def test_an_exception_while_writing_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "summary.json"
    target.write_text("old\n")
    with pytest.raises(ZeroDivisionError):
        with atomic_path(target) as tmp:
            tmp.write_text("half a fi")
            1 / 0  # noqa: B018 (the error under test)
    assert target.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_an_interrupt_while_writing_leaves_no_file(tmp_path):
    target = tmp_path / "new" / "figure.png"
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(target) as tmp:
            tmp.write_bytes(b"\x89PNG partial")
            raise KeyboardInterrupt
    assert not target.exists() and list(target.parent.iterdir()) == []


def test_a_figure_that_fails_half_way_leaves_no_partial_file_from_the_cli(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    def broken_savefig(self, fname, *args, **kwargs):
        Path(fname).write_bytes(b"\x89PNG half")
        raise OSError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    scenario = Path(__file__).parents[2] / "scenarios" / "paper_force_injection.toml"
    from twowheel import cli

    out = tmp_path / "out"
    # The OS error is reported as the CLI's one-line error (status 2), and nothing half-written stays.
    assert cli.main(["simulate", str(scenario), "--out", str(out), "--duration", "0.2"]) == 2
    leftovers = [p.name for p in out.rglob("*")] if out.exists() else []
    assert not [name for name in leftovers if name.endswith(".png") or name.endswith(".tmp")], leftovers
