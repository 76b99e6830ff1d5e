"""The LQR baseline: the linearization against the nonlinear model, the design against
python-control's, and the closed loop on the paper scenario's start with realistic sensors."""

import sys

import numpy as np
import pytest

import twowheel as tw
from twowheel import lqr

control = pytest.importorskip("control")


def _plant(friction=True):
    return lqr.linearize(tw.paper_scenario(), friction=friction)


def _accelerations(model, q, dq, u, damping):
    tau = np.zeros(5)
    tau[[0, 2, 3, 4]] = u - damping * dq[[0, 2, 3, 4]]
    return model.forward_dynamics(q, dq, tau)


def test_linearize_matches_central_differences_of_forward_dynamics():
    scenario = tw.paper_scenario()
    plant = lqr.linearize(scenario)
    model = tw.RobotModel(scenario.plant.robot)
    q0, dq0, u0 = plant.q, np.zeros(5), plant.equilibrium_input
    # An equilibrium: the accelerations vanish at u_eq.
    assert np.abs(_accelerations(model, q0, dq0, u0, plant.joint_damping)).max() < 1e-12
    # Central differences with step h: the truncation error is h²/6·|f'''| (|f'''| below about
    # 1e3 here: ~2e-8) and the rounding 1e-16·|f|/h (|f| ~ 1e2 rad/s² at the perturbed state's
    # scale: ~1e-9), so 1e-6 (relative to 1 + |entry|) fails on any wrong term.
    h = 1e-4
    x0 = np.concatenate([q0, dq0])
    for i in range(10):
        e = np.zeros(10)
        e[i] = h
        f = [_accelerations(model, (x0 + s * e)[:5], (x0 + s * e)[5:], u0, plant.joint_damping) for s in (1, -1)]
        column = (f[0] - f[1]) / (2 * h)
        np.testing.assert_allclose(plant.a[5:, i], column, rtol=1e-6, atol=1e-6, err_msg=f"A column {i}")
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        column = (_accelerations(model, q0, dq0, u0 + e, plant.joint_damping)
                  - _accelerations(model, q0, dq0, u0 - e, plant.joint_damping)) / (2 * h)
        np.testing.assert_allclose(plant.b[5:, j], column, rtol=1e-6, atol=1e-9, err_msg=f"B column {j}")
    # ẋ = (q̇, q̈): A = [[0, I], ...], B = [[0], ...].
    assert np.array_equal(plant.a[:5, :5], np.zeros((5, 5)))
    assert np.array_equal(plant.a[:5, 5:], np.eye(5))
    assert np.array_equal(plant.b[:5], np.zeros((5, 4)))


def test_the_locked_arm_plant_has_one_unstable_pair_the_wheeled_pendulum_rate():
    """With the arm joints held (their torques chosen to keep q̈_arm = 0) and the wheel torque
    at u_eq, the (θw, θ0) plant is the wheeled inverted pendulum. In the absolute angles
    (φ = θw + θ0, θ0) its linear equations at the upright COG are
    [[a + Jr, m R L − Jr], [m R L − Jr, Ja + Jr]] q̈ = [[0, 0], [0, m g L]] q, a = M R² + I_w,
    m, L the carried mass and its COG's distance from the axle, Ja = Σ m_i |p_i|² + Σ I_i their
    inertia about it, Jr the wheel's rotor inertia (on the relative angle θw = φ − θ0): so
    λ² = m g L (a + Jr) / ((a + Jr)(Ja + Jr) − (m R L − Jr)²), and 0 twice."""
    scenario = tw.paper_scenario()
    plant = lqr.linearize(scenario, friction=False)
    p = scenario.plant.robot
    model = tw.RobotModel(p)
    wb, arm = [0, 1], [2, 3, 4]
    a21, b2 = plant.a[5:, :5], plant.b[5:]
    # The arm torques that keep the arm joints still: u_arm = −B_aa⁻¹ A_a,wb δq_wb (no rates in
    # A's velocity block without friction).
    u_arm = -np.linalg.solve(b2[arm][:, 1:], a21[arm][:, wb])
    reduced = a21[np.ix_(wb, wb)] + b2[wb][:, 1:] @ u_arm
    locked = np.block([[np.zeros((2, 2)), np.eye(2)], [reduced, np.zeros((2, 2))]])
    eigenvalues = np.linalg.eigvals(locked)

    positions = model.mass_positions(plant.q)[1:] - model.mass_positions(plant.q)[0]  # rel. the axle
    masses = np.array([p.body_mass, *p.link_masses])
    m = masses.sum()
    cog = masses @ positions / m
    assert abs(cog[0]) < 1e-12  # the equilibrium: the COG above the axle
    length = cog[1]
    inertia = masses @ (positions ** 2).sum(axis=1) + p.body_inertia + sum(p.link_inertias)
    a = (m + p.wheel_mass) * p.wheel_radius ** 2 + p.wheel_inertia
    jr = p.rotor_inertias[0]
    rate = np.sqrt(m * p.gravity * length * (a + jr)
                   / ((a + jr) * (inertia + jr) - (m * p.wheel_radius * length - jr) ** 2))
    unstable = eigenvalues[eigenvalues.real > 1e-6]
    assert unstable.size == 1 and abs(unstable[0].imag) < 1e-9
    assert unstable[0].real == pytest.approx(rate, rel=1e-9)
    assert np.sort(eigenvalues.real)[0] == pytest.approx(-rate, rel=1e-9)
    # With the arm free under constant torques its links are inverted pendulums too.
    assert np.sum(np.linalg.eigvals(plant.a).real > 1e-6) == 4


