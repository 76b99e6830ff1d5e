"""The compliant contact from Python: the paper's robot over a 1 mm step (the issue's "Done
when"), convergence to the rigid rolling model as the contact stiffens, hops, the floor's
force in the results, scenario files and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

import twowheel as tw
from twowheel import experiment
from twowheel.scenario_file import ScenarioFileError, load_scenario

EDGE = 0.6  # m, the step's edge
R = 0.2


def first_touch_and_over(result, edge=EDGE, height=0.001):
    """Sample indices where the axle reaches the rigid wheel's first touch of the edge,
    x_edge − √(h(2R − h)), and where it passes the edge."""
    x = result.wheel_centre[:, 0]
    touch = int(np.argmax(x >= edge - math.sqrt(height * (2 * R - height))))
    over = int(np.argmax(x >= edge))
    return touch, over


def roll_back(result, start):
    """The largest distance the axle fell back behind its furthest x from sample `start` on, m."""
    x = result.wheel_centre[start:, 0]
    return float(np.max(np.maximum.accumulate(x) - x))


@pytest.fixture(scope="module")
def step_runs():
    floor = tw.FloorProfile().add_step(EDGE, 0.001)
    runs = {}
    for name, contact in (("rigid", tw.ContactParams(compliant=False)),
                          ("compliant", tw.ContactParams(compliant=True))):
        # The default controller (issue 15's design): on rigid rolling it gets over after a
        # roll-back, on the tyre without one.
        runs[name] = experiment.run_crossing("compliant", floor, duration=12.0, contact=contact)
    return runs


def disc_touch(result, edge=EDGE, height=0.001):
    """The first sample where the wheel's disc (radius R about the axle) reaches the edge: the
    compliant wheel, pressed into the floor, touches it before the rigid wheel's first-touch x."""
    gap = np.hypot(edge - result.wheel_centre[:, 0], result.wheel_centre[:, 1] - height)
    return int(np.argmax(gap < R))


# Issue 14's "Done when": the enveloping tyre rolls over a 1 mm step without rolling back.
# Measured with the default controller: the disc reaches the edge at 6.188 s, the axle passes it
# at 6.645 s (0.457 s), roll-back 0.00 mm; rigid rolling strikes the kink, rolls back 21.1 mm and
# is over after 2.04 s.
def test_a_1mm_step_is_crossed_at_0_1_m_per_s_without_rolling_back(step_runs):
    result, _ = step_runs["compliant"]
    touch, over = disc_touch(result), first_touch_and_over(result)[1]
    assert over > touch > 0
    back = roll_back(result, touch)
    print(f"compliant: disc touches the edge {result.time[touch]:.3f} s, over "
          f"{result.time[over]:.3f} s, roll-back {back * 1e3:.2f} mm")
    assert back <= 1e-3
    assert result.time[over] - result.time[touch] <= 1.0


def test_the_rigid_wheel_rolls_back_at_a_1mm_step_and_both_get_over(step_runs):
    """The stiff limit as issue 14 measured it (roll-back 2.4 cm), and the compliant run's
    outcome: both pass the edge within the run."""
    for name in ("rigid", "compliant"):
        result, outcome = step_runs[name]
        touch, over = (disc_touch(result) if name == "compliant" else first_touch_and_over(result)[0],
                       first_touch_and_over(result)[1])
        print(f"{name}: touch {result.time[touch]:.3f} s, over {result.time[over]:.3f} s, "
              f"roll-back {roll_back(result, touch) * 1e3:.2f} mm, {outcome.describe()}")
        assert over > touch > 0
    rigid, _ = step_runs["rigid"]
    assert roll_back(rigid, first_touch_and_over(rigid)[0]) > 1e-2


def test_the_floors_force_is_in_the_result_and_its_figure(step_runs):
    result, _ = step_runs["compliant"]
    # The step's push back shows in the true load on the wheel; the environment's force is zero.
    assert np.all(result.wheel_force == 0.0)
    touch, over = disc_touch(result), first_touch_and_over(result)[1]
    assert np.min(result.wheel_load_force[touch:over + 1]) < -5.0
    # On the level floor, at rest, the floor carries the weight.
    assert result.floor_normal_force[0] == pytest.approx(tw.RobotModel().total_mass * 9.81, rel=0.02)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drawn = result.plot()
    try:
        np.testing.assert_array_equal(drawn.lines[2][2].get_ydata(), result.wheel_load_force)
        assert drawn.axes[2].get_ylabel() == "force on the wheel (N)"
    finally:
        plt.close(drawn.figure)


