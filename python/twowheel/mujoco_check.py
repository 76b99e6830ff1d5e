"""MuJoCo as an independent check of the wheel's contact: one scenario, two simulators.

    python -m twowheel.mujoco_check [--mode rigid] [--json PATH]

A :class:`Case` is an unactuated robot (no controller, no joint friction, no motors: nothing
but the rigid bodies, gravity and the floor) started from a state ``(q, q̇)`` on a floor. The
same case runs

- in MuJoCo (:func:`run_mujoco`): the model :func:`twowheel.to_mjcf` writes, with its RK4
  integrator and the soft contact of :class:`MujocoContact` (a sphere of radius R on the floor's
  boxes: a contact that penetrates, with an elliptic friction cone), and
- in twowheel (:func:`run_twowheel`): ``twowheel.simulate`` with a controller that sends no
  current, in the contact mode named by ``mode`` (``TWOWHEEL_MODES``: ``"rigid"``, the rolling
  wheel with plastic impacts at kinks of docs/terrain.md, and ``"compliant"``, the compliant
  contact with the axle free in the plane; a contact mode is one entry there, which changes the
  scenario the simulator is given, and every function here takes it as its ``mode`` argument).

:func:`compare` reports the differences of the trajectories (θ0, the axle's x and z) sample by
sample. This is a module of the package rather than a test helper so that the command above,
docs/terrain.md's numbers and benchmarks/compare.py's MuJoCo rows all use one definition of the
exported model's set-up; it imports ``mujoco`` only when a MuJoCo run is asked for.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from collections.abc import Callable
from typing import Any

import numpy as np

from ._core import (
    ActuatorParams,
    ContactParams,
    Controller,
    FloorProfile,
    FreeFloor,
    PlantParams,
    RobotParams,
    SimulationOptions,
)
from .export import MJCF_JOINTS, to_mjcf


@dataclasses.dataclass(frozen=True)
class Case:
    """An unactuated run from a given state.

    Attributes
    ----------
    name : str
    duration : float
        s.
    step : float
        The integration step of both simulators, s (twowheel's plant step and sample time,
        MuJoCo's timestep).
    initial_q, initial_dq : tuple of 5 float
        q = (θw, θ0, θ1, θ2, θ3), rad, and q̇, rad/s, as docs/conventions.md; the axle starts at
        x = R (θw + θ0) on the level floor.
    floor : FloorProfile or None
        None: the level floor.
    """

    name: str
    duration: float
    step: float
    initial_q: tuple = (0.0,) * 5
    initial_dq: tuple = (0.0,) * 5
    floor: FloorProfile | None = None

    def __post_init__(self):
        for field in ("duration", "step"):
            value = getattr(self, field)
            if not (isinstance(value, (int, float)) and np.isfinite(value) and value > 0):
                raise ValueError(f"Case.{field} must be a finite number > 0 s, got {value!r}")
        for field in ("initial_q", "initial_dq"):
            value = np.asarray(getattr(self, field), dtype=float)
            if value.shape != (5,) or not np.all(np.isfinite(value)):
                raise ValueError(f"Case.{field} must be 5 finite numbers, got {getattr(self, field)!r}")


def tilt_release(tilt: float = 0.05, duration: float = 2.0, step: float = 1e-4) -> Case:
    """The robot at rest on the level floor, the body tilted by ``tilt`` (rad), released."""
    return Case("tilt release", duration, step, initial_q=(0.0, float(tilt), 0.0, 0.0, 0.0))


def step_push(height: float = 0.01, edge: float = 0.3, speed: float = 0.5, duration: float = 1.0,
              step: float = 1e-4) -> Case:
    """The upright robot rolling at ``speed`` (m/s) towards a step up of ``height`` (m) at x =
    ``edge`` (m): every link upright and at rest relative to the others, the wheel rolling
    (θ̇w = speed / R), an equilibrium of the unactuated robot until the wheel meets the edge."""
    radius = RobotParams().wheel_radius
    return Case("step push", duration, step, initial_dq=(speed / radius, 0.0, 0.0, 0.0, 0.0),
                floor=FloorProfile().add_step(edge, height))


@dataclasses.dataclass(frozen=True)
class MujocoContact:
    """MuJoCo's contact between the wheel and the floor, set on every colliding geom.

    Attributes
    ----------
    solref : (float, float)
        (time constant, s; damping ratio): the contact's spring-damper, MuJoCo's standard form.
        A stiffer contact (smaller time constant) penetrates less; MuJoCo needs the time
        constant at least two timesteps.
    solimp : 5 floats
        (d0, dwidth, width m, midpoint, power): the impedance, MuJoCo's default.
    friction : float
        Sliding friction coefficient μ; high, so that the wheel rolls.
    cone : {"pyramidal", "elliptic"}
        MuJoCo's friction cone (MuJoCo's default is pyramidal; see docs/terrain.md).
    """

    solref: tuple = (0.002, 1.0)
    solimp: tuple = (0.9, 0.95, 0.001, 0.5, 2.0)
    friction: float = 2.0
    cone: str = "elliptic"


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Samples of a run at t = k·step.

    Attributes
    ----------
    time : ndarray (n,)
        s.
    theta0 : ndarray (n,)
        Body angle, rad.
    axle_x, axle_z : ndarray (n,)
        The axle's position, m.
    q : ndarray (n, 5)
        (θw, θ0, θ1, θ2, θ3), rad.
    """

    time: np.ndarray
    theta0: np.ndarray
    axle_x: np.ndarray
    axle_z: np.ndarray
    q: np.ndarray


