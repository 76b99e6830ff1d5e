"""The controller parts' bindings: the checks now made in C++ reach Python as ValueError naming
the argument and the value; the gains are bound beside their controllers; the reprs.

The closed forms are asserted by the C++ suites (tests/cpp/*_controller_test.cpp,
low_pass_filter_test.cpp, motion_command_test.cpp); this file checks only the bindings.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import twowheel as tw

nan, inf = math.nan, math.inf
MODEL = tw.RobotModel()
Q = np.array([0.0, 0.1, 0.8, -1.4, 0.6])


def balance():
    b = tw.BalanceController(tw.BalanceGains(kpd=100.0, kvd=10.0), 1e-3)
    b.reset(0.0, 0.0)
    return b


def wheel():
    return tw.CompliantWheelController(tw.WheelGains(), tw.ComplianceParams.paper_simulation(), 1e-3)


def arm():
    a = tw.ArmCogController(tw.ArmCogGains(), [0.15, 0.1, 0.06], 1e-3, Q[2:])
    a.reset(MODEL, Q, np.zeros(5))
    return a


CASES = [
    # BalanceController: every argument of update and reset (the checks moved into C++)
    pytest.param(lambda: balance().update(nan, 0, 0, 0), "body_angle must be finite, got nan", id="balance.body_angle"),
    pytest.param(lambda: balance().update(0, inf, 0, 0), "body_rate must be finite, got inf", id="balance.body_rate"),
    pytest.param(lambda: balance().update(0, 0, -inf, 0), "angle_command must be finite, got -inf", id="balance.angle_command"),
    pytest.param(lambda: balance().update(0, 0, 0, nan), "rate_command must be finite, got nan", id="balance.rate_command"),
    pytest.param(lambda: balance().update(0, 0, 0, 0, interaction=nan), "interaction must be finite, got nan", id="balance.interaction"),
    pytest.param(lambda: balance().reset(nan, 0.0), "wheel_angle must be finite, got nan", id="balance.wheel_angle"),
    pytest.param(lambda: balance().reset(0.0, inf), "wheel_rate must be finite, got inf", id="balance.wheel_rate"),
    pytest.param(lambda: tw.BalanceController(tw.BalanceGains(kpd=nan), 1e-3), "kpd must be finite, got nan", id="balance.kpd"),
    # CompliantWheelController
    pytest.param(lambda: wheel().update(nan, 0, 0, 0, 0, 0), "position_command must be finite, got nan", id="wheel.position_command"),
    pytest.param(lambda: wheel().update(0, inf, 0, 0, 0, 0), "velocity_command must be finite, got inf", id="wheel.velocity_command"),
    pytest.param(lambda: wheel().update(0, 0, nan, 0, 0, 0), "acceleration_command must be finite, got nan", id="wheel.acceleration_command"),
    pytest.param(lambda: wheel().update(0, 0, 0, -inf, 0, 0), "position must be finite, got -inf", id="wheel.position"),
    pytest.param(lambda: wheel().update(0, 0, 0, 0, nan, 0), "velocity must be finite, got nan", id="wheel.velocity"),
    pytest.param(lambda: wheel().update(0, 0, 0, 0, 0, inf), "environment_force must be finite, got inf", id="wheel.environment_force"),
    # ArmCogController and the pseudo-inverse
    pytest.param(lambda: arm().update(MODEL, Q, [0, 0, nan, 0, 0], [0, 0.2], [0, 0]), "dq must be finite, got nan at index 2", id="arm.dq"),
    pytest.param(lambda: arm().update(MODEL, Q, np.zeros(5), [inf, 0.2], [0, 0]), "cog_command must be finite, got inf at index 0", id="arm.cog_command"),
    pytest.param(lambda: arm().update(MODEL, Q, np.zeros(5), [0, 0.2], [0, nan]), "cog_velocity_command must be finite, got nan at index 1", id="arm.cog_velocity_command"),
    pytest.param(lambda: arm().reset(MODEL, Q, [nan, 0, 0, 0, 0]), "dq must be finite, got nan at index 0", id="arm.reset.dq"),
    pytest.param(
        lambda: tw.ArmCogController(tw.ArmCogGains(workspace_gain=600.0), [1, 1, 1], 1e-3, Q[2:]),
        "workspace_gain * sample_time must be <= 0.5",
        id="arm.workspace_gain*sample_time",
    ),
    pytest.param(lambda: tw.ArmCogController(tw.ArmCogGains(), [1, -1, 1], 1e-3, Q[2:]), "weights must all be > 0, got -1 at index 1", id="arm.weights<0"),
    pytest.param(lambda: tw.weighted_pseudo_inverse([[0, 0, nan], [0, 1, 0]], [1, 1, 1]), "jacobian must be finite, got nan", id="pinv.jacobian-nan"),
    pytest.param(lambda: tw.weighted_pseudo_inverse(np.zeros((2, 3)), [1, 1, 1]), "jacobian must have rank 2", id="pinv.singular"),
    # MotionProfile.evaluate checks its time and its (public, mutable) fields
    pytest.param(lambda: tw.MotionProfile().evaluate(nan), "t must be a time in s, got nan", id="motion.evaluate-nan"),
    pytest.param(lambda: tw.MotionProfile(acceleration=0.0).evaluate(3.0), "motion.acceleration must be a finite number > 0, got 0", id="motion.evaluate-acceleration=0"),
]


@pytest.mark.parametrize("call, fragment", CASES)
def test_bad_input_to_the_controller_parts_is_a_value_error_naming_argument_and_value(call, fragment):
    with pytest.raises(ValueError) as info:
        call()
    assert fragment in str(info.value)


def test_a_refused_update_leaves_the_controller_as_it_was():
    b = balance()
    b.update(0.02, -0.1, 0.0, 0.0)
    before = (b.acceleration_command, b.rate_command, b.angle_command)
    with pytest.raises(ValueError):
        b.update(0.02, nan, 0.0, 0.0)
    assert (b.acceleration_command, b.rate_command, b.angle_command) == before


def test_the_gains_are_bound_beside_their_controllers_and_construct_them():
    # Registered before PaperControllerConfig, whose fields show their Python names.
    config = tw.PaperControllerConfig()
    assert isinstance(config.balance, tw.BalanceGains)
    assert isinstance(config.motion, tw.MotionProfile)
    assert "BalanceGains" in tw.BalanceController.__init__.__doc__
    assert "ArmCogGains" in tw.ArmCogController.__init__.__doc__
    assert "twowheel::" not in tw.PaperControllerConfig.__init__.__doc__


def test_reprs_show_the_key_parameters():
    gains = tw.BalanceGains(kpd=100.0, kvd=10.0)
    assert repr(tw.BalanceController(gains, 0.002)) == (
        "BalanceController(gains=BalanceGains(kpd=100.0, kvd=10.0), sample_time=0.002)"
    )
    w = repr(wheel())
    assert w.startswith("CompliantWheelController(gains=WheelGains(kp=900.0, kv=60.0, ")
    assert "compliance=ComplianceParams(enabled=True" in w and w.endswith("sample_time=0.001)")
    a = repr(tw.ArmCogController(tw.ArmCogGains(), [0.15, 0.1, 0.06], 1e-3, [0.8, -1.4, 0.6]))
    assert a.startswith("ArmCogController(gains=ArmCogGains(khp=900.0")
    assert a.endswith("weights=[0.15, 0.1, 0.06], sample_time=0.001, posture_command=[0.8, -1.4, 0.6])")
    observer = tw.DisturbanceObserver(30.0, 0.69, 2.0, 1e-3)
    assert repr(tw.AccelerationController(observer, 5.0, False)) == (
        "AccelerationController(gain=30.0, nominal_inertia=0.69, nominal_torque_constant=2.0, "
        "sample_time=0.001, current_limit=5.0, compensate=False)"
    )
    config = tw.PaperControllerConfig()
    config.compliance = tw.ComplianceParams.off()
    p = repr(tw.PaperController(config))
    assert p.startswith("PaperController(sample_time=0.001, kpd=")
    assert "compliance=False, arm_cog_control=True, disturbance_compensation=True)" in p
    assert len(p) < 200
    # Each repr follows the object: a different gain shows.
    assert "kpd=50.0" in repr(tw.BalanceController(tw.BalanceGains(kpd=50.0, kvd=1.0), 1e-3))
