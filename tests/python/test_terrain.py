"""Floor profiles from Python: the API, scenario files, the observer on a slope, and the
outcome of the balancing robot driving over a step with either wheel controller."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import twowheel as tw
from twowheel import experiment

RIGID = tw.ContactParams(compliant=False)  # rigid rolling, the stiff limit, by name


def test_profile_chains_round_trips_and_pickles():
    floor = tw.FloorProfile().add_step(1.0, 0.02).add_ramp(1.5, 1.0, 0.1).add_bump(3.0, 1.0, -0.03)
    floor.add_roughness(4.5, 1.0, 0.005, 0.05, 3)
    assert [f["kind"] for f in floor.features] == ["step", "ramp", "bump", "roughness"]
    assert tw.FloorProfile(floor.features) == floor
    assert pickle.loads(pickle.dumps(floor)) == floor
    np.testing.assert_allclose(floor.height([0.5, 1.2, 2.0, 3.5]), [0.0, 0.02, 0.07, 0.09], atol=1e-12)
    assert floor.height(7.0) == pytest.approx(0.12)


@pytest.mark.parametrize(
    "build, match",
    [
        (lambda: tw.FloorProfile().add_step(1.0, math.nan), "step height must be finite"),
        (lambda: tw.FloorProfile().add_ramp(0.0, 0.0, 0.1), "ramp length must be a finite number > 0, got 0"),
        (lambda: tw.FloorProfile().add_step(2.0, 0.1).add_step(1.0, 0.1), "overlaps the previous feature"),
        (lambda: tw.FloorProfile([{"kind": "stair", "start": 1.0}]), "kind must be"),
        (lambda: tw.FloorProfile().height([0.0, math.inf]), "x must be finite, got inf at index 1"),
        (lambda: tw.CentrePath(tw.FloorProfile().add_step(1.0, 0.3), 0.2), "cannot roll over it"),
    ],
)
def test_bad_profiles_raise_value_errors_naming_the_argument(build, match):
    with pytest.raises(ValueError, match=match):
        build()


def test_a_rejected_feature_leaves_the_profile_as_it_was():
    floor = tw.FloorProfile().add_step(0.3, 0.01)
    with pytest.raises(ValueError, match="below half its width"):
        floor.add_bump(0.5, 0.1, 0.05)
    floor.add_step(1.0, 0.02)
    with pytest.raises(ValueError, match="folds back"):  # found only when the pieces are built
        floor.add_step(1.0, -0.02)
    assert [f["kind"] for f in floor.features] == ["step", "step"]
    assert floor.height(0.31) == pytest.approx(0.01) and floor.height(1.5) == pytest.approx(0.03)
    assert len(tw.CentrePath(floor, 0.1).kinks) == 2


def test_roughness_seeds_cover_the_whole_unsigned_range():
    big = tw.FloorProfile().add_roughness(0.0, 0.5, 0.001, 0.05, 2**64 - 1)
    assert tw.FloorProfile(big.features) == big
    with pytest.raises(TypeError, match=r"FloorRoughness.seed must be an integer >= 0, got int -1"):
        tw.FloorProfile([{"kind": "roughness", "start": 0.0, "length": 0.5, "amplitude": 0.001, "cell": 0.05, "seed": -1}])


def test_unknown_feature_keys_are_rejected():
    with pytest.raises(TypeError, match=r"FloorStep\(\) got an unexpected keyword argument 'width'"):
        tw.FloorProfile([{"kind": "step", "start": 1.0, "height": 0.01, "width": 2.0}])


def test_features_are_objects_of_their_kind_built_from_one_field_list():
    # The field list names each kind's keys (a ramp's rise, a bump's width, a roughness's
    # amplitude), the geometry first and required, then the optional material and edge.
    assert tw.FloorStep._fields == ("start", "height", "stiffness", "damping", "edge_radius")
    assert tw.FloorRamp._fields == ("start", "length", "rise", "stiffness", "damping")
    assert tw.FloorBump._fields == ("start", "width", "height", "stiffness", "damping")
    assert tw.FloorRoughness._fields == ("start", "length", "amplitude", "cell", "seed", "stiffness", "damping")
    assert tw.FloorRoughness._required == ("start", "length", "amplitude", "cell", "seed")
    assert tw.FloorProfile.feature_types == {
        "step": tw.FloorStep, "ramp": tw.FloorRamp, "bump": tw.FloorBump, "roughness": tw.FloorRoughness}
    carpet = tw.FloorStep(start=1.0, height=0.005, stiffness=2e4, damping=2.0, edge_radius=0.002)
    assert repr(carpet) == "FloorStep(start=1.0, height=0.005, stiffness=20000.0, damping=2.0, edge_radius=0.002)"
    assert carpet.to_dict() == {"start": 1.0, "height": 0.005, "stiffness": 2e4, "damping": 2.0, "edge_radius": 0.002}
    assert pickle.loads(pickle.dumps(carpet)) == carpet
    assert carpet.replace(height=0.01) != carpet
    # The material unset is NaN, and an unset feature equals another (NaN equal to NaN).
    plain = tw.FloorRamp(start=2.0, length=1.0, rise=0.05)
    assert math.isnan(plain.stiffness) and plain == tw.FloorRamp(start=2.0, length=1.0, rise=0.05)
    # The objects and the dicts build the same profile; the dicts leave unset options out.
    floor = tw.FloorProfile().add(carpet).add(plain).add(tw.FloorBump(start=3.5, width=0.6, height=0.02))
    floor.add(tw.FloorRoughness(start=4.5, length=1.0, amplitude=0.003, cell=0.05, seed=2**64 - 1))
    same_geometry = tw.FloorProfile().add_step(1.0, 0.005).add_ramp(2.0, 1.0, 0.05).add_bump(3.5, 0.6, 0.02)
    same_geometry.add_roughness(4.5, 1.0, 0.003, 0.05, 2**64 - 1)
    assert floor != same_geometry  # the carpet's material and edge
    assert tw.FloorProfile(floor.features[1:]) == tw.FloorProfile(same_geometry.features[1:])
    assert floor.features[1] == {"kind": "ramp", "start": 2.0, "length": 1.0, "rise": 0.05}
    assert floor.features[0]["stiffness"] == 2e4 and floor.features[0]["edge_radius"] == 0.002
    assert tw.FloorProfile(floor.features) == floor
    assert tw.FloorProfile([carpet, plain]).features == floor.features[:2]
    assert floor.features[3]["seed"] == 2**64 - 1
    with pytest.raises(TypeError, match=r"FloorBump\(\) missing required keyword argument 'width'"):
        tw.FloorBump(start=1.0, height=0.01)


def test_step_path_kink_is_where_the_wheel_touches_the_edge():
    r, h = 0.2, 0.03
    path = tw.CentrePath(tw.FloorProfile().add_step(1.0, h), r)
    assert len(path.kinks) == 1
    assert path.kinks[0] == pytest.approx(1.0 - math.sqrt(h * (2 * r - h)), abs=1e-12)
    centre = path.centre(np.linspace(0.0, 2.0, 201))
    assert centre.shape == (201, 2)
    assert centre[0, 1] == pytest.approx(r) and centre[-1, 1] == pytest.approx(r + h)


def test_model_overloads_on_a_level_path_equal_the_flat_model():
    model = tw.RobotModel()
    rng = np.random.default_rng(2)
    for _ in range(10):
        q, dq, tau = rng.normal(size=5), rng.normal(size=5), rng.normal(size=5)
        level = tw.CentrePathPoint.flat(0.2, q[0] + q[1])
        np.testing.assert_allclose(model.mass_matrix(q, level), model.mass_matrix(q), atol=1e-12)
        np.testing.assert_allclose(
            model.forward_dynamics(q, dq, tau, 2.0, level), model.forward_dynamics(q, dq, tau, 2.0), atol=1e-12
        )


def test_scenario_with_a_floor_pickles_and_runs_the_same():
    scenario = experiment.crossing_scenario("pd", tw.FloorProfile().add_step(0.5, 0.005), duration=4.0)
    copy = pickle.loads(pickle.dumps(scenario))
    assert copy.floor == scenario.floor
    a, b = tw.simulate(scenario), tw.simulate(copy)
    assert np.array_equal(a.q, b.q)


def test_scenario_file_floor_tables(tmp_path):
    path = tmp_path / "steps.toml"
    path.write_text(
        '[[floor]]\nkind = "step"\nstart = 1.0\nheight = 0.01\n\n'
        '[[floor]]\nkind = "bump"\nstart = 2.0\nwidth = 0.5\nheight = 0.02\n'
    )
    scenario = tw.load_scenario(path)
    assert [f["kind"] for f in scenario.floor.features] == ["step", "bump"]
    path.write_text('[[floor]]\nkind = "step"\nstart = 1.0\nheight = 0.01\n\n[[floor]]\nkind = "step"\nstart = 2.0\nheight = "high"\n')
    with pytest.raises(tw.ScenarioFileError, match=r"steps.toml, line 9: floor\[1\].height: .*must be a number"):
        tw.load_scenario(path)
    path.write_text('[[floor]]\nkind = "step"\nstart = 1.0\n')
    with pytest.raises(tw.ScenarioFileError, match=r"line 1: floor\[0\].height: .*missing 'height'"):
        tw.load_scenario(path)


def test_example_scenario_file_with_carpets_loads():
    from pathlib import Path

    scenario = tw.load_scenario(Path(__file__).parents[2] / "scenarios" / "carpet_steps.toml")
    assert len(scenario.floor.features) == 4


def test_reaction_torque_observer_measures_the_slope_of_a_ramp():
    # Driving steadily up a 3° ramp, the load on the wheel joint is the weight's component
    # along the slope times R, the torque the observer should report.
    slope = math.radians(3.0)
    floor = tw.FloorProfile().add_ramp(0.3, 3.0, 3.0 * math.tan(slope))
    # The design before issue 15 drives up it; the default's waiting reference, pushing at most
    # k_x b = 0.3 m/s² while it waits, creeps (docs/controller.md, "What switching the defaults
    # moved"). Rigid rolling by name: the load is then the slope's alone (the compliant contact
    # adds its creep and rolling resistance).
    scenario = experiment.crossing_scenario("pd", floor, duration=16.0, design="cart_model", contact=RIGID)
    result = tw.simulate(scenario)
    model = tw.RobotModel(scenario.plant.robot)
    expected = model.total_mass * scenario.plant.robot.gravity * scenario.plant.robot.wheel_radius * math.sin(slope)
    on_ramp = (result.time > 12.0) & (result.time < 16.0)
    assert result.outcome == "completed"
    assert np.all(result.wheel_centre[on_ramp, 0] > 0.4) and np.all(result.wheel_centre[on_ramp, 0] < 3.2)
    assert np.mean(result.reaction_torque_estimate[on_ramp]) == pytest.approx(expected, rel=1e-5)  # measured 7e-7


# The balancing robot driving at 0.1 m/s at one step up, with the design before issue 15
# (cart_model_design(), whose reference winds up: the default's cannot climb 2 mm at 0.1 m/s on
# rigid rolling, docs/reproduce.md), on rigid rolling (by name: the claims are about its impacts;
# the compliant contact's crossings are in test_compliant_contact.py): what the simulation shows
# (docs/terrain.md, "Driving over a step"). Both controllers roll over 5 mm;
# at 2 cm both are stopped at the edge without falling (they lean on the step, roll back and
# try again). The compliant wheel does not change the outcome at either height.
@pytest.mark.parametrize("controller", experiment.CONTROLLERS)
def test_driving_over_a_small_step_passes(controller):
    _, outcome = experiment.run_crossing(controller, tw.FloorProfile().add_step(0.5, 0.005),
                                         design="cart_model", contact=RIGID)
    assert outcome.passed, outcome.describe()
    assert outcome.impacts >= 1


@pytest.mark.parametrize("controller", experiment.CONTROLLERS)
def test_driving_at_a_two_centimetre_step_is_stopped_without_falling(controller):
    result, outcome = experiment.run_crossing(controller, tw.FloorProfile().add_step(0.5, 0.02), contact=RIGID)
    assert not outcome.passed and outcome.outcome == "completed", outcome.describe()
    edge = 0.5 - math.sqrt(0.02 * (2 * 0.2 - 0.02))
    assert result.wheel_centre[:, 0].max() < 0.5  # never got its axle over the edge
    assert result.wheel_centre[:, 0].max() > edge - 1e-9  # but did reach the step


# The carpet crossing of the design before issue 15 (cart_model_design(), which gets over) on
# rigid rolling (by name: the claim is about its impacts; two 1 cm carpets, 25 s, 14 impacts) at the default
# plant step (1 ms, one RK4 step per sample) and at a quarter of it: the edges are kinks of the
# centre path, located within a step by bisection (docs/terrain.md), so the impacts, their
# number and the outcome must not depend on the step. Measured: the same outcome and impact
# count, final x 4.7e-8 m apart for both controllers (and at every carpet height 2-12 mm, at most
# 5.0e-8 m). The bound, 1 µm of travel, is 5e-6 rad of wheel angle, a tenth of a count of a
# 17-bit encoder: a step-size artefact at an impact would be far larger.
@pytest.mark.parametrize("controller", experiment.CONTROLLERS)
def test_the_carpet_crossing_does_not_depend_on_the_plant_step(controller):
    outcomes = []
    for fraction in (1, 4):
        scenario = experiment.crossing_scenario(controller, design="cart_model", contact=RIGID)
        scenario.options.plant_step /= fraction
        result = tw.simulate(scenario)
        outcomes.append(experiment.crossing_outcome(result, scenario.floor))
    default, quarter = outcomes
    assert default.passed and quarter.passed
    assert default.impacts == quarter.impacts == 14
    assert abs(default.final_x - quarter.final_x) < 1e-6
