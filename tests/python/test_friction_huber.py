"""One Huber fit in twowheel.friction.fit (issue 18, item 7): the linear and the Stribeck model
are both fitted by ``_huber_fit``, and its result solves Huber's estimating equations."""

import numpy as np
import pytest

from twowheel.friction import fit as fit_module
from twowheel.friction import fit_friction

FC, FS, VS, D = 0.9, 1.5, 0.2, 10.0  # N·m, N·m, rad/s, N·m·s/rad


def stribeck_torque(v):
    return np.sign(v) * (FC + (FS - FC) * np.exp(-((v / VS) ** 2))) + D * v


def test_both_models_go_through_the_one_huber_fit(monkeypatch):
    calls = []
    original = fit_module._huber_fit

    def spy(solve, residual_of, y, loss):
        calls.append(loss)
        return original(solve, residual_of, y, loss)

    monkeypatch.setattr(fit_module, "_huber_fit", spy)
    v = np.concatenate([np.linspace(0.05, 2, 20), -np.linspace(0.05, 2, 20)])
    fit_friction(velocity=v, torque=stribeck_torque(v), stribeck=True, loss="huber")
    # Per direction: the linear start, then the Stribeck model.
    assert calls == ["huber"] * 4


def test_the_linear_huber_fit_solves_hubers_estimating_equations():
    # At the Huber estimate, Σ ψ(r_i / (k s)) x_i = 0 with ψ(u) = clip(u, −1, 1) and s the
    # residuals' robust scale: the weighted normal equations at the converged weights.
    rng = np.random.default_rng(4)
    v = np.linspace(0.2, 2.0, 40)
    torque = 0.8 + 0.3 * v + rng.normal(0.0, 0.01, v.size)
    torque[[5, 17, 30]] += [0.4, -0.3, 0.6]
    x = np.column_stack((np.ones_like(v), v))
    coef, residual, weights = fit_module._linear_fit(x, torque, "huber")
    scale = fit_module._robust_scale(residual)
    psi = np.clip(residual / (fit_module.HUBER_K * scale), -1.0, 1.0)
    assert np.all(weights[[5, 17, 30]] < 0.2), "the outliers are down-weighted"
    np.testing.assert_allclose(x.T @ psi, 0.0, atol=1e-6 * np.abs(x).sum())
    # Ordinary least squares does not solve them: the test can tell the two apart.
    ols, *_ = np.linalg.lstsq(x, torque, rcond=None)
    psi_ols = np.clip((torque - x @ ols) / (fit_module.HUBER_K * scale), -1.0, 1.0)
    assert np.max(np.abs(x.T @ psi_ols)) > 1e3 * 1e-6 * np.abs(x).sum()


def test_a_stribeck_fit_with_huber_loss_shrugs_off_an_outlier():
    v = np.concatenate([np.linspace(0.05, 2, 20), -np.linspace(0.05, 2, 20)])
    rng = np.random.default_rng(9)
    torque = stribeck_torque(v) + rng.normal(0.0, 1e-3, v.size)
    torque[3] += 0.5  # one reading logged before the transient ended
    robust = fit_friction(velocity=v, torque=torque, stribeck=True, loss="huber")
    plain = fit_friction(velocity=v, torque=torque, stribeck=True, loss="linear")
    robust_error = abs(robust.stribeck["static_pos"] - FS)
    plain_error = abs(plain.stribeck["static_pos"] - FS)
    assert robust_error < 0.02 * FS
    assert plain_error > 3 * robust_error
    assert robust.coulomb_pos == pytest.approx(FC, rel=0.02) and robust.viscous_pos == pytest.approx(D, rel=0.01)
    assert np.isfinite(robust.stderr["coulomb_pos"]) and robust.stderr["coulomb_pos"] > 0
