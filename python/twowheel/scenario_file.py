"""Reading scenarios from TOML files.

Every table and key mirrors a field of the objects :func:`twowheel.paper_scenario` builds; a
file only lists what differs from the paper's scenario::

    name = "slow approach"

    [robot]                       # RobotParams
    body_mass = 12.0

    [actuators.wheel]             # wheel, arm1, arm2, arm3: ActuatorParams
    current_limit = 25.0
    friction = { coulomb = 0.96, viscous = 13.6 }   # or coulomb_pos, viscous_neg, ...

    [controller]                  # PaperControllerConfig; preset = "default" | "robot_design"
    dob_gain = 30.0               #   | "robot_design_without_integral" | "cart_model_design"
                                  #   | "paper_printed" first sets the whole
                                  #   controller (docs/controller.md), the keys then change it
    [controller.balance]          # kpd/kvd, natural_frequency/damping_ratio, or preset =
    preset = "default"            #   "default" | "cart_model" | "paper_printed" | "paper_response"
    [controller.compliance]       # preset = "paper_simulation" | "paper_experiment" | "off",
    preset = "off"                #   natural_frequency/damping_ratio/compliance, or the fields
    [controller.motion]           # MotionProfile
    speed = 0.1

    [environment]                 # type = "free" | "paper_injection" | "reference_spring_damper"
    type = "spring_damper"        #   | "paper_injection_wall" | "spring_damper" | "constant_force",
    stiffness = 6000.0            #   with that type's parameters

    [[floor]]                     # FloorProfile features, left to right: kind = "step"
    kind = "step"                 #   (start, height), "ramp" (start, length, rise), "bump"
    start = 1.0                   #   (start, width, height), "roughness" (start, length,
    height = 0.02                 #   amplitude, cell, seed); m. Any kind may add the surface's
    stiffness = 3.0e6             #   stiffness (N/m² per metre of contact length) and damping
    damping = 1.0                 #   (s/m) for the compliant contact (both or neither); a step
    edge_radius = 0.002           #   an edge_radius (m)

    [contact]                     # ContactParams: compliant = true/false for the compliant
    compliant = true              #   contact/rigid rolling on every floor (left out: compliant
    friction_coefficient = 0.8    #   on a floor with features, rigid on the level floor);
                                  #   friction_coefficient, tyre_stiffness, tyre_damping,
                                  #   floor_stiffness, floor_damping, slip_velocity,
                                  #   air_time_limit

    [simulation]                  # SimulationOptions: duration, plant_step, fall_angle,
    duration = 8.0                #   initial_q, initial_dq
    [sensors]                     # SensorModel: encoder_counts, rates_from_counts, rate_cutoff,
    preset = "realistic"          #   angle_bias, rate_bias, delay; preset = "realistic" also
                                  #   sets [noise] to SensorNoise.realistic() (ideal: "ideal")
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
from collections.abc import Callable
from pathlib import Path
from typing import Any

from . import _core
from ._files import unreadable_reason
from .simulation import Scenario, paper_scenario

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

MOTORS = ("wheel", "arm1", "arm2", "arm3")


class ScenarioFileError(ValueError):
    """A scenario file that cannot be read; the message names the file, line and key."""


# The largest scenario file read, bytes: a scenario is a page of TOML; a floor of 1e5 features
# written out is about 10 MB.
MAX_FILE_BYTES = 64 << 20

#: The classes of the [[floor]] tables by their ``kind``: FloorStep, FloorRamp, FloorBump,
#: FloorRoughness, each with its field list.
FLOOR_KINDS = dict(_core.FloorProfile.feature_types)

#: The top-level keys of a scenario file, one loader function each.
SECTIONS = ("name", "robot", "actuators", "controller", "environment", "floor", "contact", "simulation",
            "noise", "sensors", "sensor_fault")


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

    def assign(self, target: Any, values: dict, prefix: str, error=None, exclude: dict | None = None) -> None:
        """Set each key of ``values`` on ``target``, a bound struct, by its field list
        (``_fields``). A nested struct takes a table and is filled in place: its getter returns
        a view of ``target``'s member. ``error(key, message)`` builds the exception (by default
        one naming ``prefix.key`` and its line); ``exclude`` maps fields this table may not set
        to where they belong instead."""
        error = error or (lambda key, message: self.error(f"{prefix}.{key}", message))
        for key, value in values.items():
            if key not in type(target)._fields:
                raise error(key, "unknown key")
            if exclude and key in exclude:
                raise error(key, f"unknown key here ({exclude[key]})")
            current = getattr(target, key)
            if hasattr(type(current), "_fields"):
                if not isinstance(value, dict):
                    raise error(key, f"must be a table, got {type(value).__name__}")
                self.assign(current, value, f"{prefix}.{key}",
                            error=lambda sub, message, key=key: error(f"{key}.{sub}", message))
                continue
            if isinstance(value, dict):
                raise error(key, "must be a value, not a table")
            try:
                setattr(target, key, value)
            except AttributeError:
                raise error(key, "is read-only") from None
            except (TypeError, ValueError) as failure:
                raise error(key, str(failure).splitlines()[0]) from None

    def validated(self, prefix: str, target: Any, check, keys: dict | None = None) -> None:
        """Run ``check(target)`` (a C++ validate()); a ValueError is reported under the key of the
        field that causes it, which the field list finds (``_invalid_field``), mapped through
        ``keys`` where the file spells the field's place differently."""
        try:
            check(target)
        except ValueError as failure:
            field = target._invalid_field(check)
            if field is None:
                raise self.error(prefix, str(failure)) from None
            head, _, rest = field.partition(".")
            if keys and head in keys:
                dotted = keys[head] + (f".{rest}" if rest else "")
            else:
                dotted = f"{prefix}.{field}"
            raise self.error(dotted, str(failure)) from None


