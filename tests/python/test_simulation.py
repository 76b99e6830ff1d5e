"""The closed-loop simulator from Python: scenarios, results, subclassing, errors, determinism."""

import pickle
import traceback

import numpy as np
import pytest

import twowheel as tw


@pytest.fixture(scope="module")
def paper_result():
    return tw.simulate(tw.paper_scenario())


def test_paper_scenario_runs_and_the_robot_stays_up(paper_result):
    r = paper_result
    n = round(10.0 / 1e-3) + 1
    assert not r.fell and r.fall_time is None
    for name in ("time", "wheel_force", "wheel_force_estimate", "wheel_torque", "body_angle"):
        value = getattr(r, name)
        assert value.shape == (n,) and value.dtype == np.float64, name
    assert r.q.shape == (n, 5) and r.currents.shape == (n, 4) and r.cog.shape == (n, 2)
    contact = (r.time >= 4.5) & (r.time < 5.0)
    assert r.wheel_force[contact].min() < -10.0  # the wheel did press on the obstacle
    assert np.all(r.wheel_force[~contact] == 0.0)


def _recovery_after_contact(result, tolerance=1e-3):
    """s after the contact's end from which θ0 stays within `tolerance` (rad) of its cruise
    value, its mean over the run's last second (None: not by the end of the run). The default
    controller is still in the start's slow transient just before the contact (θ0 = 1.1e-3 rad
    there), so its value then is no value to return to."""
    t, theta0 = result.time, result.body_angle
    before = np.mean(theta0[t >= t[-1] - 1.0])
    away = np.flatnonzero((t >= 4.5) & (np.abs(theta0 - before) > tolerance))
    return None if away[-1] + 1 >= t.size else max(0.0, t[away[-1] + 1] - 5.0)


def test_the_robot_recovers_from_both_contact_models():
    # docs/reproduce.md: the wall returns θ0 within 1 mrad of the cruise 4.56 s after the
    # contact without the motion loop's load integral (a claim of that design, by name: the
    # integral adds the loop's slowest mode, and the default takes 6.9 s); the paper's (53)
    # pushes the wheel back 30 cm and the default's motion loop needs 9.0 s to catch up (8.2 s
    # without the integral). Both 16 s, so the last second is the cruise.
    wall = tw.paper_scenario("wall")
    wall.controller = wall.controller.replace(
        motion_gains=tw.MotionGains.robot_design_without_integral())
    wall.options.duration = 16.0
    assert _recovery_after_contact(tw.simulate(wall)) < 5.0
    reference = tw.paper_scenario()
    reference.options.duration = 16.0
    result = tw.simulate(reference)
    assert result.outcome == "completed"
    assert _recovery_after_contact(result) < 10.0


def first_order_lag(signal, gain, dt):
    """The true signal through the observers' g/(s+g), discretized like them."""
    a = np.exp(-gain * dt)
    out = np.zeros_like(signal)
    for k in range(1, signal.size):
        out[k] = a * out[k - 1] + (1 - a) * signal[k]
    return out


def test_rtob_follows_the_true_environment_torque_during_contact(paper_result):
    r = paper_result
    true_torque = 0.2 * r.wheel_force  # R·F, N·m
    lagged = first_order_lag(true_torque, 30.0, r.sample_time)
    window = (r.time >= 4.5) & (r.time < 5.5)
    estimate = -r.reaction_torque_estimate  # τ̂_reac ≈ −R·F
    peak = np.max(np.abs(true_torque[window]))
    rms = np.sqrt(np.mean((estimate[window] - lagged[window]) ** 2))
    print(f"RTOB vs lagged true torque over 4.5-5.5 s: RMS {rms:.4f} N·m, {rms / peak:.2%} of the peak {peak:.2f} N·m")
    assert rms < 0.05 * peak


def test_same_scenario_gives_bitwise_the_same_result_also_after_pickling(paper_result):
    scenario = tw.paper_scenario()
    again = tw.simulate(scenario)
    clone = tw.simulate(pickle.loads(pickle.dumps(scenario)))
    for other in (again, clone):
        np.testing.assert_array_equal(other.q, paper_result.q)
        np.testing.assert_array_equal(other.currents, paper_result.currents)


def test_seeded_noise_is_reproducible_and_the_seed_matters():
    scenario = tw.paper_scenario()
    scenario.options.duration = 1.0
    scenario.options.noise.angle_std = [1e-4] * 5
    scenario.options.noise.rate_std = [1e-3] * 5
    scenario.options.noise.seed = 7
    a, b = tw.simulate(scenario), tw.simulate(scenario)
    np.testing.assert_array_equal(a.measured_dq, b.measured_dq)
    scenario.options.noise.seed = 8
    assert not np.array_equal(a.measured_dq, tw.simulate(scenario).measured_dq)


