"""The documentation's code runs: the README's Python blocks in order, as a reader would paste
them into one session, and every docstring example (doctest) of the package."""

import doctest
import importlib
import pkgutil
import re
import shutil
from pathlib import Path

import matplotlib
import numpy as np
import pytest

import twowheel

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"


def readme_python_blocks() -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", README.read_text(encoding="utf-8"), re.S | re.M)


def test_the_readme_has_python_blocks():
    assert len(readme_python_blocks()) >= 5


def test_the_readme_python_blocks_run_in_order(tmp_path, monkeypatch):
    matplotlib.use("Agg")
    # The reader's working directory: the repository's scenarios, and a robot's friction log
    # (the friction block reads "log.csv": velocity, torque).
    shutil.copytree(ROOT / "scenarios", tmp_path / "scenarios")
    data = twowheel.friction.constant_velocity_test()
    np.savetxt(tmp_path / "log.csv", np.column_stack((data.velocity, data.torque)), delimiter=",",
               header="velocity,torque", comments="")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    for number, block in enumerate(readme_python_blocks(), start=1):
        try:
            exec(compile(block, f"README.md python block {number}", "exec"), namespace)
        except Exception as error:  # noqa: BLE001 (re-raised with the block's number)
            raise AssertionError(f"README.md's python block {number} raised {error!r}") from error
    # A few of the values the blocks claim, so the run is not only "no exception".
    assert namespace["ddq"].shape == (5,)
    assert namespace["M"].shape == (5, 5)
    assert namespace["result"].outcome in {"completed", "fell", "left_floor"}
    assert len(namespace["table"]) == 200


def package_modules():
    names = ["twowheel"]
    for info in pkgutil.walk_packages(twowheel.__path__, "twowheel."):
        if not info.name.endswith("_core"):
            names.append(info.name)
    return names


def docstring_examples():
    finder = doctest.DocTestFinder()
    found = []
    for name in package_modules():
        module = importlib.import_module(name)
        for test in finder.find(module, name):
            if test.examples and test.name.startswith(name):
                found.append(test)
    return found


EXAMPLES = docstring_examples()


def test_the_package_has_docstring_examples():
    assert len(EXAMPLES) >= 3


@pytest.mark.parametrize("example", EXAMPLES, ids=[t.name for t in EXAMPLES])
def test_docstring_example(example, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(example, clear_globs=True)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{example.name}: {result.failed} of {result.attempted} examples failed"
