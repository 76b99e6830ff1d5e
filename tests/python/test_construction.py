"""Pickle and construction never crash (issue 17, item 5): pickle protocols 0 and 1 raise
TypeError naming the protocol, and an object made by ``__new__`` without ``__init__`` raises
TypeError on use. The classes are tried in subprocesses (several to one, see ``run_each``), so
a crash fails its class's test instead of killing pytest."""

from __future__ import annotations

import pickle
import subprocess
import sys
import textwrap

import pytest

import twowheel as tw
from twowheel import _core

# Every class the compiled module binds (the exception type aside).
CLASSES = sorted(
    name for name, value in vars(_core).items()
    if isinstance(value, type) and not issubclass(value, BaseException) and not name.startswith("_")
)

# One way to build each class, for the pickling cases.
INSTANCES = {
    "RobotModel": "tw.RobotModel(tw.RobotParams())",
    "FloorProfile": "tw.FloorProfile([{'kind': 'step', 'start': 1.0, 'height': 0.01}])",
    "FreeFloor": "tw.FreeFloor()",
    "ConstantWheelForce": "tw.ConstantWheelForce(1.0, 0.0)",
    "SpringDamperContact": "tw.SpringDamperContact.paper_injection()",
    "PaperController": "tw.PaperController()",
    **{cls.__name__: f"tw.{cls.__name__}()" for cls in (
        tw.RobotParams, tw.JointFriction, tw.ActuatorParams, tw.BalanceGains, tw.WheelGains,
        tw.ComplianceParams, tw.ArmCogGains, tw.MotionProfile, tw.MotionGains,
        tw.PaperControllerConfig, tw.PlantParams, tw.SensorNoise, tw.SensorFault, tw.SimulationOptions)},
}


def run(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120)


# A child runs `case(name)` for each name on its command line, in that order, and prints
# "start NAME" before and "done NAME: ANSWER" (what case returned) or "fail NAME: ERROR" after
# it; each case collects its garbage before it is done, so that a crash in a destructor is its
# own case's. The names after a crash run in a new child: a crash fails only its own case.
_CHILD = """
import gc, sys
{case}
for name in sys.argv[1:]:
    print("start", name, flush=True)
    try:
        answer = case(name)
        gc.collect()
    except BaseException as error:  # the parent reports it
        print(f"fail {{name}}: {{type(error).__name__}}: {{error}}"[:2000].replace("\\n", " "), flush=True)
    else:
        print(f"done {{name}}: {{answer}}", flush=True)
"""


def run_each(names: list[str], case: str) -> dict[str, tuple[str, str]]:
    """(status, text) per name: ("done", case's answer), ("fail", the exception) or
    ("crashed", the exit status and stderr). `case` defines ``case(name) -> str``."""
    script = _CHILD.format(case=textwrap.dedent(case))
    outcomes: dict[str, tuple[str, str]] = {}
    pending = list(names)
    while pending:
        child = subprocess.run([sys.executable, "-c", script, *pending], capture_output=True, text=True, timeout=600)
        started = None
        for line in child.stdout.splitlines():
            status, _, rest = line.partition(" ")
            if status == "start":
                started = rest
            elif status in ("done", "fail"):
                name, _, text = rest.partition(": ")
                outcomes[name] = (status, text)
                started = None
        if started is not None or child.returncode != 0:
            # Died in a case (or between them, at import: then every pending name fails).
            for name in [started] if started is not None else pending:
                outcomes.setdefault(name, ("crashed", f"exit {child.returncode}: {child.stderr[-2000:]}"))
        pending = [name for name in pending if name not in outcomes]
    return outcomes


def test_every_bound_class_is_covered():
    assert len(CLASSES) >= 30 and "FloorProfile" in CLASSES and "RobotModel" in CLASSES