def _friction(reader: _Reader, value: Any, dotted: str) -> _core.JointFriction:
    """A JointFriction from its fields, or from ``coulomb``/``viscous`` for both directions."""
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
    for key in values:
        if key not in _core.JointFriction._fields:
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

    Parameters
    ----------
    path : str or pathlib.Path
        The TOML file (UTF-8); keys it leaves out keep the paper's defaults.

    Raises
    ------
    ScenarioFileError
        (a ValueError) for a missing or malformed file, an unknown key or an invalid value,
        naming the file, the line and the key.
    """
    path = Path(path)
    reader, data = _read(path)
    scenario = paper_scenario()
    scenario.name = _load_name(reader, data, path.stem)
    _load_robot(reader, data, scenario.plant.robot)
    _load_actuators(reader, data, scenario.plant)
    _load_controller(reader, data, scenario.controller, scenario.plant.robot)
    if "environment" in data:
        scenario.environment = _environment(reader, reader.table(data["environment"], "environment"), scenario.plant.robot)
    if "floor" in data:
        scenario.floor = _floor(reader, data["floor"])
    _load_simulation(reader, data, scenario.options)
    _check_together(reader, scenario)
    return scenario


def _read(path: Path) -> tuple[_Reader, dict]:
    """The file's text parsed as TOML, with only the known sections."""
    reason = unreadable_reason(path, MAX_FILE_BYTES)
    if reason is not None:
        raise ScenarioFileError(f"{path}: {reason}")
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
    except RecursionError:
        # tomllib parses nested arrays and tables recursively: thousands deep exhaust the stack.
        raise ScenarioFileError(f"{path}: not a scenario file: arrays or tables nested too deeply") from None
    reader = _Reader(path, text)
    for key in data:
        if key not in SECTIONS:
            raise reader.error(key, f"unknown key (expected one of {sorted(SECTIONS)})")
    return reader, data


