"""The package as shipped: its example scenarios, its optional dependencies, its sdist and the
metadata a package index shows."""

import re
import subprocess
import sys
import tarfile
from pathlib import Path

try:
    import tomllib
except ImportError:  # Python 3.10
    import tomli as tomllib

import pytest

import twowheel as tw
from conftest import import_or_skip
from twowheel import scenarios

ROOT = Path(__file__).resolve().parents[2]


# --- example scenarios ------------------------------------------------------------------------

def test_the_shipped_scenarios_are_the_repository_s_and_load():
    shipped = scenarios.names()
    in_repository = sorted(p.stem for p in (ROOT / "scenarios").glob("*.toml"))
    assert shipped == in_repository and shipped
    for name in shipped:
        installed = scenarios.path(name)
        assert installed.read_bytes() == (ROOT / "scenarios" / f"{name}.toml").read_bytes()
        assert isinstance(tw.load_scenario(installed), tw.Scenario)


def test_an_unknown_scenario_name_lists_the_known_ones():
    with pytest.raises(ValueError, match=r"'no_such'.*carpet_steps"):
        scenarios.path("no_such")
    with pytest.raises(TypeError, match="name must be a str"):
        scenarios.path(3)


def test_simulate_list_prints_each_shipped_scenario_and_its_file(tmp_path):
    run = subprocess.run([sys.executable, "-m", "twowheel.cli", "simulate", "--list"],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    rows = [line.split("\t") for line in run.stdout.splitlines()]
    assert [name for name, _ in rows] == scenarios.names()
    assert all(Path(path).is_file() for _, path in rows)


def test_simulate_without_a_scenario_says_how_to_list_them(tmp_path):
    run = subprocess.run([sys.executable, "-m", "twowheel.cli", "simulate"],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 2 and "twowheel simulate --list" in run.stderr


# --- optional dependencies --------------------------------------------------------------------

def test_the_stribeck_fit_without_scipy_names_the_extra(monkeypatch):
    data = tw.friction.constant_velocity_test()
    monkeypatch.setitem(sys.modules, "scipy.optimize", None)  # import scipy.optimize fails
    with pytest.raises(ImportError, match=r"twowheel\[stribeck\]"):
        tw.friction.fit_friction(data, stribeck=True)
    tw.friction.fit_friction(data)  # the linear fit needs no scipy


def test_every_import_of_the_package_is_a_declared_dependency():
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    declared = {re.split(r"[<>=!;\[ ]", d, maxsplit=1)[0].lower() for d in project["dependencies"]}
    optional = {re.split(r"[<>=!;\[ ]", d, maxsplit=1)[0].lower()
                for extra in ("stribeck", "mujoco", "tune") for d in project["optional-dependencies"][extra]}
    imported = set()
    for source in (ROOT / "python" / "twowheel").rglob("*.py"):
        for match in re.finditer(r"^\s*(?:from|import) ([a-zA-Z_]\w*)", source.read_text(), re.M):
            imported.add(match.group(1))
    third_party = {name for name in imported if name not in sys.stdlib_module_names} - {"twowheel", "tomli"}
    assert third_party <= declared | optional, f"imported, not declared: {third_party - declared - optional}"
    assert "scipy" in optional and "scipy" not in declared


# --- the sdist and the index's metadata -------------------------------------------------------

@pytest.fixture(scope="module")
def sdist(tmp_path_factory):
    import_or_skip("scikit_build_core")
    import_or_skip("hatch_fancy_pypi_readme")
    out = tmp_path_factory.mktemp("sdist")
    # The backend's own sdist hook, in the repository (as `python -m build --sdist` calls it).
    code = ("import sys; from scikit_build_core.build import build_sdist; "
            "print(build_sdist(sys.argv[1]))")
    run = subprocess.run([sys.executable, "-c", code, str(out)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return out / run.stdout.strip().splitlines()[-1]


def test_the_sdist_has_the_sources_and_not_the_outputs(sdist):
    with tarfile.open(sdist) as archive:
        names = {name.split("/", 1)[1] for name in archive.getnames() if "/" in name}
    for needed in ("LICENSE", "CHANGELOG.md", "pyproject.toml", "CMakeLists.txt", "cmake/twowheelConfig.cmake.in",
                   "scenarios/carpet_steps.toml", "python/twowheel/scenarios/__init__.py"):
        assert needed in names
    outputs = ("twowheel-reproduce/", "twowheel-demo/", "twowheel-out/", "build/", ".venv/", "docs/_build/")
    assert not [n for n in names if n.startswith(outputs) or n.endswith(".gif")]


def test_the_index_readme_has_only_absolute_links(sdist):
    with tarfile.open(sdist) as archive:
        member = next(m for m in archive.getmembers() if m.name.endswith("/PKG-INFO"))
        metadata = archive.extractfile(member).read().decode()
    readme = metadata.split("\n\n", 1)[1]
    links = re.findall(r"\]\(([^)\s]+)\)", readme)
    assert links and all(link.startswith(("https://", "#")) for link in links), \
        [link for link in links if not link.startswith(("https://", "#"))]
    assert "Project-URL: Source, https://" in metadata
    assert sum(line.startswith("Classifier:") for line in metadata.splitlines()) >= 10
    assert "License :: OSI Approved :: BSD License" in metadata


def test_the_license_is_the_declared_one():
    declared = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["license"]
    assert declared == {"text": "BSD-3-Clause"}
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License") and "the twowheel developers" in text


# --- the stub's shapes ------------------------------------------------------------------------

def test_the_stub_writes_shapes_as_numpy_does():
    stub = (Path(tw.__file__).with_name("_core.pyi")).read_text()
    assert not re.search(r'"\[\w+, \w+\]"', stub), "an Eigen-style shape is left in the stub"
    assert re.search(r'def forward_dynamics\(self, q[^\n]*-> typing\.Annotated\[numpy\.typing\.NDArray\[numpy\.float64\], "\(5,\)"\]', stub)
