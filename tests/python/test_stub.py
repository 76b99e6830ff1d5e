"""The committed type stub matches the compiled module, and every argument is documented."""

import ast
import inspect
import re
import subprocess
import sys
from pathlib import Path

import pytest

import twowheel
from conftest import import_or_skip
from twowheel import _core

STUB = Path(twowheel.__file__).with_name("_core.pyi")


def signatures(source: str) -> set[tuple[str, ...]]:
    """(scope, name, *parameter names) of every def in a stub."""
    found = set()

    def visit(node, scope):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.ClassDef):
                found.add((scope, child.name))
                visit(child, child.name)
            elif isinstance(child, ast.FunctionDef):
                args = child.args
                names = [a.arg for a in (*args.posonlyargs, *args.args, *args.kwonlyargs)]
                found.add((scope, child.name, *names))

    visit(ast.parse(source), "")
    return found


def test_the_stub_is_installed_and_covers_every_public_name():
    assert STUB.is_file(), "python/twowheel/_core.pyi is missing from the installed package"
    stub = signatures(STUB.read_text(encoding="utf-8"))
    top_level = {entry[1] for entry in stub if entry[0] == ""}
    public = {name for name in dir(_core) if not name.startswith("_")}
    assert public <= top_level, f"not in the stub: {public - top_level}"


def test_the_stub_matches_a_freshly_generated_one():
    import_or_skip("pybind11_stubgen")
    out = Path(__import__("tempfile").mkdtemp())
    subprocess.run(
        [sys.executable, "-m", "pybind11_stubgen", "twowheel._core", "-o", str(out)],
        check=True,
        capture_output=True,
    )
    fresh = signatures((out / "twowheel" / "_core.pyi").read_text(encoding="utf-8"))
    committed = signatures(STUB.read_text(encoding="utf-8"))
    assert fresh == committed, (
        "python/twowheel/_core.pyi is stale; run scripts/update_stubs.sh. "
        f"Missing: {sorted(fresh - committed)}; extra: {sorted(committed - fresh)}"
    )


def documented_callables():
    for name in dir(_core):
        obj = getattr(_core, name)
        if name.startswith("_"):
            continue
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if not attr.startswith("_") and callable(member) and not isinstance(member, property):
                    yield f"{name}.{attr}", getattr(obj, attr)
        elif callable(obj):
            yield name, obj


@pytest.mark.parametrize(("name", "function"), list(documented_callables()))
def test_every_argument_is_documented(name, function):
    doc = function.__doc__ or ""
    header = doc.splitlines()[0] if doc else ""
    parameters = re.findall(r"[(,]\s*\*?(\w+):", header)
    undocumented = [p for p in parameters if p not in ("self", "kwargs") and not re.search(rf"^{p}\b", doc, re.M)]
    assert not undocumented, f"{name}: undocumented parameters {undocumented}"
    assert len(doc.splitlines()) > 1, f"{name} has no docstring"