def _load_name(reader: _Reader, data: dict, default: str) -> str:
    if "name" not in data:
        return default
    if not isinstance(data["name"], str):
        raise reader.error("name", "must be a string")
    return data["name"]


def _load_robot(reader: _Reader, data: dict, robot: _core.RobotParams) -> None:
    """[robot]: the plant's RobotParams, in place."""
    if "robot" in data:
        reader.assign(robot, reader.table(data["robot"], "robot"), "robot")


def _load_actuators(reader: _Reader, data: dict, plant: _core.PlantParams) -> None:
    """[actuators.wheel|arm1|arm2|arm3]: each an ActuatorParams, in place; ``friction`` a table."""
    if "actuators" not in data:
        return
    for motor, values in reader.table(data["actuators"], "actuators").items():
        dotted = f"actuators.{motor}"
        if motor not in MOTORS:
            raise reader.error(dotted, f"unknown motor (expected one of {list(MOTORS)})")
        values = dict(reader.table(values, dotted))
        actuator = plant.actuators[MOTORS.index(motor)]
        if "friction" in values:
            actuator.friction = _friction(reader, values.pop("friction"), f"{dotted}.friction")
        reader.assign(actuator, values, dotted)


def _load_controller(reader: _Reader, data: dict, config: _core.PaperControllerConfig, robot) -> None:
    """[controller] and its tables, in place; the nominal model starts as the plant's robot."""
    config.model = robot
    if "controller" not in data:
        return
    values = dict(reader.table(data["controller"], "controller"))
    if "preset" in values:
        designs = {
            "default": _core.PaperControllerConfig,
            "robot_design": _core.PaperControllerConfig.robot_design,
            "robot_design_without_integral": _core.PaperControllerConfig.robot_design_without_integral,
            "cart_model_design": _core.PaperControllerConfig.cart_model_design,
            "paper_printed": _core.PaperControllerConfig.paper_printed,
        }
        name = values.pop("preset")
        if not isinstance(name, str) or name not in designs:
            raise reader.error("controller.preset", f"must be one of {sorted(designs)}, got {name!r}")
        design = designs[name]()
        for field in _core.PaperControllerConfig._fields:
            if field != "model":
                setattr(config, field, getattr(design, field))
    special = {key: reader.table(values.pop(key), f"controller.{key}")
               for key in ("balance", "compliance", "rtob_friction") if key in values}
    reader.assign(config, values, "controller")  # the model before the balance, which reads it
    if "balance" in special:
        model = config.model
        gains, rest = _preset(
            reader,
            special["balance"],
            "controller.balance",
            {
                "default": _core.BalanceGains.robot_default,
                "cart_model": _core.BalanceGains.default_design,
                "paper_printed": _core.BalanceGains.paper_printed,
                "paper_response": _core.BalanceGains.paper_response,
            },
            {("natural_frequency", "damping_ratio"): lambda w, z: _core.BalanceGains.from_response(
                w, z, model.wheel_radius, model.body_length, model.gravity)},
        )
        if gains is not None:
            config.balance = gains
        reader.assign(config.balance, rest, "controller.balance")
    if "compliance" in special:
        compliance, rest = _preset(
            reader,
            special["compliance"],
            "controller.compliance",
            {
                "paper_simulation": _core.ComplianceParams.paper_simulation,
                "paper_experiment": _core.ComplianceParams.paper_experiment,
                "off": _core.ComplianceParams.off,
            },
            {("natural_frequency", "damping_ratio", "compliance"): _core.ComplianceParams.from_response},
        )
        if compliance is not None:
            config.compliance = compliance
        reader.assign(config.compliance, rest, "controller.compliance")
    if "rtob_friction" in special:
        config.rtob_friction = _friction(reader, special["rtob_friction"], "controller.rtob_friction")


