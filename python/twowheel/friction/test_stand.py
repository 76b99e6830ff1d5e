"""The constant-velocity test of §6B, in simulation, on a test stand."""

from __future__ import annotations

import math

import numpy as np

from .._core import AccelerationController, DisturbanceObserver, JointFriction, PlantParams
from .data import FrictionData

DEFAULT_VELOCITIES = tuple(s * v for v in (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0) for s in (1, -1))


def constant_velocity_test(
    velocities=DEFAULT_VELOCITIES,
    *,
    friction: JointFriction | None = None,
    plant: PlantParams | None = None,
    velocity_noise: float = 1e-3,
    seed: int = 0,
    settle_time: float = 1.0,
    measure_time: float = 1.0,
    sample_time: float = 1e-3,
    dob_gain: float = 30.0,
    velocity_gain: float = 20.0,
    nominal_inertia: float | None = None,
    return_log: bool = False,
):
    """Run the wheel motor at each constant velocity and read its disturbance observer.

    The robot is on a test stand: the body is clamped and the wheel turns free of the floor, so
    the motor drives the wheel's own inertia (wheel plus reflected rotor,
    ``wheel_inertia + rotor_inertias[0]``) against its friction, with no gravity term. A
    velocity loop (``a_ref = velocity_gain·(v_ref − v)``) runs through DOB acceleration control
    at ``sample_time``; after ``settle_time`` the DOB estimate is averaged over ``measure_time``:
    at constant velocity it is the friction torque (eq. (54)).

    Parameters
    ----------
    velocities : sequence of float
        Test velocities, rad/s (both signs to identify both directions).
    friction : JointFriction, optional
        The plant's true friction; default Coulomb 0.96 N·m, viscous 13.6 N·m·s/rad.
    plant : PlantParams, optional
        Wheel inertia, rotor inertia, torque constant and current limit (``PlantParams.paper()``).
    velocity_noise : float
        Standard deviation of the measured velocity, rad/s (Gaussian, seeded).
    seed : int
    settle_time, measure_time, sample_time : float
        s.
    dob_gain, velocity_gain : float
        rad/s and 1/s.
    nominal_inertia : float, optional
        The DOB's Mn, kg·m² (default: the true inertia).
    return_log : bool
        Also return the raw log ``(time, velocity, torque)`` of the whole sequence (measured
        velocity and DOB estimate), as a real robot would record it.

    Returns
    -------
    FrictionData, or (FrictionData, (time, velocity, torque))
        One averaged sample per test.
    """
    try:
        speeds = None if isinstance(velocities, (str, bytes)) else np.asarray(velocities, dtype=float)
    except (TypeError, ValueError):
        speeds = None
    if speeds is None or speeds.ndim != 1 or speeds.size == 0:
        raise ValueError(f"velocities must be a non-empty 1-D sequence of numbers (rad/s), got {velocities!r}")
    if not np.all(np.isfinite(speeds)):
        bad = int(np.flatnonzero(~np.isfinite(speeds))[0])
        raise ValueError(f"velocities must be finite (rad/s), got {speeds[bad]} at index {bad}")
    for name, value in (("settle_time", settle_time), ("measure_time", measure_time), ("sample_time", sample_time)):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a finite number > 0 (s), got {value!r}")
    if not (math.isfinite(velocity_noise) and velocity_noise >= 0):
        raise ValueError(f"velocity_noise must be a finite number >= 0 (rad/s), got {velocity_noise!r}")
    plant = PlantParams.paper() if plant is None else plant
    friction = JointFriction.symmetric(0.96, 13.6) if friction is None else friction
    robot, motor = plant.robot, plant.actuators[0]
    inertia = robot.wheel_inertia + robot.rotor_inertias[0]
    mn = inertia if nominal_inertia is None else nominal_inertia
    rng = np.random.default_rng(seed)
    substeps = 4
    h = sample_time / substeps
    settle = int(round(settle_time / sample_time))
    measure = int(round(measure_time / sample_time))

    def acceleration(omega, current):
        return (motor.motor_torque(current) - friction.torque(omega)) / inertia

    averaged_v, averaged_t = [], []
    log_t, log_v, log_tau = [], [], []
    omega, t = 0.0, 0.0
    control = AccelerationController(
        DisturbanceObserver(dob_gain, mn, motor.torque_constant, sample_time), motor.current_limit
    )
    control.reset(velocity=omega)
    for target in velocities:
        readings: list[float] = []
        measured_speeds: list[float] = []
        for k in range(settle + measure):
            measured = omega + velocity_noise * rng.standard_normal()
            current = control.update(velocity_gain * (target - measured), measured)
            if k >= settle:
                readings.append(control.observer.estimate)
                measured_speeds.append(measured)
            if return_log:
                log_t.append(t)
                log_v.append(measured)
                log_tau.append(control.observer.estimate)
            for _ in range(substeps):  # RK4 on the plant, the current held
                k1 = acceleration(omega, current)
                k2 = acceleration(omega + 0.5 * h * k1, current)
                k3 = acceleration(omega + 0.5 * h * k2, current)
                k4 = acceleration(omega + h * k3, current)
                omega += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += sample_time
        averaged_v.append(float(np.mean(measured_speeds)))
        averaged_t.append(float(np.mean(readings)))
    data = FrictionData(np.array(averaged_v), np.array(averaged_t), "constant-velocity test")
    if return_log:
        return data, (np.array(log_t), np.array(log_v), np.array(log_tau))
    return data