def test_linearize_refuses_a_point_that_is_not_an_equilibrium():
    model = tw.RobotModel()
    with pytest.raises(ValueError, match=r"q is not an equilibrium: the passive body row's gravity torque is .* N·m"):
        model.linearize([0, 0.05, 0.8, -1.4, 0.6])
    q = model.upright_equilibrium([0, 0.05, 0.8, -1.4, 0.6])
    with pytest.raises(ValueError, match=r"dq is not an equilibrium's.*at index 1"):
        model.linearize(q, [0, 0.1, 0, 0, 0])
    with pytest.raises(ValueError, match="q must have 5 elements"):
        model.linearize([0, 0])
    with pytest.raises(ValueError, match="joint_damping must be >= 0"):
        model.linearize(q, None, [-1, 0, 0, 0])
    # Rolling at a constant rate is an equilibrium: the same A but for the rate terms.
    rolling = model.linearize(q, [2.0, 0, 0, 0, 0])
    np.testing.assert_allclose(rolling.a[5:, :5], model.linearize(q).a[5:, :5], rtol=1e-12, atol=1e-12)


def test_state_space_and_the_missing_extra(monkeypatch):
    plant = _plant()
    system = plant.to_state_space()
    assert isinstance(system, control.StateSpace)
    np.testing.assert_array_equal(system.A, plant.a)
    np.testing.assert_array_equal(system.B, plant.b)
    assert system.state_labels[1] == "theta_0" and system.input_labels[0] == "tau_wheel"
    monkeypatch.setitem(sys.modules, "control", None)
    with pytest.raises(ImportError, match=r"control \(the 'lqr' extra"):
        plant.to_state_space()