def _load_simulation(reader: _Reader, data: dict, options: _core.SimulationOptions) -> None:
    """[simulation], [sensors], [noise] and [[sensor_fault]]: the SimulationOptions, in place."""
    if "simulation" in data:
        reader.assign(options, reader.table(data["simulation"], "simulation"), "simulation",
                      exclude={"noise": "the [noise] table", "sensor_faults": "the [[sensor_fault]] tables",
                               "contact": "the [contact] table", "sensors": "the [sensors] table"})
    if "contact" in data:
        reader.assign(options.contact, reader.table(data["contact"], "contact"), "contact")
    if "sensors" in data:
        table = reader.table(data["sensors"], "sensors")
        presets = {"realistic": _core.SensorModel.realistic, "ideal": _core.SensorModel}
        model, rest = _preset(reader, table, "sensors", presets, {})
        if model is not None:
            options.sensors = model
            # A preset is the whole sensor, its noise with it ([noise] may change that after).
            realistic = table["preset"] == "realistic"
            options.noise = _core.SensorNoise.realistic() if realistic else _core.SensorNoise()
        sensors = options.sensors
        reader.assign(sensors, rest, "sensors")
        options.sensors = sensors
    if "noise" in data:
        reader.assign(options.noise, reader.table(data["noise"], "noise"), "noise")
    if "sensor_fault" in data:
        options.sensor_faults = _sensor_faults(reader, data["sensor_fault"])


def _check_together(reader: _Reader, scenario: Scenario) -> None:
    """What only the whole scenario can check, reported under the key that causes it."""
    config, options = scenario.controller, scenario.options
    reader.validated("controller", config, lambda c: c.validate())
    reader.validated("simulation", options, lambda o: o.validate(config.sample_time),
                     keys={"noise": "noise", "sensor_faults": "sensor_fault", "contact": "contact",
                           "sensors": "sensors"})
    # The wheel on the floor, which simulate() would otherwise reject only when it starts: the
    # radius is to blame if the paper's wheel fits on this floor, else the floor.
    try:
        _core.CentrePath(scenario.floor, scenario.plant.robot.wheel_radius)
    except ValueError as error:
        try:
            _core.CentrePath(scenario.floor, _core.RobotParams().wheel_radius)
            key = "robot.wheel_radius"
        except ValueError:
            key = "floor"
        raise reader.error(key, str(error)) from None


