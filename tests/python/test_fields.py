"""One field list per parameter struct (issue 18, items 2 and 3): the bindings built from each
struct's visit_fields behave alike, getters are live views or immutable values (never silent
copies), and the scenario loader reads tables through the same lists, reporting key paths."""

from __future__ import annotations

import copy
import gc
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import twowheel as tw

# Every struct bound from its field list, with a value for one of its fields that differs from
# the default (so a round trip that dropped it would show).
STRUCTS = {
    tw.RobotParams: ("body_mass", 11.5),
    tw.JointFriction: ("viscous_neg", 0.25),
    tw.ActuatorParams: ("torque_constant", 2.5),
    tw.BalanceGains: ("kpd", 99.0),
    tw.WheelGains: ("kv", 61.0),
    tw.ComplianceParams: ("stiffness", 55.0),
    tw.ArmCogGains: ("null_stiffness", 3.0),
    tw.MotionProfile: ("speed", -0.2),
    tw.MotionGains: ("max_acceleration", 0.5),
    tw.PaperControllerConfig: ("dob_gain", 45.0),
    tw.PlantParams: ("robot", tw.RobotParams(body_mass=12.5)),
    tw.SensorNoise: ("seed", 7),
    tw.SensorFault: ("mode", "nan"),
    tw.SimulationOptions: ("duration", 3.5),
}
EXAMPLES = sorted((Path(__file__).parents[2] / "scenarios").glob("*.toml"))


def changed(cls):
    name, value = STRUCTS[cls]
    return cls(**{name: value})


@pytest.mark.parametrize("cls", STRUCTS, ids=lambda c: c.__name__)
def test_fields_are_the_keys_of_to_dict_repr_and_the_constructor(cls):
    obj = changed(cls)
    assert isinstance(cls._fields, tuple) and len(cls._fields) == len(set(cls._fields)) > 0
    assert tuple(obj.to_dict()) == cls._fields
    assert repr(obj).startswith(cls.__name__ + "(")
    for name in cls._fields:
        assert f"{name}=" in repr(obj)
    assert cls(**obj.to_dict()) == obj
    assert obj != cls()


@pytest.mark.parametrize("cls", STRUCTS, ids=lambda c: c.__name__)
def test_unknown_or_positional_arguments_raise_the_same_type_error(cls):
    with pytest.raises(TypeError, match=rf"^{cls.__name__}\(\) got an unexpected keyword argument 'nonsense' \(nonsense=1\)$"):
        cls(nonsense=1)
    with pytest.raises(TypeError, match=rf"{cls.__name__}\(\) takes keyword arguments only"):
        cls(1.0)
    with pytest.raises(TypeError, match=r"replace\(\) got an unexpected keyword argument 'nonsense'"):
        cls().replace(nonsense=1)


def test_a_misspelt_robot_params_field_names_it():
    # Before: pybind11's "incompatible constructor arguments" overload dump.
    with pytest.raises(TypeError, match=r"^RobotParams\(\) got an unexpected keyword argument 'body_mas' \(body_mas=1\)$"):
        tw.RobotParams(body_mas=1)


