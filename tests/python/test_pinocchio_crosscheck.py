"""The closed-form model against Pinocchio's rigid-body algorithms on the same robot.

Pinocchio has no rolling constraint, so the robot is built as a tree with coordinates
p = (x, φ, θ0, θ1, θ2, θ3): a prismatic X joint at axle height carrying the wheel's mass, a
revolute Y joint for the wheel's spin, and a revolute Y chain for the body and the arm, point
masses at the link tips. Rolling without slip is the linear map p = A q (x = R(θw + θ0),
φ = θw + θ0), so the constrained equations are M = Aᵀ M_p A, H = Aᵀ h_p, G = Aᵀ g_p.
A positive rotation about +Y tilts +Z towards +X: the paper's clockwise-positive convention.
"""

import numpy as np
import pytest

import twowheel as tw

from conftest import import_or_skip

pin = import_or_skip("pinocchio")


def build_pinocchio(params: tw.RobotParams):
    model = pin.Model()
    model.gravity.linear = np.array([0.0, 0.0, -params.gravity])
    r = params.wheel_radius

    def inertia(mass, z, spin):
        return pin.Inertia(mass, np.array([0.0, 0.0, z]), np.diag([0.0, spin, 0.0]))

    axle = model.addJoint(0, pin.JointModelPX(), pin.SE3(np.eye(3), np.array([0.0, 0.0, r])), "x")
    model.appendBodyToJoint(axle, inertia(params.wheel_mass, 0.0, 0.0), pin.SE3.Identity())
    wheel = model.addJoint(axle, pin.JointModelRY(), pin.SE3.Identity(), "wheel")
    model.appendBodyToJoint(wheel, inertia(0.0, 0.0, params.wheel_inertia), pin.SE3.Identity())
    parent = model.addJoint(axle, pin.JointModelRY(), pin.SE3.Identity(), "body")
    model.appendBodyToJoint(
        parent, inertia(params.body_mass, params.body_length, params.body_inertia), pin.SE3.Identity()
    )
    offset = params.body_length
    for i in range(3):
        joint = model.addJoint(
            parent, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([0.0, 0.0, offset])), f"arm{i + 1}"
        )
        model.appendBodyToJoint(
            joint,
            inertia(params.link_masses[i], params.link_lengths[i], params.link_inertias[i]),
            pin.SE3.Identity(),
        )
        parent, offset = joint, params.link_lengths[i]
    return model


def rolling_map(radius):
    a = np.zeros((6, 5))
    a[0, :2] = radius  # x = R (θw + θ0)
    a[1, :2] = 1.0  # φ = θw + θ0
    a[2:, 1:] = np.eye(4)  # θ0..θ3
    return a


PARAMS = {
    "paper": tw.RobotParams(),
    "inertias": tw.RobotParams(
        body_mass=11.0,
        link_masses=(1.3, 0.7, 0.45),
        body_inertia=0.21,
        link_inertias=(0.011, 0.007, 0.003),
        wheel_inertia=0.25,
        gravity=9.80665,
    ),
}


@pytest.mark.parametrize("name", PARAMS)
def test_mass_matrix_coriolis_and_gravity_agree_with_pinocchio(name, rng):
    params = PARAMS[name]
    ours = tw.RobotModel(params)
    pmodel = build_pinocchio(params)
    pdata = pmodel.createData()
    a = rolling_map(params.wheel_radius)
    worst = {"M": 0.0, "H": 0.0, "G": 0.0}
    for _ in range(100):
        q = rng.uniform(-np.pi, np.pi, 5)
        dq = rng.uniform(-5.0, 5.0, 5)
        p, dp = a @ q, a @ dq
        m_p = pin.crba(pmodel, pdata, p)
        m_p = np.triu(m_p) + np.triu(m_p, 1).T  # crba fills the upper triangle
        g_p = pin.computeGeneralizedGravity(pmodel, pdata, p)
        h_p = pin.rnea(pmodel, pdata, p, dp, np.zeros(6)) - g_p
        for key, expected, actual in (
            ("M", a.T @ m_p @ a, ours.mass_matrix(q)),
            ("H", a.T @ h_p, ours.coriolis_centrifugal(q, dq)),
            ("G", a.T @ g_p, ours.gravity(q)),
        ):
            worst[key] = max(worst[key], float(np.max(np.abs(expected - actual))))
    assert worst["M"] <= 1e-9, worst
    assert worst["H"] <= 1e-9, worst
    assert worst["G"] <= 1e-9, worst


def test_forward_dynamics_agrees_with_pinocchio_on_the_constrained_system(rng):
    params = PARAMS["inertias"]
    ours = tw.RobotModel(params)
    pmodel = build_pinocchio(params)
    pdata = pmodel.createData()
    a = rolling_map(params.wheel_radius)
    for _ in range(20):
        q, dq = rng.uniform(-np.pi, np.pi, 5), rng.uniform(-5, 5, 5)
        tau = np.array([rng.uniform(-20, 20), 0.0, *rng.uniform(-5, 5, 3)])
        force = rng.uniform(-50, 50)
        p, dp = a @ q, a @ dq
        m_p = pin.crba(pmodel, pdata, p)
        m_p = np.triu(m_p) + np.triu(m_p, 1).T
        nle = pin.nonLinearEffects(pmodel, pdata, p, dp)
        # A horizontal force on the axle is a generalized force on the prismatic x joint.
        f_p = np.zeros(6)
        f_p[0] = force
        expected = np.linalg.solve(a.T @ m_p @ a, tau + a.T @ (f_p - nle))
        np.testing.assert_allclose(ours.forward_dynamics(q, dq, tau, force), expected, rtol=0, atol=1e-9)