def test_a_crossing_converges_to_the_rigid_model_as_the_contact_stiffens():
    """A smooth bump (radius 0.26 m > R: no kinks, so no impact model enters) at 0.1 m/s: the
    axle's x against the rigid run's as the tyre and floor stiffen together and the friction's
    regularization shrinks with them (the rows of docs/terrain.md's convergence table)."""
    floor = tw.FloorProfile().add_bump(0.3, 0.4, 0.02)
    rigid, _ = experiment.run_crossing("compliant", floor, duration=6.0, contact=tw.ContactParams(compliant=False))
    errors = []
    defaults = tw.ContactParams()
    for scale in (1.0, 10.0, 100.0):
        contact = tw.ContactParams(compliant=True, tyre_stiffness=defaults.tyre_stiffness * scale,
                                   floor_stiffness=defaults.floor_stiffness * scale,
                                   slip_velocity=0.05 / math.sqrt(scale))
        result, outcome = experiment.run_crossing("compliant", floor, duration=6.0, contact=contact)
        assert outcome.outcome == "completed"
        dx = float(np.max(np.abs(result.wheel_centre[:, 0] - rigid.wheel_centre[:, 0])))
        dtheta = float(np.max(np.abs(result.body_angle - rigid.body_angle)))
        errors.append(dx)
        print(f"stiffness x{scale:g}: max |Δx| {dx * 1e3:.3f} mm, max |Δθ0| {dtheta:.2e} rad, "
              f"plant step {result.plant_step:.2e} s")
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.2 * errors[0]


def test_a_hop_is_logged_and_left_floor_is_an_outcome_after_the_air_time_limit():
    scenario = tw.paper_scenario()
    scenario.plant = tw.PlantParams()  # friction-free joints: the uncontrolled robot rolls on
    scenario.controller = _ZeroCurrents()
    scenario.floor = tw.FloorProfile().add_step(0.3, -0.02)
    options = scenario.options
    options.duration = 0.5
    options.fall_angle = 1.5
    options.initial_q = [0.0, 0.0, 0.8, -1.4, 0.6]
    options.initial_dq = [10.0, 0.0, 0.0, 0.0, 0.0]
    options.contact = tw.ContactParams(compliant=True)
    scenario.options = options
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    assert result.hops and 0.02 < result.hops[0]["air_time"] < 0.1
    assert result.hops[0]["landing_impulse"] > 0.0
    options.contact = tw.ContactParams(compliant=True, air_time_limit=0.01)
    scenario.options = options
    cut = tw.simulate(scenario)
    assert cut.outcome == "left_floor"
    assert cut.left_floor_time == pytest.approx(result.hops[0]["start_time"] + 0.01, abs=2e-3)


class _ZeroCurrents(tw.Controller):
    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        pass

    def update(self, measurement):
        return np.zeros(4)


@pytest.mark.parametrize(
    "field, value, match",
    [
        ("tyre_stiffness", 0.0, r"tyre_stiffness must be a finite number > 0 N/m² \(per metre of contact length\), got 0"),
        ("floor_stiffness", math.inf, r"floor_stiffness must be a finite number > 0 N/m² \(per metre of contact length\), got inf"),
        ("tyre_damping", -1.0, "tyre_damping must be a finite number >= 0 s/m, got -1"),
        ("floor_damping", math.nan, "floor_damping must be a finite number >= 0 s/m, got nan"),
        ("friction_coefficient", -0.5, "friction_coefficient must be a finite number >= 0, got -0.5"),
        ("slip_velocity", 0.0, "slip_velocity"),
        ("air_time_limit", -1.0, "air_time_limit"),
    ],
)
def test_bad_contact_parameters_are_value_errors_naming_the_field(field, value, match):
    with pytest.raises(ValueError, match=match):
        tw.ContactParams(**{field: value})


@pytest.mark.parametrize(
    "feature, error, match",
    [
        ({"kind": "step", "start": 1.0, "height": 0.01, "edge_radius": 0.02},
         ValueError, r"step edge_radius must be <= \|height\| = 0.01 m"),
        ({"kind": "step", "start": 1.0, "height": 0.01, "stiffness": -1.0, "damping": 1.0},
         ValueError, r"step stiffness must be a finite number > 0 N/m² \(per metre of contact length\), got -1"),
        ({"kind": "step", "start": 1.0, "height": 0.01, "stiffness": 1e5, "damping": -2.0},
         ValueError, "step damping must be a finite number >= 0 s/m, got -2"),
        ({"kind": "step", "start": 1.0, "height": 0.01, "stiffness": 1e5},
         ValueError, r"step stiffness and damping go together \(both set or neither\), got stiffness = 1e\+05, damping = nan"),
        # A ramp has no edge: its field list has no edge_radius.
        ({"kind": "ramp", "start": 1.0, "length": 1.0, "rise": 0.1, "edge_radius": 0.01},
         TypeError, r"FloorRamp\(\) got an unexpected keyword argument 'edge_radius'"),
    ],
)
def test_bad_floor_materials_are_errors_naming_the_key(feature, error, match):
    with pytest.raises(error, match=match):
        tw.FloorProfile([feature])