@pytest.mark.parametrize("cls", STRUCTS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("how", ["pickle", "copy", "deepcopy", "replace"])
def test_copies_keep_every_field(cls, how):
    obj = changed(cls)
    if how == "pickle":
        other = pickle.loads(pickle.dumps(obj, protocol=pickle.HIGHEST_PROTOCOL))
    elif how == "copy":
        other = copy.copy(obj)
    elif how == "deepcopy":
        other = copy.deepcopy(obj)
    else:
        other = obj.replace()
    assert other == obj and other is not obj and type(other) is cls


def test_robot_params_derives_the_wheel_inertia_from_the_mass_and_radius_given():
    p = tw.RobotParams(wheel_mass=10.0, wheel_radius=0.3)
    assert p.wheel_inertia == 0.5 * 10.0 * 0.3 * 0.3
    assert tw.RobotParams(wheel_mass=10.0, wheel_inertia=None).wheel_inertia == 0.5 * 10.0 * 0.2 * 0.2
    assert tw.RobotParams(wheel_inertia=1.5).wheel_inertia == 1.5
    assert p.replace(wheel_mass=2.0).wheel_inertia == p.wheel_inertia  # replace changes only what it is given


@pytest.mark.parametrize(("cls", "field", "value"), [
    (tw.RobotParams, "wheel_radius", -1.0),
    (tw.RobotParams, "link_masses", (1.0, 0.0, 1.0)),
    (tw.ActuatorParams, "current_limit", 0.0),
    (tw.ActuatorParams, "torque_constant", math.nan),
])
def test_a_rejected_value_names_the_field_and_leaves_the_object_as_it_was(cls, field, value):
    obj = cls()
    before = obj.to_dict()
    with pytest.raises(ValueError, match=field):
        setattr(obj, field, value)
    assert obj.to_dict() == before
    with pytest.raises(ValueError, match=field):
        cls(**{field: value})


@pytest.mark.parametrize(("cls", "field"), [(tw.SimulationOptions, "duration"), (tw.RobotParams, "body_mass"),
                                            (tw.SensorFault, "start_time")])
def test_a_number_field_refuses_a_bool_and_a_string_by_name(cls, field):
    for value in (True, "heavy"):
        with pytest.raises(TypeError, match=rf"{field} must be a number, got {type(value).__name__}"):
            setattr(cls(), field, value)


# --- live views -------------------------------------------------------------------------------
def test_writes_into_a_vector_field_reach_the_object():
    s = tw.paper_scenario()
    s.options.initial_q[1] = 0.3  # silently lost before
    s.options.noise.rate_std[2] = 1e-3
    assert s.options.initial_q[1] == 0.3 and s.options.initial_q[2] == 0.8
    assert s.options.noise.rate_std[2] == 1e-3
    assert s.options.initial_q.base is not None  # a view, not an owned copy
    # The run sees the write: the first logged sample is the initial state.
    s.options.duration = 0.01
    assert tw.simulate(s).q[0, 1] == 0.3


def test_writes_into_nested_structs_and_actuators_reach_the_object():
    s = tw.paper_scenario()
    s.plant.actuators[0].current_limit = 12.0
    s.plant.robot.body_mass = 14.0
    s.controller.balance.kpd = 120.0
    s.options.noise.seed = 9
    assert s.plant.actuators[0].current_limit == 12.0 and s.plant.actuators[1].current_limit == 20.0
    assert s.plant.robot.body_mass == 14.0 and s.controller.balance.kpd == 120.0
    assert s.options.noise.seed == 9


def test_a_view_keeps_its_owner_alive():
    q = tw.SimulationOptions().initial_q
    robot = tw.PlantParams.paper().robot
    gc.collect()
    np.testing.assert_array_equal(q, [0.0, 0.05, 0.8, -1.4, 0.6])
    assert robot.body_mass == 13.0


def test_to_dict_is_a_snapshot_of_owned_values():
    options = tw.SimulationOptions()
    d = options.to_dict()
    d["initial_q"][1] = 0.7
    d["noise"].seed = 4
    assert options.initial_q[1] == 0.05 and options.noise.seed == 0


# --- immutable values -------------------------------------------------------------------------
def test_the_sensor_faults_are_a_tuple_of_read_only_copies():
    options = tw.SimulationOptions()
    options.sensor_faults = [tw.SensorFault(coordinate=2)]
    assert isinstance(options.sensor_faults, tuple)
    with pytest.raises(AttributeError):
        options.sensor_faults.append(tw.SensorFault())  # silently lost before
    with pytest.raises(AttributeError, match=r"SensorFault.start_time cannot be set: .*read-only copy"):
        options.sensor_faults[0].start_time = 3.0
    assert options.sensor_faults[0].start_time == 0.0
    fault = copy.copy(options.sensor_faults[0])  # a copy of a read-only copy is an ordinary value
    fault.start_time = 3.0
    options.sensor_faults = [*options.sensor_faults, fault]
    assert [f.start_time for f in options.sensor_faults] == [0.0, 3.0]


def test_array_fields_are_tuples_and_joint_friction_is_immutable():
    robot = tw.RobotParams()
    assert isinstance(robot.link_masses, tuple)
    with pytest.raises(AttributeError):
        tw.JointFriction().coulomb_pos = 1.0
    actuator = tw.ActuatorParams()
    with pytest.raises(AttributeError):
        actuator.friction.coulomb_pos = 1.0
    actuator.friction = actuator.friction.replace(coulomb_pos=1.0, coulomb_neg=1.0)
    assert actuator.friction == tw.JointFriction.symmetric(1.0, 0.0)


def test_the_controllers_configuration_is_a_read_only_copy_all_the_way_down():
    controller = tw.PaperController()
    with pytest.raises(AttributeError, match="read-only copy"):
        controller.config.dob_gain = 1.0
    with pytest.raises(AttributeError, match="read-only copy"):
        controller.config.model.body_mass = 1.0
    with pytest.raises(AttributeError, match="read-only copy"):
        controller.config.balance.kpd = 1.0
    assert controller.config == tw.PaperControllerConfig()


# --- key paths ----------------------------------------------------------------------------------
def test_invalid_field_finds_the_key_path_of_a_failed_validation():
    config = tw.PaperControllerConfig()
    assert config._invalid_field(lambda c: c.validate()) is None
    config.balance.kpd = math.nan
    assert config._invalid_field(lambda c: c.validate()) == "balance.kpd"
    options = tw.SimulationOptions()
    options.plant_step = 1e-12
    assert options._invalid_field(lambda o: o.validate(1e-3)) == "plant_step"
    fault = tw.SensorFault(start_time=2.0, end_time=1.0)
    assert fault._invalid_field(lambda f: f.validate()) == "end_time"


@pytest.mark.parametrize(("text", "message"), [
    ("[controller.balance]\nkpd = nan\n", r"bad.toml, line 2: controller.balance.kpd: "),
    ("[controller.model]\nwheel_radius = -1.0\n", r"bad.toml, line 2: controller.model.wheel_radius: .*got -1"),
    ("[robot]\nwheel_radius = -1\n", r"bad.toml, line 2: robot.wheel_radius: wheel_radius must be a finite number > 0, got -1"),
    ("[noise]\nangle_std = [0, -1, 0, 0, 0]\n", r"bad.toml, line 2: noise.angle_std: "),
    ("[actuators.arm2]\ncurrent_limit = 0\n", r"bad.toml, line 2: actuators.arm2.current_limit: .*got 0"),
    ("[actuators.wheel]\nfriction = { coulomb = -1 }\n", r"actuators.wheel.friction: "),
    ("[simulation]\nnoise = { seed = 1 }\n", r"simulation.noise: unknown key here \(the \[noise\] table\)"),
    ("[simulation]\nduration = true\n", r"simulation.duration: SimulationOptions.duration must be a number, got bool True"),
    ("[[sensor_fault]]\nstart_time = 2.0\nend_time = 1.0\n", r"line 3: sensor_fault\[0\].end_time: "),
    ("[[sensor_fault]]\ncoordinate = 1\nkind = 2\n", r"line 3: sensor_fault\[0\].kind: unknown key \(expected coordinate"),
    ("[controller.motion]\nacceleration = 0\n", r"line 2: controller.motion.acceleration: "),
])
def test_scenario_file_errors_carry_the_key_path(tmp_path, text, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(tw.ScenarioFileError, match=message):
        tw.load_scenario(path)


def test_a_wheel_too_big_for_the_floor_is_reported_under_the_radius(tmp_path):
    path = tmp_path / "big.toml"
    path.write_text("[robot]\nwheel_radius = 2.5\n[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.01\n")
    with pytest.raises(tw.ScenarioFileError, match=r"big.toml, line 2: robot.wheel_radius: "):
        tw.load_scenario(path)


# --- the example scenarios load to the objects they describe ------------------------------------
def _expected(name: str) -> tw.Scenario:
    """The example files, built by hand (independently of the loader)."""
    s = tw.paper_scenario()
    s.controller.motion.start_time = 1.0
    s.controller.motion.speed = 0.1
    if name == "carpet_steps":
        s.name = "carpet steps"
        s.controller.compliance = tw.ComplianceParams.paper_experiment()
        s.environment = tw.FreeFloor()
        s.floor = tw.FloorProfile([
            {"kind": "step", "start": 0.5, "height": 0.01}, {"kind": "step", "start": 0.9, "height": -0.01},
            {"kind": "step", "start": 1.3, "height": 0.01}, {"kind": "step", "start": 1.7, "height": -0.01},
        ])
        s.options.duration = 25.0
    elif name == "carpet_steps_tuned_8mm":
        # What `twowheel tune scenarios/carpet_steps.toml --height 8` wrote (docs/reproduce.md).
        s = _expected("carpet_steps")
        s.name = "carpet steps (tuned for 8 mm)"
        config = s.controller
        config.compliance = tw.ComplianceParams.from_response(2.4953323881584346, 1.0, 0.0018263675012401704)
        balance, wheel, motion = config.balance, config.wheel, config.motion_gains
        balance.kpd, balance.kvd = 54.14306111409079, 11.458730350766519
        wheel.kp, wheel.kv = 2191.577695437091, 19.634183500433874
        motion.position_gain, motion.velocity_gain = 2.841716308815723, 1.765234683958553
        config.balance, config.wheel, config.motion_gains = balance, wheel, motion
        s.controller = config
        s.options = tw.realistic_sensors(s.options)  # the sensors it was tuned with
    elif name == "conventional_pd_drag":
        s.name = "conventional PD with drag"
        s.controller.compliance = tw.ComplianceParams.off()
        s.environment = tw.ConstantWheelForce(-10.0, 3.0)
        s.options.duration = 8.0
        s.options.noise.angle_std = [0.0, 1e-4, 0.0, 0.0, 0.0]
        s.options.noise.rate_std = [1e-3] * 5
        s.options.noise.seed = 1
    elif name == "paper_force_injection":
        s.name = "paper force injection"
        s.controller.compliance = tw.ComplianceParams.paper_simulation()
        s.controller.motion.start_time = 2.0
        s.environment = tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0)
        s.options.duration = 10.0
        s.options.initial_q = [0.0, 0.05, 0.8, -1.4, 0.6]
    else:
        raise AssertionError(f"no expected scenario for {name}: add one")
    return s


def _state(environment):
    return type(environment), environment.__getstate__()


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_scenario_loads_to_the_objects_it_describes(path):
    loaded, expected = tw.load_scenario(path), _expected(path.stem)
    assert loaded.name == expected.name
    assert loaded.plant == expected.plant
    assert loaded.controller == expected.controller
    assert loaded.options == expected.options
    assert loaded.floor == expected.floor
    np.testing.assert_equal(_state(loaded.environment), _state(expected.environment))  # NaN == NaN here
