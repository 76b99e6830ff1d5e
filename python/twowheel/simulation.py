"""Scenarios, the closed-loop run and its result.

A :class:`Scenario` is plain data (it pickles): the plant, the controller (a
:class:`PaperControllerConfig` or any :class:`Controller`, including a Python subclass), the
environment and the run options. :func:`simulate` runs it in C++ with the GIL released and
returns a :class:`SimulationResult` whose signals are owned numpy arrays sampled at the
controller's sample time.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from collections.abc import Iterator
from typing import Any

import numpy as np

from . import _core
from ._core import (
    Controller,
    Environment,
    FloorProfile,
    FreeFloor,
    PaperController,
    PaperControllerConfig,
    PlantParams,
    SimulationOptions,
    SpringDamperContact,
)


@dataclasses.dataclass
class Scenario:
    """Everything one run needs.

    Attributes
    ----------
    plant : PlantParams
        The true robot and motors.
    controller : PaperControllerConfig or Controller
        A configuration of the paper's controller, or a controller object. Every run has its
        own controller (a fresh one built from a ``PaperControllerConfig``, a copy of a
        controller object), so runs never share state and the object given is never written.
    environment : Environment
        What acts on the wheel (``FreeFloor()``: nothing); each run uses its own copy.
    options : SimulationOptions
        Duration (s), plant step (s), fall angle (rad), initial state, sensor noise and seed.
    name : str
        A label for tables and figures.
    floor : FloorProfile
        The floor the wheel rolls on (flat by default): steps, ramps, bumps, roughness.
    """

    plant: PlantParams = dataclasses.field(default_factory=PlantParams.paper)
    controller: Any = dataclasses.field(default_factory=PaperControllerConfig)
    environment: Environment = dataclasses.field(default_factory=FreeFloor)
    options: SimulationOptions = dataclasses.field(default_factory=SimulationOptions)
    name: str = "scenario"
    floor: FloorProfile = dataclasses.field(default_factory=FloorProfile)

    def replace(self, **changes: Any) -> Scenario:
        """A deep copy with top-level fields replaced."""
        new = copy.deepcopy(self)
        for key, value in changes.items():
            if not hasattr(new, key) or key.startswith("_"):
                raise TypeError(f"Scenario has no field {key!r}")
            setattr(new, key, value)
        return new


def paper_scenario() -> Scenario:
    """The paper's simulation (§6A): Tables 5-7 and the force injection.

    The robot starts at rest with the body tilted 0.05 rad, balances, drives forward at
    0.1 m/s from 2 s, and meets the spring-damper obstacle of Table 5 (K_e = 6000 N/m,
    D_e = 600 N·s/m) from 4.5 s to 5.0 s; 10 s in all. The controller's nominal model is the
    plant's, the compliance uses Table 5 (ω_env = 10 rad/s, ζ_env = 1, C_env = 1e-4 m/N).
    """
    plant = PlantParams.paper()
    config = PaperControllerConfig()
    config.model = plant.robot
    options = SimulationOptions()
    options.duration = 10.0
    return Scenario(
        plant=plant,
        controller=config,
        environment=SpringDamperContact.paper_injection(),
        options=options,
        name="paper",
    )


@dataclasses.dataclass
class SimulationResult:
    """Signals of one run, sampled at t_k = k·Ts (rows), as owned numpy arrays.

    Attributes
    ----------
    time : ndarray (n,)
        s.
    q, dq : ndarray (n, 5)
        True coordinates (rad) and velocities (rad/s).
    measured_q, measured_dq : ndarray (n, 5)
        What the controller saw (with sensor noise).
    currents : ndarray (n, 4)
        Current references, A (wheel, arm 1-3), held until the next sample.
    motor_torques : ndarray (n, 4)
        ``Kt·clip(I)``, N·m.
    wheel_torque : ndarray (n,)
        The wheel motor's torque, N·m.
    wheel_position : ndarray (n,)
        The axle's travel ``R (θw + θ0)``, m: x on a flat floor, the arc length along the
        wheel centre's path on a profile.
    wheel_centre : ndarray (n, 2)
        The axle's (x, z), m.
    floor_force : ndarray (n, 2)
        The floor's reaction on the wheel, (x, z), N.
    floor_normal_force, floor_tangential_force : ndarray (n,)
        Its components along the path's normal and tangent, N.
    floor_axle_torque : ndarray (n,)
        Its torque on the wheel about the axle, N·m (positive as the wheel's angle).
    wedged : ndarray (n,) of bool
        Where the wheel sat in a kink (against a step it could not climb).
    wheel_force : ndarray (n,)
        The true environment force on the wheel, N (+X).
    wheel_force_estimate : ndarray (n,)
        The RTOB's estimate of that force, ``−τ̂_reac / R``, N.
    environment_force_estimate : ndarray (n,)
        The paper's ``F_env = τ̂_reac / R`` (the force on the environment), N.
    reaction_torque_estimate : ndarray (n,)
        τ̂_reac of the wheel motor, N·m.
    disturbance_estimates : ndarray (n, 4)
        τ̂_dis per motor, N·m.
    cog : ndarray (n, 2)
        True COG of body and arm relative to the axle, m.
    arm_cog, arm_cog_command : ndarray (n, 2)
        The virtual second pendulum (arm COG relative to the shoulder) and its command, m.
    pendulum_length, pendulum_angle : ndarray (n,)
        l_d (m) and θ_d (rad, absolute) of the virtual double pendulum.
    body_angle_command, reference_position, wheel_position_command : ndarray (n,)
        θ0_cmd (rad), the motion profile's x_ref (m, NaN before it starts), x_cmd (m).
    compliance_position : ndarray (n,)
        x_e of the compliance filter, m.
    fell : bool
        Whether |θ0| passed the fall angle (the run then ends there).
    fall_time : float or None
        s.
    left_floor : bool
        Whether the floor's normal force went negative: the wheel would leave the floor (the
        run ends there; the model has no flight phase).
    left_floor_time : float or None
        s.
    impact_count : int
        Impacts at kinks of the floor (plastic; every strike counts).
    impact_energy_loss : float
        J, the kinetic energy those impacts removed.
    sample_time, plant_step : float
        s.
    name : str
    """

    time: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    measured_q: np.ndarray
    measured_dq: np.ndarray
    currents: np.ndarray
    motor_torques: np.ndarray
    wheel_position: np.ndarray
    wheel_centre: np.ndarray
    floor_force: np.ndarray
    floor_normal_force: np.ndarray
    floor_tangential_force: np.ndarray
    floor_axle_torque: np.ndarray
    wedged: np.ndarray
    wheel_force: np.ndarray
    wheel_force_estimate: np.ndarray
    environment_force_estimate: np.ndarray
    reaction_torque_estimate: np.ndarray
    disturbance_estimates: np.ndarray
    cog: np.ndarray
    arm_cog: np.ndarray
    arm_cog_command: np.ndarray
    pendulum_length: np.ndarray
    pendulum_angle: np.ndarray
    body_angle_command: np.ndarray
    reference_position: np.ndarray
    wheel_position_command: np.ndarray
    compliance_position: np.ndarray
    fell: bool
    fall_time: float | None
    left_floor: bool
    left_floor_time: float | None
    impact_count: int
    impact_energy_loss: float
    sample_time: float
    plant_step: float
    name: str = "scenario"

    @property
    def wheel_torque(self) -> np.ndarray:
        """The wheel motor's torque, N·m, (n,)."""
        return self.motor_torques[:, 0]

    @property
    def outcome(self) -> str:
        """``"fell"``, ``"left_floor"`` or ``"completed"``."""
        return "fell" if self.fell else "left_floor" if self.left_floor else "completed"

    @property
    def body_angle(self) -> np.ndarray:
        """θ0, rad, (n,)."""
        return self.q[:, 1]

    def __iter__(self) -> Iterator[np.ndarray]:
        """``t, q = result``, as python-control's responses unpack."""
        return iter((self.time, self.q))

    def to_pandas(self):
        """The signals as a pandas DataFrame indexed by time (one column per component)."""
        import pandas as pd

        columns: dict[str, np.ndarray] = {}
        names = {"q": ["theta_w", "theta_0", "theta_1", "theta_2", "theta_3"]}
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            if field.name == "time" or not isinstance(value, np.ndarray):
                continue
            if value.ndim == 1:
                columns[field.name] = value
            else:
                labels = names.get(field.name) or [str(i) for i in range(value.shape[1])]
                for i, label in enumerate(labels):
                    columns[f"{field.name}[{label}]" if field.name != "q" else label] = value[:, i]
        frame = pd.DataFrame(columns, index=pd.Index(self.time, name="time (s)"))
        return frame

    def plot(self, ax=None):
        """Body angle (rad), wheel torque (N·m) and wheel force with its estimate (N) against
        time (s), on three stacked axes (created if ``ax`` is None). Returns the axes."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7), constrained_layout=True)
        ax[0].plot(self.time, self.body_angle, label="θ0")
        ax[0].plot(self.time, self.body_angle_command, "--", label="θ0 command")
        ax[0].set_ylabel("body angle (rad)")
        ax[1].plot(self.time, self.wheel_torque)
        ax[1].set_ylabel("wheel torque (N·m)")
        ax[2].plot(self.time, self.wheel_force, label="true")
        ax[2].plot(self.time, self.wheel_force_estimate, "--", label="RTOB estimate")
        ax[2].set_ylabel("force on the wheel (N)")
        ax[2].set_xlabel("time (s)")
        for a in ax:
            a.legend(loc="best") if a.get_legend_handles_labels()[0] else None
        ax[0].set_title(self.name)
        return ax


def _copy_for_run(value: Any, field: str) -> Any:
    """A run's own copy of a Python subclass of Controller or Environment: a fresh instance of
    its class with a deep copy of its attributes (or the class's own ``__deepcopy__``). The
    built-in C++ ones are copied by the run itself, before it releases the GIL."""
    cls = type(value)
    if cls.__module__ == _core.__name__:
        return value
    base = Controller if isinstance(value, Controller) else Environment
    native = next(c for c in cls.__mro__ if c.__module__ == _core.__name__)
    if native is not base and not hasattr(cls, "__deepcopy__"):
        # A subclass of a built-in (PaperController, SpringDamperContact, ...): its C++ part
        # cannot be copied from Python, and sharing it would race.
        raise TypeError(
            f"scenario.{field} ({cls.__name__}) subclasses the built-in {native.__name__} and "
            f"cannot be copied for the run; define __deepcopy__, or subclass {base.__name__}"
        )
    try:
        if hasattr(cls, "__deepcopy__"):
            return copy.deepcopy(value)
        copied = cls.__new__(cls)
        base.__init__(copied)
        copied.__dict__.update(copy.deepcopy(value.__dict__))
        return copied
    except Exception as error:
        raise TypeError(
            f"scenario.{field} ({cls.__name__}) cannot be copied for the run, and runs never "
            f"share a {base.__name__}: {type(error).__name__}: {error}; define __deepcopy__ "
            "for it"
        ) from error


def _controller_for(scenario: Scenario) -> Controller:
    controller = scenario.controller
    if isinstance(controller, PaperControllerConfig):
        return PaperController(controller)
    if isinstance(controller, Controller):
        return _copy_for_run(controller, "controller")
    raise TypeError(
        "scenario.controller must be a PaperControllerConfig or a Controller, "
        f"got {type(controller).__name__}"
    )


def simulate(scenario: Scenario | None = None, progress: bool | Any = False) -> SimulationResult:
    """Run a scenario (the paper's by default) and return its result.

    Parameters
    ----------
    scenario : Scenario, optional
        The paper's (:func:`paper_scenario`) by default.
    progress : bool or callable, optional
        True: a tqdm progress bar in simulated seconds, shown only once the run has taken
        more than a second. A callable is called as ``progress(samples_done, samples_total)``
        every 1000 samples and at the end.

    Raises
    ------
    ValueError
        An invalid parameter (named in the message).
    SimulationError
        A non-finite current or state during the run (the message names the step and time).
        A fall is not an error: ``result.fell`` reports it.
    """
    scenario = paper_scenario() if scenario is None else scenario
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a Scenario, got {type(scenario).__name__}")
    controller = _controller_for(scenario)
    for field, kind in (("plant", PlantParams), ("environment", Environment), ("options", SimulationOptions)):
        value = getattr(scenario, field)
        if not isinstance(value, kind):
            raise TypeError(f"scenario.{field} must be a {kind.__name__}, got {type(value).__name__}")
    if not isinstance(scenario.floor, FloorProfile):
        raise TypeError(f"scenario.floor must be a FloorProfile, got {type(scenario.floor).__name__}")
    environment = _copy_for_run(scenario.environment, "environment")
    bar = None
    if progress is True:
        from tqdm.auto import tqdm

        bar = tqdm(total=round(scenario.options.duration, 3), unit="s", desc=scenario.name, delay=1.0,
                   bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.1f}/{total:.1f} s simulated [{elapsed}]")
        sample_time = controller.sample_time()

        def report(done: int, total: int) -> None:
            # The last sample is at the duration, one past the samples' count × Ts: clamp.
            bar.update(min(bar.total, round(done * sample_time, 3)) - bar.n)  # honours the delay

        callback = report
    elif progress is False or progress is None:
        callback = None
    elif callable(progress):
        callback = progress
    else:
        raise TypeError(f"progress must be a bool or a callable, got {type(progress).__name__}")
    try:
        log = _core._simulate(scenario.plant, controller, environment, scenario.options,
                              scenario.floor, callback)
    finally:
        if bar is not None:
            bar.close()
    radius = scenario.plant.robot.wheel_radius
    q = log.q
    env_force = log.environment_force_estimate
    return SimulationResult(
        time=log.time,
        q=q,
        dq=log.dq,
        measured_q=log.measured_q,
        measured_dq=log.measured_dq,
        currents=log.currents,
        motor_torques=log.motor_torques,
        wheel_position=radius * (q[:, 0] + q[:, 1]),
        wheel_centre=log.wheel_centre,
        floor_force=log.floor_force,
        floor_normal_force=log.floor_normal_force,
        floor_tangential_force=log.floor_tangential_force,
        floor_axle_torque=log.floor_axle_torque,
        wedged=log.wedged > 0.5,
        wheel_force=log.wheel_force,
        wheel_force_estimate=-env_force,
        environment_force_estimate=env_force,
        reaction_torque_estimate=log.reaction_torque_estimate,
        disturbance_estimates=log.disturbance_estimates,
        cog=log.cog,
        arm_cog=log.arm_cog,
        arm_cog_command=log.cog_command,
        pendulum_length=log.pendulum_length,
        pendulum_angle=log.pendulum_angle,
        body_angle_command=log.body_angle_command,
        reference_position=log.reference_position,
        wheel_position_command=log.wheel_position_command,
        compliance_position=log.compliance_position,
        fell=bool(log.fell),
        fall_time=None if math.isnan(log.fall_time) else float(log.fall_time),
        left_floor=bool(log.left_floor),
        left_floor_time=None if math.isnan(log.left_floor_time) else float(log.left_floor_time),
        impact_count=int(log.impact_count),
        impact_energy_loss=float(log.impact_energy_loss),
        sample_time=log.sample_time,
        plant_step=log.plant_step,
        name=scenario.name,
    )