def _frictionless_plant(params: RobotParams) -> PlantParams:
    plant = PlantParams.paper()
    plant.robot = params
    # Ideal current drivers with no friction: with zero current, no torque at all.
    plant.actuators = [ActuatorParams(torque_constant=a.torque_constant, current_limit=a.current_limit)
                       for a in plant.actuators]
    return plant


class _NoCurrent(Controller):
    """A controller that sends no current: the robot is unactuated."""

    def __init__(self, sample_time: float):
        super().__init__()
        self._sample_time = float(sample_time)

    def sample_time(self) -> float:
        return self._sample_time

    def reset(self, measurement) -> None:
        pass

    def update(self, measurement) -> np.ndarray:
        return np.zeros(4)

    def __deepcopy__(self, memo):
        return _NoCurrent(self._sample_time)


def with_contact(scenario: Any, contact: ContactParams) -> Any:
    """``scenario`` with ``options.contact = contact`` (the scenario is changed and returned)."""
    if not isinstance(contact, ContactParams):
        raise TypeError(f"contact must be a ContactParams, got {type(contact).__name__}")
    options = scenario.options.replace()
    options.contact = contact
    scenario.options = options
    return scenario


def _stiffer(contact: ContactParams, factor: float) -> ContactParams:
    """A copy of ``contact`` with its tyre and floor stiffness multiplied by ``factor``
    (``contact`` itself is left unchanged)."""
    return contact.replace(tyre_stiffness=contact.tyre_stiffness * factor,
                           floor_stiffness=contact.floor_stiffness * factor)


#: twowheel's contact modes by name: each takes the scenario the harness built and returns the
#: one to simulate. "rigid": the rolling wheel of docs/terrain.md (``ContactParams(compliant=False)``;
#: the default contact is compliant on a floor with features, such as the step push's);
#: "compliant": the compliant contact at its defaults (a rubber tyre on carpet, docs/terrain.md,
#: "The compliant contact"); "compliant_stiff": the same with the tyre and the floor 100 times
#: stiffer, the compliant contact near its rigid limit.
TWOWHEEL_MODES: dict[str, Callable[[Any], Any]] = {
    "rigid": lambda scenario: with_contact(scenario, ContactParams(compliant=False)),
    "compliant": lambda scenario: with_contact(scenario, ContactParams(compliant=True)),
    "compliant_stiff": lambda scenario: with_contact(scenario, _stiffer(ContactParams(compliant=True), 100.0)),
}



