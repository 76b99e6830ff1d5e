"""The motion loop's load integral (issue 15, ``MotionGains.integral_gain``, ``LoadIntegrator``):
held against a steady drag it settles at the acceleration the lean law needs to hold the drag,
with no steady velocity or position error; up a 5 % ramp the robot keeps the commanded speed;
held against a step it cannot climb the integral stops at its limit and the robot stands, leaning
by the push the limit states; the arm's COG task without the workspace observer tolerates the
gyro's noise through its pseudo-differentiated θ̈0."""

import math

import numpy as np
import pytest

import twowheel as tw

def integral_gains(base: tw.MotionGains | None = None) -> tw.MotionGains:
    """The default's gains (MotionGains.robot_design(), the load integral on: k_i = 0.3 s⁻³)."""
    gains = tw.MotionGains() if base is None else base
    assert gains.integral_gain == 0.3
    return gains


def cruise_scenario(environment, floor=None, duration=16.0) -> tw.Scenario:
    """The paper's robot on the default controller with the integral, cruising at 0.1 m/s from 1 s."""
    scenario = tw.paper_scenario()
    config = tw.PaperControllerConfig()
    config.model = scenario.plant.robot
    config.motion_gains = integral_gains(config.motion_gains)
    motion = config.motion
    motion.start_time, motion.speed = 1.0, 0.1
    config.motion = motion
    scenario.controller = config
    scenario.environment = environment
    if floor is not None:
        scenario.floor = floor
    scenario.options.duration = duration
    return scenario


def lean_command(config: tw.PaperControllerConfig, acceleration: float) -> float:
    """PaperController's body-angle command for `acceleration` (m/s²): the lean with the wheel's
    reaction, asin(M10·a/(R g Σm l0)) less a/(R Kpd) (docs/controller.md, "Lean")."""
    p = config.model
    model = tw.RobotModel(p)
    m10 = model.mass_matrix([0.0, 0.0, 0.8, -1.4, 0.6])[1, 0]
    carried = p.body_mass + sum(p.link_masses)
    gain = m10 / (p.wheel_radius * p.gravity * carried * p.body_length)
    return math.asin(gain * acceleration) - acceleration / (p.wheel_radius * config.balance.kpd)


def integral_for_drag(config: tw.PaperControllerConfig, drag: float) -> float:
    """The I (m/s²) whose lean command holds a horizontal force `drag` (N) on the axle at constant
    speed: the wheel not accelerating, (15) leaves θ0 = θ0_cmd, and the passive θ0 row of (4) is
    g Σm l0 sin θ0 = F R (the arm's COG above the shoulder)."""
    p = config.model
    carried = p.body_mass + sum(p.link_masses)
    lean = math.asin(drag * p.wheel_radius / (p.gravity * carried * p.body_length))
    low, high = 0.0, 3.0  # lean_command rises monotonically over this range
    for _ in range(100):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if lean_command(config, mid) < lean else (low, mid)
    return 0.5 * (low + high)


def _late(result: tw.SimulationResult, start: float) -> np.ndarray:
    return result.time >= start


def _travel(scenario: tw.Scenario, result: tw.SimulationResult) -> np.ndarray:
    """The travel R(θw + θ0) the motion loop closes on, m."""
    return scenario.plant.robot.wheel_radius * (result.q[:, 0] + result.q[:, 1])


