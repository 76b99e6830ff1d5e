"""The controller on a real robot's sensors and held back (issue 15): the paper scenario with
noise on every joint and with the ``realistic`` sensors stays up without the wheel torque's
noise blowing up; over carpets the motion loop does not wind up and race; the lean for an
acceleration is the robot's steady lean (the wheel's reaction included); the sensor options'
bad input is a ValueError naming the field and the value; the ``[sensors]`` table loads."""

import math

import numpy as np
import pytest

import twowheel as tw
from twowheel.experiment import CONTROLLERS, carpet_floor, crossing_scenario

SEEDS = (1, 2, 3)


def robot_scenario(contact: str = "wall") -> tw.Scenario:
    """The paper scenario with the controller designed for a real robot (issue 15), its obstacle
    the wall on the wheel's actual position by default: a contact a real robot meets."""
    scenario = tw.paper_scenario(contact)
    config = tw.PaperControllerConfig.robot_design()
    config.model = scenario.plant.robot
    scenario.controller = config
    return scenario


def _noisy(scenario: tw.Scenario, seed: int) -> tw.Scenario:
    noise = tw.SensorNoise(angle_std=np.full(5, 2e-4), rate_std=np.full(5, 2e-3), seed=seed)
    scenario.options.noise = noise
    return scenario


@pytest.fixture(scope="module")
def noise_free():
    return tw.simulate(robot_scenario())


@pytest.mark.parametrize("seed", SEEDS)
def test_the_paper_scenario_with_noise_on_every_joint_stays_up(noise_free, seed):
    # 2e-4 rad on every angle and 2e-3 rad/s on every rate: with the raw double difference of
    # θ_d (a gain of 1/Ts² = 1e6) the robot fell at about 3 s (test below); pseudo-
    # differentiated, it stays up and the wheel torque's spread at most doubles.
    result = tw.simulate(_noisy(robot_scenario(), seed))
    assert result.outcome == "completed"
    assert np.std(result.wheel_torque) <= 2.0 * np.std(noise_free.wheel_torque)


def test_with_raw_differences_the_same_noise_makes_the_robot_fall():
    # The control of the test above: the design before issue 15, with the raw differences
    # (1/Ts² on the angle noise), falls under the same noise.
    scenario = tw.paper_scenario("wall")
    config = tw.PaperControllerConfig.cart_model_design()
    config.model = scenario.plant.robot
    scenario = _noisy(scenario.replace(controller=config), SEEDS[0])
    assert not scenario.controller.pseudo_differentiation
    assert tw.simulate(scenario).outcome == "fell"


@pytest.mark.parametrize("seed", SEEDS)
def test_the_paper_scenario_on_realistic_sensors_stays_up(noise_free, seed):
    scenario = robot_scenario()
    scenario.options = tw.realistic_sensors(scenario.options, seed)
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    assert np.std(result.wheel_torque) <= 2.0 * np.std(noise_free.wheel_torque)
    # The encoders really were quantized: every measured motor angle is a whole count.
    step = 2 * math.pi / 131072
    counts = result.measured_q[:, [0, 2, 3, 4]] / step
    assert np.max(np.abs(counts - np.round(counts))) < 1e-6


@pytest.mark.parametrize("controller", CONTROLLERS)
@pytest.mark.parametrize("height", [0.014, 0.020])
def test_over_carpets_the_motion_loop_does_not_wind_up_and_race(controller, height):
    # Before issue 15 the reference kept moving while an edge held the robot: the error reached
    # 1.28 m and, over the edge, the robot raced at 0.75 m/s and fell. With the waiting
    # reference it may stop at an edge it cannot climb, but never races.
    scenario = crossing_scenario(controller, carpet_floor(height), speed=0.1, sensors="realistic", design="robot")
    result = tw.simulate(scenario)
    assert result.outcome != "fell"
    # Forward, in the direction of the command, from the start of the motion (the recovery from
    # the 0.05 rad start before it reaches 0.35 m/s; an edge throws the wheel back at up to
    # 0.33 m/s, docs/controller.md).
    moving = result.time >= scenario.controller.motion.start_time
    axle_speed = np.gradient(result.wheel_centre[:, 0], result.time)[moving]
    assert np.max(axle_speed) <= 0.25
    # The error never winds up (it reached 1.28 m before): the reference waits at b (its clock
    # stopped wherever the lag passes b), so the lag exceeds b only by how far an edge throws
    # the wheel back after the reference stopped (13 cm at 20 mm with the 0.3 m/s² clip). The
    # lag as the controller measures it, from the encoders' travel R(θw + θ0): on the tyre the
    # axle's x differs from that travel by the wheel's slip against the edge (measured up to
    # 4 cm), which the motion loop cannot see.
    travel = scenario.plant.robot.wheel_radius * (result.measured_theta_w + result.measured_theta_0)
    lag = result.reference_position - travel
    bound = scenario.controller.motion_gains.tracking_error_bound
    assert np.all(result.reference_clock_rate[lag > bound] == 0.0)
    thrown_back = np.max(np.maximum.accumulate(travel) - travel)
    assert np.nanmax(lag) <= bound + thrown_back + 0.01