def _environment(reader: _Reader, values: dict, robot) -> _core.Environment:
    values = dict(values)
    kind = values.pop("type", "paper_injection")
    if not isinstance(kind, str):
        raise reader.error("environment.type", f"must be a string, got {type(kind).__name__} {kind!r}")
    # kind: (its keys, a builder taking them as keyword arguments)
    builders: dict[str, tuple[tuple[str, ...], Callable[..., Any]]] = {
        "free": ((), lambda: _core.FreeFloor()),
        # The paper's obstacle, (53) as printed: Δx from the controller's position reference.
        "paper_injection": ((), lambda: _core.ReferenceSpringDamperContact.paper_injection()),
        "reference_spring_damper": (
            ("stiffness", "damping", "start_time", "end_time", "surface"),
            lambda stiffness=6000.0, damping=600.0, start_time=4.5, end_time=5.0, surface=math.nan: (
                _core.ReferenceSpringDamperContact(stiffness, damping, start_time=start_time,
                                                   end_time=end_time, surface=surface)
            ),
        ),
        # The same law on the wheel's actual position: a wall the wheel rebounds off.
        "paper_injection_wall": ((), lambda: _core.SpringDamperContact.paper_injection()),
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
    """[[floor]]: one feature a table, each read through its kind's field list, then the profile
    built once from them all."""
    if not isinstance(value, list):
        raise reader.error("floor", "must be an array of tables ([[floor]]), one per feature")
    features = [_floor_feature(reader, index, table) for index, table in enumerate(value)]
    try:
        return _core.FloorProfile(features)  # one build, O(n) in the features
    except ValueError:
        pass
    # Each feature is valid on its own, so one does not fit where it goes (it overlaps the one
    # before, a corner does not fit). A profile of the first k features fails exactly when one
    # of them does (each is checked against those before it only), so bisect for the first
    # failing prefix: O(n log n) on this error path, instead of a rebuild per feature.
    good, bad = 0, len(features)
    while bad - good > 1:
        middle = (good + bad) // 2
        try:
            _core.FloorProfile(features[:middle])
            good = middle
        except ValueError:
            bad = middle
    index = bad - 1
    floor, feature = _core.FloorProfile(features[:index]), features[index]

    def fits(candidate) -> None:
        _core.FloorProfile(features[:index]).add(candidate)

    message = "does not fit after the features before it"
    try:
        fits(feature)
    except ValueError as error:
        message = error.args[0] if error.args else str(error)
    # The key: the first field that stops the feature fitting, each tried over an example of
    # its kind placed after the floor's end.
    start = floor.end + 1.0 if math.isfinite(floor.end) else 0.0
    key = feature._invalid_field(fits, base=type(feature).example(start))
    raise _floor_error(reader, index, key, message)


def _floor_error(reader: _Reader, index: int, key: str | None, message: str) -> ScenarioFileError:
    # The key's line in its [[floor]] table, or the line of `floor = [...]` written inline.
    line = _line_in_array_table(reader, "floor", index, key) or reader.line_of("floor")
    where = f"{reader.path}, line {line}" if line else str(reader.path)
    return ScenarioFileError(f"{where}: floor[{index}]{'.' + key if key else ''}: {message}")


def _floor_feature(reader: _Reader, index: int, table: Any):
    """The index-th [[floor]] table as a feature of its kind (FloorStep, ...), by its field list:
    unknown, missing and mistyped keys, and a feature invalid on its own, named by their key."""
    if not isinstance(table, dict):
        raise _floor_error(reader, index, None, f"must be a table, got {type(table).__name__}")
    values = dict(table)
    kinds = FLOOR_KINDS
    kind = values.pop("kind", None)
    if not isinstance(kind, str) or kind not in kinds:
        raise _floor_error(reader, index, "kind", f"must be one of {sorted(kinds)}, got {kind!r}")
    cls = kinds[kind]
    for key in values:
        if key not in cls._fields:
            raise _floor_error(reader, index, key, f"unknown key for kind {kind!r} (expected {', '.join(cls._fields)})")
    for key in cls._required:
        if key not in values:
            raise _floor_error(reader, index, key, f"missing '{key}' (a {kind} needs {', '.join(cls._required)})")
    feature = cls.example()
    reader.assign(feature, values, f"floor[{index}]", error=lambda key, message: _floor_error(reader, index, key, message))
    try:
        feature.validate()
    except ValueError as failure:
        raise _floor_error(reader, index, feature._invalid_field(lambda f: f.validate()), str(failure)) from None
    return feature


def _sensor_faults(reader: _Reader, value: Any) -> list:
    if not isinstance(value, list):
        raise reader.error("sensor_fault", f"must be an array of tables ([[sensor_fault]]), got {type(value).__name__}")
    faults = []
    for index, table in enumerate(value):
        dotted = f"sensor_fault[{index}]"

        def error(key: str | None, message: str, index=index, dotted=dotted) -> ScenarioFileError:
            line = _line_in_array_table(reader, "sensor_fault", index, key)
            where = f"{reader.path}, line {line}" if line else str(reader.path)
            return ScenarioFileError(f"{where}: {dotted}{'.' + key if key else ''}: {message}")

        if not isinstance(table, dict):
            raise error(None, f"must be a table, got {type(table).__name__}")
        fault = _core.SensorFault()
        reader.assign(fault, table, dotted, error=lambda key, message, error=error: error(
            key, message + (" (expected " + ", ".join(_core.SensorFault._fields) + ")" if message == "unknown key" else "")))
        try:
            fault.validate()
        except ValueError as failure:
            raise error(fault._invalid_field(lambda f: f.validate()), str(failure)) from None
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