class PythonDrag(tw.Environment):
    """ConstantWheelForce(-10, 3) written in Python: switched in sample(), as the C++ one is."""

    def reset(self):
        self.on = False

    def sample(self, time, q, dq):
        self.on = time >= 3.0

    def wheel_force(self, time, q, dq):
        return -10.0 if self.on else 0.0


def test_a_python_environment_equals_its_cpp_twin():
    base = tw.paper_scenario().replace(environment=tw.ConstantWheelForce(-10.0, 3.0))
    base.options.duration = 4.0
    cpp = tw.simulate(base)
    py = tw.simulate(base.replace(environment=PythonDrag()))
    np.testing.assert_array_equal(cpp.q, py.q)


class SampledDrag(tw.Environment):
    """ConstantWheelForce(force, start) with the switch decided once per sample, in sample()."""

    def __init__(self, force, start):
        super().__init__()
        self.force, self.start, self.on = force, start, False

    def reset(self):
        self.on = False

    def sample(self, time, q, dq):
        self.on = time >= self.start

    def wheel_force(self, time, q, dq):
        return self.force if self.on else 0.0


def plant_step_changes(environment):
    """max |Δq| (rad) of the paper robot under ``environment()`` for 6 s as the plant step goes
    from the default (1 ms) to 1/2, and from 1/2 to 1/4 of it."""
    runs = []
    for fraction in (1, 2, 4):
        scenario = tw.paper_scenario().replace(environment=environment())
        scenario.options.duration = 6.0
        scenario.options.plant_step /= fraction
        runs.append(tw.simulate(scenario))
    return [float(np.max(np.abs(a.q - b.q))) for a, b in zip(runs, runs[1:])]


# A drag switched on at a sample instant (3 s = 3000 Ts) starts at a step boundary, so RK4 can
# integrate it as accurately as the run without it (tests/cpp/closed_loop_test.cpp: second order at
# least, the default within one count of a 17-bit encoder, 2π/2¹⁷ = 4.8e-5 rad). Decided in
# sample(), it is: changes 1.82e-5 and 1.89e-6 rad (ratio 9.6), as without the drag. Decided
# from each RK4 stage's time, as ConstantWheelForce once did, the last stage of the step ending
# at 3 s is evaluated at t_k + h, which in floating point is 3.0 (h = 1, 0.25 ms) or just past
# it (0.5 ms), so already "on": h/6 of a step's impulse too early, an error of first order
# (changes 6.68e-5, 3.32e-5 rad, ratio 2.0; at 1 ms about 1.3e-4 rad from the converged run).
# So the built-in environments switch in sample(), and both tests below hold.
def test_a_force_switched_at_a_sample_instant_in_sample_converges_like_the_smooth_run():
    changes = plant_step_changes(lambda: SampledDrag(-10.0, 3.0))
    assert changes[0] / changes[1] > 4.0, changes
    assert 4.0 / 3.0 * changes[0] < 2 * np.pi / 2**17, changes


def test_constant_wheel_force_switched_at_a_sample_instant_converges_like_the_smooth_run():
    changes = plant_step_changes(lambda: tw.ConstantWheelForce(-10.0, 3.0))
    assert changes[0] / changes[1] > 4.0, changes
    assert 4.0 / 3.0 * changes[0] < 2 * np.pi / 2**17, changes


class OpenLoop(tw.Controller):
    def __init__(self, fail_at=None, value=0.0):
        super().__init__()
        self.fail_at, self.value, self.calls = fail_at, value, 0

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        self.calls = 0

    def update(self, measurement):
        self.calls += 1
        if self.fail_at is not None and measurement.time >= self.fail_at:
            raise KeyError("controller gave up")
        return [self.value, 0.0, 0.0, 0.0]


def test_a_python_controller_runs_and_an_unactuated_robot_falls():
    scenario = tw.paper_scenario().replace(controller=OpenLoop())
    result = tw.simulate(scenario)
    assert result.fell and 0.1 < result.fall_time < 3.0
    assert result.time[-1] == pytest.approx(result.fall_time)
    assert scenario.controller.calls == 0  # the run updated its own copy
    assert np.all(np.isnan(result.body_angle_command))  # no signals from a Python controller


