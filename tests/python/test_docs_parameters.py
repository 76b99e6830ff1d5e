"""Every parameter of a public Python function or method is documented in its docstring.

The pure-Python modules are checked here. A parameter is documented when numpydoc's own parser
finds it in the "Parameters" section (or, for a dataclass, "Attributes"), or when the docstring's
prose names it as ``name`` with its meaning (the house's style for one-line helpers). The
compiled module's arguments are checked against its docstrings in test_stub.py. A new public
function with an undocumented parameter fails this test, naming the function and the parameter.
"""

import importlib
import inspect
import re

import pytest

from conftest import import_or_skip

docscrape = import_or_skip("numpydoc.docscrape")

MODULES = [
    "twowheel.animation",
    "twowheel.crossing_study",
    "twowheel.demo",
    "twowheel.experiment",
    "twowheel.friction.data",
    "twowheel.friction.fit",
    "twowheel.friction.test_stand",
    "twowheel.reproduce",
    "twowheel.result",
    "twowheel.scenario_file",
    "twowheel.scenarios",
    "twowheel.simulation",
    "twowheel.sweep",
    "twowheel.tuning",
]


def public_callables():
    """(qualified name, callable) of each public function, class and public method defined in
    MODULES (a name a module imports from elsewhere is checked where it is defined)."""
    found = []
    for module_name in MODULES:
        module = importlib.import_module(module_name)
        for name, value in vars(module).items():
            if name.startswith("_") or getattr(value, "__module__", None) != module_name:
                continue
            if inspect.isfunction(value):
                found.append((f"{module_name}.{name}", value))
            elif inspect.isclass(value):
                found.append((f"{module_name}.{name}", value))
                for attr, member in vars(value).items():
                    if attr.startswith("_") or not inspect.isfunction(member):
                        continue
                    found.append((f"{module_name}.{name}.{attr}", member))
    return found


CALLABLES = public_callables()


def documented_parameters(obj) -> set[str]:
    doc = docscrape.ClassDoc(obj, config={"show_class_members": False}) if inspect.isclass(obj) \
        else docscrape.FunctionDoc(obj)
    names = set()
    sections = ["Parameters", "Other Parameters"] + (["Attributes"] if inspect.isclass(obj) else [])
    for section in sections:
        for parameter in doc[section]:
            # "a, b : float" documents both; "*args" and "**kwargs" as written.
            for part in parameter.name.split(","):
                names.add(part.strip().lstrip("*"))
    names.update(re.findall(r"``(\w+)``", inspect.getdoc(obj) or ""))
    return names


def signature_parameters(obj) -> list[str]:
    target = obj.__init__ if inspect.isclass(obj) else obj
    try:
        signature = inspect.signature(target)
    except (TypeError, ValueError):
        return []
    names = []
    for parameter in signature.parameters.values():
        if parameter.name in {"self", "cls"}:
            continue
        names.append(parameter.name)
    return names


def test_the_check_finds_the_public_api():
    names = {name for name, _ in CALLABLES}
    # A few the README uses: if these went missing the check would pass by checking nothing.
    for expected in ("twowheel.simulation.simulate", "twowheel.sweep.run_sweep",
                     "twowheel.reproduce.reproduce", "twowheel.friction.fit.fit_friction",
                     "twowheel.result.SimulationResult.plot"):
        assert expected in names
    assert len(CALLABLES) > 60


def test_a_missing_parameter_is_found():
    def documented_one_of_two(a, b):
        """Adds.

        Parameters
        ----------
        a : float
            The first.
        """

    missing = set(signature_parameters(documented_one_of_two)) - documented_parameters(documented_one_of_two)
    assert missing == {"b"}

    def prose_only(a, b):
        """Adds ``a`` (m) to b."""

    assert set(signature_parameters(prose_only)) - documented_parameters(prose_only) == {"b"}


# Exceptions take the message as BaseException's *args; a class without an __init__ of its own
# has no parameters of its own.
CHECKED = [(name, obj) for name, obj in CALLABLES
           if not (inspect.isclass(obj) and (issubclass(obj, BaseException) or obj.__init__ is object.__init__))]


@pytest.mark.parametrize("name, obj", CHECKED, ids=[name for name, _ in CHECKED])
def test_every_parameter_is_documented(name, obj):
    parameters = signature_parameters(obj)
    documented = documented_parameters(obj)
    missing = [p for p in parameters if p not in documented]
    assert not missing, f"{name}: parameters without an entry in the docstring's Parameters: {missing}"