@pytest.mark.parametrize("method", ["continuous", "discrete"])
def test_the_design_is_python_controls_and_stabilizes(method):
    plant = _plant()
    q, r = lqr.bryson_weights(plant)
    k = lqr.lqr_gain(plant, q, r, method=method)
    if method == "continuous":
        expected, _, _ = control.lqr(plant.a, plant.b, q, r)
    else:
        ad, bd = lqr.zoh(plant.a, plant.b, 1e-3)
        expected, _, _ = control.dlqr(ad, bd, q, r)
        assert np.abs(np.linalg.eigvals(ad - bd @ k)).max() < 1  # Schur: the sampled loop is stable
        # ZOH against python-control's c2d.
        discrete = control.c2d(plant.to_state_space(), 1e-3, method="zoh")
        np.testing.assert_allclose(ad, discrete.A, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(k, expected, rtol=1e-6, atol=1e-6 * np.abs(expected).max())
    assert np.linalg.eigvals(plant.a - plant.b @ k).real.max() < 0  # Hurwitz


def test_bad_design_input_names_the_argument():
    plant = _plant()
    q, r = lqr.bryson_weights(plant)
    with pytest.raises(ValueError, match="Q must be positive semidefinite"):
        lqr.lqr_gain(plant, -q, r)
    with pytest.raises(ValueError, match="R must be positive definite"):
        lqr.lqr_gain(plant, q, np.zeros(4))
    with pytest.raises(ValueError, match=r"Q must have shape \(10, 10\)"):
        lqr.lqr_gain(plant, np.eye(3), r)
    with pytest.raises(ValueError, match=r"R must have shape \(4, 4\)"):
        lqr.lqr_gain(plant, q, np.eye(5))
    with pytest.raises(ValueError, match="R must be symmetric"):
        lqr.lqr_gain(plant, q, np.triu(np.ones((4, 4))))
    with pytest.raises(ValueError, match="Q must be finite"):
        lqr.lqr_gain(plant, np.full((10, 10), np.nan), r)
    with pytest.raises(ValueError, match="method must be 'discrete' or 'continuous'"):
        lqr.lqr_gain(plant, method="exact")
    with pytest.raises(ValueError, match="deviations must be 10 finite numbers > 0"):
        lqr.bryson_weights(plant, deviations=[0.1] * 9)
    with pytest.raises(TypeError, match="scenario must be a Scenario"):
        tw.lqr_design("paper")
    config = tw.LqrControllerConfig()
    with pytest.raises(ValueError, match="current_limits\\[0\\] must be > 0"):
        tw.LqrController(config.replace(current_limits=(0, 20, 20, 20)))
    with pytest.raises(ValueError, match="gain_wheel must be finite"):
        tw.LqrController(config.replace(gain_wheel=[np.nan] + [0] * 9))


def _level_floor_run(sensors, seed=0):
    scenario = tw.lqr_scenario(tw.paper_scenario()).replace(environment=tw.FreeFloor())
    if sensors == "realistic":
        scenario.options = tw.realistic_sensors(scenario.options, seed)
    return scenario, tw.simulate(scenario)


@pytest.mark.parametrize("sensors,seed", [("ideal", 0), ("realistic", 0), ("realistic", 7)])
def test_the_lqr_balances_the_paper_start_and_follows_0_1_m_per_s(sensors, seed):
    """From the paper scenario's start (θ0 = 0.05 rad, 0.125 rad from the upright equilibrium of
    its arm posture) the LQR balances and, from 2 s, follows the 0.1 m/s profile on the level
    floor. The bound on the tracking error is derived: with the realistic IMU's biases b
    (θ0: 1e-3 rad, θ̇0: 0.05 °/s) the loop settles where A δx + B (−K (δx + b)) = 0, so the
    travel error in the cruise is e_ss = R (δθw + δθ0) of δx = (A − BK)⁻¹ B K b (−2.3 mm); the
    ideal sensors' is zero. The cruise's mean error stays within 0.3 mm of e_ss (the ramp's
    residual and the continuous model of the sampled loop), every sample within 1 mm of it
    (the noise: about 0.14 mm standard deviation measured)."""
    scenario, result = _level_floor_run(sensors, seed)
    assert result.outcome == "completed"
    plant = lqr.linearize(scenario)
    gain = tw.LqrController(scenario.controller).gain
    bias = np.zeros(10)
    if sensors == "realistic":
        bias[1] = scenario.options.sensors.angle_bias[1]
        bias[6] = scenario.options.sensors.rate_bias[1]
    dx = np.linalg.solve(plant.a - plant.b @ gain, plant.b @ gain @ bias)
    predicted = plant.wheel_radius * (dx[0] + dx[1])
    if sensors == "realistic":
        assert -3e-3 < predicted < -1.5e-3
    q = result.states
    travel = plant.wheel_radius * (q[0] + q[1])
    reference = result.outputs[list(result.output_labels).index("wheel_reference_position")]
    cruise = result.time > scenario.controller.motion.start_time + 4.0
    error = (travel - reference)[cruise]
    assert abs(error.mean() - predicted) < 3e-4
    assert np.abs(error - predicted).max() < 1e-3
    # Balanced: the body at its equilibrium, the arm at its posture, the torque within limits.
    assert abs(q[1][-1] - plant.q[1]) < 5e-3
    np.testing.assert_allclose(q[2:5, -1], plant.q[2:], atol=5e-3)
    assert np.all(np.abs(result.inputs[0]) <= 30.0)
    assert travel[-1] - travel[0] > 0.7


def test_the_lqr_controller_runs_bitwise_again_and_pickles():
    import pickle

    scenario = tw.lqr_scenario(tw.paper_scenario())
    scenario.options.duration = 3.0
    first, second = tw.simulate(scenario), tw.simulate(pickle.loads(pickle.dumps(scenario)))
    assert np.array_equal(first.states, second.states)
    controller = tw.LqrController(scenario.controller)
    copied = pickle.loads(pickle.dumps(controller))
    assert np.array_equal(copied.gain, controller.gain) and copied.gain.shape == (4, 10)
    assert controller.signal_names()[:3] == ["reference_position", "wheel_reference_position",
                                             "wheel_reference_velocity"]


def test_the_design_takes_any_real_sample_time():
    design = tw.lqr_design(sample_time=np.float32(1e-3))
    assert design.sample_time == pytest.approx(1e-3, rel=1e-7)
    with pytest.raises(TypeError, match="sample_time must be a finite number > 0 s, got bool True"):
        tw.lqr_design(sample_time=True)


def test_on_the_paper_scenario_the_lqrs_reference_keeps_the_push_on_and_it_falls():
    # The LQR publishes the motion profile's reference as (53)'s x^ref (the "motion" reading).
    on_the_reference = tw.simulate(tw.lqr_scenario())
    assert on_the_reference.fell and 5.0 < on_the_reference.fall_time < 5.6
    assert np.abs(on_the_reference.wheel_force).max() > 200.0
    on_the_wall = tw.simulate(tw.lqr_scenario(tw.paper_scenario("wall")))
    assert on_the_wall.outcome == "completed" and np.abs(on_the_wall.wheel_force).max() < 100.0