def test_a_python_controllers_exception_reaches_the_caller_with_its_traceback():
    controller = OpenLoop(fail_at=0.05)
    scenario = tw.paper_scenario().replace(controller=controller)
    with pytest.raises(KeyError, match="controller gave up") as info:
        tw.simulate(scenario)
    assert "update" in [frame.name for frame in traceback.extract_tb(info.value.__traceback__)]
    controller.fail_at = None  # the objects stay usable
    scenario.options.duration = 0.1
    assert tw.simulate(scenario).time.size == 101


def test_non_finite_currents_raise_simulation_error_naming_the_step():
    scenario = tw.paper_scenario().replace(controller=OpenLoop(value=np.nan))
    with pytest.raises(tw.SimulationError, match=r"current\[0\] = nan at step 0 \(t = 0 s\)"):
        tw.simulate(scenario)


class BrokenFloor(tw.Environment):
    def wheel_force(self, time, q, dq):
        return float("nan") if time > 0.02 else 0.0


def test_a_non_finite_environment_force_raises_simulation_error():
    scenario = tw.paper_scenario().replace(environment=BrokenFloor())
    with pytest.raises(tw.SimulationError, match=r"environment returned wheel_force = nan at t = 0.02"):
        tw.simulate(scenario)


def test_a_controller_at_another_sample_time_runs_with_the_default_plant_step():
    # plant_step is the largest step: a 0.5 ms controller takes one 0.5 ms step a sample, a
    # 2.5 ms one three of 0.833 ms.
    for sample_time, step in ((5e-4, 5e-4), (2.5e-3, 2.5e-3 / 3)):
        scenario = tw.paper_scenario()
        scenario.controller.sample_time = sample_time
        scenario.options.duration = 0.2
        result = tw.simulate(scenario)
        assert result.sample_time == sample_time and result.plant_step == pytest.approx(step, rel=1e-15)
        assert result.outcome == "completed"
        np.testing.assert_allclose(np.diff(result.time), sample_time, rtol=1e-9)


def test_bad_scenarios_are_rejected_up_front():
    scenario = tw.paper_scenario()
    scenario.options.plant_step = 1e-12
    with pytest.raises(ValueError, match="plant_step must be >= sample_time / 1e"):
        tw.simulate(scenario)
    with pytest.raises(TypeError, match="scenario.controller must be a PaperControllerConfig, an LqrControllerConfig or a Controller"):
        tw.simulate(tw.paper_scenario().replace(controller="paper"))
    with pytest.raises(TypeError, match="Scenario has no field 'robot'"):
        tw.paper_scenario().replace(robot=tw.RobotParams())
    config = tw.PaperControllerConfig()
    config.dob_gain = -1.0
    with pytest.raises(ValueError, match="dob_gain must be a finite number > 0, got -1"):
        tw.simulate(tw.paper_scenario().replace(controller=config))
    with pytest.raises(TypeError, match="unexpected keyword argument 'kd'"):
        tw.BalanceGains(kd=1.0)


def test_configs_round_trip_and_compare():
    config = tw.PaperControllerConfig()
    config.balance = tw.BalanceGains.paper_printed()
    config.nominal_inertias = (0.6, 0.15, 0.1, 0.06)
    assert pickle.loads(pickle.dumps(config)) == config
    assert config != tw.PaperControllerConfig()
    config.balance.kpd = 5.0  # nested fields are live references
    assert config.balance.kpd == 5.0
    assert "kpd=5.0" in repr(config)


def test_result_tables_and_figures(paper_result, tmp_path):
    frame = paper_result.to_pandas()
    assert frame.index.name == "time (s)" and "theta_0" in frame and "wheel_force" in frame
    import matplotlib

    matplotlib.use("Agg")
    axes = paper_result.plot()
    assert [a.get_ylabel() for a in axes] == ["body angle (rad)", "wheel torque (N·m)", "force on the wheel (N)"]
    assert axes[-1].get_xlabel() == "time (s)"
    t, q = paper_result
    assert t is paper_result.time and q is paper_result.q


def compliance_tracking_error(compliance, force):
    """Largest |x − (x_cmd − x_e)| after a force step, with x_e = (27)'s response to F_env."""
    from scipy import signal

    scenario = tw.paper_scenario().replace(environment=tw.ConstantWheelForce(-force, 3.0))
    scenario.controller.motion.start_time = float("inf")
    scenario.controller.compliance = tw.ComplianceParams.from_response(10.0, 1.0, compliance)
    scenario.options.duration = 6.0
    r = tw.simulate(scenario)
    assert not r.fell
    w, z = 10.0, 1.0
    _, x_e, _ = signal.lsim(signal.lti([compliance * w * w], [1.0, 2 * z * w, w * w]), r.environment_force_estimate, r.time)
    window = r.time >= 3.0
    error = np.max(np.abs(r.wheel_position[window] - (r.wheel_position_command[window] - x_e[window])))
    return error, np.max(x_e[window])


