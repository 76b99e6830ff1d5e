"""Bad input, table-driven: every public constructor, function and scenario key tried with 0,
negative, NaN, ±inf, the wrong shape, the wrong type, empty and huge values.

Each case asserts the documented exception type (ValueError, TypeError, ScenarioFileError,
FrictionDataError, SimulationError for a finite input that overflows) AND that the message
names the argument and the value received (docs/conventions.md, docs/reliability.md).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

import twowheel as tw
from twowheel import friction
from twowheel.friction import FrictionDataError
from twowheel.sweep import grid, random_overrides, set_path

nan, inf = math.nan, math.inf
MODEL = tw.RobotModel()
Q = np.zeros(5)


def config(**fields):
    c = tw.PaperControllerConfig()
    for key, value in fields.items():
        setattr(c, key, value)
    c.validate()


def nested(part, field, value):
    c = tw.PaperControllerConfig()
    struct = getattr(c, part)
    setattr(struct, field, value)
    setattr(c, part, struct)
    c.validate()


def options(**fields):
    o = tw.SimulationOptions()
    for key, value in fields.items():
        setattr(o, key, value)
    o.validate(1e-3)


def noise(**fields):
    o = tw.SimulationOptions()
    n = o.noise
    for key, value in fields.items():
        setattr(n, key, value)
    o.noise = n
    o.validate(1e-3)


def fault(**fields):
    o = tw.SimulationOptions()
    o.sensor_faults = [tw.SensorFault(**fields)]
    o.validate(1e-3)


def dob(**changes):
    args = dict(gain=30.0, nominal_inertia=1.0, nominal_torque_constant=1.0, sample_time=1e-3)
    args.update(changes)
    return tw.DisturbanceObserver(**args)


def rtob(**changes):
    args = dict(gain=30.0, nominal_inertia=1.0, nominal_torque_constant=1.0, sample_time=1e-3)
    args.update(changes)
    return tw.ReactionTorqueObserver(**args)


ARM = dict(gains=tw.ArmCogGains(), weights=[1.0, 1.0, 1.0], sample_time=1e-3, posture_command=[0.8, -1.4, 0.6])


def arm(**changes):
    return tw.ArmCogController(**{**ARM, **changes})


def flat_rhs(t, x):
    return -x


# (callable, exception type, fragments the message must contain: the argument and the value)
CASES = [
    # RobotParams: every field, 0 / negative / nan / inf / shape / type / empty
    pytest.param(lambda: tw.RobotParams(body_mass=0.0), ValueError, ["body_mass", "got 0"], id="RobotParams.body_mass=0"),
    pytest.param(lambda: tw.RobotParams(body_mass=-1.0), ValueError, ["body_mass", "got -1"], id="RobotParams.body_mass<0"),
    pytest.param(lambda: tw.RobotParams(wheel_mass=nan), ValueError, ["wheel_mass", "got nan"], id="RobotParams.wheel_mass=nan"),
    pytest.param(lambda: tw.RobotParams(wheel_radius=nan), ValueError, ["wheel_radius", "got nan"], id="RobotParams.wheel_radius=nan"),
    pytest.param(lambda: tw.RobotParams(body_length=-inf), ValueError, ["body_length", "got -inf"], id="RobotParams.body_length=-inf"),
    pytest.param(lambda: tw.RobotParams(gravity=inf), ValueError, ["gravity", "got inf"], id="RobotParams.gravity=inf"),
    pytest.param(lambda: tw.RobotParams(gravity=-9.81), ValueError, ["gravity", "got -9.81"], id="RobotParams.gravity<0"),
    pytest.param(lambda: tw.RobotParams(wheel_inertia=-1.0), ValueError, ["wheel_inertia", "got -1"], id="RobotParams.wheel_inertia<0"),
    pytest.param(lambda: tw.RobotParams(body_inertia=nan), ValueError, ["body_inertia", "got nan"], id="RobotParams.body_inertia=nan"),
    pytest.param(lambda: tw.RobotParams(link_masses=(1.0, 2.0)), ValueError, ["link_masses", "3 elements", "got 2"], id="RobotParams.link_masses-short"),
    pytest.param(lambda: tw.RobotParams(link_masses=[[1.0, 2.0, 3.0]]), ValueError, ["link_masses", "shape (1, 3)"], id="RobotParams.link_masses-2d"),
    pytest.param(lambda: tw.RobotParams(link_lengths="abc"), TypeError, ["link_lengths", "str"], id="RobotParams.link_lengths-str"),
    pytest.param(lambda: tw.RobotParams(link_lengths=[]), ValueError, ["link_lengths", "got 0"], id="RobotParams.link_lengths-empty"),
    pytest.param(lambda: tw.RobotParams(link_inertias=(0.0, nan, 0.0)), ValueError, ["link_inertias", "nan"], id="RobotParams.link_inertias=nan"),
    pytest.param(lambda: tw.RobotParams(rotor_inertias=(-1, 0, 0, 0)), ValueError, ["rotor_inertias[0]", "got -1"], id="RobotParams.rotor_inertias<0"),
    pytest.param(lambda: tw.RobotParams(body_mass="heavy"), TypeError, ["body_mass", "heavy"], id="RobotParams.body_mass-str"),
    pytest.param(lambda: tw.RobotParams(mass=1.0), TypeError, ["mass=1.0"], id="RobotParams-unknown-key"),
    pytest.param(lambda: setattr(tw.RobotParams(), "body_mass", nan), ValueError, ["body_mass", "got nan"], id="RobotParams.body_mass-set-nan"),
    # RobotModel methods
    pytest.param(lambda: tw.RobotModel("paper"), TypeError, ["paper"], id="RobotModel-str"),
    pytest.param(lambda: MODEL.forward_dynamics(np.zeros(4), Q, Q), ValueError, ["q must have 5 elements", "got 4"], id="forward_dynamics.q-short"),
    pytest.param(lambda: MODEL.forward_dynamics(np.zeros((5, 1)), Q, Q), ValueError, ["q must be 1-D", "(5, 1)"], id="forward_dynamics.q-2d"),
    pytest.param(lambda: MODEL.forward_dynamics([], Q, Q), ValueError, ["q must have 5 elements", "got 0"], id="forward_dynamics.q-empty"),
    pytest.param(lambda: MODEL.forward_dynamics(None, Q, Q), TypeError, ["q must be", "NoneType"], id="forward_dynamics.q-None"),
    pytest.param(lambda: MODEL.forward_dynamics(np.zeros(5, complex), Q, Q), TypeError, ["q must be an array-like of 5 numbers"], id="forward_dynamics.q-complex"),
    pytest.param(lambda: MODEL.forward_dynamics(Q, [0, 0, nan, 0, 0], Q), ValueError, ["dq must be finite", "nan at index 2"], id="forward_dynamics.dq-nan"),
    pytest.param(lambda: MODEL.forward_dynamics(Q, Q, [inf, 0, 0, 0, 0]), ValueError, ["tau must be finite", "inf at index 0"], id="forward_dynamics.tau-inf"),
    pytest.param(lambda: MODEL.forward_dynamics(Q, Q, Q, wheel_force=nan), ValueError, ["wheel_force", "got nan"], id="forward_dynamics.wheel_force-nan"),
    pytest.param(lambda: MODEL.forward_dynamics(Q, np.full(5, 1e200), Q), tw.SimulationError, ["overflowed", "for finite inputs"], id="forward_dynamics.dq-huge"),
    pytest.param(lambda: MODEL.mass_matrix(np.full(5, 1e308)), tw.SimulationError, ["mass_matrix overflowed"], id="mass_matrix.q-huge"),
    pytest.param(lambda: MODEL.inverse_dynamics(Q, Q, [0, 0, 0, 0, -inf]), ValueError, ["ddq must be finite", "-inf at index 4"], id="inverse_dynamics.ddq-inf"),
    pytest.param(lambda: MODEL.cog(np.array([object()] * 5)), TypeError, ["q must be an array-like"], id="cog.q-objects"),
    pytest.param(lambda: MODEL.interactive_torque(Q, Q, Q, 7, 1.0), ValueError, ["joint must be in 0..4", "got 7"], id="interactive_torque.joint=7"),
    pytest.param(lambda: MODEL.interactive_torque(Q, Q, Q, -1, 1.0), ValueError, ["joint", "got -1"], id="interactive_torque.joint<0"),
    pytest.param(lambda: MODEL.interactive_torque(Q, Q, Q, 0, nan), ValueError, ["nominal_inertia", "got nan"], id="interactive_torque.inertia-nan"),
    pytest.param(lambda: MODEL.impact_momentum_map(Q, [nan, 0], [1, 0]), ValueError, ["tangent_before", "nan"], id="impact_momentum_map.nan"),
    pytest.param(lambda: tw.RobotModel(tw.RobotParams(body_mass=1e308)).forward_dynamics(Q, Q, Q), tw.SimulationError, ["overflowed"], id="RobotModel.body_mass-huge"),
    # Observers and controller parts
    pytest.param(lambda: dob(gain=0.0), ValueError, ["gain", "got 0"], id="DisturbanceObserver.gain=0"),
    pytest.param(lambda: dob(sample_time=-1e-3), ValueError, ["sample_time", "got -0.001"], id="DisturbanceObserver.sample_time<0"),
    pytest.param(lambda: dob(nominal_inertia=inf), ValueError, ["nominal_inertia", "got inf"], id="DisturbanceObserver.inertia=inf"),
    pytest.param(lambda: dob(gain=1e300), ValueError, ["gain * sample_time", "1e+300"], id="DisturbanceObserver.gain-huge"),
    pytest.param(lambda: dob().update(nan, 0.0), ValueError, ["current", "got nan"], id="DisturbanceObserver.update-nan"),
    pytest.param(lambda: rtob(nominal_torque_constant=0.0), ValueError, ["nominal_torque_constant", "got 0"], id="ReactionTorqueObserver.kt=0"),
    pytest.param(lambda: rtob().environment_force(0.0), ValueError, ["lever_arm", "got 0"], id="ReactionTorqueObserver.lever_arm=0"),
    pytest.param(lambda: rtob().update(0.0, inf), ValueError, ["velocity", "got inf"], id="ReactionTorqueObserver.update-inf"),
    pytest.param(lambda: tw.WorkspaceObserver(-60.0, 1e-3), ValueError, ["gain", "got -60"], id="WorkspaceObserver.gain<0"),
    pytest.param(lambda: tw.WorkspaceObserver(60.0, 1e-3).update([0, 0, 0], [0, 0]), ValueError, ["acceleration_reference", "2 elements", "got 3"], id="WorkspaceObserver.update-shape"),
    pytest.param(lambda: tw.WorkspaceObserver(60.0, 1e-3).update([nan, 0], [0, 0]), ValueError, ["acceleration_reference", "nan at index 0"], id="WorkspaceObserver.update-nan"),
    pytest.param(lambda: tw.AccelerationController(dob(), 0.0), ValueError, ["current_limit", "got 0"], id="AccelerationController.limit=0"),
    pytest.param(lambda: tw.AccelerationController(dob(), 10.0).update(inf, 0.0), ValueError, ["acceleration_reference", "got inf"], id="AccelerationController.update-inf"),
    pytest.param(lambda: tw.BalanceController(tw.BalanceGains.default_design(), 0.0), ValueError, ["sample_time", "got 0"], id="BalanceController.sample_time=0"),
    pytest.param(lambda: tw.BalanceController(tw.BalanceGains.default_design(), 1e-3).update(nan, 0, 0, 0), ValueError, ["body_angle", "got nan"], id="BalanceController.update-nan"),
    pytest.param(lambda: tw.CompliantWheelController(tw.WheelGains(), tw.ComplianceParams.paper_simulation(), nan), ValueError, ["sample_time", "got nan"], id="CompliantWheelController.sample_time=nan"),
    pytest.param(lambda: tw.CompliantWheelController(tw.WheelGains(), tw.ComplianceParams.paper_simulation(), 1e-3).update(0, 0, 0, 0, 0, -inf), ValueError, ["environment_force", "got -inf"], id="CompliantWheelController.update-inf"),
    pytest.param(lambda: arm(weights=[1, 1]), ValueError, ["weights", "3 elements", "got 2"], id="ArmCogController.weights-shape"),
    pytest.param(lambda: arm(posture_command=[nan, -1.4, 0.6]), ValueError, ["posture_command", "nan at index 0"], id="ArmCogController.posture-nan"),
    pytest.param(lambda: tw.weighted_pseudo_inverse(np.zeros((2, 3)), [1, 1, 1]), ValueError, ["jacobian", "singular"], id="weighted_pseudo_inverse-singular"),
    pytest.param(lambda: tw.weighted_pseudo_inverse(np.zeros((3, 3)), [1, 1, 1]), ValueError, ["jacobian", "shape (3, 3)"], id="weighted_pseudo_inverse-shape"),
    pytest.param(lambda: tw.virtual_pendulum(MODEL, [0, nan, 0, 0, 0]), ValueError, ["q must be finite", "nan at index 1"], id="virtual_pendulum.q-nan"),
    pytest.param(lambda: tw.BalanceGains.from_response(0.0, 1.0), ValueError, ["natural_frequency", "got 0"], id="BalanceGains.from_response-0"),
    pytest.param(lambda: tw.BalanceGains.from_response(9.0, -1.0), ValueError, ["damping_ratio", "got -1"], id="BalanceGains.from_response-zeta<0"),
    pytest.param(lambda: tw.BalanceGains.for_robot(MODEL, [0, 0], 9.0, 1.0), ValueError, ["posture", "got 2"], id="BalanceGains.for_robot-shape"),
    pytest.param(lambda: tw.ComplianceParams.from_response(10.0, 1.0, nan), ValueError, ["compliance", "got nan"], id="ComplianceParams.from_response-nan"),
    pytest.param(lambda: tw.Measurement(0.0, [0, 0], Q), ValueError, ["q must have 5 elements", "got 2"], id="Measurement.q-shape"),
    # PaperControllerConfig and its parts (validated by validate(), PaperController and simulate)
    pytest.param(lambda: config(sample_time=0.0), ValueError, ["sample_time", "got 0"], id="config.sample_time=0"),
    pytest.param(lambda: config(dob_gain=nan), ValueError, ["dob_gain", "got nan"], id="config.dob_gain=nan"),
    pytest.param(lambda: config(rtob_gain=inf), ValueError, ["rtob_gain", "got inf"], id="config.rtob_gain=inf"),
    pytest.param(lambda: config(current_limits=(-1, 20, 20, 20)), ValueError, ["current_limits[0]", "got -1"], id="config.current_limits<0"),
    pytest.param(lambda: config(current_limits=(1, 2)), ValueError, ["current_limits", "4 elements", "got 2"], id="config.current_limits-shape"),
    pytest.param(lambda: config(nominal_torque_constants=(0, 1, 1, 1)), ValueError, ["nominal_torque_constants[0]", "got 0"], id="config.kt=0"),
    pytest.param(lambda: config(nominal_inertias=(-1, 0, 0, 0)), ValueError, ["nominal_inertias[0]", "got -1"], id="config.inertia<0"),
    pytest.param(lambda: config(model=3), TypeError, ["RobotParams", "3"], id="config.model-int"),
    pytest.param(lambda: nested("balance", "kpd", nan), ValueError, ["kpd", "got nan"], id="config.balance.kpd=nan"),
    pytest.param(lambda: nested("wheel", "kp", -1.0), ValueError, ["kp", "got -1"], id="config.wheel.kp<0"),
    pytest.param(lambda: nested("compliance", "mass", 0.0), ValueError, ["compliance.mass", "got 0"], id="config.compliance.mass=0"),
    pytest.param(lambda: nested("arm", "workspace_gain", inf), ValueError, ["workspace_gain", "got inf"], id="config.arm.workspace_gain=inf"),
    pytest.param(lambda: nested("motion", "speed", nan), ValueError, ["motion.speed", "got nan"], id="config.motion.speed=nan"),
    pytest.param(lambda: nested("motion", "acceleration", 0.0), ValueError, ["motion.acceleration", "got 0"], id="config.motion.acceleration=0"),
    pytest.param(lambda: nested("motion_gains", "max_acceleration", -1.0), ValueError, ["max_acceleration", "got -1"], id="config.motion_gains<0"),
    pytest.param(lambda: tw.PaperController(tw.PaperControllerConfig(dob_gain=-2.0)), ValueError, ["dob_gain", "got -2"], id="PaperController-invalid"),
    pytest.param(lambda: tw.PaperController("paper"), TypeError, ["paper"], id="PaperController-str"),
    # Friction, actuators, plant
    pytest.param(lambda: tw.JointFriction(coulomb_pos=-1.0), ValueError, ["coulomb_pos", "got -1"], id="JointFriction.coulomb<0"),
    pytest.param(lambda: tw.JointFriction(velocity_band=0.0), ValueError, ["velocity_band", "got 0"], id="JointFriction.band=0"),
    pytest.param(lambda: tw.JointFriction.symmetric(nan, 1.0), ValueError, ["coulomb", "got nan"], id="JointFriction.symmetric-nan"),
    pytest.param(lambda: tw.JointFriction().torque(nan), ValueError, ["velocity", "got nan"], id="JointFriction.torque-nan"),
    pytest.param(lambda: tw.JointFriction().torque([0.0, inf]), ValueError, ["velocity", "inf at index 1"], id="JointFriction.torque-inf"),
    pytest.param(lambda: tw.ActuatorParams(torque_constant=0.0), ValueError, ["torque_constant", "got 0"], id="ActuatorParams.kt=0"),
    pytest.param(lambda: tw.ActuatorParams(current_limit=nan), ValueError, ["current_limit", "got nan"], id="ActuatorParams.limit=nan"),
    pytest.param(lambda: tw.ActuatorParams(current_limit=-inf), ValueError, ["current_limit", "got -inf"], id="ActuatorParams.limit=-inf"),
    pytest.param(lambda: tw.ActuatorParams(friction="x"), TypeError, ["friction", "'x'"], id="ActuatorParams.friction-str"),
    pytest.param(lambda: tw.ActuatorParams().joint_torque(nan, 0.0), ValueError, ["current_reference", "got nan"], id="ActuatorParams.joint_torque-nan"),
    pytest.param(lambda: tw.ActuatorParams().motor_torque(inf), ValueError, ["current_reference", "got inf"], id="ActuatorParams.motor_torque-inf"),
    pytest.param(lambda: setattr(tw.PlantParams.paper(), "actuators", [tw.ActuatorParams()]), ValueError, ["actuators", "4 elements", "got 1"], id="PlantParams.actuators-short"),
    pytest.param(
        lambda: setattr(tw.PlantParams.paper(), "actuators", [1, 2, 3, 4]), TypeError, ["actuators[0]", "int"], id="PlantParams.actuators-ints",
    ),
    # SimulationOptions, SensorNoise, SensorFault
    pytest.param(lambda: options(duration=0.0), ValueError, ["duration", "got 0"], id="options.duration=0"),
    pytest.param(lambda: options(duration=inf), ValueError, ["duration", "got inf"], id="options.duration=inf"),
    pytest.param(lambda: options(duration=1e12), ValueError, ["duration / sample_time", "1e+15"], id="options.duration-huge"),
    pytest.param(lambda: options(plant_step=-1e-4), ValueError, ["plant_step", "got -1e-04"], id="options.plant_step<0"),
    pytest.param(lambda: options(plant_step=1e-12), ValueError, ["plant_step must be >= sample_time / 1e+06", "got 1e-12"], id="options.plant_step-tiny"),
    pytest.param(lambda: options(fall_angle=nan), ValueError, ["fall_angle", "got nan"], id="options.fall_angle=nan"),
    pytest.param(lambda: options(initial_q=[0, 0]), ValueError, ["initial_q", "got 2"], id="options.initial_q-shape"),
    pytest.param(lambda: options(initial_dq=[0, nan, 0, 0, 0]), ValueError, ["initial_dq", "nan at index 1"], id="options.initial_dq-nan"),
    pytest.param(lambda: options(initial_q="zeros"), TypeError, ["initial_q", "str"], id="options.initial_q-str"),
    pytest.param(lambda: tw.SimulationOptions().validate(0.0), ValueError, ["sample_time", "got 0"], id="options.validate-sample_time=0"),
    pytest.param(lambda: noise(angle_std=[0, -1, 0, 0, 0]), ValueError, ["noise.angle_std", "-1 at index 1"], id="noise.angle_std<0"),
    pytest.param(lambda: noise(rate_std=[0, nan, 0, 0, 0]), ValueError, ["noise.rate_std", "nan at index 1"], id="noise.rate_std=nan"),
    pytest.param(lambda: noise(seed=-1), TypeError, ["SensorNoise", "-1"], id="noise.seed<0"),
    pytest.param(lambda: noise(seed=2**70), TypeError, [str(2**70)], id="noise.seed-huge"),
    pytest.param(lambda: fault(coordinate=5), ValueError, ["sensor_faults[0].coordinate", "got 5"], id="SensorFault.coordinate=5"),
    pytest.param(lambda: fault(coordinate=-1), ValueError, ["coordinate", "got -1"], id="SensorFault.coordinate<0"),
    pytest.param(lambda: fault(start_time=nan), ValueError, ["start_time", "got nan"], id="SensorFault.start_time=nan"),
    pytest.param(lambda: fault(start_time=1.0, end_time=0.5), ValueError, ["end_time", "got 0.5"], id="SensorFault.end<start"),
    pytest.param(lambda: fault(mode="stuck"), ValueError, ["mode", "'stuck'"], id="SensorFault.mode-unknown"),
    pytest.param(lambda: fault(mode=3), TypeError, ["mode", "int"], id="SensorFault.mode-int"),
    pytest.param(lambda: fault(coordinate=1.5), TypeError, ["1.5"], id="SensorFault.coordinate-float"),
    pytest.param(lambda: setattr(tw.SimulationOptions(), "sensor_faults", [1]), TypeError, ["sensor_faults[0]", "int"], id="options.sensor_faults-ints"),
    pytest.param(lambda: setattr(tw.SimulationOptions(), "sensor_faults", 3), TypeError, ["sensor_faults", "int"], id="options.sensor_faults-int"),
    # Environments
    pytest.param(lambda: tw.ConstantWheelForce(nan, 0.0), ValueError, ["force", "got nan"], id="ConstantWheelForce.force=nan"),
    pytest.param(lambda: tw.ConstantWheelForce(1.0, 2.0, 1.0), ValueError, ["end_time", "start_time = 2, end_time = 1"], id="ConstantWheelForce.end<start"),
    pytest.param(lambda: tw.SpringDamperContact(-1.0, 600.0, start_time=4.5, end_time=5.0), ValueError, ["stiffness", "got -1"], id="SpringDamperContact.stiffness<0"),
    pytest.param(lambda: tw.SpringDamperContact(6000.0, 600.0, 0.0, 4.5, 5.0), ValueError, ["radius", "got 0"], id="SpringDamperContact.radius=0"),
    pytest.param(lambda: tw.SpringDamperContact(-1.0, 600.0, start_time=4.5, end_time=5.0), ValueError, ["stiffness", "got -1"], id="SpringDamperContact.stiffness=-1"),
    pytest.param(lambda: tw.SpringDamperContact.paper_injection(nan), ValueError, ["radius", "got nan"], id="paper_injection.radius=nan"),
    pytest.param(lambda: tw.ReferenceSpringDamperContact(-1.0, 600.0, start_time=4.5, end_time=5.0), ValueError, ["stiffness", "got -1"], id="ReferenceSpringDamperContact.stiffness<0"),
    pytest.param(lambda: tw.ReferenceSpringDamperContact(6000.0, nan, start_time=4.5, end_time=5.0), ValueError, ["damping", "got nan"], id="ReferenceSpringDamperContact.damping=nan"),
    pytest.param(lambda: tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=5.0, end_time=4.5), ValueError, ["end_time", "start_time = 5, end_time = 4.5"], id="ReferenceSpringDamperContact.end<start"),
    pytest.param(lambda: tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=inf), ValueError, ["surface", "got inf"], id="ReferenceSpringDamperContact.surface=inf"),
    pytest.param(lambda: tw.paper_scenario("floor"), ValueError, ["contact must be one of", "'floor'"], id="paper_scenario.contact"),
    # Terrain: FloorProfile and CentrePath
    pytest.param(lambda: tw.FloorProfile().add_step(nan, 0.02), ValueError, ["step start", "got nan"], id="FloorProfile.add_step-nan"),
    pytest.param(lambda: tw.FloorProfile().add_step(1.0, 1e300), ValueError, ["height", "1e+300"], id="FloorProfile.add_step-huge"),
    pytest.param(lambda: tw.FloorProfile().add_ramp(1.0, 0.0, 0.1), ValueError, ["ramp length", "got 0"], id="FloorProfile.add_ramp-length=0"),
    pytest.param(lambda: tw.FloorProfile().add_bump(1.0, -0.1, 0.01), ValueError, ["width", "got -0.1"], id="FloorProfile.add_bump-width<0"),
    pytest.param(lambda: tw.FloorProfile().add_roughness(1.0, 1.0, 0.01, 0.0, 1), ValueError, ["cell", "got 0"], id="FloorProfile.add_roughness-cell=0"),
    pytest.param(lambda: tw.FloorProfile([3]), TypeError, ["floor feature", "int"], id="FloorProfile-features-int"),
    pytest.param(lambda: tw.FloorProfile([{"kind": "hole", "start": 1.0}]), ValueError, ["kind", "'hole'"], id="FloorProfile-kind-unknown"),
    pytest.param(
        lambda: tw.FloorProfile([{"kind": "step", "start": 1.0}]), TypeError, ["FloorStep()", "missing", "'height'"],
        id="FloorProfile-key-missing",
    ),
    pytest.param(lambda: tw.FloorStep(start=1.0, height="a"), TypeError, ["FloorStep.height", "'a'"], id="FloorStep-str"),
    pytest.param(lambda: tw.FloorStep(start=1.0, height=0.0).validate(), ValueError, ["step height", "got 0"], id="FloorStep.validate-0"),
    pytest.param(lambda: tw.FloorProfile().add(tw.FloorRamp(start=1.0, length=-1.0, rise=0.1)), ValueError, ["ramp length", "got -1"],
                 id="FloorProfile.add-ramp-length<0"),
    pytest.param(lambda: tw.FloorProfile().height(nan), ValueError, ["x must be finite", "nan"], id="FloorProfile.height-nan"),
    pytest.param(lambda: tw.FloorProfile.bump_radius(0.0, 0.01), ValueError, ["width", "got 0"], id="FloorProfile.bump_radius-0"),
    pytest.param(lambda: tw.CentrePath(tw.FloorProfile(), 0.0), ValueError, ["wheel_radius", "got 0"], id="CentrePath.radius=0"),
    pytest.param(lambda: tw.CentrePath("flat", 0.2), TypeError, ["flat"], id="CentrePath-str"),
    pytest.param(lambda: tw.CentrePath(tw.FloorProfile(), 0.2).at(nan), ValueError, ["wheel_angle", "got nan"], id="CentrePath.at-nan"),
    pytest.param(lambda: tw.CentrePath(tw.FloorProfile().add_step(1.0, 0.02), 0.2).kink_angle(99), ValueError, ["kink", "got 99"], id="CentrePath.kink_angle-99"),
    pytest.param(lambda: tw.CentrePath(tw.FloorProfile(), 0.2).centre([0.0, nan]), ValueError, ["arc_length", "nan at index 1"], id="CentrePath.centre-nan"),
    pytest.param(
        lambda: tw.CentrePathPoint.flat(nan, 0.0), ValueError, ["radius", "nan"], id="CentrePathPoint.flat-nan",
    ),
    pytest.param(
        lambda: MODEL.impact_momentum_map(Q, [0.0, 0.0], [1.0, 0.0]), ValueError, ["tangent_before", "0"], id="impact_momentum_map-zero-tangent",
    ),
    # Integrators
    pytest.param(lambda: tw.integrate(flat_rhs, x0=[1.0], dt=0.0, n_steps=10), ValueError, ["dt", "got 0"], id="integrate.dt=0"),
    pytest.param(lambda: tw.integrate(flat_rhs, x0=[1.0], dt=0.1, n_steps=-1), ValueError, ["n_steps", "got -1"], id="integrate.n_steps<0"),
    pytest.param(lambda: tw.integrate(flat_rhs, x0=[], dt=0.1, n_steps=1), ValueError, ["x0", "(0,)"], id="integrate.x0-empty"),
    pytest.param(lambda: tw.integrate(lambda t, x: x * nan, x0=[1.0], dt=0.1, n_steps=2), tw.SimulationError, ["state component 0", "nan", "step 1"], id="integrate-rhs-nan"),
    pytest.param(lambda: tw.integrate(lambda t, x: np.zeros(3), x0=[1.0], dt=0.1, n_steps=2), ValueError, ["return value of f", "got 3"], id="integrate-rhs-shape"),
    pytest.param(lambda: tw.integrate(flat_rhs, x0=[1.0], dt=0.1, n_steps=2, method="rk45"), ValueError, ["method", "'rk45'"], id="integrate.method"),
    pytest.param(lambda: tw.rk4_step(flat_rhs, 0.0, [1.0], nan), ValueError, ["dt", "got nan"], id="rk4_step.dt=nan"),
    # Friction identification (twowheel.friction)
    pytest.param(lambda: friction.fit_friction(velocity=[], torque=[]), FrictionDataError, ["no samples"], id="fit_friction-empty"),
    pytest.param(lambda: friction.fit_friction(velocity=[1.0, nan], torque=[1.0, 2.0]), FrictionDataError, ["sample 1", "not finite"], id="fit_friction-nan"),
    pytest.param(lambda: friction.fit_friction(velocity=[1.0, 2.0], torque=[1.0]), FrictionDataError, ["same length", "got 2 and 1"], id="fit_friction-lengths"),
    pytest.param(lambda: friction.fit_friction(friction.FrictionData(np.array([1.0, 2.0, -1.0]), np.array([1.0, 2.0]))), FrictionDataError, ["same length", "got 3 and 2"], id="fit_friction-data-lengths"),
    pytest.param(lambda: friction.fit_friction([[1.0, 2.0], [3.0, 4.0]]), TypeError, ["data must be a FrictionData", "list"], id="fit_friction-data-list"),
    pytest.param(lambda: friction.fit_friction(velocity=[1.0, 2.0], torque=[1.0, 2.0], directions="up"), FrictionDataError, ["directions", "'up'"], id="fit_friction.directions"),
    pytest.param(lambda: friction.fit_friction(velocity=[1.0, 2.0], torque=[1.0, 2.0], loss="l1"), FrictionDataError, ["loss", "'l1'"], id="fit_friction.loss"),
    pytest.param(lambda: friction.fit_friction(velocity="fast", torque=[1.0]), TypeError, ["velocity", "str"], id="fit_friction.velocity-str"),
    pytest.param(lambda: friction.fit_friction(velocity=np.ones((3, 3)), torque=np.ones((3, 3))), FrictionDataError, ["velocity must be 1-D", "(3, 3)"], id="fit_friction-2d"),
    pytest.param(lambda: friction.fit_friction(velocity=[0.0, 0.0, 0.0], torque=[1.0, 2.0, 3.0]), FrictionDataError, ["every velocity is 0"], id="fit_friction-at-rest"),
    pytest.param(lambda: friction.fit_friction(velocity=[1e308, -1e308, 1e308, -1e308], torque=[1.0, -1.0, 1.0, 1.0]), FrictionDataError, ["1 distinct positive velocity"], id="fit_friction-huge"),
    pytest.param(lambda: friction.steady_segments([0.0], [1.0], [1.0]), FrictionDataError, ["time must increase", "at least 2"], id="steady_segments-short"),
    pytest.param(lambda: friction.steady_segments([0.0, 1.0, 2.0], [1.0, nan, 1.0], [1.0, 1.0, 1.0]), FrictionDataError, ["velocity[1]", "nan"], id="steady_segments-nan"),
    pytest.param(lambda: friction.steady_segments(np.linspace(0, 1, 10), np.ones(10), np.ones(10), window=-1.0), FrictionDataError, ["window", "-1.0"], id="steady_segments.window<0"),
    pytest.param(lambda: friction.constant_velocity_test(velocities=[nan]), ValueError, ["velocities", "nan at index 0"], id="constant_velocity_test-nan"),
    pytest.param(lambda: friction.constant_velocity_test(velocities=[]), ValueError, ["velocities", "[]"], id="constant_velocity_test-empty"),
    pytest.param(lambda: friction.constant_velocity_test(sample_time=0.0), ValueError, ["sample_time", "0.0"], id="constant_velocity_test.sample_time=0"),
    # Sweep helpers and simulate
    pytest.param(lambda: grid(tw.paper_scenario(), {"options..duration": [1.0]}), ValueError, ["options..duration"], id="grid-bad-path"),
    pytest.param(lambda: grid(tw.paper_scenario(), {"options.durat": [1.0]}), AttributeError, ["durat", "options.durat"], id="grid-unknown-field"),
    pytest.param(lambda: grid(tw.paper_scenario(), {}), TypeError, ["at least one override path"], id="grid-empty"),
    pytest.param(lambda: random_overrides(tw.paper_scenario(), -1, 0, {"options.duration": (1, 2)}), ValueError, ["n must be >= 0", "got -1"], id="random_overrides.n<0"),
    pytest.param(lambda: random_overrides(tw.paper_scenario(), 1.5, 0, {"options.duration": (1, 2)}), TypeError, ["n must be an int", "1.5"], id="random_overrides.n-float"),
    pytest.param(lambda: random_overrides(tw.paper_scenario(), 1, "x", {"options.duration": (1, 2)}), TypeError, ["seed", "'x'"], id="random_overrides.seed-str"),
    pytest.param(lambda: random_overrides(tw.paper_scenario(), 1, 0, {"options.duration": (1, inf)}), ValueError, ["options.duration", "inf"], id="random_overrides-range-inf"),
    pytest.param(lambda: random_overrides(tw.paper_scenario(), 1, 0, {"options.duration": (1, 2, 3)}), ValueError, ["options.duration", "(1, 2, 3)"], id="random_overrides-range-shape"),
    pytest.param(lambda: set_path(tw.paper_scenario(), "options.initial_q[7]", 1.0), IndexError, ["options.initial_q[7]", "1.0"], id="set_path-index"),
    pytest.param(lambda: set_path(tw.paper_scenario(), "options.duration", "long"), TypeError, ["options.duration", "'long'"], id="set_path-str"),
    pytest.param(lambda: set_path(tw.paper_scenario(), "plant.robot.body_mass", -1.0), ValueError, ["body_mass", "-1"], id="set_path-negative"),
    pytest.param(lambda: tw.run_sweep(tw.paper_scenario()), TypeError, ["scenarios must be a sequence"], id="sweep-one-scenario"),
    pytest.param(lambda: tw.run_sweep([tw.paper_scenario()], workers=0), ValueError, ["workers", "got 0"], id="sweep.workers=0"),
    pytest.param(lambda: tw.simulate("paper"), TypeError, ["scenario must be a Scenario", "str"], id="simulate-str"),
    pytest.param(lambda: tw.simulate(tw.paper_scenario().replace(floor=3)), TypeError, ["scenario.floor", "int"], id="simulate.floor-int"),
    pytest.param(lambda: tw.simulate(tw.paper_scenario().replace(environment=3)), TypeError, ["scenario.environment", "int"], id="simulate.environment-int"),
    pytest.param(lambda: tw.simulate(tw.paper_scenario().replace(options=None)), TypeError, ["scenario.options", "NoneType"], id="simulate.options-None"),
]


@pytest.mark.parametrize(("call", "error", "fragments"), CASES)
def test_bad_input_raises_the_documented_error_naming_argument_and_value(call, error, fragments):
    with pytest.raises(Exception) as info:
        call()
    assert isinstance(info.value, error), f"{type(info.value).__name__}: {info.value}"
    assert type(info.value) is not RuntimeError, "a bare RuntimeError is never the answer"
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message, f"{fragment!r} not in {message!r}"


# Scenario files: each key with a bad value gives a ScenarioFileError naming the file, the line
# and the key, and the value.
SCENARIO_CASES = [
    ("[robot]\nbody_mass = 0.0\n", 2, "robot.body_mass", "got 0"),
    ("[robot]\nwheel_radius = 3.0\n[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.01\n", 2, "robot.wheel_radius", "on a floor with features, got 3"),
    ("[robot]\nwheel_radius = nan\n", 2, "robot.wheel_radius", "got nan"),
    ("[robot]\ngravity = -inf\n", 2, "robot.gravity", "got -inf"),
    ("[robot]\nlink_masses = []\n", 2, "robot.link_masses", "got 0"),
    ("[robot]\nlink_lengths = [[0.2, 0.2, 0.18]]\n", 2, "robot.link_lengths", "shape (1, 3)"),
    ("[robot]\nbody_mass = 1e400\n", 2, "robot.body_mass", "got inf"),  # TOML overflows to inf
    ("[actuators.wheel]\ncurrent_limit = -1.0\n", 2, "actuators.wheel.current_limit", "got -1"),
    ("[actuators.arm1]\ntorque_constant = \"strong\"\n", 2, "actuators.arm1.torque_constant", "'strong'"),
    ("[actuators.wheel]\nfriction = { coulomb = -0.5 }\n", 2, "actuators.wheel.friction", "got -0.5"),
    ("[controller]\nsample_time = 0.0\n", 2, "controller.sample_time", "got 0"),
    ("[controller]\ncurrent_limits = [1.0, 2.0]\n", 2, "controller.current_limits", "got 2"),
    ("[controller]\nrtob_gain = inf\n", 2, "controller.rtob_gain", "got inf"),
    ("[controller.balance]\nnatural_frequency = -8.0\ndamping_ratio = 1.0\n", None, "controller.balance", "got -8"),
    ("[controller.compliance]\nmass = 0.0\n", 2, "controller.compliance.mass", "got 0"),
    ("[controller.motion]\nacceleration = nan\n", 2, "controller.motion.acceleration", "got nan"),
    ("[environment]\ntype = \"constant_force\"\nforce = nan\n", None, "environment", "got nan"),
    ("[environment]\ntype = \"spring_damper\"\nstiffness = -1.0\n", None, "environment", "got -1"),
    ("[simulation]\nduration = -1.0\n", 2, "simulation.duration", "got -1"),
    ("[simulation]\nduration = 1e12\n", 2, "simulation.duration", "1e+15"),
    ("[simulation]\nplant_step = 1e-12\n", 2, "simulation.plant_step", "1e-12"),
    ("[simulation]\ninitial_q = \"up\"\n", 2, "simulation.initial_q", "str"),
    ("[noise]\nangle_std = [0, -0.1, 0, 0, 0]\n", 2, "noise.angle_std", "-0.1 at index 1"),
    ("[noise]\nseed = -3\n", 2, "noise.seed", "-3"),
    ("[[sensor_fault]]\ncoordinate = 9\n", 2, "sensor_fault[0].coordinate", "got 9"),
    ("[[sensor_fault]]\nmode = \"stuck\"\n", 2, "sensor_fault[0].mode", "'stuck'"),
    ("[[sensor_fault]]\nstart_time = 1.0\nend_time = 0.5\n", 3, "sensor_fault[0].end_time", "got 0.5"),
    ("[[sensor_fault]]\ncolour = 1\n", 2, "sensor_fault[0].colour", "unknown key"),
    ("sensor_fault = 3\n", 1, "sensor_fault", "int"),
    ("[[floor]]\nkind = \"step\"\nstart = nan\nheight = 0.02\n", None, "floor[0]", "nan"),
    ("name = 3\n", 1, "name", "must be a string"),
]


@pytest.mark.parametrize(("text", "line", "key", "value"), SCENARIO_CASES, ids=[c[2] + "=" + c[3] for c in SCENARIO_CASES])
def test_bad_scenario_keys_name_the_file_line_key_and_value(tmp_path, text, line, key, value):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(tw.ScenarioFileError) as info:
        tw.load_scenario(path)
    message = str(info.value)
    assert message.startswith(str(path)), message
    if line is not None:
        assert f", line {line}: " in message, message
    assert re.search(re.escape(key), message), message
    assert value in message, message


def test_there_are_at_least_60_bad_input_cases():
    assert len(CASES) + len(SCENARIO_CASES) >= 60
