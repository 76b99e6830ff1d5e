"""Observers from Python: frequency response against scipy, bindings, errors."""

import copy
import math

import numpy as np
import pytest
from scipy import signal

import twowheel as tw

G, TS, MN, KT = 30.0, 1e-3, 0.69, 2.0


def sinusoid_response(observer_update, omega, periods=8):
    """Amplitude of the observer's estimate for a disturbance sin(ωt) on an exact plant.

    The motor (inertia MN, no current) is driven only by the disturbance, so its velocity is
    known in closed form: v(t) = −(1 − cos ωt) / (ω MN).
    """
    duration = 5.0 / G + periods * 2 * np.pi / omega
    n = int(round(duration / TS))
    t = np.arange(1, n + 1) * TS
    velocity = -(1.0 - np.cos(omega * t)) / (omega * MN)
    estimate = np.array([observer_update(v) for v in velocity])
    keep = t > 5.0 / G  # past the transient
    basis = np.column_stack((np.sin(omega * t[keep]), np.cos(omega * t[keep]), np.ones(keep.sum())))
    coeffs, *_ = np.linalg.lstsq(basis, estimate[keep], rcond=None)
    return math.hypot(coeffs[0], coeffs[1])


@pytest.mark.parametrize("omega", [1.0, 5.0, 10.0, 20.0, 30.0])
def test_dob_frequency_response_matches_first_order_low_pass(omega):
    dob = tw.DisturbanceObserver(G, MN, KT, TS)
    dob.reset(velocity=0.0)
    measured = sinusoid_response(lambda v: dob.update(0.0, v), omega)
    _, h = signal.freqs([G], [1.0, G], worN=[omega])
    assert measured == pytest.approx(abs(h[0]), rel=0.01)


def test_rtob_with_nothing_to_compensate_is_the_dob():
    dob = tw.DisturbanceObserver(G, MN, KT, TS)
    rtob = tw.ReactionTorqueObserver(G, MN, KT, TS)
    rng = np.random.default_rng(1)
    for current, velocity in rng.normal(size=(200, 2)):
        assert rtob.update(current, velocity) == dob.update(current, velocity)


def test_rtob_removes_friction_at_constant_velocity():
    friction = tw.JointFriction.symmetric(0.96, 13.6)
    rtob = tw.ReactionTorqueObserver(G, MN, KT, TS, friction=friction)
    dob = tw.DisturbanceObserver(G, MN, KT, TS)
    velocity = 0.5
    current = friction.torque(velocity) / KT  # holds the speed against friction
    for _ in range(1000):  # 30 time constants: the start-up transient is below 1e-12
        dob.update(current, velocity)
        rtob.update(current, velocity)
    assert dob.estimate == pytest.approx(friction.torque(velocity), rel=1e-9)  # DOB sees friction
    assert abs(rtob.estimate) < 1e-9  # RTOB: no reaction torque
    assert rtob.environment_force(0.2) == pytest.approx(rtob.estimate / 0.2)


def test_acceleration_controller_feeds_back_the_estimate():
    control = tw.AccelerationController(tw.DisturbanceObserver(G, MN, KT, TS), current_limit=5.0)
    control.reset(velocity=0.0)
    velocity, load = 0.0, 2.0
    for _ in range(300):
        current = control.update(1.0, velocity)
        velocity += TS * (KT * current - load) / MN
    assert control.observer.estimate == pytest.approx(load, rel=1e-3)
    assert (control.current * KT - control.observer.estimate) / MN == pytest.approx(1.0, rel=1e-3)
    control.compensate = False
    assert control.update(1.0, velocity) == pytest.approx(MN * 1.0 / KT)
    assert control.update(1e6, velocity) == 5.0 and control.saturated


def test_workspace_observer_shapes_and_copies():
    wob = tw.WorkspaceObserver(60.0, TS)
    out = wob.update([0.1, 0.2], [0.0, 0.0])
    assert out.shape == (2,) and out.dtype == np.float64
    clone = copy.deepcopy(wob)
    wob.update([0.1, 0.2], [1.0, 1.0])
    assert not np.array_equal(clone.estimate, wob.estimate)  # a copy, not a view
    with pytest.raises(ValueError, match="^acceleration_reference must have 2 elements, got 3$"):
        wob.update([0.0, 0.0, 0.0], [0.0, 0.0])