def test_under_a_steady_drag_the_integral_settles_at_the_drags_lean_with_no_steady_error():
    # 10 N against the motion from 3 s. The integral holds it: 24 s later the speed is the
    # commanded 0.1 m/s and the robot on its reference, with I at the acceleration whose lean
    # command holds 10 N (integral_for_drag: 0.2832 m/s²). The tolerance: the slowest poles of the
    # motion loop s³ + k_v s² + k_x s + k_i, (1, 2, 0.3): −0.273 ± 0.363j, leave e^(−0.273·24)
    # = 1.4e-3 of the 0.28 m/s² step, 4e-4 m/s², within 1e-3; the speed's and the lag's likewise.
    # drag / m_total (0.418 m/s², the acceleration 10 N gives the free robot) is not what I holds:
    # the lean law realizes an acceleration a through the wheel's reaction M10·a/R, not Σm·a.
    scenario = cruise_scenario(tw.ConstantWheelForce(-10.0, 3.0), duration=30.0)
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    late = _late(result, 27.0)
    travel = _travel(scenario, result)
    speed = np.gradient(travel, result.time)[late]
    expected = integral_for_drag(scenario.controller, 10.0)
    assert np.mean(result.load_integral[late]) == pytest.approx(expected, abs=1e-3)
    assert abs(np.mean(speed) - 0.1) < 1e-3
    assert np.max(np.abs(result.reference_position - travel)[late]) < 2e-3
    assert abs(expected - 10.0 / scenario.plant.robot.total_mass) > 0.1
    # The control: without the integral the same drag leaves the robot creeping behind a waiting
    # reference (the loop's push while waiting, k_x·b, is about what 10 N takes).
    scenario.controller.motion_gains = scenario.controller.motion_gains.replace(integral_gain=0.0)
    without = tw.simulate(scenario)
    creep = np.gradient(_travel(scenario, without), without.time)[late]
    assert np.mean(creep) < 0.05
    assert np.all(without.load_integral[late] == 0.0)


def test_up_a_5_percent_ramp_the_robot_keeps_the_commanded_speed():
    # From 0.1 m a 3 m ramp rising 0.15 m. The default without the integral climbed 1.0 mm in
    # 6 s (docs/controller.md); with it the travel speed along the ramp settles at the command.
    scenario = cruise_scenario(tw.FreeFloor(), tw.FloorProfile().add_ramp(0.1, 3.0, 0.15), duration=30.0)
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    late = _late(result, 25.0)
    travel = _travel(scenario, result)
    assert abs(np.mean(np.gradient(travel, result.time)[late]) - 0.1) < 1e-3
    assert np.max(np.abs(result.reference_position - travel)[late]) < 2e-3
    # The axle climbs at the commanded travel less the tyre's creep under the traction the slope
    # takes (Σ m g sin α = 11.7 N on the regularized friction): measured 2.7 % slower. It only
    # loses: never more than the travel's 20.0 mm over 25-29 s, and within 5 %.
    climbed = np.interp(29.0, result.time, result.wheel_centre[:, 1]) - np.interp(25.0, result.time, result.wheel_centre[:, 1])
    by_travel = 4.0 * 0.1 * 0.05 / math.hypot(1.0, 0.05)
    assert 0.95 * by_travel < climbed < by_travel


def test_held_at_a_step_it_cannot_climb_the_integral_stays_within_its_limit_and_the_robot_stands():
    # A 3 cm step at 0.4 m takes about 116 N to push over (W·sqrt(2h/R)/(1 − h/R)), beyond the
    # 68 N a lean at the 0.8 rad fall angle holds. The integral never exceeds max_push, so the
    # lean command never exceeds lean_command(max_acceleration + max_push) (0.31 rad); the robot
    # stays up, pushing and being thrown back by the edge.
    scenario = cruise_scenario(tw.FreeFloor(), tw.FloorProfile().add_step(0.4, 0.03), duration=20.0)
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    gains = scenario.controller.motion_gains
    assert np.nanmax(np.abs(result.load_integral)) <= gains.max_push
    limit = lean_command(scenario.controller, gains.max_acceleration + gains.max_push)
    assert np.nanmax(np.abs(result.body_angle_command)) <= limit + 1e-12
    assert np.max(result.wheel_centre[:, 0]) < 0.4  # never over the step
    assert np.max(np.abs(result.body_angle)) < scenario.options.fall_angle - 0.3


def _noisy(scenario: tw.Scenario, seed: int) -> tw.Scenario:
    scenario.options.noise = tw.SensorNoise(angle_std=np.full(5, 2e-4), rate_std=np.full(5, 2e-3), seed=seed)
    return scenario