def default_robot() -> RobotParams:
    """The robot of every case unless one is given: the paper scenario's plant (Table 6 with the
    reflected rotor inertias of docs/controller.md, which the MJCF carries as armature)."""
    return PlantParams.paper().robot


def run_twowheel(case: Case, params: RobotParams | None = None, mode: str = "rigid") -> Trajectory:
    """``case`` in ``twowheel.simulate``, contact mode ``mode`` (a key of ``TWOWHEEL_MODES``),
    on ``params`` (:func:`default_robot` if None).

    The run may end early: when the body passes the horizontal (the fall angle is π/2) or the
    wheel would leave the floor (the rigid mode has no flight; the compliant mode's ends after
    its ``air_time_limit``); the trajectory is then shorter.
    """
    from .simulation import Scenario, simulate

    if mode not in TWOWHEEL_MODES:
        raise ValueError(f"mode must be one of {sorted(TWOWHEEL_MODES)}, got {mode!r}")
    params = default_robot() if params is None else params
    options = SimulationOptions(duration=case.duration, plant_step=case.step, fall_angle=np.pi / 2,
                                initial_q=np.asarray(case.initial_q, float),
                                initial_dq=np.asarray(case.initial_dq, float))
    scenario = Scenario(plant=_frictionless_plant(params), controller=_NoCurrent(case.step),
                        environment=FreeFloor(), options=options, name=case.name,
                        floor=case.floor if case.floor is not None else FloorProfile())
    result = simulate(TWOWHEEL_MODES[mode](scenario))
    return Trajectory(time=np.asarray(result.time), theta0=np.asarray(result.q[:, 1]),
                      axle_x=np.asarray(result.wheel_centre_x), axle_z=np.asarray(result.wheel_centre_z),
                      q=np.asarray(result.q))


def _import_mujoco():
    """MuJoCo, or an ImportError naming the extra that installs it."""
    try:
        import mujoco
    except ImportError as error:
        raise ImportError("the MuJoCo cross-check needs MuJoCo: pip install 'twowheel[mujoco]' "
                          "(or pip install mujoco)") from error
    return mujoco


def mujoco_model(params: RobotParams | None = None, floor: FloorProfile | None = None,
                 contact: MujocoContact = MujocoContact(), step: float = 1e-3, integrator: str = "RK4"):
    """The exported model loaded in MuJoCo with ``contact``, ``step`` (s) and ``integrator``
    (a name of ``mujoco.mjtIntegrator`` without its ``mjINT_`` prefix: "RK4", "Euler", ...)."""
    mujoco = _import_mujoco()

    params = default_robot() if params is None else params
    model = mujoco.MjModel.from_xml_string(to_mjcf(params, floor))
    model.opt.timestep = step
    model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{integrator.upper()}")
    model.opt.cone = getattr(mujoco.mjtCone, f"mjCONE_{contact.cone.upper()}")
    for i in range(model.ngeom):
        if model.geom_contype[i] or model.geom_conaffinity[i]:
            model.geom_solref[i] = contact.solref
            model.geom_solimp[i] = contact.solimp
            model.geom_friction[i, 0] = contact.friction
    return model