def test_the_wheel_yields_to_a_force_step_as_26_27_say():
    # (26): x = PD-tracking of x_cmd − ω²/(s² + 2ζωs + ω²)·C·F_env. The position loop is not
    # ideal: the force step itself is rejected by the DOB within ~1/g_ob, leaving a transient
    # tracking error of ~0.4 mm for 5 N. The compliance's deflection must dominate that error for
    # (26) to describe the response, so the test uses C = 1e-2 m/N (50 mm at 5 N).
    error, deflection = compliance_tracking_error(1e-2, 5.0)
    table5_error, table5_deflection = compliance_tracking_error(1e-4, 5.0)
    print(
        f"C = 1e-2 m/N: deflection {deflection * 1e3:.2f} mm, largest deviation from (26)-(27) "
        f"{error * 1e3:.3f} mm ({error / deflection:.1%}); Table 5's C = 1e-4: "
        f"{table5_deflection * 1e3:.3f} mm, deviation {table5_error * 1e3:.3f} mm"
    )
    assert error < 0.05 * deflection


def body_angle_deviation(gains, natural_frequency, damping_ratio, dob_gain):
    """Largest |θ0 − (the second-order response with ωn, ζ)| from θ0(0) = 0.01 rad, as a fraction
    of θ0(0), for the robot where (16)-(17)'s assumptions hold: a single pendulum (1 g arm links
    held rigid), the wheel's acceleration imposed (DOB at `dob_gain`), no position loop."""
    from scipy import signal

    robot = tw.RobotParams(link_masses=(1e-3, 1e-3, 1e-3), rotor_inertias=(0.5, 0.05, 0.05, 0.05))
    scenario = tw.paper_scenario().replace(environment=tw.FreeFloor())
    scenario.plant.robot = robot
    config = scenario.controller
    config.model = robot
    config.arm_cog_control = False
    config.pendulum_interaction = False
    config.dob_gain = dob_gain
    config.motion.start_time = float("inf")
    config.motion_gains.hold_velocity_gain = 0.0
    # The wheel's acceleration imposed, as (16)-(17) assume: the motor's −θ̈0 term by the raw
    # difference, not through the default's 100 rad/s pseudo-differentiator, whose lag is a
    # controller's, not the model's.
    config.pseudo_differentiation = False
    config.balance = gains
    scenario.options.duration = 2.0
    scenario.options.initial_q = [0.0, 0.01, 0.8, -1.4, 0.6]
    r = tw.simulate(scenario)
    assert not r.fell
    w, z = natural_frequency, damping_ratio
    a = np.array([[0.0, 1.0], [-w * w, -2 * z * w]])
    system = signal.StateSpace(a, np.zeros((2, 1)), np.array([[1.0, 0.0]]), np.zeros((1, 1)))
    _, expected, _ = signal.lsim(system, np.zeros_like(r.time), r.time, X0=[0.01, 0.0])
    return float(np.max(np.abs(r.body_angle - expected)) / 0.01)


def test_the_body_angle_follows_the_corrected_16_17_where_its_assumptions_hold():
    # (13) models a cart pushed by a force; the wheel motor also pushes back on the body. With
    # that reaction included (BalanceGains.for_robot) and the wheel's acceleration imposed by a
    # fast DOB, the closed loop is the designed second-order system.
    robot = tw.RobotParams(link_masses=(1e-3, 1e-3, 1e-3), rotor_inertias=(0.5, 0.05, 0.05, 0.05))
    posture = [0.0, 0.0, 0.8, -1.4, 0.6]
    results = {}
    for w, z in ((9.76, 1.0), (6.0, 1.0), (9.76, 0.7)):
        gains = tw.BalanceGains.for_robot(tw.RobotModel(robot), posture, w, z)
        results[(w, z)] = body_angle_deviation(gains, w, z, dob_gain=300.0)
    paper_formula = body_angle_deviation(tw.BalanceGains.from_response(9.76, 1.0), 9.76, 1.0, dob_gain=300.0)
    slow_dob = body_angle_deviation(tw.BalanceGains.for_robot(tw.RobotModel(robot), posture, 9.76, 1.0), 9.76, 1.0, dob_gain=30.0)
    print(f"deviation from the designed response: {results} with the wheel's reaction and a 300 rad/s DOB; "
          f"{paper_formula:.1%} for (17) with l0 alone; {slow_dob:.1%} with the paper's 30 rad/s DOB")
    assert all(value < 0.05 for value in results.values())
    assert paper_formula > 0.2  # (13) without the reaction torque does not describe the robot


