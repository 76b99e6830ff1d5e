"""Friction identification from constant-velocity tests (paper §5B, §6B, eq. (54)).

At constant velocity a motor's disturbance observer sees only its friction (and gravity, which
is nil for the wheel): running the motor at several constant speeds in both directions and
reading the observer after the transient gives friction-against-velocity data, to which
:func:`fit_friction` fits Coulomb + viscous friction per direction (optionally with a Stribeck
term). :func:`constant_velocity_test` runs that experiment in simulation; :func:`load_friction_data`
reads a real robot's logs.
"""

from .data import FrictionData, FrictionDataError, load_friction_data, steady_segments
from .fit import FrictionFit, fit_friction
from .test_stand import constant_velocity_test

__all__ = [
    "FrictionData",
    "FrictionDataError",
    "FrictionFit",
    "constant_velocity_test",
    "fit_friction",
    "load_friction_data",
    "steady_segments",
]
