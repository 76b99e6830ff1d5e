"""The paper's printed values where twowheel keeps them (Tables 5 and 7), the default balance
design, and the contact law (52)-(53) as implemented (docs/errata.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import twowheel as tw


def test_table_5_environment_and_compliance():
    contact = tw.SpringDamperContact.paper_injection()
    assert (contact.stiffness, contact.damping, contact.start_time, contact.end_time) == (6000.0, 600.0, 4.5, 5.0)
    simulation = tw.ComplianceParams.paper_simulation()
    assert simulation.natural_frequency == pytest.approx(10.0)
    assert simulation.damping_ratio == pytest.approx(1.0)
    assert simulation.force_gain / simulation.stiffness == pytest.approx(1e-4)  # C_env = A/K, m/N
    experiment = tw.ComplianceParams.paper_experiment()
    assert (experiment.natural_frequency, experiment.damping_ratio) == pytest.approx((5.0, 1.0))
    assert experiment.force_gain / experiment.stiffness == pytest.approx(5e-5)


def test_table_7_gains_are_the_defaults():
    config = tw.PaperControllerConfig()
    assert (config.wheel.kp, config.wheel.kv) == (900.0, 60.0)
    assert (config.arm.khp, config.arm.khv) == (900.0, 60.0)
    assert (config.dob_gain, config.rtob_gain, config.arm.workspace_gain) == (30.0, 30.0, 60.0)
    printed = tw.BalanceGains.paper_printed()
    assert (printed.kpd, printed.kvd) == (10.5, 27.2)


def test_default_balance_design_keeps_the_papers_natural_frequency_with_unit_damping():
    # Corrected (17): ωn² = (R Kpd − g)/l0, ζ = R Kvd/(2 l0 ωn), with R = 0.2 m, l0 = 0.125 m.
    gains = tw.BalanceGains.default_design()
    r, l0, g = 0.2, 0.125, 9.81
    printed = tw.BalanceGains.paper_printed()
    papers_omega = math.sqrt((r * printed.kpd + g) / l0)  # (17) as printed, Table 7's Kpd: 9.76 rad/s
    omega = math.sqrt((r * gains.kpd - g) / l0)  # the corrected (17) with the default Kpd
    assert omega == pytest.approx(papers_omega, rel=1e-3)
    assert r * gains.kvd / (2 * l0 * omega) == pytest.approx(1.0)
    assert gains.kpd == pytest.approx(108.6, abs=0.05) and gains.kvd == pytest.approx(12.2, abs=0.01)


def _contact_state(travel: float, rate: float) -> tuple[np.ndarray, np.ndarray, tw.ContactState]:
    """q, dq and the contact state with the axle at x = travel (m) moving at rate (m/s) on the
    level floor, body upright, R = 0.2 m."""
    q, dq = np.zeros(5), np.zeros(5)
    q[0], dq[0] = travel / 0.2, rate / 0.2
    return q, dq, tw.ContactState.level(0.2, q[0], dq[0])


@pytest.mark.parametrize("penetration, rate", [(0.002, 0.1), (0.0005, 0.1), (0.003, -0.05), (0.01, -1.0)])
def test_contact_law_52_acts_on_the_actual_position_pushes_only_and_ramps_its_damping(penetration, rate):
    # The surface at x_s = 1.0 m: the wheel's front is x + R.
    contact = tw.SpringDamperContact(6000.0, 600.0, start_time=0.0, end_time=10.0, surface=1.0)
    q, dq, c = _contact_state(1.0 - 0.2 + penetration, rate)
    ramp = min(1.0, penetration / 1e-3)
    expected = min(0.0, -(6000.0 * penetration + 600.0 * ramp * rate))
    contact.sample(1.0, q, dq, c)
    assert contact.wheel_force(1.0, q, dq, c) == pytest.approx(expected, rel=1e-12, abs=1e-12)


def test_contact_law_is_zero_apart_and_outside_its_time_window():
    contact = tw.SpringDamperContact(6000.0, 600.0, start_time=1.0, end_time=2.0, surface=1.0)
    q, dq, c = _contact_state(1.0 - 0.2 + 0.002, 0.1)
    assert contact.wheel_force(1.5, q, dq, c) == 0.0  # not sampled yet: no contact
    window = {}
    for t in (0.5, 0.999, 1.0, 1.5, 1.999, 2.0, 3.0):  # the window is decided at each sample
        contact.sample(t, q, dq, c)
        window[t] = contact.wheel_force(t, q, dq, c) != 0.0
    assert window == {0.5: False, 0.999: False, 1.0: True, 1.5: True, 1.999: True, 2.0: False, 3.0: False}
    contact.sample(1.5, q, dq, c)
    apart, _, c_apart = _contact_state(1.0 - 0.2 - 0.001, 0.1)
    assert contact.wheel_force(1.5, apart, dq, c_apart) == 0.0
    # Placed where the wheel's front is at the start time, as the paper's simulation does.
    placed = tw.SpringDamperContact.paper_injection()
    q0, dq0, c0 = _contact_state(0.37, 0.1)
    placed.sample(4.5, q0, dq0, c0)
    assert placed.placed_surface == pytest.approx(0.37 + 0.2)
    assert math.isnan(placed.surface)  # the parameter: placed at the start time


def _balancing_in_place(duration: float = 5.0) -> tw.Scenario:
    scenario = tw.paper_scenario()
    scenario.environment = tw.FreeFloor()
    scenario.options.duration = duration
    scenario.controller.motion.start_time = math.inf  # never drive: balance from the 0.05 rad tilt
    return scenario


def test_without_rotor_inertias_the_dob_controlled_robot_cannot_balance():
    # docs/controller.md: the point-mass robot of Table 6 needs the motors' reflected inertia.
    plain = _balancing_in_place()
    assert tw.simulate(plain).outcome == "completed"
    bare = plain.replace()
    robot = bare.plant.robot
    robot.rotor_inertias = (0.0, 0.0, 0.0, 0.0)
    bare.plant.robot = robot
    bare.controller.model = robot
    result = tw.simulate(bare)
    # The controller swings the body so hard that the wheel would leave the floor (0.60 s when
    # this was written; before the floor's normal force was checked, it fell at 1.29 s).
    assert result.outcome != "completed"
    assert result.time[-1] < 2.0


def _balancing_with(config: tw.PaperControllerConfig, feedforward: bool) -> np.ndarray:
    """max |θ0| after 1 s balancing in place with `config`, the feedforward on or off."""
    scenario = _balancing_in_place()
    config.model = scenario.plant.robot
    config.motion.start_time = math.inf
    config.wheel.acceleration_feedforward = feedforward
    result = tw.simulate(scenario.replace(controller=config))
    return np.abs(result.body_angle[result.time > 1.0]).max()


def test_the_acceleration_feedforward_damps_the_balancing_oscillation():
    # docs/controller.md: with the cart-model design's stiffer balance gains (Kpd = 108.6),
    # max |θ0| after 1 s, 6.4e-4 rad with it and 4.2e-3 rad without (a lightly damped
    # oscillation through the PD's lag); with the default's (Kpd = 82.46) 5.8e-4 and 1.4e-3.
    cart = tw.PaperControllerConfig.cart_model_design
    assert _balancing_with(cart(), True) < 1e-3
    assert _balancing_with(cart(), False) > 3e-3
    with_it, without = _balancing_with(tw.PaperControllerConfig(), True), _balancing_with(tw.PaperControllerConfig(), False)
    assert with_it < 1e-3 and without > 2.0 * with_it


# --- (53) as printed: Δx from the controller's position reference ------------------------------


def _law_52(penetration: float, rate: float) -> float:
    """(52) for penetration −Δx (m) and its rate (m/s), Table 5, push-only, damping ramped
    over 1 mm: written here independently of the C++."""
    if penetration <= 0.0:
        return 0.0
    return min(0.0, -(6000.0 * penetration + 600.0 * min(1.0, penetration / 1e-3) * rate))


@pytest.mark.parametrize("penetration, rate", [(0.0005, 0.1), (0.002, 0.1), (0.03, 0.16), (0.003, -0.05),
                                               (0.01, -1.0), (-0.001, 0.1)])
def test_reference_contact_is_52_with_delta_x_from_the_reference(penetration, rate):
    contact = tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=1.0)
    # x^ref + R − x_s = −Δx of (53), the reference's front past the surface.
    reference = 1.0 - 0.2 + penetration
    assert contact.force(reference, rate, 0.2, 1.0) == pytest.approx(_law_52(penetration, rate), abs=1e-9)


@pytest.fixture(scope="module")
def paper_reference_run():
    scenario = tw.paper_scenario()
    return scenario, tw.simulate(scenario)


def test_the_paper_scenarios_force_is_53_at_every_sample_of_its_run(paper_reference_run):
    # The run's force, sample by sample, against (53)'s closed form on the controller's logged
    # reference: x_s is where the reference's front was at 4.5 s, the force held over the
    # interval from the reference the controller published at its start.
    scenario, r = paper_reference_run
    assert isinstance(scenario.environment, tw.ReferenceSpringDamperContact)
    R = scenario.plant.robot.wheel_radius
    t, x_ref, v_ref = r.time, r.wheel_reference_position, r.wheel_reference_velocity
    start = np.searchsorted(t, 4.5 - 1e-9)
    surface = x_ref[start] + R
    window = (t >= 4.5) & (t < 5.0)
    expected = np.array([_law_52(x_ref[k] + R - surface, v_ref[k]) if window[k] else 0.0 for k in range(t.size)])
    np.testing.assert_allclose(r.wheel_force, expected, rtol=0, atol=1e-9)
    assert r.wheel_force[window].min() < -10.0  # it did push
    # The reference is not the wheel: (53)'s Δx differs from the actual position's.
    assert np.max(np.abs(x_ref[window] - r.wheel_centre[window, 0])) > 0.01


def test_the_paper_scenarios_contact_force_is_zero_outside_4_5_to_5_s(paper_reference_run):
    _, r = paper_reference_run
    window = (r.time >= 4.5) & (r.time < 5.0)
    assert np.all(r.wheel_force[~window] == 0.0)


@pytest.mark.xfail(strict=True, reason=(
    "issue 14's 'Done when', measured: with x^ref = ∫∫ẍ^ref ((53) as its symbols read, the "
    "default) the force acts from 4.501 to 4.614 s, 22.8 % of the window above 1 N with the "
    "motion loop's load integral (23.0 % without it, 21.6 % with cart_model_design()): the "
    "reference follows the wheel out of the obstacle. The reading that "
    "sustains it, the motion profile's reference (obstacle_reference='motion', 99.8 %), grows it "
    "to 260 N and every design falls (docs/reproduce.md, 'Which x^ref')"))
def test_the_paper_scenarios_contact_force_exceeds_1_N_for_80_percent_of_the_window(paper_reference_run):
    _, r = paper_reference_run
    window = (r.time >= 4.5) & (r.time < 5.0)
    assert np.mean(np.abs(r.wheel_force[window]) > 1.0) >= 0.8


def test_the_wall_variant_is_the_scenario_before_issue_14():
    wall = tw.paper_scenario("wall")
    assert isinstance(wall.environment, tw.SpringDamperContact)
    by_hand = tw.paper_scenario().replace(environment=tw.SpringDamperContact.paper_injection())
    a, b = tw.simulate(wall), tw.simulate(by_hand)
    np.testing.assert_array_equal(a.wheel_force, b.wheel_force)
    np.testing.assert_array_equal(a.states, b.states)
    pushing = a.time[a.wheel_force != 0.0]
    # The wheel rebounds off the wall: the force ends long before the window does.
    assert pushing[0] >= 4.5 and pushing[-1] < 4.7
    with pytest.raises(ValueError, match="contact must be one of"):
        tw.paper_scenario("floor")


class _NoReference(tw.Controller):
    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        pass

    def update(self, measurement):
        return [0.0, 0.0, 0.0, 0.0]


def test_a_reference_contact_with_a_controller_that_publishes_no_reference_is_a_clear_error():
    scenario = tw.paper_scenario().replace(
        controller=_NoReference(),
        environment=tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=0.05, end_time=0.1))
    with pytest.raises(ValueError, match=r"position reference, but at t = 0.05 s it is \(nan m, nan m/s\).*"
                                         r"'wheel_reference_position' \(m\) and 'wheel_reference_velocity'"):
        tw.simulate(scenario)


class _PublishesAReference(_NoReference):
    """Holds still and publishes a reference that drives 0.2 m/s into the obstacle."""

    def signal_names(self):
        return ("wheel_reference_position", "wheel_reference_velocity")

    def reset(self, measurement):
        self.time = measurement.time

    def signals(self):
        return [0.2 * self.time, 0.2]

    def update(self, measurement):
        self.time = measurement.time
        return [0.0, 0.0, 0.0, 0.0]


_SEEN: list = []  # what _Recorder's run copies saw (a run copies the environment object)


class _Recorder(tw.Environment):
    def sample(self, time, q, dq, contact):
        _SEEN.append((contact.reference_position, contact.reference_velocity))

    def wheel_force(self, time, q, dq, contact):
        return 0.0


def _held_still_publishing_a_reference(environment) -> tw.Scenario:
    scenario = tw.paper_scenario().replace(environment=environment)
    scenario.controller = _PublishesAReference()
    scenario.options.duration = 0.05
    scenario.options.initial_q = [0.0, 0.0, 0.8, -1.4, 0.6]
    return scenario


def test_python_controllers_publish_a_reference_and_python_environments_receive_it():
    contact = tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=0.01, end_time=1.0)
    r = tw.simulate(_held_still_publishing_a_reference(contact))
    t = r.time
    expected = [_law_52(0.2 * (tk - 0.01), 0.2) if tk >= 0.01 else 0.0 for tk in t]
    np.testing.assert_allclose(r.wheel_force, expected, rtol=0, atol=1e-9)
    _SEEN.clear()
    tw.simulate(_held_still_publishing_a_reference(_Recorder()))
    np.testing.assert_array_equal(np.array(_SEEN), np.column_stack([0.2 * t, np.full(t.size, 0.2)]))


# --- Which x^ref: the readings of (53) the controller can publish ------------------------------


@pytest.mark.parametrize("reading", ["acceleration", "motion", "compliance"])
def test_the_controller_publishes_the_chosen_reading_of_x_ref(reading):
    scenario = tw.paper_scenario()
    scenario.options.duration = 4.0
    scenario.environment = tw.FreeFloor()
    scenario.controller.obstacle_reference = reading
    r = tw.simulate(scenario)
    default = tw.simulate(scenario.replace(controller=tw.paper_scenario().controller))
    np.testing.assert_array_equal(r.states, default.states)  # only what it publishes differs
    moving = r.time >= scenario.controller.motion.start_time
    published = r.wheel_reference_position
    if reading == "acceleration":
        np.testing.assert_array_equal(published, default.wheel_reference_position)
    elif reading == "motion":
        np.testing.assert_array_equal(published[moving], r.reference_position[moving])
        # ẋ^ref: the profile's 0.1 m/s cruise, 0.2 m/s² ramp (the reference does not wait here).
        cruise = r.time >= scenario.controller.motion.start_time + 0.5 + 0.1
        np.testing.assert_allclose(r.wheel_reference_velocity[cruise], 0.1, atol=1e-12)
        before = ~moving
        travel = 0.2 * (r.theta_w + r.theta_0)
        np.testing.assert_allclose(published[before], travel[before], atol=1e-12)
    else:
        np.testing.assert_allclose(published, r.wheel_position_command - r.compliance_position,
                                   atol=1e-12)


def test_the_motion_reading_sustains_the_force_through_the_window_and_the_robot_falls():
    # The reading the paper's text implies: the force lasts 4.5-5.0 s. It grows at K_e·0.1 m/s,
    # beyond what the robot can hold (Σm g l0 sin θ0 / R = 68 N at the fall angle).
    scenario = tw.paper_scenario()
    scenario.controller.obstacle_reference = "motion"
    r = tw.simulate(scenario)
    window = (r.time >= 4.5) & (r.time < 5.0)
    assert np.mean(np.abs(r.wheel_force[window]) > 1.0) >= 0.8
    assert np.all(r.wheel_force[~window] == 0.0)
    assert np.abs(r.wheel_force).max() > 200.0
    assert r.outcome == "fell"
    p = scenario.plant.robot
    carried = p.body_mass + sum(p.link_masses)
    assert carried * p.gravity * p.body_length * math.sin(0.8) / p.wheel_radius < 70.0


def test_a_bad_obstacle_reference_is_a_clear_error():
    config = tw.PaperControllerConfig()
    with pytest.raises(ValueError, match="obstacle_reference must be 'acceleration', 'motion' or 'compliance', got 'wheel'"):
        config.obstacle_reference = "wheel"
    with pytest.raises(TypeError, match="obstacle_reference must be a str"):
        config.obstacle_reference = 1


def test_both_contacts_share_the_law_and_the_window_of_their_base():
    wall = tw.SpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=1.0)
    literal = tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=1.0)
    for contact in (wall, literal):
        assert isinstance(contact, tw.SpringDamperObstacle)
        for penetration, rate in [(0.0005, 0.1), (0.002, 0.1), (0.003, -0.05), (-0.001, 0.1)]:
            assert contact.law(penetration, rate) == pytest.approx(_law_52(penetration, rate), abs=1e-9)
    assert literal.force(1.0 - 0.2 + 0.002, 0.1, 0.2, 1.0) == pytest.approx(literal.law(0.002, 0.1), rel=1e-12)
    assert repr(literal).startswith("ReferenceSpringDamperContact(stiffness=6000.0")
    with pytest.raises(TypeError):
        tw.SpringDamperObstacle()
