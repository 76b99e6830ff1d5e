"""Pickle and construction never crash (issue 17, item 5): pickle protocols 0 and 1 raise
TypeError naming the protocol, and an object made by ``__new__`` without ``__init__`` raises
TypeError on use. Each class is tried in a subprocess, so a crash fails its test instead of
killing pytest."""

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


def test_every_bound_class_is_covered():
    assert len(CLASSES) >= 30 and "FloorProfile" in CLASSES and "RobotModel" in CLASSES


@pytest.mark.parametrize("name", CLASSES)
def test_an_object_made_without_init_raises_type_error_on_use(name):
    result = run(f"""
        import twowheel._core as core
        cls = core.{name}
        try:
            obj = cls.__new__(cls)
        except TypeError:
            print("refused at __new__")
            raise SystemExit(0)
        used = 0
        for attribute in sorted(set(dir(cls)) - {{"__class__", "__init__", "__new__", "__setstate__",
                                                  "__init_subclass__", "__subclasshook__", "__doc__",
                                                  "__module__", "__dict__", "__weakref__", "__getattribute__",
                                                  "__setattr__", "__delattr__", "__dir__"}}):
            try:
                getattr(obj, attribute)
            except TypeError as error:
                assert "without calling its constructor" in str(error), (attribute, error)
                used += 1
            else:
                raise AssertionError(f"{{attribute}} was reachable on an uninitialized {name}")
        for use in (repr, str, lambda o: o == o, __import__("pickle").dumps, __import__("copy").deepcopy):
            try:
                use(obj)
            except (TypeError, RuntimeError):
                used += 1
        print("ok", used)
    """)
    assert result.returncode == 0, f"exit {result.returncode}: {result.stderr[-2000:]}"
    assert result.stdout.startswith(("ok", "refused")), result.stdout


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


@pytest.mark.parametrize("name", sorted(INSTANCES))
def test_pickle_protocols_0_and_1_raise_type_error_naming_the_protocol(name):
    result = run(f"""
        import pickle
        import twowheel as tw
        obj = {INSTANCES[name]}
        for protocol in (0, 1):
            try:
                pickle.dumps(obj, protocol=protocol)
            except TypeError as error:
                assert f"protocol {{protocol}}" in str(error), error
                print("refused", protocol)
            else:
                raise AssertionError(f"protocol {{protocol}} pickled")
        try:
            again = pickle.loads(pickle.dumps(obj, protocol=2))
            print("protocol 2", type(again).__name__)
        except TypeError as error:
            print("not picklable", error)
    """)
    assert result.returncode == 0, f"exit {result.returncode}: {result.stderr[-2000:]}"
    assert "refused 0" in result.stdout and "refused 1" in result.stdout


def test_pickle_protocol_2_and_up_still_round_trip():
    for protocol in range(2, pickle.HIGHEST_PROTOCOL + 1):
        for obj in (tw.RobotParams(body_mass=12.0), tw.FloorProfile([{"kind": "step", "start": 1.0, "height": 0.01}])):
            assert pickle.loads(pickle.dumps(obj, protocol=protocol)) == obj