def _steady_lean_run(wheel_reaction_lean: bool):
    scenario = robot_scenario()
    scenario.environment = tw.FreeFloor()
    config = scenario.controller
    config.wheel_reaction_lean = wheel_reaction_lean
    motion = config.motion
    motion.start_time, motion.acceleration, motion.speed = 1.0, 0.2, 0.8  # 4 s at 0.2 m/s²
    config.motion = motion
    scenario.options.duration = 4.5
    return scenario, tw.simulate(scenario)


def test_the_lean_command_is_the_robots_steady_lean_at_constant_acceleration():
    # At a constant travel acceleration a, with the arm still, the passive θ0 row of (4) is
    # M10·a/R = g·Σm·l0·sin θ0 (the arm's COG task keeps the arm's COG above the shoulder):
    # the wheel motor's reaction is in M10/R, which the cart model (13) replaces by Σm·z_cog.
    scenario, result = _steady_lean_run(True)
    p = scenario.plant.robot
    model = tw.RobotModel(p)
    q = scenario.options.initial_q.copy()
    q[1] = 0.0
    m10 = model.mass_matrix(q)[1, 0]
    carried = p.body_mass + sum(p.link_masses)
    a = 0.2
    predicted = math.asin(m10 * a / (p.wheel_radius * p.gravity * carried * p.body_length))
    window = (result.time > 3.0) & (result.time < 4.8)
    simulated = float(np.mean(result.body_angle[window]))
    commanded = float(np.mean(result.body_angle_command[window]))
    assert simulated == pytest.approx(predicted, rel=0.05)
    # The command is that lean less the lag the balance law (15) needs to ask for a:
    # Kpd (θ0 − θ0_cmd) = a/R.
    lag = a / (p.wheel_radius * scenario.controller.balance.kpd)
    assert commanded == pytest.approx(predicted - lag, rel=0.05)
    # The cart model's lean is about a third of it.
    cog = model.cog(q)
    cart = math.atan2(a * cog[1], p.gravity * p.body_length)
    assert cart < 0.4 * simulated


INF = math.inf


@pytest.mark.parametrize(
    "field, value, words",
    [
        ("sensors", tw.SensorModel(encoder_counts=[0.0, INF, 4096, 4096, 4096]),
         ["sensors.encoder_counts[0]", "got 0"]),
        ("sensors", tw.SensorModel(encoder_counts=[INF, INF, -4096, 4096, 4096]),
         ["sensors.encoder_counts[2]", "got -4096"]),
        ("sensors", tw.SensorModel(rate_cutoff=3141.6), ["sensors.rate_cutoff", "Nyquist", "got 3141.6"]),
        ("sensors", tw.SensorModel(delay=0.0015), ["sensors.delay", "whole number of samples", "got 0.0015"]),
        ("noise", tw.SensorNoise(angle_std=[0.0, -1e-4, 0, 0, 0]), ["noise.angle_std", "got -1e-04"]),
    ],
    ids=["counts=0", "counts<0", "cutoff>=nyquist", "delay-1.5-samples", "negative-noise"],
)
def test_bad_sensor_options_are_a_value_error_naming_the_field_and_value(field, value, words):
    scenario = robot_scenario()
    setattr(scenario.options, field, value)
    with pytest.raises(ValueError) as error:
        tw.simulate(scenario)
    for word in words:
        assert word in str(error.value)


def test_a_differentiator_cutoff_at_or_above_nyquist_is_refused():
    config = tw.PaperControllerConfig()
    config.differentiator_cutoff = math.pi / config.sample_time
    with pytest.raises(ValueError, match="differentiator_cutoff must be below the Nyquist rate"):
        config.validate()
    with pytest.raises(ValueError, match="cutoff must be below the Nyquist rate"):
        tw.PseudoDifferentiator(4000.0, 1e-3)