def test_a_crash_fails_only_its_own_case():
    # The batching itself: a case that kills its interpreter is reported as crashed, the
    # names after it still run (in a new child), and a raised error is that case's failure.
    outcomes = run_each(["a", "crash", "b", "raise", "c"], """
        import os
        def case(name):
            if name == "crash":
                os.abort()
            if name == "raise":
                raise ValueError("bad " + name)
            return "ran " + name
    """)
    assert outcomes["a"] == ("done", "ran a") and outcomes["b"] == ("done", "ran b") and outcomes["c"] == ("done", "ran c")
    assert outcomes["crash"][0] == "crashed" and outcomes["crash"][1].startswith("exit -6")
    assert outcomes["raise"] == ("fail", "ValueError: bad raise")


@pytest.fixture(scope="module")
def uses_without_init() -> dict[str, tuple[str, str]]:
    return run_each(CLASSES, """
        import copy, pickle
        import twowheel._core as core
        def case(name):
            cls = getattr(core, name)
            try:
                obj = cls.__new__(cls)
            except TypeError:
                return "refused at __new__"
            used = 0
            for attribute in sorted(set(dir(cls)) - {"__class__", "__init__", "__new__", "__setstate__",
                                                     "__init_subclass__", "__subclasshook__", "__doc__",
                                                     "__module__", "__dict__", "__weakref__", "__getattribute__",
                                                     "__setattr__", "__delattr__", "__dir__"}):
                try:
                    getattr(obj, attribute)
                except TypeError as error:
                    assert "without calling its constructor" in str(error), (attribute, error)
                    used += 1
                else:
                    raise AssertionError(f"{attribute} was reachable on an uninitialized {name}")
            for use in (repr, str, lambda o: o == o, pickle.dumps, copy.deepcopy):
                try:
                    use(obj)
                except (TypeError, RuntimeError):
                    used += 1
            del obj
            return f"ok {used}"
    """)


@pytest.mark.parametrize("name", CLASSES)
def test_an_object_made_without_init_raises_type_error_on_use(name, uses_without_init):
    status, text = uses_without_init[name]
    assert status == "done", f"{name}: {status}: {text}"
    assert text.startswith(("ok", "refused")), text


def test_the_issues_examples_raise_type_error():
    result = run("""
        import twowheel as tw
        for make, use in [(lambda: tw.FloorProfile.__new__(tw.FloorProfile), lambda o: o.height([0.0])),
                          (lambda: tw.RobotModel.__new__(tw.RobotModel), lambda o: o.mass_matrix([0.0] * 5))]:
            obj = make()
            try:
                use(obj)
            except TypeError as error:
                print(type(obj).__name__, error)
            else:
                raise AssertionError("no error")
    """)
    assert result.returncode == 0, result.stderr[-2000:]
    assert "FloorProfile was made without calling its constructor" in result.stdout
    assert "RobotModel was made without calling its constructor" in result.stdout


@pytest.fixture(scope="module")
def low_protocols() -> dict[str, tuple[str, str]]:
    builders = "\n".join(f"    {name!r}: lambda: {code}," for name, code in sorted(INSTANCES.items()))
    return run_each(sorted(INSTANCES), f"""
import pickle
import twowheel as tw
BUILD = {{
{builders}
}}
def case(name):
    obj = BUILD[name]()
    answer = []
    for protocol in (0, 1):
        try:
            pickle.dumps(obj, protocol=protocol)
        except TypeError as error:
            assert f"protocol {{protocol}}" in str(error), error
            answer.append(f"refused {{protocol}}")
        else:
            raise AssertionError(f"protocol {{protocol}} pickled")
    try:
        again = pickle.loads(pickle.dumps(obj, protocol=2))
        answer.append(f"protocol 2 {{type(again).__name__}}")
    except TypeError as error:
        answer.append(f"not picklable {{error}}")
    return "; ".join(answer)
""")


@pytest.mark.parametrize("name", sorted(INSTANCES))
def test_pickle_protocols_0_and_1_raise_type_error_naming_the_protocol(name, low_protocols):
    status, text = low_protocols[name]
    assert status == "done", f"{name}: {status}: {text}"
    assert "refused 0" in text and "refused 1" in text, text


def test_pickle_protocol_2_and_up_still_round_trip():
    for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
        for obj in (tw.RobotParams(body_mass=12.0), tw.FloorProfile([{"kind": "step", "start": 1.0, "height": 0.01}])):
            assert pickle.loads(pickle.dumps(obj, protocol=protocol)) == obj