def test_a_contact_too_stiff_for_the_plant_step_is_a_value_error_naming_the_key():
    scenario = tw.paper_scenario()
    options = scenario.options
    options.duration = 0.01
    options.contact = tw.ContactParams(compliant=True, tyre_stiffness=1e14, floor_stiffness=1e14)
    scenario.options = options
    with pytest.raises(ValueError, match=r"contact.tyre_stiffness = 1e\+14 N/m² .* too stiff for plant_step"):
        tw.simulate(scenario)


def test_scenario_files_read_the_contact_table_and_floor_materials(tmp_path):
    path = tmp_path / "carpet.toml"
    path.write_text(
        "[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.005\nstiffness = 2.0e4\ndamping = 2.0\n"
        "edge_radius = 0.002\n\n[[floor]]\nkind = \"step\"\nstart = 2.0\nheight = -0.005\n\n"
        "[contact]\ncompliant = true\nfriction_coefficient = 0.6\ntyre_stiffness = 2.0e5\n",
        encoding="utf-8")
    scenario = load_scenario(path)
    assert scenario.options.contact.compliant
    assert scenario.options.contact.friction_coefficient == 0.6
    assert scenario.options.contact.tyre_stiffness == 2.0e5
    first = scenario.floor.features[0]
    assert (first["stiffness"], first["damping"], first["edge_radius"]) == (2.0e4, 2.0, 0.002)
    assert "stiffness" not in scenario.floor.features[1]
    assert tw.FloorProfile(scenario.floor.features) == scenario.floor


@pytest.mark.parametrize(
    "text, match",
    [
        ("[contact]\ntyre_stiffness = -1.0\n", r"line 2: contact.tyre_stiffness: .*> 0 N/m² \(per metre of contact length\), got -1"),
        ("[contact]\nfriction_coefficient = -0.2\n", r"line 2: contact.friction_coefficient"),
        ("[contact]\ngrip = 1.0\n", r"line 2: contact.grip: unknown key"),
        ("[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.01\nedge_radius = 0.05\n",
         r"line 5: floor\[0\].edge_radius"),
        ("[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.01\nstiffness = 0.0\ndamping = 1.0\n",
         r"line 5: floor\[0\].stiffness"),
    ],
)
def test_bad_contact_keys_in_scenario_files_name_the_line_and_key(tmp_path, text, match):
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(ScenarioFileError, match=match):
        load_scenario(path)


def test_compliant_runs_are_deterministic():
    floor = tw.FloorProfile().add_step(0.4, 0.005)
    contact = tw.ContactParams(compliant=True)
    first, _ = experiment.run_crossing("pd", floor, duration=3.0, start_time=0.2, speed=0.3, contact=contact)
    again, _ = experiment.run_crossing("pd", floor, duration=3.0, start_time=0.2, speed=0.3, contact=contact)
    np.testing.assert_array_equal(first.states, again.states)
    np.testing.assert_array_equal(first.outputs, again.outputs)


def test_on_the_level_floor_the_true_load_is_the_environments_force():
    """wheel_load_force is the level rolling model's residual on the wheel's row: with rigid
    rolling on the level floor it is the environment's force itself (the paper scenario's
    injected force, up to round-off)."""
    result = tw.simulate(tw.paper_scenario())
    assert np.max(np.abs(result.wheel_force)) > 10.0
    np.testing.assert_allclose(result.wheel_load_force, result.wheel_force, atol=1e-8 * np.max(np.abs(result.wheel_force)) + 1e-9)


def test_the_compliant_loop_hands_over_the_reference_and_reads_the_sensor_model():
    # The compliant loop is a loop of its own: it must give (53) the controller's reference (the
    # paper scenario's obstacle acts, the run completes) and measure through options.sensors
    # (every measured motor angle a whole count of the realistic 17-bit encoders).
    scenario = tw.paper_scenario()
    scenario.options.contact = tw.ContactParams(compliant=True)
    scenario.options.sensors = tw.SensorModel.realistic()
    result = tw.simulate(scenario)
    assert result.outcome == "completed"
    during = (result.time >= 4.5) & (result.time < 5.0)
    assert np.max(np.abs(result.wheel_force[during])) > 1.0
    assert np.all(result.wheel_force[result.time >= 5.0] == 0.0)
    step = 2 * math.pi / 131072
    counts = result.measured_q[:, [0, 2, 3, 4]] / step
    assert np.max(np.abs(counts - np.round(counts))) < 1e-6


