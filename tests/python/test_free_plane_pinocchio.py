"""The free-plane dynamics (axle free in x and z) against Pinocchio on the same robot built as a
tree: prismatic X and Z joints at the axle (the planar base joints ``x``, ``z`` of the MJCF
export) carrying the wheel's mass, a revolute Y joint for the wheel's spin (φ, absolute), and
the body and arm chain. s = (x, z, θw, θ0, θ1, θ2, θ3) maps to Pinocchio's p = (x, z, φ, θ0..θ3)
by φ = θw + θ0: p = B s, so M = Bᵀ M_p B, bias = Bᵀ h_p, gravity = Bᵀ g_p."""

import numpy as np
import pytest

import twowheel as tw

from conftest import import_or_skip

pin = import_or_skip("pinocchio")


def build_free_plane(params: tw.RobotParams):
    model = pin.Model()
    model.gravity.linear = np.array([0.0, 0.0, -params.gravity])

    def inertia(mass, z, spin):
        return pin.Inertia(mass, np.array([0.0, 0.0, z]), np.diag([0.0, spin, 0.0]))

    x = model.addJoint(0, pin.JointModelPX(), pin.SE3.Identity(), "x")
    model.appendBodyToJoint(x, inertia(0.0, 0.0, 0.0), pin.SE3.Identity())
    axle = model.addJoint(x, pin.JointModelPZ(), pin.SE3.Identity(), "z")
    model.appendBodyToJoint(axle, inertia(params.wheel_mass, 0.0, 0.0), pin.SE3.Identity())
    wheel = model.addJoint(axle, pin.JointModelRY(), pin.SE3.Identity(), "wheel")
    model.appendBodyToJoint(wheel, inertia(0.0, 0.0, params.wheel_inertia), pin.SE3.Identity())
    parent = model.addJoint(axle, pin.JointModelRY(), pin.SE3.Identity(), "theta0")
    model.appendBodyToJoint(parent, inertia(params.body_mass, params.body_length, params.body_inertia),
                            pin.SE3.Identity())
    offset = params.body_length
    for i in range(3):
        joint = model.addJoint(parent, pin.JointModelRY(), pin.SE3(np.eye(3), np.array([0.0, 0.0, offset])),
                               f"theta{i + 1}")
        model.appendBodyToJoint(joint, inertia(params.link_masses[i], params.link_lengths[i],
                                               params.link_inertias[i]), pin.SE3.Identity())
        parent, offset = joint, params.link_lengths[i]
    return model


def test_free_plane_terms_agree_with_pinocchio(rng):
    params = tw.RobotParams(body_mass=11.0, link_masses=(1.3, 0.7, 0.45), body_inertia=0.21,
                            link_inertias=(0.011, 0.007, 0.003), wheel_inertia=0.25)
    model = tw.RobotModel(params)
    pmodel = build_free_plane(params)
    pdata = pmodel.createData()
    b = np.eye(7)
    b[2, 3] = 1.0  # φ = θw + θ0
    worst = {"M": 0.0, "bias": 0.0, "gravity": 0.0}
    for _ in range(100):
        s = np.concatenate([rng.uniform(-1.0, 1.0, 2), rng.uniform(-np.pi, np.pi, 5)])
        ds = rng.uniform(-3.0, 3.0, 7)
        p, dp = b @ s, b @ ds
        m_p = pin.crba(pmodel, pdata, p)
        m_p = np.triu(m_p) + np.triu(m_p, 1).T
        g_p = pin.computeGeneralizedGravity(pmodel, pdata, p)
        h_p = pin.rnea(pmodel, pdata, p, dp, np.zeros(7)) - g_p
        m, bias, gravity = tw.free_plane_terms(model, s, ds)
        for key, expected, actual in (("M", b.T @ m_p @ b, m), ("bias", b.T @ h_p, bias),
                                      ("gravity", b.T @ g_p, gravity)):
            worst[key] = max(worst[key], float(np.max(np.abs(expected - actual))))
    assert max(worst.values()) <= 1e-9, worst


def test_rolling_projection_of_the_free_plane_is_the_rigid_model(rng):
    model = tw.RobotModel(tw.RobotParams(rotor_inertias=(0.5, 0.05, 0.05, 0.05)))
    jc = tw.rolling_constraint_jacobian(0.2)
    assert jc.shape == (7, 5)
    q = rng.uniform(-1.0, 1.0, 5)
    s = np.concatenate([[0.2 * (q[0] + q[1]), 0.2], q])
    m, _, _ = tw.free_plane_terms(model, s, np.zeros(7))
    np.testing.assert_allclose(jc.T @ m @ jc, model.mass_matrix(q), atol=1e-12)
    with pytest.raises(ValueError, match="s must have 7 elements"):
        tw.free_plane_terms(model, np.zeros(6), np.zeros(7))
