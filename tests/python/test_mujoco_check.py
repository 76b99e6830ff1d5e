"""twowheel's rigid rolling contact and its compliant contact against MuJoCo's soft contact on
the exported robot (twowheel.mujoco_check; the numbers are in docs/terrain.md, "MuJoCo
cross-check" and "MuJoCo cross-check of the compliant contact").

The robot is unactuated in both. twowheel's own integration error is negligible here (θ0 at
plant steps 1e-3 s and 1e-4 s agree to 3.4e-11 rad over the tilt release), so what separates the
runs is MuJoCo's contact: it is a spring-damper in the normal direction (solref's time constant
τ, damping ratio 1) and its friction is a soft constraint too, so the wheel penetrates (by
~g τ²: 3.9e-6 m at τ = 2 ms) and creeps while it rolls (up to 3.1e-4 m/s). Both vanish as
τ → 0, where MuJoCo's contact becomes the rigid rolling contact; the differences are measured
first order in τ. The tolerances are the differences measured at τ = 2 ms (elliptic cone,
μ = 2, h = 1e-4 s, MuJoCo 4.0.1) with a factor of about 2 for other MuJoCo versions and
platforms; a model error (a 1 % heavier body, checked below) is far outside them.
"""

import numpy as np
import pytest

import twowheel as tw
from twowheel import mujoco_check as mc

from conftest import import_or_skip

import_or_skip("mujoco")

CONTACT = mc.MujocoContact()  # solref (0.002, 1), elliptic cone, μ = 2


@pytest.fixture(scope="module")
def tilt():
    return mc.compare(mc.tilt_release(), contact=CONTACT)


def test_tilt_release_agrees_with_mujoco_until_the_body_is_horizontal(tilt):
    comparison, ours, theirs = tilt
    # Released at 0.05 rad, the body reaches the horizontal (twowheel's run ends there: it would
    # strike the floor) at 0.861 s in both.
    assert 0.85 < comparison.duration < 0.87
    assert abs(comparison.final["mujoco_theta0"] - np.pi / 2) < 0.01
    assert comparison.max_theta0_difference <= 1e-3, comparison  # measured 4.7e-4 rad
    assert comparison.max_axle_x_difference <= 2.5e-5, comparison  # measured 1.09e-5 m
    assert comparison.max_axle_z_difference <= 1e-5, comparison  # MuJoCo's penetration, 3.9e-6 m
    # The wheel rolls back as the body falls forward: 4.5 cm, the same in both to 1.1e-5 m.
    assert comparison.final["twowheel_axle_x"] > 0.04


def test_the_difference_is_first_order_in_mujocos_contact_time_constant(tilt):
    # Halving τ halves the difference (measured 4.70e-4 -> 2.38e-4 -> 1.20e-4 rad at
    # τ = 2, 1, 0.5 ms): the rigid rolling contact is MuJoCo's stiff limit, not a different model.
    stiffer = mc.compare(mc.tilt_release(), contact=mc.MujocoContact(solref=(0.001, 1.0)))[0]
    ratio = tilt[0].max_theta0_difference / stiffer.max_theta0_difference
    assert 1.8 < ratio < 2.2, ratio


def test_the_tolerance_detects_a_model_error(tilt):
    # The same MuJoCo run against twowheel with the body 1 % heavier: far outside the tolerance.
    heavier = mc.default_robot().replace(body_mass=mc.default_robot().body_mass * 1.01)
    other = mc.run_twowheel(mc.tilt_release(), heavier)
    theirs = tilt[2]
    n = min(other.time.size, theirs.time.size)
    assert np.max(np.abs(other.theta0[:n] - theirs.theta0[:n])) > 1e-2


def test_step_push_crosses_the_edge_alike_in_both():
    # Rolling upright at 0.5 m/s into a 1 cm step at 0.3 m: the wheel meets the edge at 0.475 s
    # (a plastic impact in twowheel, a critically damped contact in MuJoCo), climbs and has its
    # axle over the edge at 0.641 s in both.
    case = mc.step_push()
    comparison, ours, theirs = mc.compare(case, contact=CONTACT)
    assert comparison.duration == pytest.approx(1.0)
    over = [run.time[np.argmax(run.axle_x >= 0.3)] for run in (ours, theirs)]
    assert abs(over[0] - over[1]) <= 2e-3 and 0.63 < over[0] < 0.65, over
    assert min(ours.axle_z[-1], theirs.axle_z[-1]) > 0.2 + 0.01 - 1e-4  # on top of the step
    assert comparison.max_theta0_difference <= 1.5e-3, comparison  # measured 6.6e-4 rad
    assert comparison.max_axle_x_difference <= 1e-4, comparison  # measured 4.9e-5 m
    assert comparison.max_axle_z_difference <= 2.5e-4, comparison  # penetration at the edge, 1.2e-4 m


@pytest.mark.parametrize("field, value", [("duration", -1.0), ("step", 0.0), ("duration", float("nan"))])
def test_a_case_refuses_bad_times(field, value):
    with pytest.raises(ValueError, match=f"Case.{field} must be a finite number > 0"):
        mc.Case(**{"name": "bad", "duration": 1.0, "step": 1e-3, field: value})


def test_a_case_refuses_a_bad_state():
    with pytest.raises(ValueError, match="Case.initial_q must be 5 finite numbers"):
        mc.Case("bad", 1.0, 1e-3, initial_q=(0.0, 0.1))