class _RecordingBar:
    """Stands in for tqdm: records the bar's total and where its updates leave it."""

    made: list = []

    def __init__(self, total, **kwargs):
        self.total, self.n = total, 0.0
        _RecordingBar.made.append(self)

    def update(self, step):
        self.n += step

    def close(self):
        pass


def test_the_progress_bar_ends_at_the_duration_in_seconds(monkeypatch):
    # The callback's sample count once shadowed the bar's total in seconds, so the clamp compared
    # seconds with samples and the bar ended one sample past its total (tqdm warned on long runs).
    import tqdm.auto

    monkeypatch.setattr(tqdm.auto, "tqdm", _RecordingBar)
    scenario = tw.paper_scenario()
    options = scenario.options
    options.duration = 1.5
    scenario.options = options
    tw.simulate(scenario, progress=True)
    bar = _RecordingBar.made[-1]
    assert bar.total == 1.5
    assert bar.n == pytest.approx(1.5, abs=1e-12)


class _HoldStill(tw.Controller):
    """A Python controller with a gain of its own: zero currents scaled by nothing."""

    def __init__(self, gain=0.0):
        super().__init__()
        self.gain = gain

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        pass

    def update(self, measurement):
        return [self.gain * measurement.q[1], 0.0, 0.0, 0.0]


class _Push(tw.Environment):
    def __init__(self, force=1.0):
        super().__init__()
        self.force = force

    def wheel_force(self, time, q, dq, contact):
        return self.force


def test_a_scenario_with_python_subclasses_copies_as_a_run_copies_them():
    # replace(), copy.deepcopy, sweep.grid and lqr_scenario deep-copy the scenario; the bound
    # classes' own deepcopy refused Python subclasses ("cannot pickle '_HoldStill' object").
    import copy

    scenario = tw.paper_scenario().replace(controller=_HoldStill(2.0), environment=_Push(3.0))
    scenario.options.duration = 0.3
    renamed = scenario.replace(name="renamed")
    copied = copy.deepcopy(scenario)
    for other in (renamed, copied):
        assert type(other.controller) is _HoldStill and other.controller is not scenario.controller
        assert other.controller.gain == 2.0
        assert type(other.environment) is _Push and other.environment.force == 3.0
        np.testing.assert_array_equal(tw.simulate(other).states, tw.simulate(scenario).states)
    copied.controller.gain = 5.0  # the copy's own
    assert scenario.controller.gain == 2.0
    rows = tw.sweep.grid(scenario, {"options.duration": [0.1, 0.2]})
    assert [r.options.duration for r in rows] == [0.1, 0.2]


def test_replace_names_only_fields_and_a_name_is_a_str():
    scenario = tw.paper_scenario()
    with pytest.raises(TypeError, match=r"Scenario has no field 'replace'; the fields are plant, controller"):
        scenario.replace(replace=1)
    with pytest.raises(TypeError, match=r"name must be a str, got int 5"):
        scenario.replace(name=5)


def test_the_default_plant_step_on_the_paper_scenario_is_within_two_encoder_counts_of_converged():
    # The paper scenario as shipped ((53) on the reference); closed_loop_test.cpp checks the wall
    # variant. Halving the 1 ms step four times: the change shrinks faster than second order,
    # and the default's own error, (4/3) of the first change (Richardson), is below one 17-bit
    # count on the body and arm joints and below two on the wheel, driven 30 cm back by the push
    # (measured: 1.7 counts on θw, 0.24 at most on the others, 2.5 mN of contact force).
    runs = []
    for step in (1e-3, 5e-4, 2.5e-4, 1.25e-4):
        scenario = tw.paper_scenario()
        scenario.options.plant_step = step
        runs.append(tw.simulate(scenario))
        assert not runs[-1].fell and runs[-1].q.shape == runs[0].q.shape
    changes = [np.abs(a.q - b.q).max(axis=0) for a, b in zip(runs, runs[1:])]
    largest = [change.max() for change in changes]
    assert largest[0] / largest[1] > 4.0 and largest[1] / largest[2] > 4.0
    count = 2 * np.pi / 2**17
    error = 4.0 / 3.0 * changes[0]
    assert error[0] < 2 * count
    assert np.all(error[1:] < count)
    assert np.abs(runs[0].wheel_force - runs[1].wheel_force).max() < 0.01
