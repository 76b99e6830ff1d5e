"""twowheel: simulation and control of a two-wheel mobile manipulator.

The dynamics, observers, controllers and the closed-loop simulator run in a C++17 core
(``twowheel._core``); this package re-exports it with a Pythonic API. Conventions
(coordinates, signs, units) are in ``docs/conventions.md``.

Examples
--------
>>> import numpy as np
>>> import twowheel as tw
>>> model = tw.RobotModel()  # the paper's Table 6 robot
>>> model.forward_dynamics(np.zeros(5), np.zeros(5), np.zeros(5)).shape  # q̈, rad/s²
(5,)
>>> result = tw.simulate(tw.paper_scenario())
>>> result.outcome, result.states.shape[0]
('completed', 10)
"""

from ._core import (
    AccelerationController,
    ActuatorParams,
    ArmCogController,
    ArmCogGains,
    BalanceController,
    BalanceGains,
    CancelToken,
    CentrePath,
    CentrePathPoint,
    ComplianceParams,
    CompliantContact,
    CompliantWheelController,
    ConstantWheelForce,
    ContactForces,
    ContactParams,
    ContactState,
    Controller,
    DisturbanceObserver,
    Environment,
    FloorProfile,
    FloorReaction,
    FreeFloor,
    JointFriction,
    Measurement,
    MotionGains,
    MotionProfile,
    MotionReference,
    PaperController,
    PaperControllerConfig,
    PlantParams,
    PseudoDifferentiator,
    ReactionTorqueObserver,
    ReferenceSpringDamperContact,
    RobotModel,
    RobotParams,
    RunCancelled,
    SensorFault,
    SensorModel,
    SensorNoise,
    SimulationError,
    SimulationOptions,
    SpringDamperContact,
    WheelGains,
    WorkspaceObserver,
    __version__,
    euler_step,
    free_plane_terms,
    integrate,
    quantize_angle,
    reduced_pendulum_model,
    rk4_step,
    rolling_constraint_jacobian,
    virtual_pendulum,
    weighted_pseudo_inverse,
)
from . import friction
from .export import to_mjcf, to_urdf
from .scenario_file import ScenarioFileError, load_scenario
from .simulation import Scenario, SimulationResult, paper_scenario, realistic_sensors, simulate
from . import sweep  # the module (callable as before, with a DeprecationWarning)
from .sweep import run_sweep
from .crossing_study import StudyResult, WheelController, study, wilson_interval
from .tuning import tune

__all__ = [
    "AccelerationController",
    "ActuatorParams",
    "ArmCogController",
    "ArmCogGains",
    "BalanceController",
    "BalanceGains",
    "CancelToken",
    "CentrePath",
    "CentrePathPoint",
    "ComplianceParams",
    "CompliantContact",
    "CompliantWheelController",
    "ConstantWheelForce",
    "ContactForces",
    "ContactParams",
    "ContactState",
    "Controller",
    "DisturbanceObserver",
    "Environment",
    "FloorProfile",
    "FloorReaction",
    "FreeFloor",
    "JointFriction",
    "Measurement",
    "MotionGains",
    "MotionProfile",
    "MotionReference",
    "PaperController",
    "PaperControllerConfig",
    "PlantParams",
    "PseudoDifferentiator",
    "ReactionTorqueObserver",
    "ReferenceSpringDamperContact",
    "RobotModel",
    "RobotParams",
    "RunCancelled",
    "Scenario",
    "ScenarioFileError",
    "SensorFault",
    "SensorModel",
    "SensorNoise",
    "SimulationError",
    "SimulationOptions",
    "SimulationResult",
    "SpringDamperContact",
    "StudyResult",
    "WheelController",
    "WheelGains",
    "WorkspaceObserver",
    "__version__",
    "euler_step",
    "free_plane_terms",
    "friction",
    "integrate",
    "quantize_angle",
    "load_scenario",
    "paper_scenario",
    "realistic_sensors",
    "reduced_pendulum_model",
    "rk4_step",
    "rolling_constraint_jacobian",
    "run_sweep",
    "simulate",
    "study",
    "sweep",
    "to_mjcf",
    "to_urdf",
    "tune",
    "virtual_pendulum",
    "weighted_pseudo_inverse",
    "wilson_interval",
]