def test_an_unknown_contact_mode_is_refused():
    with pytest.raises(ValueError, match="mode must be one of \\['compliant', 'compliant_stiff', 'rigid'\\], got 'spongy'"):
        mc.run_twowheel(mc.tilt_release(duration=0.01), mode="spongy")


def test_the_stiffened_contact_is_a_copy_and_leaves_its_argument_unchanged():
    # The "compliant_stiff" mode builds its contact with _stiffer: it must return a modified
    # copy, so that a caller's ContactParams (or a shared default) is never stiffened in place.
    original = tw.ContactParams(compliant=True, tyre_stiffness=3.0e7, floor_stiffness=4.0e6)
    before = original.to_dict()
    stiff = mc._stiffer(original, 100.0)
    assert original.to_dict() == before
    assert stiff is not original
    assert (stiff.tyre_stiffness, stiff.floor_stiffness) == (3.0e9, 4.0e8)
    assert stiff.replace(tyre_stiffness=3.0e7, floor_stiffness=4.0e6) == original


# The compliant contact mode (docs/terrain.md, "MuJoCo cross-check of the compliant contact"):
# twowheel's compliant contact at its defaults (the enveloping rubber tyre on carpet,
# Hunt–Crossley damping, friction regularized over v_s = 0.05 m/s) against the same MuJoCo run
# as above. Tolerances are about twice the values measured with MuJoCo 4.0.1.

WEIGHT = tw.RobotModel().total_mass * 9.81  # N, m g of the paper's robot


def static_sinkage(floor=None):
    """How far the default tyre on the default carpet sinks under the robot's weight at rest, m:
    the contact model's own resting height (its closed form is tested in C++)."""
    contact = tw.CompliantContact(floor or tw.FloorProfile(), tw.ContactParams(compliant=True), 0.2)
    return 0.2 - contact.resting_height(0.0, WEIGHT)


@pytest.fixture(scope="module")
def compliant_tilt():
    return mc.compare(mc.tilt_release(), mode="compliant", contact=CONTACT)


def test_compliant_tilt_release_agrees_with_mujoco_to_its_sinkage_and_creep(compliant_tilt):
    comparison, ours, theirs = compliant_tilt
    # The body reaches the horizontal at 0.856 s (MuJoCo's and the rigid mode's: 0.861 s): the
    # regularized friction lets the wheel creep while the falling body pulls on it.
    assert 0.85 < comparison.duration < 0.87
    assert comparison.max_theta0_difference <= 0.07, comparison  # measured 0.0357 rad
    assert comparison.max_axle_x_difference <= 1.3e-3, comparison  # measured 6.5e-4 m
    # Δz is the tyre's and carpet's static deflection under m g against MuJoCo's 3.9 µm.
    sinkage = static_sinkage()
    assert abs(comparison.max_axle_z_difference - sinkage) < 0.05 * sinkage, comparison


def test_the_compliant_difference_is_first_order_in_the_friction_regularization(compliant_tilt, monkeypatch):
    # Halving the slip velocity v_s halves the difference (measured 0.0357 -> 0.0189 rad): the
    # creep of the regularized friction, not the normal compliance, is what separates the runs,
    # as MuJoCo's soft friction constraint separates it from the rigid mode.
    contact = tw.ContactParams(compliant=True, slip_velocity=0.025)
    monkeypatch.setitem(mc.TWOWHEEL_MODES, "half_slip", lambda scenario: mc.with_contact(scenario, contact))
    ours = mc.run_twowheel(mc.tilt_release(), mode="half_slip")
    theirs = compliant_tilt[2]
    n = min(ours.time.size, theirs.time.size)
    difference = float(np.max(np.abs(ours.theta0[:n] - theirs.theta0[:n])))
    ratio = compliant_tilt[0].max_theta0_difference / difference
    assert 1.7 < ratio < 2.1, ratio  # measured 1.89


def test_compliant_step_push_crosses_the_edge_as_mujoco_does():
    # Rolling upright at 0.5 m/s into the 1 cm step. At the defaults the enveloping tyre starts
    # climbing before the rigid disc would touch the edge and loses nothing to an impact, so its
    # axle is over the edge sooner (measured 0.6294 s against MuJoCo's 0.641 s); 100 times
    # stiffer, the difference shrinks to the rigid limit's (measured 0.6406 s), as does the
    # body's (Δθ0 0.0497 rad at the defaults, 0.0300 rad stiffer). At the end the wheel is on the
    # step, pressed into it by its static deflection.
    default, ours, theirs = mc.compare(mc.step_push(), mode="compliant", contact=CONTACT)
    stiff, ours_stiff, _ = mc.compare(mc.step_push(), mode="compliant_stiff", contact=CONTACT)
    assert default.duration == pytest.approx(1.0)
    over = {name: run.time[np.argmax(run.axle_x >= 0.3)]
            for name, run in (("default", ours), ("stiff", ours_stiff), ("mujoco", theirs))}
    assert 0.0 < over["mujoco"] - over["default"] <= 0.025, over
    assert abs(over["stiff"] - over["mujoco"]) <= 2e-3, over
    assert ours.axle_z[-1] == pytest.approx(0.2 + 0.01 - static_sinkage(), abs=1e-3)
    assert default.max_theta0_difference <= 0.1, default  # measured 0.0497 rad
    assert stiff.max_theta0_difference < default.max_theta0_difference, (stiff, default)
    assert default.max_axle_x_difference <= 0.01, default  # measured 4.84e-3 m