def _arm_without_observer() -> tw.Scenario:
    scenario = tw.paper_scenario("wall")
    config = tw.PaperControllerConfig()
    config.model = scenario.plant.robot
    config.arm = config.arm.replace(use_workspace_observer=False)
    scenario.controller = config
    return scenario


@pytest.mark.parametrize("seed", (1, 2, 3))
def test_the_arm_without_the_workspace_observer_tolerates_the_noise(seed):
    # The arm's COG task without the observer uses θ̈0, now the gyro's θ̇0 pseudo-differentiated
    # at 100 rad/s (a raw difference had a gain of 1/Ts = 1e3 on the 2e-3 rad/s noise). With
    # 2e-4 rad / 2e-3 rad/s on every joint the paper scenario stays up and no motor's torque
    # spreads by more than twice the noise-free run's.
    clean = tw.simulate(_arm_without_observer())
    assert clean.outcome == "completed"
    noisy = tw.simulate(_noisy(_arm_without_observer(), seed))
    assert noisy.outcome == "completed"
    ratio = np.std(noisy.motor_torques, axis=0) / np.std(clean.motor_torques, axis=0)
    assert np.all(ratio <= 2.0), ratio


def test_the_arm_body_acceleration_cutoff_at_or_above_nyquist_is_refused():
    config = tw.PaperControllerConfig()
    config.arm = config.arm.replace(body_acceleration_cutoff=math.pi / config.sample_time)
    with pytest.raises(ValueError, match=r"arm\.body_acceleration_cutoff must be below the Nyquist rate.*got 3141\.59"):
        config.validate()
    gains = tw.ArmCogGains(body_acceleration_cutoff=-1.0)
    with pytest.raises(ValueError, match=r"body_acceleration_cutoff must be a finite number > 0, got -1"):
        tw.ArmCogController(gains, [0.15, 0.1, 0.06], 1e-3, [0.8, -1.4, 0.6])


def test_the_integral_and_the_cutoff_load_from_a_scenario_file(tmp_path):
    before = tmp_path / "before.toml"
    before.write_text('[controller]\npreset = "robot_design_without_integral"\n')
    assert tw.load_scenario(before).controller.motion_gains.integral_gain == 0.0
    path = tmp_path / "integral.toml"
    path.write_text("[controller.motion_gains]\nintegral_gain = 0.3\nmax_push = 0.4\n"
                    "[controller.arm]\nbody_acceleration_cutoff = 50.0\n")
    config = tw.load_scenario(path).controller
    assert (config.motion_gains.integral_gain, config.motion_gains.max_push) == (0.3, 0.4)
    assert config.arm.body_acceleration_cutoff == 50.0
    bad = tmp_path / "bad.toml"
    bad.write_text("[controller.motion_gains]\nmax_push = -1.0\n")
    with pytest.raises(tw.ScenarioFileError, match=r"max_push"):
        tw.load_scenario(bad)


def test_the_default_has_the_integral_and_the_default_before_it_is_available_by_name():
    default = tw.PaperControllerConfig()
    gains = default.motion_gains
    assert (gains.integral_gain, gains.integral_release_gain, gains.integral_release_margin, gains.max_push) == (0.3, 20.0, 0.05, 0.5)
    assert default == tw.PaperControllerConfig.robot_design()
    before = tw.PaperControllerConfig.robot_design_without_integral()
    assert before.motion_gains == tw.MotionGains.robot_design_without_integral()
    assert before.motion_gains.integral_gain == 0.0
    assert before.replace(motion_gains=gains) == default
    assert tw.MotionGains.cart_model_default().integral_gain == 0.0
    assert tw.PaperControllerConfig.cart_model_design().motion_gains.integral_gain == 0.0
    # By name in a scenario file and in the experiment.
    from twowheel.experiment import DESIGNS, crossing_scenario
    assert "robot_without_integral" in DESIGNS
    assert crossing_scenario(design="robot_without_integral").controller.motion_gains.integral_gain == 0.0