@pytest.mark.parametrize(
    ("factory", "message"),
    [
        (lambda: tw.DisturbanceObserver(0.0, MN, KT, TS), "gain must be a finite number > 0, got 0"),
        (lambda: tw.DisturbanceObserver(-30.0, MN, KT, TS), "gain must be a finite number > 0, got -30"),
        (lambda: tw.DisturbanceObserver(math.nan, MN, KT, TS), "gain must be a finite number > 0, got nan"),
        (lambda: tw.DisturbanceObserver(G, MN, KT, 0.0), "sample_time must be a finite number > 0, got 0"),
        (lambda: tw.DisturbanceObserver(G, MN, KT, -1e-3), "sample_time must be a finite number > 0, got -0.001"),
        (lambda: tw.DisturbanceObserver(G, MN, KT, math.inf), "sample_time must be a finite number > 0, got inf"),
        (lambda: tw.DisturbanceObserver(1000.0, MN, KT, TS), r"gain \* sample_time must be <= 0.5 .*got 1"),
        (lambda: tw.DisturbanceObserver(G, 0.0, KT, TS), "nominal_inertia must be a finite number > 0, got 0"),
        (lambda: tw.DisturbanceObserver(G, MN, math.inf, TS), "nominal_torque_constant must be .*, got inf"),
        (lambda: tw.ReactionTorqueObserver(G, MN, KT, TS * 600), r"gain \* sample_time must be <= 0.5"),
        (lambda: tw.WorkspaceObserver(math.inf, TS), "gain must be a finite number > 0, got inf"),
        (lambda: tw.AccelerationController(tw.DisturbanceObserver(G, MN, KT, TS), current_limit=0.0),
         r"current_limit must be > 0 \(inf for no limit\), got 0"),
        (lambda: tw.JointFriction(coulomb_pos=-1.0), "friction.coulomb_pos must be a finite number >= 0, got -1"),
        (lambda: tw.JointFriction(velocity_band=0.0), "friction.velocity_band must be a finite number > 0, got 0"),
        (lambda: tw.ActuatorParams(torque_constant=math.nan), "actuator.torque_constant must be .*, got nan"),
    ],
)
def test_bad_parameters_raise_value_error_naming_them(factory, message):
    with pytest.raises(ValueError, match=message):
        factory()


def test_bad_samples_raise_value_error():
    dob = tw.DisturbanceObserver(G, MN, KT, TS)
    with pytest.raises(ValueError, match="^current must be finite, got nan$"):
        dob.update(math.nan, 0.0)
    with pytest.raises(ValueError, match="^interactive_torque must be finite, got inf$"):
        tw.ReactionTorqueObserver(G, MN, KT, TS).update(0.0, 0.0, math.inf)


def test_friction_and_actuator_values():
    f = tw.JointFriction(coulomb_pos=1.0, coulomb_neg=0.5, viscous_pos=2.0, viscous_neg=3.0)
    np.testing.assert_allclose(f.torque([2.0, -2.0]), [1.0 + 4.0, -0.5 - 6.0], rtol=1e-12)
    assert eval(repr(f), {"JointFriction": tw.JointFriction}) == f
    import pickle

    assert pickle.loads(pickle.dumps(f)) == f
    motor = tw.ActuatorParams(torque_constant=2.0, current_limit=10.0, friction=f)
    assert motor.motor_torque(50.0) == 20.0 and motor.motor_torque(-50.0) == -20.0
    assert motor.joint_torque(1.0, 2.0) == pytest.approx(2.0 - 5.0)


def test_interactive_torque_is_inverse_dynamics_minus_the_nominal_term(model, rng):
    q, dq, ddq = rng.normal(size=(3, 5))
    expected = model.inverse_dynamics(q, dq, ddq)[0] - 0.7 * ddq[0]
    assert model.interactive_torque(q, dq, ddq, 0, 0.7) == pytest.approx(expected, rel=1e-14)
    with pytest.raises(ValueError, match="^joint must be in 0..4, got 5$"):
        model.interactive_torque(q, dq, ddq, 5, 0.7)
