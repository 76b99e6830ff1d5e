"""The LQR baseline: the plant linearized about its upright equilibrium and a linear-quadratic
state-feedback design on it, run by the C++ :class:`~twowheel.LqrController`
(docs/controller.md, "The LQR baseline").

:func:`linearize` gives the continuous-time (A, B) of a scenario's plant (the motor torques as
inputs, the viscous part of the actuators' friction included, θ0 passive), as a
:class:`LinearPlant` that converts to a python-control ``StateSpace``. :func:`lqr_design`
weighs the state and the torques by Bryson's rule from stated allowed deviations
(:data:`ALLOWED_DEVIATIONS`, :data:`ALLOWED_TORQUES`) and returns an
:class:`~twowheel.LqrControllerConfig` ready to run.

The design is discrete by default: the controller holds its torques over Ts (zero-order hold),
so the ZOH discretization of (A, B) at Ts is the sampled loop the simulator runs, and the
discrete Riccati equation's K is optimal for it; ``method="continuous"`` solves the continuous
one (at 1 kHz the two differ by O(|λ| Ts), |λ| the fastest closed-loop pole). Both use scipy's
Riccati solvers (the ``lqr`` extra: ``pip install twowheel[lqr]``).
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any

import numpy as np

from ._core import LqrControllerConfig, RobotModel
from .simulation import Scenario

#: The state's labels (q then q̇), rad and rad/s.
STATE_LABELS = ("theta_w", "theta_0", "theta_1", "theta_2", "theta_3",
                "dtheta_w", "dtheta_0", "dtheta_1", "dtheta_2", "dtheta_3")
#: The inputs' labels: the motor torques, N·m.
INPUT_LABELS = ("tau_wheel", "tau_arm_1", "tau_arm_2", "tau_arm_3")

#: Bryson's rule's allowed deviations of the physical error z = (x, θ0, θ1, θ2, θ3, ẋ, θ̇0,
#: θ̇1, θ̇2, θ̇3): x = R(θw + θ0) the axle's travel. Travel 0.05 m (the carpets' scale is
#: centimetres; the paper controller's steady tracking error is below it), body 0.05 rad (the
#: paper scenario's start tilt), arm joints 0.05 rad, travel rate 0.1 m/s (the cruise speed),
#: body rate 0.5 rad/s, arm rates 1 rad/s. Units m, rad, m/s, rad/s.
ALLOWED_DEVIATIONS = (0.05, 0.05, 0.05, 0.05, 0.05, 0.1, 0.5, 1.0, 1.0, 1.0)
#: Bryson's rule's allowed torques, N·m: the motors' limits Kt·I_max of the paper plant
#: (2 N·m/A × 30 A on the wheel, 1 N·m/A × 20 A on each arm joint).
ALLOWED_TORQUES = (60.0, 20.0, 20.0, 20.0)

_EXTRA = "pip install 'twowheel[lqr]'"


def _require(module: str, purpose: str) -> Any:
    try:
        return __import__(module, fromlist=["_"])
    except ImportError as error:
        raise ImportError(f"{purpose} needs {module.split('.')[0]} (the 'lqr' extra: {_EXTRA})") from error


@dataclass(frozen=True)
class LinearPlant:
    """The continuous-time linearization ``d(δx)/dt = A δx + B δu`` about an equilibrium.

    Attributes
    ----------
    a : numpy.ndarray
        A, (10, 10), state x = (q, q̇) in rad and rad/s.
    b : numpy.ndarray
        B, (10, 4), inputs the motor torques (wheel, arm 1-3), N·m.
    q : numpy.ndarray
        The equilibrium configuration, (5,) rad.
    equilibrium_input : numpy.ndarray
        u_eq, (4,) N·m.
    wheel_radius : float
        R, m (the travel is R(θw + θ0)).
    joint_damping : numpy.ndarray
        The viscous friction included, (4,) N·m·s/rad.
    """

    a: np.ndarray
    b: np.ndarray
    q: np.ndarray
    equilibrium_input: np.ndarray
    wheel_radius: float
    joint_damping: np.ndarray
    state_labels: tuple[str, ...] = STATE_LABELS
    input_labels: tuple[str, ...] = INPUT_LABELS

    def to_state_space(self):
        """A python-control ``StateSpace(A, B, I, 0)`` with the state and input labels (the
        output is the state). ImportError naming the ``lqr`` extra without python-control."""
        control = _require("control", "LinearPlant.to_state_space")
        return control.ss(self.a, self.b, np.eye(10), np.zeros((10, 4)), states=list(self.state_labels),
                          inputs=list(self.input_labels), outputs=list(self.state_labels))

    def physical_map(self) -> np.ndarray:
        """C, (10, 10): z = C δx, the physical error (travel x = R(θw + θ0), the joints, their
        rates) of :data:`ALLOWED_DEVIATIONS`."""
        c = np.eye(10)
        c[0, :2] = c[5, 5:7] = self.wheel_radius
        return c


def _scenario_or_default(scenario: Scenario | None) -> Scenario:
    if scenario is None:
        from .simulation import paper_scenario

        return paper_scenario()
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a Scenario, got {type(scenario).__name__}")
    return scenario


def linearize(scenario: Scenario | None = None, *, friction: bool = True) -> LinearPlant:
    """The continuous-time (A, B) of ``scenario``'s plant about the upright equilibrium of its
    initial arm posture (``RobotModel.upright_equilibrium``), at rest on the level floor.

    The plant is the scenario's ``plant.robot`` (rigid bodies and rotor inertias) with the motor
    torques as inputs; with ``friction`` the viscous part of each actuator's friction (the mean
    of its two directions) is a damping at its joint. The Coulomb part is not linear and is
    left out (docs/controller.md, "The LQR baseline").

    Parameters
    ----------
    scenario : Scenario, optional
        Default :func:`twowheel.paper_scenario`.
    friction : bool
        Include the actuators' viscous friction.

    Returns
    -------
    LinearPlant
    """
    scenario = _scenario_or_default(scenario)
    if not isinstance(friction, bool):
        raise TypeError(f"friction must be a bool, got {type(friction).__name__} {friction!r}")
    robot = scenario.plant.robot
    model = RobotModel(robot)
    q = model.upright_equilibrium(np.asarray(scenario.options.initial_q, dtype=float))
    damping = np.zeros(4)
    if friction:
        damping = np.array([0.5 * (a.friction.viscous_pos + a.friction.viscous_neg) for a in scenario.plant.actuators])
    plant = model.linearize(q, None, damping)
    return LinearPlant(a=plant.a, b=plant.b, q=plant.q, equilibrium_input=plant.equilibrium_input,
                       wheel_radius=float(robot.wheel_radius), joint_damping=damping)


def _matrix(name: str, value: Any, shape: tuple[int, int]) -> np.ndarray:
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a {shape[0]}x{shape[1]} array of numbers, got {type(value).__name__}") from None
    if array.ndim == 1 and array.shape[0] == shape[0]:
        array = np.diag(array)  # a diagonal given as its entries
    if array.shape != shape:
        raise ValueError(f"{name} must have shape {shape} (or its diagonal, ({shape[0]},)), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} must be finite, got {array!r}")
    if not np.allclose(array, array.T, rtol=0, atol=1e-12 * max(1.0, float(np.abs(array).max()))):
        raise ValueError(f"{name} must be symmetric, got {array!r}")
    return 0.5 * (array + array.T)


def bryson_weights(plant: LinearPlant, deviations=ALLOWED_DEVIATIONS, torques=ALLOWED_TORQUES):
    """Bryson's rule: Q = Cᵀ diag(1/z_max²) C on the physical error z = C δx, R = diag(1/u_max²).

    Parameters
    ----------
    plant : LinearPlant
        Gives C (:meth:`LinearPlant.physical_map`).
    deviations : sequence of 10 float
        z_max: travel (m), θ0..θ3 (rad), travel rate (m/s), their rates (rad/s), each > 0.
    torques : sequence of 4 float
        u_max, N·m, each > 0.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        Q (10, 10) and R (4, 4).
    """
    for name, values, size in (("deviations", deviations, 10), ("torques", torques, 4)):
        array = np.asarray(values, dtype=float)
        if array.shape != (size,) or not np.all(np.isfinite(array)) or np.any(array <= 0):
            raise ValueError(f"{name} must be {size} finite numbers > 0, got {values!r}")
    c = plant.physical_map()
    q = c.T @ np.diag(1.0 / np.asarray(deviations, dtype=float) ** 2) @ c
    r = np.diag(1.0 / np.asarray(torques, dtype=float) ** 2)
    return q, r


def lqr_gain(plant: LinearPlant, q=None, r=None, *, method: str = "discrete", sample_time: float = 1e-3):
    """K (4, 10) minimizing ∫ δxᵀ Q δx + δuᵀ R δu (continuous) or its sum over samples of Ts
    with the ZOH discretization of (A, B) (discrete), with δu = −K δx.

    Parameters
    ----------
    plant : LinearPlant
    q : array_like, optional
        Q, (10, 10) symmetric positive semidefinite (or its diagonal); default Bryson's.
    r : array_like, optional
        R, (4, 4) symmetric positive definite (or its diagonal); default Bryson's.
    method : {"discrete", "continuous"}
    sample_time : float
        Ts, s, > 0 (the discrete design's).

    Returns
    -------
    numpy.ndarray
        K, (4, 10).
    """
    if method not in ("discrete", "continuous"):
        raise ValueError(f"method must be 'discrete' or 'continuous', got {method!r}")
    if isinstance(sample_time, bool) or not isinstance(sample_time, numbers.Real):
        raise TypeError(f"sample_time must be a finite number > 0 s, got {type(sample_time).__name__} {sample_time!r}")
    if not (math.isfinite(sample_time) and sample_time > 0):
        raise ValueError(f"sample_time must be a finite number > 0 s, got {sample_time!r}")
    sample_time = float(sample_time)
    default_q, default_r = bryson_weights(plant)
    q = default_q if q is None else _matrix("Q", q, (10, 10))
    r = default_r if r is None else _matrix("R", r, (4, 4))
    if np.linalg.eigvalsh(q).min() < -1e-12 * max(1.0, float(np.abs(q).max())):
        raise ValueError(f"Q must be positive semidefinite, its smallest eigenvalue is {np.linalg.eigvalsh(q).min():.3g}")
    if np.linalg.eigvalsh(r).min() <= 0:
        raise ValueError(f"R must be positive definite, its smallest eigenvalue is {np.linalg.eigvalsh(r).min():.3g}")
    linalg = _require("scipy.linalg", "lqr_gain")
    a, b = plant.a, plant.b
    if method == "continuous":
        p = linalg.solve_continuous_are(a, b, q, r)
        return np.linalg.solve(r, b.T @ p)
    ad, bd = zoh(a, b, sample_time)
    p = linalg.solve_discrete_are(ad, bd, q, r)
    return np.linalg.solve(r + bd.T @ p @ bd, bd.T @ p @ ad)


def zoh(a: np.ndarray, b: np.ndarray, sample_time: float) -> tuple[np.ndarray, np.ndarray]:
    """The zero-order-hold discretization (Ad, Bd) at ``sample_time`` (s): the exponential of
    the block matrix [[A, B], [0, 0]]·Ts."""
    linalg = _require("scipy.linalg", "zoh")
    n, m = b.shape
    block = np.zeros((n + m, n + m))
    block[:n, :n], block[:n, n:] = a, b
    e = linalg.expm(block * sample_time)
    return e[:n, :n], e[:n, n:]


def lqr_design(scenario: Scenario | None = None, q=None, r=None, *, method: str = "discrete",
               sample_time: float = 1e-3, friction: bool = True) -> LqrControllerConfig:
    """An :class:`~twowheel.LqrControllerConfig` for ``scenario``: K from :func:`lqr_gain` on
    :func:`linearize`'s plant, about the upright equilibrium of the initial arm posture, with
    the scenario's motion profile and (for a PaperControllerConfig) its torque constants,
    current limits and identified wheel friction.

    Parameters
    ----------
    scenario : Scenario, optional
        Default :func:`twowheel.paper_scenario`.
    q, r, method, sample_time
        As for :func:`lqr_gain` (default: Bryson's weights, the discrete design at 1 ms).
    friction : bool
        The actuators' viscous friction in the plant designed on.

    Returns
    -------
    LqrControllerConfig
    """
    scenario = _scenario_or_default(scenario)
    plant = linearize(scenario, friction=friction)
    k = lqr_gain(plant, q, r, method=method, sample_time=sample_time)
    config = LqrControllerConfig()
    config.sample_time = float(sample_time)
    config.wheel_radius = plant.wheel_radius
    config.equilibrium_q = plant.q
    config.equilibrium_torques = plant.equilibrium_input
    config.gain_wheel, config.gain_arm_1, config.gain_arm_2, config.gain_arm_3 = (row for row in k)
    paper = scenario.controller
    if hasattr(paper, "motion"):
        config.motion = paper.motion
    if hasattr(paper, "nominal_torque_constants"):
        config.nominal_torque_constants = paper.nominal_torque_constants
        config.current_limits = paper.current_limits
    if hasattr(paper, "rtob_friction"):
        config.wheel_friction = paper.rtob_friction
    if hasattr(paper, "motion_gains"):
        config.tracking_error_bound = paper.motion_gains.tracking_error_bound
    return config


def lqr_scenario(scenario: Scenario | None = None, **design: Any) -> Scenario:
    """``scenario`` (default the paper's) with its controller replaced by :func:`lqr_design`'s
    (keyword arguments go to it).

    On the paper scenario itself the LQR falls (at 5.39 s): it publishes the motion profile's
    reference as (53)'s x^ref, which keeps moving into the obstacle, so the force grows to
    229 N, as with ``obstacle_reference="motion"`` for the paper's controller
    (docs/reproduce.md, "Which x^ref"). On ``paper_scenario("wall")`` it completes (peak 65 N).
    """
    scenario = _scenario_or_default(scenario)
    return scenario.replace(controller=lqr_design(scenario, **design), name=f"{scenario.name} (LQR)")
