"""The paper scenario's plant in plain NumPy, as a careful user would write it without twowheel.

This is the yardstick ``compare.py`` times the package against. It implements, from the
equations in ``cpp/src/robot_model.cpp``, ``actuator.cpp``, ``friction.cpp``,
``environment.cpp`` and ``simulator.cpp`` (and docs/dynamics.md):

- the closed-form M(q), H(q, q̇), G(q) in absolute link angles, mapped to q by the constant
  T (vectorized: outer products for the 4×4 link block, no Python loops over links);
- the motors: Kt·clip(I, ±I_max) minus tanh-smoothed Coulomb plus viscous friction;
- the spring–damper obstacle of the paper (placed where the wheel's front is at 4.5 s,
  damping ramped over the first millimetre, pushing only);
- the sampled loop: the controller at Ts = 1 ms (zero-order hold), the plant integrated between
  samples either by a plain RK4 loop at the package's default plant step
  (``tw.SimulationOptions().plant_step``, h = Ts; the package's scheme, so trajectories can be
  compared to round-off) or by ``scipy.integrate.solve_ivp`` (RK45) from sample to sample.

The controller is **not** the paper's PaperController (observers, COG task, compliance: about
600 lines of C++). It is :class:`StateFeedbackController`, a discrete LQR about the upright
equilibrium of the paper's posture with gravity feed-forward and the paper's drive (0.1 m/s
from 2 s), the same object on both sides: here as plain NumPy, in the package as a
``twowheel.Controller`` subclass (:class:`PackageController`). It costs a fraction of the plant
(one 4×10 product per millisecond against 4 forward dynamics, one RK4 step), so the NumPy
timing is, if anything, flattered by the simpler controller.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

import twowheel as tw

#: The motors drive q[0] (wheel) and q[2..4] (arm joints); q[1], the body, is passive.
MOTOR_JOINTS = np.array([0, 2, 3, 4])


class NumpyPlant:
    """The robot, its motors and the obstacle, from a ``tw.PlantParams`` (SI units).

    Parameters are copied out as floats and arrays once; no twowheel call is made afterwards.
    """

    def __init__(self, plant: tw.PlantParams):
        robot = plant.robot
        self.radius = float(robot.wheel_radius)  # m
        self.gravity_acceleration = float(robot.gravity)  # m/s²
        masses = np.array([robot.body_mass, *robot.link_masses])  # kg, body and link tips
        self.lengths = np.array([robot.body_length, *robot.link_lengths])  # m
        self.inertias = np.array([robot.body_inertia, *robot.link_inertias])  # kg·m²
        # μ_j: the mass at or beyond link j, kg; μ_max(i,j) for the link block.
        self.outboard = np.cumsum(masses[::-1])[::-1]
        index = np.arange(4)
        self.outboard_max = self.outboard[np.maximum.outer(index, index)]
        self.length_products = np.outer(self.lengths, self.lengths)  # m²
        self.wheel_row_scale = self.radius * self.outboard * self.lengths  # kg·m²
        total_mass = masses.sum() + robot.wheel_mass
        self.wheel_wheel = total_mass * self.radius**2 + robot.wheel_inertia  # kg·m²
        self.rotor = np.zeros(5)
        self.rotor[MOTOR_JOINTS] = robot.rotor_inertias  # kg·m²
        # P = T q: absolute wheel angle φ = θw + θ0, absolute link angles α_j = θ0 + … + θj.
        self.to_absolute = np.array(
            [[1, 1, 0, 0, 0], [0, 1, 0, 0, 0], [0, 1, 1, 0, 0], [0, 1, 1, 1, 0], [0, 1, 1, 1, 1]],
            dtype=float,
        )
        self.wheel_jacobian = np.array([self.radius, self.radius, 0.0, 0.0, 0.0])  # m
        act = plant.actuators
        self.torque_constants = np.array([a.torque_constant for a in act])  # N·m/A
        self.current_limits = np.array([a.current_limit for a in act])  # A
        self.coulomb_pos = np.array([a.friction.coulomb_pos for a in act])  # N·m
        self.coulomb_neg = np.array([a.friction.coulomb_neg for a in act])
        self.viscous_pos = np.array([a.friction.viscous_pos for a in act])  # N·m·s/rad
        self.viscous_neg = np.array([a.friction.viscous_neg for a in act])
        self.velocity_band = np.array([a.friction.velocity_band for a in act])  # rad/s

    # --- rigid-body dynamics -------------------------------------------------------------
    def dynamics_terms(self, q, dq):
        """M (5,5) kg·m², H (5,) N·m and G (5,) N·m at q (5,) rad, dq (5,) rad/s."""
        alpha = np.cumsum(q[1:])  # absolute link angles, rad
        omega = np.cumsum(dq[1:])  # their rates, rad/s
        s, c = np.sin(alpha), np.cos(alpha)
        cos_diff = np.outer(c, c) + np.outer(s, s)  # cos(α_i − α_j)
        sin_diff = np.outer(s, c) - np.outer(c, s)  # sin(α_i − α_j)
        link_block = self.outboard_max * self.length_products
        ma = np.empty((5, 5))
        ma[0, 0] = self.wheel_wheel
        ma[0, 1:] = ma[1:, 0] = self.wheel_row_scale * c
        ma[1:, 1:] = link_block * cos_diff + np.diag(self.inertias)
        t = self.to_absolute
        m = t.T @ ma @ t
        m[np.diag_indices(5)] += self.rotor
        omega_sq = omega * omega
        h_abs = np.empty(5)
        h_abs[0] = -np.dot(self.wheel_row_scale * s, omega_sq)
        h_abs[1:] = (link_block * sin_diff) @ omega_sq
        g_abs = np.zeros(5)
        g_abs[1:] = -self.gravity_acceleration * self.outboard * self.lengths * s
        return m, t.T @ h_abs, t.T @ g_abs

    def forward_dynamics(self, q, dq, tau, wheel_force=0.0):
        """q̈ = M⁻¹ (τ + Jᵀ F − H − G), (5,) rad/s²."""
        m, h, g = self.dynamics_terms(q, dq)
        return np.linalg.solve(m, tau + wheel_force * self.wheel_jacobian - h - g)

    # --- motors and environment ----------------------------------------------------------
    def joint_torques(self, currents, dq):
        """τ (5,) N·m from the current references (4,) A at the joint velocities dq (5,)."""
        v = dq[MOTOR_JOINTS]
        sign = np.tanh(v / self.velocity_band)
        positive = v >= 0.0
        friction = np.where(positive, self.coulomb_pos, self.coulomb_neg) * sign + np.where(
            positive, self.viscous_pos, self.viscous_neg
        ) * v
        tau = np.zeros(5)
        tau[MOTOR_JOINTS] = (
            self.torque_constants * np.clip(currents, -self.current_limits, self.current_limits)
            - friction
        )
        return tau

    def state_derivative(self, t, x, currents, contact):
        """ẋ (10,) for x = (q, q̇), currents (4,) A held, the contact force at (t, q, q̇)."""
        q, dq = x[:5], x[5:]
        force = contact.wheel_force(t, q, dq) if contact is not None else 0.0
        return np.concatenate((dq, self.forward_dynamics(q, dq, self.joint_torques(currents, dq), force)))


@dataclass
class NumpyContact:
    """The paper's obstacle (eq. (52) on the wheel's actual position): K_e N/m, D_e N·s/m,
    placed where the wheel's front is at the first sample at or after ``start_time`` (s), acting
    over the sample intervals that start in [start_time, end_time) (decided in ``sample``)."""

    stiffness: float = 6000.0
    damping: float = 600.0
    radius: float = 0.2
    start_time: float = 4.5
    end_time: float = 5.0
    damping_depth: float = 1e-3  # m: the damper ramps in over the first millimetre
    surface: float = math.nan
    active: bool = False

    def reset(self):
        self.surface = math.nan
        self.active = False

    def sample(self, t, q):
        self.active = self.start_time <= t < self.end_time
        if math.isnan(self.surface) and t >= self.start_time:
            self.surface = self.radius * (q[0] + q[1]) + self.radius

    def wheel_force(self, t, q, dq):
        if not self.active or math.isnan(self.surface):
            return 0.0
        penetration = self.radius * (q[0] + q[1]) + self.radius - self.surface
        if penetration <= 0.0:
            return 0.0
        rate = self.radius * (dq[0] + dq[1])
        damping = self.damping * min(1.0, penetration / self.damping_depth)
        return min(0.0, -(self.stiffness * penetration + damping * rate))


# --- the controller used on both sides ---------------------------------------------------
class StateFeedbackController:
    """Discrete LQR at Ts about the upright equilibrium of the initial arm posture, with the
    gravity feed-forward of that equilibrium, driving the axle at ``drive_speed`` (m/s) from
    ``drive_start`` (s) as the paper's scenario does.

    currents (4,) A = u* − K (x − x_ref(t)), x = (q, q̇) measured.
    """

    def __init__(self, gains, equilibrium_state, equilibrium_currents, radius,
                 sample_time=1e-3, drive_start=2.0, drive_speed=0.1):
        self.gains = np.asarray(gains, dtype=float)  # (4,10) A per rad and per rad/s
        self.equilibrium_state = np.asarray(equilibrium_state, dtype=float)  # (10,)
        self.equilibrium_currents = np.asarray(equilibrium_currents, dtype=float)  # (4,) A
        self.radius = float(radius)  # m
        self.sample_time = float(sample_time)  # s
        self.drive_start = float(drive_start)  # s
        self.drive_speed = float(drive_speed)  # m/s

    def reference(self, t):
        """x_ref (10,): the equilibrium with the wheel rolling at the drive speed."""
        ref = self.equilibrium_state.copy()
        if t >= self.drive_start:
            rate = self.drive_speed / self.radius  # rad/s of θw + θ0; θ0 stays put
            ref[0] += rate * (t - self.drive_start)
            ref[5] = rate
        return ref

    def update(self, t, q, dq):
        error = np.concatenate((q, dq)) - self.reference(t)
        return self.equilibrium_currents - self.gains @ error


class PackageController(tw.Controller):
    """The same :class:`StateFeedbackController` run by ``twowheel.simulate`` (a GIL round trip
    per sample, as any Python controller)."""

    def __init__(self, law: StateFeedbackController):
        super().__init__()
        self.law = law

    def sample_time(self):
        return self.law.sample_time

    def reset(self, measurement):
        pass

    def update(self, measurement):
        return self.law.update(measurement.time, measurement.q, measurement.dq)


def design_state_feedback(plant: tw.PlantParams, posture, sample_time=1e-3):
    """LQR gains for :class:`StateFeedbackController` on the NumPy plant.

    The equilibrium keeps the arm joints at ``posture`` (3,) rad and tilts the body until the
    COG is over the axle (G_θ0 = 0); the arm motors hold gravity (u* = G/Kt). The plant is
    linearized by central differences without Coulomb friction (its tanh has a 1e-2 rad/s band
    the loop leaves at once) and discretized with the zero-order hold at Ts.
    """
    from scipy.linalg import expm, solve_discrete_are
    from scipy.optimize import brentq

    model = NumpyPlant(plant)

    def body_gravity(theta0):
        q = np.array([0.0, theta0, *posture])
        return model.dynamics_terms(q, np.zeros(5))[2][1]

    theta0 = brentq(body_gravity, -0.7, 0.7, xtol=1e-15)
    q_star = np.array([0.0, theta0, *posture])
    g_star = model.dynamics_terms(q_star, np.zeros(5))[2]
    u_star = g_star[MOTOR_JOINTS] / model.torque_constants
    x_star = np.concatenate((q_star, np.zeros(5)))

    model.coulomb_pos = model.coulomb_neg = np.zeros(4)

    def f(x, u):
        return model.state_derivative(0.0, x, u, None)

    a = np.zeros((10, 10))
    b = np.zeros((10, 4))
    for i in range(10):
        step = np.zeros(10)
        step[i] = 1e-6
        a[:, i] = (f(x_star + step, u_star) - f(x_star - step, u_star)) / 2e-6
    for j in range(4):
        step = np.zeros(4)
        step[j] = 1e-6
        b[:, j] = (f(x_star, u_star + step) - f(x_star, u_star - step)) / 2e-6
    # Zero-order hold: exp([[A, B], [0, 0]] Ts).
    block = np.zeros((14, 14))
    block[:10, :10], block[:10, 10:] = a, b
    phi = expm(block * sample_time)
    ad, bd = phi[:10, :10], phi[:10, 10:]
    weights = np.diag([10.0, 400.0, 100.0, 100.0, 100.0, 1.0, 10.0, 1.0, 1.0, 1.0])
    effort = np.diag([1.0, 1.0, 1.0, 1.0])
    p = solve_discrete_are(ad, bd, weights, effort)
    gains = np.linalg.solve(effort + bd.T @ p @ bd, bd.T @ p @ ad)
    return StateFeedbackController(gains, x_star, u_star, model.radius, sample_time)


# --- the two reference loops ------------------------------------------------------------
@dataclass
class ReferenceRun:
    time: np.ndarray  # (n,) s
    q: np.ndarray  # (n,5) rad
    currents: np.ndarray  # (n,4) A
    wheel_force: np.ndarray  # (n,) N
    fell: bool


def _sampled_loop(law: StateFeedbackController, contact: NumpyContact | None, initial_state, duration,
                  fall_angle, advance) -> ReferenceRun:
    """The controller sampled every Ts with its currents held (ZOH); ``advance(t, x, u)``
    integrates the plant from one sample to the next."""
    ts = law.sample_time
    samples = int(math.floor(duration / ts + 1e-9)) + 1
    x = np.array(initial_state, dtype=float)
    if contact is not None:
        contact.reset()
    time, qs, cs, fs = np.zeros(samples), np.zeros((samples, 5)), np.zeros((samples, 4)), np.zeros(samples)
    fell, n = False, samples
    for k in range(samples):
        t = k * ts
        q, dq = x[:5], x[5:]
        if contact is not None:
            contact.sample(t, q)
        u = law.update(t, q, dq)
        time[k], qs[k], cs[k] = t, q, u
        fs[k] = contact.wheel_force(t, q, dq) if contact is not None else 0.0
        if abs(q[1]) > fall_angle:
            fell, n = True, k + 1
            break
        if k + 1 == samples:
            break
        x = advance(t, x, u)
    return ReferenceRun(time[:n], qs[:n], cs[:n], fs[:n], fell)


def simulate_rk4(model: NumpyPlant, law: StateFeedbackController, contact: NumpyContact | None,
                 initial_state, duration, plant_step=None, fall_angle=0.8) -> ReferenceRun:
    """The sampled loop with a plain RK4 loop at ``plant_step`` (s) between samples; None: the
    package's default, ``tw.SimulationOptions().plant_step``."""
    if plant_step is None:
        plant_step = tw.SimulationOptions().plant_step
    substeps = round(law.sample_time / plant_step)
    h = law.sample_time / substeps
    f = model.state_derivative

    def advance(t, x, u):
        for i in range(substeps):
            ti = t + i * h
            k1 = f(ti, x, u, contact)
            k2 = f(ti + 0.5 * h, x + 0.5 * h * k1, u, contact)
            k3 = f(ti + 0.5 * h, x + 0.5 * h * k2, u, contact)
            k4 = f(ti + h, x + h * k3, u, contact)
            x = x + (h / 6.0) * (k1 + 2.0 * (k2 + k3) + k4)
        return x

    return _sampled_loop(law, contact, initial_state, duration, fall_angle, advance)


