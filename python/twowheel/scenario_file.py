"""Reading scenarios from TOML files.

Every table and key mirrors a field of the objects :func:`twowheel.paper_scenario` builds; a
file only lists what differs from the paper's scenario::

    name = "slow approach"

    [robot]                       # RobotParams
    body_mass = 12.0

    [actuators.wheel]             # wheel, arm1, arm2, arm3: ActuatorParams
    current_limit = 25.0
    friction = { coulomb = 0.96, viscous = 13.6 }   # or coulomb_pos, viscous_neg, ...

    [controller]                  # PaperControllerConfig
    dob_gain = 30.0
    [controller.balance]          # kpd/kvd, natural_frequency/damping_ratio, or
    preset = "default"            #   preset = "default" | "paper_printed" | "paper_response"
    [controller.compliance]       # preset = "paper_simulation" | "paper_experiment" | "off",
    preset = "off"                #   natural_frequency/damping_ratio/compliance, or the fields
    [controller.motion]           # MotionProfile
    speed = 0.1

    [environment]                 # type = "free" | "paper_injection" | "spring_damper"
    type = "spring_damper"        #        | "constant_force", with that type's parameters
    stiffness = 6000.0

    [[floor]]                     # FloorProfile features, left to right: kind = "step"
    kind = "step"                 #   (start, height), "ramp" (start, length, rise), "bump"
    start = 1.0                   #   (start, width, height), "roughness" (start, length,
    height = 0.02                 #   amplitude, cell, seed); m

    [simulation]                  # SimulationOptions: duration, plant_step, fall_angle,
    duration = 8.0                #   initial_q, initial_dq
    [noise]                       # SensorNoise: angle_std, rate_std, seed
    seed = 1

    [[sensor_fault]]              # SensorFault, one table each: coordinate (0..4), start_time,
    coordinate = 1                #   end_time (s; inf by default), mode = "freeze" | "nan"
    start_time = 3.0
    end_time = 3.2
    mode = "freeze"

Errors name the file, the line (where it can be found) and the key.
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path
from typing import Any

from . import _core
from .simulation import Scenario, paper_scenario

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

MOTORS = ("wheel", "arm1", "arm2", "arm3")


class ScenarioFileError(ValueError):
    """A scenario file that cannot be read; the message names the file, line and key."""


class _Reader:
    def __init__(self, path: Path, text: str):
        self.path = path
        self.lines = text.splitlines()

    def line_of(self, dotted: str) -> int | None:
        """Best-effort line number of ``a.b.key`` (its table header, then the key)."""
        *tables, key = dotted.split(".")
        start = 0
        if tables:
            header = re.compile(r"^\s*\[+\s*" + r"\s*\.\s*".join(map(re.escape, tables)) + r"\s*\]+")
            for i, line in enumerate(self.lines):
                if header.match(line):
                    start = i
                    break
        pattern = re.compile(r"^\s*" + re.escape(key) + r"\s*=")
        for i in range(start, len(self.lines)):
            if pattern.match(self.lines[i]):
                return i + 1
        for i, line in enumerate(self.lines):  # inline tables and dotted keys
            if re.search(r"\b" + re.escape(key) + r"\s*=", line):
                return i + 1
        return None

    def error(self, dotted: str, message: str) -> ScenarioFileError:
        line = self.line_of(dotted)
        where = f"{self.path}, line {line}" if line else str(self.path)
        return ScenarioFileError(f"{where}: {dotted}: {message}")

    def table(self, value: Any, dotted: str) -> dict:
        if not isinstance(value, dict):
            raise self.error(dotted, f"must be a table, got {type(value).__name__}")
        return value

    def assign(self, target: Any, values: dict, prefix: str, skip: tuple[str, ...] = ()) -> None:
        """Set each key on ``target`` (a bound struct), naming the key on any failure."""
        for key, value in values.items():
            dotted = f"{prefix}.{key}" if prefix else key
            if key in skip:
                continue
            if key.startswith("_") or not isinstance(getattr(type(target), key, None), property):
                raise self.error(dotted, "unknown key")  # methods (e.g. damping_ratio()) too
            if isinstance(value, dict):
                raise self.error(dotted, "must be a value, not a table")
            if isinstance(value, bool) and not isinstance(getattr(target, key), bool):
                # TOML's true/false would otherwise pass as 1.0/0.0 into a number field.
                raise self.error(dotted, f"must be a number, got the boolean {str(value).lower()}")
            try:
                setattr(target, key, value)
            except AttributeError:
                raise self.error(dotted, "is read-only here (derived from other fields)") from None
            except (TypeError, ValueError) as error:
                raise self.error(dotted, str(error)) from None


def _friction(reader: _Reader, value: Any, dotted: str) -> _core.JointFriction:
    values = dict(reader.table(value, dotted))
    if "coulomb" in values or "viscous" in values:
        for key in ("coulomb", "viscous"):
            for side in ("_pos", "_neg"):
                if key + side in values:
                    raise reader.error(f"{dotted}.{key}{side}", f"give either {key} or {key}_pos/{key}_neg")
        values.setdefault("coulomb", 0.0)
        values.setdefault("viscous", 0.0)
        values["coulomb_pos"] = values["coulomb_neg"] = values.pop("coulomb")
        values["viscous_pos"] = values["viscous_neg"] = values.pop("viscous")
    known = ("coulomb_pos", "coulomb_neg", "viscous_pos", "viscous_neg", "velocity_band")
    for key in values:
        if key not in known:
            raise reader.error(f"{dotted}.{key}", "unknown key")
    try:
        return _core.JointFriction(**values)
    except (TypeError, ValueError) as error:
        raise reader.error(dotted, str(error)) from None


def _preset(reader: _Reader, values: dict, dotted: str, factories: dict, build_from: dict):
    """A struct from `preset = name`, or from a named alternative parameterization, or None."""
    values = dict(values)
    if "preset" in values:
        name = values.pop("preset")
        if not isinstance(name, str) or name not in factories:
            raise reader.error(f"{dotted}.preset", f"must be one of {sorted(factories)}, got {name!r}")
        return factories[name](), values
    for keys, factory in build_from.items():
        if any(k in values for k in keys):
            missing = [k for k in keys if k not in values]
            if missing:
                raise reader.error(f"{dotted}.{missing[0]}", f"missing (needed with {', '.join(keys)})")
            args = [values.pop(k) for k in keys]
            try:
                return factory(*args), values
            except (TypeError, ValueError) as error:
                raise reader.error(dotted, str(error)) from None
    return None, values


def load_scenario(path: str | Path) -> Scenario:
    """Read a TOML scenario; unspecified values are the paper's (:func:`paper_scenario`).

    Raises
    ------
    ScenarioFileError
        (a ValueError) for a missing or malformed file, an unknown key or an invalid value,
        naming the file, the line and the key.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise ScenarioFileError(f"{path}: cannot read the scenario file: {error.strerror or error}") from None
    except UnicodeDecodeError as error:
        line = path.read_bytes()[: error.start].count(b"\n") + 1
        raise ScenarioFileError(f"{path}, line {line}: not UTF-8 text: {error.reason} at byte {error.start}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ScenarioFileError(f"{path}: not valid TOML: {error}") from None
    reader = _Reader(path, text)
    scenario = paper_scenario()
    scenario.name = path.stem
    known = {"name", "robot", "actuators", "controller", "environment", "floor", "simulation", "noise", "sensor_fault"}
    for key in data:
        if key not in known:
            raise reader.error(key, f"unknown key (expected one of {sorted(known)})")

    if "name" in data:
        if not isinstance(data["name"], str):
            raise reader.error("name", "must be a string")
        scenario.name = data["name"]

    plant = scenario.plant
    robot = plant.robot
    if "robot" in data:
        reader.assign(robot, reader.table(data["robot"], "robot"), "robot")
    plant.robot = robot
    if "actuators" in data:
        actuators = list(plant.actuators)
        for motor, values in reader.table(data["actuators"], "actuators").items():
            dotted = f"actuators.{motor}"
            if motor not in MOTORS:
                raise reader.error(dotted, f"unknown motor (expected one of {list(MOTORS)})")
            values = dict(reader.table(values, dotted))
            current = actuators[MOTORS.index(motor)]
            friction = (
                _friction(reader, values.pop("friction"), f"{dotted}.friction") if "friction" in values else current.friction
            )
            args = {"torque_constant": current.torque_constant, "current_limit": current.current_limit}
            for key, value in values.items():
                if key not in args:
                    raise reader.error(f"{dotted}.{key}", "unknown key")
                if isinstance(value, bool) or not isinstance(value, (int, float)):
                    raise reader.error(f"{dotted}.{key}", f"must be a number, got {type(value).__name__} {value!r}")
                args[key] = value
            try:
                actuators[MOTORS.index(motor)] = _core.ActuatorParams(friction=friction, **args)
            except (TypeError, ValueError) as error:
                field = re.match(r"actuator\.(\w+)", str(error))
                raise reader.error(f"{dotted}.{field.group(1)}" if field else dotted, str(error)) from None
        plant.actuators = actuators

    config = scenario.controller
    config.model = plant.robot
    if "controller" in data:
        values = dict(reader.table(data["controller"], "controller"))
        nested = {}
        for key in ("model", "balance", "wheel", "compliance", "arm", "motion", "motion_gains", "rtob_friction"):
            if key in values:
                nested[key] = reader.table(values.pop(key), f"controller.{key}")
        reader.assign(config, values, "controller")
        if "model" in nested:
            model = config.model
            reader.assign(model, nested["model"], "controller.model")
            config.model = model
        if "balance" in nested:
            gains, rest = _preset(
                reader,
                nested["balance"],
                "controller.balance",
                {
                    "default": _core.BalanceGains.default_design,
                    "paper_printed": _core.BalanceGains.paper_printed,
                    "paper_response": _core.BalanceGains.paper_response,
                },
                {("natural_frequency", "damping_ratio"): lambda w, z: _core.BalanceGains.from_response(
                    w, z, config.model.wheel_radius, config.model.body_length, config.model.gravity)},
            )
            gains = gains or config.balance
            reader.assign(gains, rest, "controller.balance")
            config.balance = gains
        if "compliance" in nested:
            compliance, rest = _preset(
                reader,
                nested["compliance"],
                "controller.compliance",
                {
                    "paper_simulation": _core.ComplianceParams.paper_simulation,
                    "paper_experiment": _core.ComplianceParams.paper_experiment,
                    "off": _core.ComplianceParams.off,
                },
                {("natural_frequency", "damping_ratio", "compliance"): _core.ComplianceParams.from_response},
            )
            compliance = compliance or config.compliance
            reader.assign(compliance, rest, "controller.compliance")
            config.compliance = compliance
        for key in ("wheel", "arm", "motion", "motion_gains"):
            if key in nested:
                target = getattr(config, key)
                reader.assign(target, nested[key], f"controller.{key}")
                setattr(config, key, target)
        if "rtob_friction" in nested:
            config.rtob_friction = _friction(reader, nested["rtob_friction"], "controller.rtob_friction")

    if "environment" in data:
        scenario.environment = _environment(reader, reader.table(data["environment"], "environment"), robot)

    if "floor" in data:
        scenario.floor = _floor(reader, data["floor"])

    options = scenario.options
    if "simulation" in data:
        reader.assign(options, reader.table(data["simulation"], "simulation"), "simulation")
    if "noise" in data:
        noise = options.noise
        reader.assign(noise, reader.table(data["noise"], "noise"), "noise")
        options.noise = noise
    if "sensor_fault" in data:
        options.sensor_faults = _sensor_faults(reader, data["sensor_fault"])

    _validated(reader, "controller", config.validate)
    _validated(reader, "simulation", lambda: options.validate(config.sample_time))
    # The wheel on the floor: what simulate() would otherwise reject only when it starts.
    try:
        _core.CentrePath(scenario.floor, scenario.plant.robot.wheel_radius)
    except ValueError as error:
        key = "robot.wheel_radius" if str(error).startswith("wheel_radius") else "floor"
        raise reader.error(key, str(error)) from None
    return scenario


def _validated(reader: _Reader, prefix: str, check) -> None:
    """Run a C++ validate(); its message starts with the field's name, which gives the key."""
    try:
        check()
    except ValueError as error:
        field = re.match(r"[A-Za-z_][\w.]*", str(error))
        name = field.group(0) if field else None
        dotted = f"{prefix}.{name}" if name else prefix
        raise reader.error(dotted, str(error)) from None


def _environment(reader: _Reader, values: dict, robot) -> _core.Environment:
    values = dict(values)
    kind = values.pop("type", "paper_injection")
    if not isinstance(kind, str):
        raise reader.error("environment.type", f"must be a string, got {type(kind).__name__} {kind!r}")
    builders = {
        "free": ((), lambda: _core.FreeFloor()),
        "paper_injection": ((), lambda: _core.SpringDamperContact.paper_injection()),
        "spring_damper": (
            ("stiffness", "damping", "start_time", "end_time", "surface"),
            lambda stiffness=6000.0, damping=600.0, start_time=4.5, end_time=5.0, surface=math.nan: _core.SpringDamperContact(
                stiffness, damping, start_time=start_time, end_time=end_time, surface=surface
            ),
        ),
        "constant_force": (
            ("force", "start_time", "end_time"),
            lambda force=0.0, start_time=0.0, end_time=math.inf: _core.ConstantWheelForce(force, start_time, end_time),
        ),
    }
    if kind not in builders:
        raise reader.error("environment.type", f"must be one of {sorted(builders)}, got {kind!r}")
    allowed, build = builders[kind]
    for key in values:
        if key not in allowed:
            raise reader.error(f"environment.{key}", f"unknown key for type {kind!r}")
    try:
        return build(**values)
    except (TypeError, ValueError) as error:
        raise reader.error("environment", str(error)) from None


def _floor(reader: _Reader, value: Any) -> _core.FloorProfile:
    if not isinstance(value, list):
        raise reader.error("floor", "must be an array of tables ([[floor]]), one per feature")
    floor = _core.FloorProfile()
    for index, feature in enumerate(value):
        if not isinstance(feature, dict):
            line = reader.line_of("floor")
            where = f"{reader.path}, line {line}" if line else str(reader.path)
            raise ScenarioFileError(f"{where}: floor[{index}]: must be a table, got {type(feature).__name__}")
        try:
            floor = _core.FloorProfile(list(floor.features) + [dict(feature)])
        except (TypeError, ValueError) as error:
            message = error.args[0] if error.args else str(error)
            named = re.search(r"key '(\w+)'|missing '(\w+)'|^(\w+) (?:height|length|start)", message)
            key = next((g for g in named.groups() if g), None) if named else None
            line = _line_in_array_table(reader, "floor", index, key)
            where = f"{reader.path}, line {line}" if line else str(reader.path)
            raise ScenarioFileError(f"{where}: floor[{index}]{'.' + key if key else ''}: {message}") from None
    return floor


def _sensor_faults(reader: _Reader, value: Any) -> list:
    if not isinstance(value, list):
        raise reader.error("sensor_fault", f"must be an array of tables ([[sensor_fault]]), got {type(value).__name__}")
    faults = []
    for index, table in enumerate(value):
        dotted = f"sensor_fault[{index}]"

        def error(key: str | None, message: str) -> ScenarioFileError:
            line = _line_in_array_table(reader, "sensor_fault", index, key)
            where = f"{reader.path}, line {line}" if line else str(reader.path)
            return ScenarioFileError(f"{where}: {dotted}{'.' + key if key else ''}: {message}")

        if not isinstance(table, dict):
            raise error(None, f"must be a table, got {type(table).__name__}")
        fault = _core.SensorFault()
        for key, item in table.items():
            if key.startswith("_") or not hasattr(type(fault), key) or key in ("validate", "to_dict"):
                raise error(key, "unknown key (expected coordinate, start_time, end_time, mode)")
            try:
                setattr(fault, key, item)
            except (TypeError, ValueError) as failure:
                raise error(key, str(failure).splitlines()[0] + f" (got {item!r})") from None
        try:
            fault.validate()
        except ValueError as failure:
            field = re.match(r"[A-Za-z_]\w*", str(failure))
            raise error(field.group(0) if field else None, str(failure)) from None
        faults.append(fault)
    return faults


def _line_in_array_table(reader: _Reader, table: str, index: int, key: str | None) -> int | None:
    """The line of ``key`` in the index-th ``[[table]]`` (or of its header)."""
    header = re.compile(r"^\s*\[\[\s*" + re.escape(table) + r"\s*\]\]")
    starts = [i for i, line in enumerate(reader.lines) if header.match(line)]
    if index >= len(starts):
        return None
    end = starts[index + 1] if index + 1 < len(starts) else len(reader.lines)
    if key:
        pattern = re.compile(r"^\s*" + re.escape(key) + r"\s*=")
        for i in range(starts[index], end):
            if pattern.match(reader.lines[i]):
                return i + 1
    return starts[index] + 1
