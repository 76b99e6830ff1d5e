"""The controller's parts, stepped from Python."""

import numpy as np
import pytest

import twowheel as tw

MODEL = tw.RobotModel()
Q = np.array([0.0, 0.1, 0.8, -1.4, 0.6])


def test_balance_controller_is_eq_15_and_integrates_its_command():
    gains = tw.BalanceGains(kpd=100.0, kvd=10.0)
    balance = tw.BalanceController(gains, 1e-3)
    balance.reset(wheel_angle=0.0, wheel_rate=0.0)
    a = balance.update(0.02, -0.1, 0.0, 0.0, interaction=0.5)
    assert a == pytest.approx(100.0 * 0.02 + 10.0 * -0.1 - 0.5)
    balance.update(0.02, -0.1, 0.0, 0.0, interaction=0.5)
    assert balance.rate_command == pytest.approx(a * 1e-3)  # the held acceleration, integrated
    assert balance.angle_command == pytest.approx(0.5 * a * 1e-6)


def test_compliant_wheel_controller_yields_by_c_env_in_steady_state():
    wheel = tw.CompliantWheelController(tw.WheelGains(), tw.ComplianceParams.paper_simulation(), 1e-3)
    for _ in range(3000):  # 3 s ≫ 1/ω_env
        wheel.update(0.0, 0.0, 0.0, 0.0, 0.0, 50.0)
    assert wheel.compliance_position == pytest.approx(1e-4 * 50.0, rel=1e-6)  # C_env·F
    off = tw.CompliantWheelController(tw.WheelGains(), tw.ComplianceParams.off(), 1e-3)
    assert off.update(0.01, 0.0, 0.0, 0.0, 0.0, 50.0) == pytest.approx(900.0 * 0.01)


def test_virtual_pendulum_and_reduced_model_agree_on_gravity():
    vdip = tw.virtual_pendulum(MODEL, Q)
    assert vdip["length"] == pytest.approx(np.linalg.norm(MODEL.arm_cog(Q)))
    assert vdip["relative_angle"] == pytest.approx(vdip["angle"] - Q[1])
    _, _, g = tw.reduced_pendulum_model(MODEL.params, [0.0, Q[1], vdip["angle"]], [0, 0, 0], vdip["length"], vdip["arm_mass"])
    assert MODEL.gravity(Q)[1] == pytest.approx(g[1] + g[2], rel=1e-12)


def test_arm_cog_controller_and_the_weighted_pseudo_inverse():
    jacobian = MODEL.arm_cog_jacobian(Q)[:, 2:]
    pinv = tw.weighted_pseudo_inverse(jacobian, [0.15, 0.1, 0.06])
    np.testing.assert_allclose(jacobian @ pinv, np.eye(2), atol=1e-12)
    with pytest.raises(ValueError, match=r"jacobian must have shape \(2, 3\)"):
        tw.weighted_pseudo_inverse(np.eye(3), [1, 1, 1])
    arm = tw.ArmCogController(tw.ArmCogGains(), [0.15, 0.1, 0.06], 1e-3, Q[2:])
    arm.reset(MODEL, Q, np.zeros(5))
    target = MODEL.arm_cog(Q) + np.array([0.01, 0.0])
    ddq = arm.update(MODEL, Q, np.zeros(5), target, [0.0, 0.0])
    assert ddq.shape == (3,)
    # At rest the task acceleration asked for is K_hp times the error, delivered through J.
    np.testing.assert_allclose(jacobian @ ddq, 900.0 * np.array([0.01, 0.0]), rtol=1e-9, atol=1e-9)
