"""The measurement scripts the docs cite (tools/measure/) exist, run, and are cited.

A number in the docs says how it was measured; the command it names must be in the repository,
so a reader can measure it again: no doc cites a scratch path under /tmp, every script it names
exists, every script of tools/measure/ is cited by some doc and still imports (its ``--help``
runs against the installed package), and one cheap script runs end to end.
"""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MEASURE = ROOT / "tools" / "measure"
# What the repository ships as text a reader follows: the docs, the README, the notebooks, the
# package's own docstrings.
SHIPPED = sorted([*ROOT.glob("docs/**/*.md"), ROOT / "README.md", ROOT / "CHANGELOG.md",
                  *ROOT.glob("notebooks/*.ipynb"), *ROOT.glob("python/twowheel/**/*.py")])
DOCS = sorted([*ROOT.glob("docs/**/*.md"), ROOT / "README.md"])
# Modules the scripts import, not scripts themselves.
HELPERS = {"designs.py"}
SCRIPTS = sorted(p for p in MEASURE.glob("*.py") if p.name not in HELPERS)


def relative(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def test_the_tools_folder_has_scripts():
    assert len(SCRIPTS) >= 5


def test_nothing_shipped_cites_a_path_under_tmp():
    found = [f"{relative(path)}:{number}: {line.strip()[:120]}"
             for path in SHIPPED
             for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1)
             if re.search(r"(?<![\w.])/tmp/", line)]
    assert not found, "cites a scratch path under /tmp (put the script in tools/measure/):\n" + "\n".join(found)


def cited_paths(text: str) -> set[str]:
    """The script paths a text runs or names: ``python <path>.py`` and ``tools/....py``."""
    runs = re.findall(r"python3? +([\w./-]+\.py)\b", text)
    tools = re.findall(r"(?<![\w/])(tools/[\w./-]+\.py)\b", text)
    return set(runs) | set(tools)


def test_cited_paths_are_found():
    text = "(`python tools/measure/a.py --x`, `python3 scripts/b.py`; tools/measure/c.py and `mytools/d.py`)"
    assert cited_paths(text) == {"tools/measure/a.py", "scripts/b.py", "tools/measure/c.py"}


def test_every_script_a_doc_runs_exists():
    missing = [f"{relative(doc)}: {cited}" for doc in DOCS
               for cited in sorted(cited_paths(doc.read_text(encoding="utf-8")))
               if not (ROOT / cited).is_file()]
    assert not missing, "the docs cite scripts that are not in the repository:\n" + "\n".join(missing)


def test_every_python_file_a_doc_names_exists():
    # A bare `name.py` in backticks must be some file of the repository (a scratch script's
    # name is not a citation a reader can follow).
    files = {p.relative_to(ROOT).as_posix() for folder in ("python", "tools", "tests", "benchmarks", "scripts", "docs")
             for p in (ROOT / folder).rglob("*.py")}
    missing = []
    for doc in DOCS:
        for name in re.findall(r"`([\w./-]+\.py)\b", doc.read_text(encoding="utf-8")):
            if not any(f == name or f.endswith("/" + name) for f in files):
                missing.append(f"{relative(doc)}: {name}")
    assert not missing, "the docs name Python files that are not in the repository:\n" + "\n".join(missing)


def test_every_measurement_script_is_cited_by_a_doc():
    docs = "\n".join(doc.read_text(encoding="utf-8") for doc in DOCS)
    uncited = [relative(script) for script in SCRIPTS if relative(script) not in docs]
    assert not uncited, f"scripts no doc cites (remove them, or cite them where their numbers are): {uncited}"


def run_script(script: Path, *arguments: str, timeout: float = 120.0) -> subprocess.CompletedProcess:
    # As a reader runs it: the installed package, from the repository's root.
    return subprocess.run([sys.executable, str(script), *arguments], capture_output=True, text=True, cwd=ROOT,
                          timeout=timeout)


@pytest.mark.parametrize("script", SCRIPTS, ids=[s.name for s in SCRIPTS])
def test_the_script_documents_itself_and_its_help_runs(script):
    docstring = script.read_text(encoding="utf-8").split('"""')[1]
    assert "docs/" in docstring and "About" in docstring, f"{script.name}'s docstring names its doc section and time"
    assert f"python {relative(script)}" in docstring, f"{script.name}'s docstring shows its command"
    done = run_script(script, "--help")
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("usage:") and "docs/" in done.stdout


def test_the_lean_script_runs_and_its_formula_matches_its_simulation():
    # The cheapest script end to end (about a second): the printed formula and the simulated
    # steady lean, which docs/controller.md's "Lean" quotes as agreeing within 5 %.
    done = run_script(MEASURE / "lean_at_constant_acceleration.py")
    assert done.returncode == 0, done.stderr
    match = re.search(r"formula ([\d.]+) rad, simulated steady theta0 ([\d.]+) rad", done.stdout)
    assert match, done.stdout
    formula, simulated = map(float, match.groups())
    assert formula > 0.05
    assert simulated == pytest.approx(formula, rel=0.05)


def test_a_script_rejects_an_unknown_option():
    done = run_script(MEASURE / "motion_clip.py", "--no-such-option")
    assert done.returncode == 2 and "--no-such-option" in done.stderr