def test_the_default_contact_is_compliant_on_a_floor_with_features_and_rigid_on_the_level_floor():
    """ContactParams() leaves `compliant` unset: a floor with features runs the compliant loop
    (its RK4 substep is the contact's, 0.5 ms, and the axle sinks into the floor), the level
    floor the rigid one (the plant step 1 ms, the axle at R); True and False choose for every
    floor."""
    assert tw.ContactParams().compliant is None
    step = tw.FloorProfile().add_step(5.0, 0.001)  # beyond the run: the level floor under the wheel
    runs = {}
    for floor_name, floor in (("level", tw.FloorProfile()), ("step", step)):
        for compliant in (None, True, False):
            scenario = experiment.crossing_scenario("pd", floor, duration=0.2, contact=tw.ContactParams(compliant=compliant))
            runs[floor_name, compliant] = tw.simulate(scenario)
    for key, result in runs.items():
        compliant = key[1] if key[1] is not None else key[0] == "step"
        sunk = result.wheel_centre[0, 1] < R - 1e-4
        assert sunk == compliant, key
        assert (result.plant_step < 1e-3) == compliant, key
    np.testing.assert_array_equal(runs["step", None].states, runs["step", True].states)
    np.testing.assert_array_equal(runs["level", None].states, runs["level", False].states)


def test_compliant_is_none_true_or_false():
    assert tw.ContactParams(compliant=True).compliant is True
    assert tw.ContactParams(compliant=False).compliant is False
    params = tw.ContactParams(compliant=True)
    params.compliant = None
    assert params == tw.ContactParams()
    with pytest.raises(TypeError, match="ContactParams.compliant must be None, True or False, got str"):
        tw.ContactParams(compliant="yes")
    import pickle

    assert pickle.loads(pickle.dumps(tw.ContactParams(compliant=False))).compliant is False


def test_on_the_level_floor_the_compliant_contact_agrees_with_rigid_rolling():
    """Why the level floor keeps rigid rolling by default: balancing and driving at 0.1 m/s for
    8 s, the compliant run stays within 3.8 mm (x) and 8.1e-3 rad (θ0, against a largest lean of
    0.066 rad) of the rigid one (measured; bounds about twice). The difference is mostly the
    friction's creep: with a slip_velocity four times the default it grows to 5.7 mm and
    3.6e-2 rad, beyond the bound, so the bound can fail."""
    def run(contact):
        scenario = experiment.crossing_scenario("compliant", tw.FloorProfile(), duration=8.0, contact=contact)
        return tw.simulate(scenario)

    def apart(a, b):
        return (float(np.max(np.abs(a.wheel_centre[:, 0] - b.wheel_centre[:, 0]))),
                float(np.max(np.abs(a.body_angle - b.body_angle))))

    rigid, compliant = run(tw.ContactParams(compliant=False)), run(tw.ContactParams(compliant=True))
    dx, dtheta = apart(rigid, compliant)
    print(f"level floor: max |Δx| {dx * 1e3:.3f} mm, max |Δθ0| {dtheta:.2e} rad")
    assert compliant.outcome == rigid.outcome == "completed"
    assert dx < 8e-3
    assert dtheta < 1.6e-2
    creeping = run(tw.ContactParams(compliant=True, slip_velocity=0.2))
    assert apart(rigid, creeping)[1] > 1.6e-2


@pytest.mark.parametrize("height", [0.005, 0.01])
def test_higher_steps_at_0_1_m_per_s_in_both_contacts(height):
    """The 5 mm and 1 cm steps of docs/terrain.md's crossing table, with the design before
    issue 15 (its reference winds up; the default's waits, and stalls at both steps in both
    contacts): rigid rolling strikes the kink, rolls back (measured 65 mm, 155 mm) and gets over on a later try within 16 s; the
    enveloping tyre meets no impact and, with the lean the controller gives, stalls against the
    edge (measured: pressed at x = 0.560 m and 0.464 m, never over within 16 s)."""
    floor = tw.FloorProfile().add_step(EDGE, height)
    rigid, rigid_outcome = experiment.run_crossing("compliant", floor, duration=16.0,
                                                   contact=tw.ContactParams(compliant=False),
                                                   design="cart_model")
    compliant, compliant_outcome = experiment.run_crossing("compliant", floor, duration=16.0,
                                                           contact=tw.ContactParams(compliant=True),
                                                           design="cart_model")
    touch, over = first_touch_and_over(rigid, height=height)
    print(f"h = {height * 1e3:g} mm: rigid {rigid_outcome.describe()}, roll-back "
          f"{roll_back(rigid, touch) * 1e3:.1f} mm; compliant {compliant_outcome.describe()}")
    assert rigid_outcome.passed and roll_back(rigid, touch) > 0.02
    assert not compliant_outcome.passed and compliant_outcome.outcome == "completed"
    assert np.max(compliant.wheel_centre[:, 0]) < EDGE
    assert np.max(compliant.wheel_centre[:, 0]) > EDGE - math.sqrt(height * (2 * R - height)) - 0.01