#: solve_ivp's tolerances: RK45 to 1e-8 relative, 1e-10 absolute (rad, rad/s). Over the first
#: second of reference_setup() (before the contact) RK45 at these agrees with RK4 at h = 0.125 ms
#: to 4.7e-10 rad; RK4 at the package's default h = 1 ms is 5.2e-7 rad from that run (at the
#: earlier default 0.25 ms: 7.8e-9), so RK45 here is the more accurate of the two.
SOLVE_IVP_RTOL = 1e-8
SOLVE_IVP_ATOL = 1e-10


def simulate_solve_ivp(model: NumpyPlant, law: StateFeedbackController, contact: NumpyContact | None,
                       initial_state, duration, fall_angle=0.8) -> ReferenceRun:
    """The sampled loop with ``solve_ivp(RK45)`` from each sample to the next (ZOH currents)."""
    from scipy.integrate import solve_ivp

    def advance(t, x, u):
        sol = solve_ivp(model.state_derivative, (t, t + law.sample_time), x, method="RK45", args=(u, contact),
                        rtol=SOLVE_IVP_RTOL, atol=SOLVE_IVP_ATOL)
        return sol.y[:, -1]

    return _sampled_loop(law, contact, initial_state, duration, fall_angle, advance)


def reference_setup(duration=10.0):
    """The plant, controller, contact and initial state of the reference scenario: the paper's
    plant, posture and obstacle with :class:`StateFeedbackController`: the obstacle as a wall on
    the wheel's actual position (tw.paper_scenario("wall")), the law NumpyContact mirrors; the
    state feedback publishes no position reference for the paper's (53).
    Returns (scenario for twowheel.simulate, NumpyPlant, law, NumpyContact, x0 (10,))."""
    scenario = tw.paper_scenario("wall")
    scenario.options.duration = duration
    posture = scenario.options.initial_q[2:]
    law = design_state_feedback(scenario.plant, posture, sample_time=1e-3)
    scenario.controller = PackageController(law)
    scenario.name = "paper plant, state feedback"
    model = NumpyPlant(scenario.plant)
    contact = NumpyContact(radius=model.radius)
    x0 = np.concatenate((scenario.options.initial_q, scenario.options.initial_dq))
    return scenario, model, law, contact, x0