def test_the_sensors_table_of_a_scenario_file(tmp_path):
    path = tmp_path / "real.toml"
    path.write_text('[sensors]\npreset = "realistic"\ndelay = 0.001\n[noise]\nseed = 4\n')
    scenario = tw.load_scenario(path)
    assert scenario.options.sensors.delay == 0.001
    assert scenario.options.sensors.encoder_counts[0] == 131072
    assert scenario.options.noise.rate_std[1] == tw.SensorNoise.realistic().rate_std[1]
    assert scenario.options.noise.seed == 4
    bad = tmp_path / "bad.toml"
    bad.write_text("[sensors]\nencoder_counts = [0, inf, 4096, 4096, 4096]\n")
    with pytest.raises(tw.ScenarioFileError, match=r"sensors\.encoder_counts"):
        tw.load_scenario(bad)


def test_the_defaults_are_the_robot_design_and_the_designs_before_are_available_by_name():
    default = tw.PaperControllerConfig()
    assert default == tw.PaperControllerConfig.robot_design()
    assert default.motion_gains == tw.MotionGains() == tw.MotionGains.robot_design()
    assert default.obstacle_reference == "acceleration"
    old = tw.BalanceGains.default_design()
    assert (round(old.kpd, 1), round(old.kvd, 1)) == (108.6, 12.2)
    cart = tw.PaperControllerConfig.cart_model_design()
    assert cart.balance == old
    assert cart.motion_gains == tw.MotionGains.cart_model_default()
    assert not (cart.pseudo_differentiation or cart.wheel_reaction_lean)
    printed = tw.PaperControllerConfig.paper_printed()
    assert (printed.balance.kpd, printed.balance.kvd) == (10.5, 27.2)
    assert printed.replace(balance=old) == cart
    # Only the designed parts differ: Table 7's gains are every design's.
    assert cart.replace(balance=default.balance, motion_gains=default.motion_gains,
                        pseudo_differentiation=True, wheel_reaction_lean=True) == default
    legacy = tw.MotionGains.cart_model_default()
    assert (legacy.position_gain, legacy.velocity_gain, legacy.max_acceleration) == (3.0, 4.0, 1.0)
    assert math.isinf(legacy.tracking_error_bound)
    design = tw.PaperControllerConfig.robot_design()
    assert design.balance == tw.BalanceGains.robot_default()
    assert design.motion_gains == tw.MotionGains.robot_design()
    assert design.pseudo_differentiation and design.wheel_reaction_lean
    # robot_default() is for_robot at the scenario's posture, (ωn, ζ) = (9.76, 1).
    model = tw.RobotModel(tw.RobotParams())
    expected = tw.BalanceGains.for_robot(model, [0, 0, 0.8, -1.4, 0.6], 9.76, 1.0)
    assert design.balance == expected


def test_after_the_contact_the_body_returns_to_its_cruise_within_five_seconds():
    # The paper scenario run on to 15 s: after the contact (4.5-5.0 s) θ0 comes back within
    # 1 mrad of its cruise value (its mean over the last second) within 5 s, and stays. The
    # value just before the contact, which `twowheel reproduce`'s recovery compares with, is
    # with robot_design()'s motion loop still the start's transient (docs/controller.md).
    # A claim of the design without the motion loop's load integral, by name: the integral adds
    # the loop's slowest mode (poles −0.27 ± 0.36j), and the default takes 6.9 s (16 s run).
    scenario = robot_scenario()
    scenario.controller = scenario.controller.replace(
        motion_gains=tw.MotionGains.robot_design_without_integral())
    scenario.options.duration = 15.0
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    cruise = float(np.mean(result.body_angle[result.time >= 14.0]))
    off = np.abs(result.body_angle - cruise) > 1e-3
    last_off = result.time[off & (result.time > 5.0)]
    assert last_off.size and last_off[-1] - 5.0 < 5.0


@pytest.mark.parametrize("seed", (None,) + SEEDS)
def test_robot_design_stays_up_in_the_literal_53_paper_scenario(seed):
    # With the 1 m/s² clip of before, robot_design() fell here at 6.47 s (6.18-6.64 s with the
    # noise): pushed back at 0.4 m/s, the motion loop asked for the clip, whose true lean is
    # 0.39 rad, and the wheel saturated at 60 N·m; the waiting reference never waited (σ = 1
    # until 5 s). Its clip is now 0.3 m/s² (docs/controller.md, "Motion").
    scenario = robot_scenario("reference")
    if seed is not None:
        scenario = _noisy(scenario, seed)
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    assert np.abs(result.body_angle).max() < 0.2
