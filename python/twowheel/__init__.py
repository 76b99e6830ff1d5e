"""twowheel: simulation and control of a two-wheel mobile manipulator.

The dynamics run in a C++17 core (``twowheel._core``); this package re-exports it with a
Pythonic API. Conventions (coordinates, signs, units) are in ``docs/conventions.md``.
"""

from ._core import (
    AccelerationController,
    ActuatorParams,
    DisturbanceObserver,
    JointFriction,
    ReactionTorqueObserver,
    RobotModel,
    RobotParams,
    SimulationError,
    __version__,
    euler_step,
    integrate,
    rk4_step,
    WorkspaceObserver,
)

__all__ = [
    "AccelerationController",
    "ActuatorParams",
    "DisturbanceObserver",
    "JointFriction",
    "ReactionTorqueObserver",
    "RobotModel",
    "RobotParams",
    "SimulationError",
    "__version__",
    "euler_step",
    "integrate",
    "rk4_step",
    "WorkspaceObserver",
]