def initial_mujoco_state(case: Case, params: RobotParams | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(qpos, qvel) of the free-plane model, MuJoCo's order ``MJCF_JOINTS``, for the case's
    (q, q̇): x = R (θw + θ0), z = 0 (the axle at height R: the wheel just touching)."""
    radius = (default_robot() if params is None else params).wheel_radius
    rolling = np.zeros((7, 5))
    rolling[0, :2] = radius
    rolling[2, 1] = rolling[3, 0] = 1.0
    rolling[4:, 2:] = np.eye(3)
    return rolling @ np.asarray(case.initial_q, float), rolling @ np.asarray(case.initial_dq, float)


def run_mujoco(case: Case, params: RobotParams | None = None, contact: MujocoContact = MujocoContact(),
               integrator: str = "RK4") -> Trajectory:
    """``case`` in MuJoCo on the exported model (see :func:`mujoco_model`), a sample per step."""
    mujoco = _import_mujoco()

    params = default_robot() if params is None else params
    model = mujoco_model(params, case.floor, contact, case.step, integrator)
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = initial_mujoco_state(case, params)
    n = int(round(case.duration / case.step))
    qpos = np.empty((n + 1, model.nq))
    qpos[0] = data.qpos
    for k in range(1, n + 1):
        mujoco.mj_step(model, data)
        qpos[k] = data.qpos
    x, z, theta0, wheel = (qpos[:, MJCF_JOINTS.index(j)] for j in ("x", "z", "theta0", "wheel"))
    q = np.column_stack((wheel, theta0, qpos[:, 4:7]))
    return Trajectory(time=np.arange(n + 1) * case.step, theta0=theta0, axle_x=x,
                      axle_z=params.wheel_radius + z, q=q)


@dataclasses.dataclass(frozen=True)
class Comparison:
    """Two trajectories of one case over their common samples.

    Attributes
    ----------
    case : str
    mode : str
        twowheel's contact mode.
    duration : float
        s, the common span (twowheel's run may end early, see :func:`run_twowheel`).
    max_theta0_difference, max_axle_x_difference, max_axle_z_difference : float
        Largest |twowheel − MuJoCo| over the common span, rad, m, m.
    final : dict
        The last common sample's θ0 (rad), x, z (m) in each.
    """

    case: str
    mode: str
    duration: float
    max_theta0_difference: float
    max_axle_x_difference: float
    max_axle_z_difference: float
    final: dict

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def compare(case: Case, params: RobotParams | None = None, mode: str = "rigid",
            contact: MujocoContact = MujocoContact()) -> tuple[Comparison, Trajectory, Trajectory]:
    """Run ``case`` in twowheel (contact mode ``mode``) and in MuJoCo; their differences, and
    both trajectories (twowheel's first)."""
    ours = run_twowheel(case, params, mode)
    theirs = run_mujoco(case, params, contact)
    n = min(ours.time.size, theirs.time.size)
    if not np.allclose(ours.time[:n], theirs.time[:n], rtol=0, atol=1e-9):
        raise RuntimeError("the two runs are not sampled at the same times")

    def worst(a, b):
        return float(np.max(np.abs(a[:n] - b[:n])))

    final = {f"{who}_{what}": float(getattr(run, what)[n - 1])
             for who, run in (("twowheel", ours), ("mujoco", theirs)) for what in ("theta0", "axle_x", "axle_z")}
    comparison = Comparison(case=case.name, mode=mode, duration=float(ours.time[n - 1]),
                            max_theta0_difference=worst(ours.theta0, theirs.theta0),
                            max_axle_x_difference=worst(ours.axle_x, theirs.axle_x),
                            max_axle_z_difference=worst(ours.axle_z, theirs.axle_z), final=final)
    return comparison, ours, theirs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="twowheel against MuJoCo on the exported robot")
    parser.add_argument("--mode", default="rigid", choices=sorted(TWOWHEEL_MODES), help="twowheel's contact mode")
    parser.add_argument("--json", help="also write the comparisons to this file")
    args = parser.parse_args(argv)
    rows = []
    for case in (tilt_release(), step_push()):
        comparison = compare(case, mode=args.mode)[0]
        rows.append(comparison.as_dict())
        print(f"{case.name}: {comparison.duration:g} s compared; max |Δθ0| = {comparison.max_theta0_difference:.3g} rad, "
              f"max |Δx| = {comparison.max_axle_x_difference:.3g} m, max |Δz| = {comparison.max_axle_z_difference:.3g} m; "
              + ", ".join(f"{k} {v:.4g}" for k, v in comparison.final.items()))
    if args.json:
        from ._files import atomic_path

        with atomic_path(args.json) as tmp:
            tmp.write_text(json.dumps(rows, indent=2), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
