"""Least-squares fits of Coulomb + viscous friction per direction."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .._core import JointFriction

#: Huber's tuning constant: 95 % efficiency for Gaussian residuals, bounded influence beyond.
HUBER_K = 1.345


@dataclasses.dataclass(frozen=True)
class FrictionFit:
    """Fitted friction, as a load torque (positive for positive velocity).

    For v > 0: ``τ = coulomb_pos + viscous_pos·v``; for v < 0: ``τ = −coulomb_neg + viscous_neg·v``
    (coulomb values are magnitudes). With a Stribeck term the Coulomb part is
    ``F_c + (F_s − F_c)·exp(−(v/v_s)²)`` in each direction.

    Parameters
    ----------
    viscous_pos, viscous_neg : float
        Viscous coefficient per direction, N·m·s/rad.
    coulomb_pos, coulomb_neg : float
        Coulomb torque per direction, N·m (the negative direction's as a magnitude).

    Attributes
    ----------
    coulomb_pos, viscous_pos, coulomb_neg, viscous_neg : float
        N·m and N·m·s/rad (NaN for a direction not fitted).
    stderr : dict
        Standard error of each parameter (same keys), N·m or N·m·s/rad.
    r2 : float
        Coefficient of determination over all samples used.
    n_samples : int
    loss : str
        ``"linear"`` (ordinary least squares) or ``"huber"``.
    stribeck : dict or None
        ``{"static_pos", "static_neg", "velocity"}`` (N·m, N·m, rad/s) when fitted.
    """

    coulomb_pos: float
    viscous_pos: float
    coulomb_neg: float
    viscous_neg: float
    stderr: dict
    r2: float
    n_samples: int
    loss: str
    stribeck: dict | None = None

    def torque(self, velocity):
        """Predicted friction torque (N·m) at ``velocity`` (rad/s, scalar or array)."""
        v = np.asarray(velocity, dtype=float)
        pos = self.coulomb_pos + self.viscous_pos * v
        neg = -self.coulomb_neg + self.viscous_neg * v
        if self.stribeck is not None:
            bump = np.exp(-((v / self.stribeck["velocity"]) ** 2))
            pos = pos + (self.stribeck["static_pos"] - self.coulomb_pos) * bump
            neg = neg - (self.stribeck["static_neg"] - self.coulomb_neg) * bump
        out = np.where(v > 0, pos, np.where(v < 0, neg, 0.0))
        return float(out) if out.ndim == 0 else out

    def to_joint_friction(self, velocity_band: float = 0.01) -> JointFriction:
        """The fit as the simulator's JointFriction (Stribeck term dropped), e.g. for
        ``PaperControllerConfig.rtob_friction``. A direction not fitted takes the other's values.

        Parameters
        ----------
        velocity_band : float, optional
            Half-width of the velocity band around zero over which the Coulomb term is smoothed,
            rad/s (> 0).
        """
        values = [self.coulomb_pos, self.coulomb_neg, self.viscous_pos, self.viscous_neg]
        cp, cn, vp, vn = values
        if math.isnan(cp):
            cp, vp = cn, vn
        if math.isnan(cn):
            cn, vn = cp, vp
        return JointFriction(
            coulomb_pos=max(cp, 0.0), coulomb_neg=max(cn, 0.0),
            viscous_pos=max(vp, 0.0), viscous_neg=max(vn, 0.0), velocity_band=velocity_band,
        )

    def to_dict(self) -> dict:
        """JSON-ready: the four parameters, ``stderr_<name>`` for each, ``r2`` and the rest."""
        d = {k: getattr(self, k) for k in ("coulomb_pos", "viscous_pos", "coulomb_neg", "viscous_neg")}
        d.update({f"stderr_{k}": v for k, v in self.stderr.items()})
        d.update(r2=self.r2, n_samples=self.n_samples, loss=self.loss)
        if self.stribeck is not None:
            d["stribeck"] = dict(self.stribeck)
        return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in d.items()}


def _robust_scale(residual: np.ndarray) -> float:
    """The residuals' standard deviation estimated from their median absolute deviation
    (1.4826 MAD: σ for Gaussian residuals), in the residuals' unit; the outliers that the
    Huber weights down-weight barely move it."""
    return float(1.4826 * np.median(np.abs(residual - np.median(residual))))


def _huber_fit(solve, residual_of, y: np.ndarray, loss: str):
    """The one robust fit of this module: ordinary or Huber least squares of a model to ``y``.

    ``solve(weights)`` returns the parameters minimizing Σ weights·residual² (for the linear
    model, weighted least squares; for the Stribeck model, nonlinear least squares from the
    previous parameters); ``residual_of(parameters)`` returns y − model, (n,) in y's unit.
    With ``loss="huber"`` the weights are Huber's, min(1, k·s / |r|) with k = HUBER_K and the
    scale s re-estimated from the MAD at each pass (iteratively reweighted least squares), until
    the parameters stop changing (relative 1e-12) or 100 passes.

    Returns (parameters, residual (n,), weights (n,)).
    """
    weights = np.ones_like(y)
    params = solve(weights)
    if loss == "huber":
        for _ in range(100):
            residual = residual_of(params)
            scale = _robust_scale(residual)
            if scale <= 1e-15 * (1.0 + np.max(np.abs(y))):
                break  # an exact fit: nothing to down-weight
            u = np.abs(residual) / (HUBER_K * scale)
            new_weights = np.where(u <= 1.0, 1.0, 1.0 / np.maximum(u, 1.0))
            new_params = solve(new_weights)
            converged = np.allclose(new_params, params, rtol=1e-12, atol=1e-14)
            params, weights = new_params, new_weights
            if converged:
                break
    return params, residual_of(params), weights


def _linear_fit(x: np.ndarray, y: np.ndarray, loss: str):
    """Coefficients, residuals and weights of an OLS or Huber fit of y ≈ x·b, x (n, p)."""

    def solve(weights):
        sw = np.sqrt(weights)
        coef, *_ = np.linalg.lstsq(x * sw[:, None], y * sw, rcond=None)
        return coef

    return _huber_fit(solve, lambda coef: y - x @ coef, y, loss)


def _stderr(jacobian: np.ndarray, residual: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """Standard errors of a (weighted) least-squares fit, (p,), from the model's Jacobian
    d model / d parameters (n, p) at the solution (x itself for a linear model)."""
    n, p = jacobian.shape
    if n <= p:
        return np.full(p, np.nan)
    xw = jacobian * np.sqrt(weights)[:, None]
    sigma2 = float(np.sum(weights * residual**2) / (n - p))
    try:
        cov = sigma2 * np.linalg.inv(xw.T @ xw)
    except np.linalg.LinAlgError:
        return np.full(p, np.nan)
    return np.sqrt(np.maximum(np.diag(cov), 0.0))


def _samples(values, name: str) -> np.ndarray:
    """``values`` as a 1-D float array; TypeError naming ``name`` for anything not numbers."""
    if isinstance(values, (str, bytes)):
        raise TypeError(f"{name} must be an array-like of numbers, got {type(values).__name__}")
    array = np.asarray(values)
    if array.dtype.kind not in "fiub":
        raise TypeError(f"{name} must be an array-like of numbers, got {type(values).__name__} of {array.dtype}")
    if array.ndim > 1:
        from .data import FrictionDataError

        raise FrictionDataError(f"{name} must be 1-D, got shape {array.shape}")
    return array.astype(float).ravel()


def fit_friction(data=None, *, velocity=None, torque=None, directions: str = "both",
                 loss: str = "huber", stribeck: bool = False, source: str = "data") -> FrictionFit:
    """Fit Coulomb + viscous friction per direction by least squares.

    Parameters
    ----------
    data : FrictionData, optional
        Samples (or per-test averages); alternatively pass ``velocity`` and ``torque``.
    velocity, torque : array_like, optional
        rad/s and N·m, same length.
    directions : {"both", "positive", "negative"}
        Which directions to fit; each needs at least two distinct velocities.
    loss : {"huber", "linear"}
        ``"huber"`` (default) down-weights residuals beyond 1.345 robust standard deviations
        (iteratively reweighted least squares, scale from the MAD): a few bad readings, such as
        a test logged before the transient ended, barely move the fit, while clean Gaussian data
        lose only 5 % efficiency. ``"linear"``: ordinary least squares.
    stribeck : bool
        Also fit a Stribeck term (static friction and its velocity scale; nonlinear least
        squares, needs at least four distinct speeds per direction).
    source : str
        Named in error messages (a file name).

    Raises
    ------
    FrictionDataError
        Too few distinct velocities in a fitted direction, only one sign when both are asked,
        no samples, non-finite values, or unknown options.
    """
    from .data import FrictionData, FrictionDataError

    if data is not None:
        if velocity is not None or torque is not None:
            raise TypeError("give either data or velocity and torque, not both")
        if not isinstance(data, FrictionData):
            raise TypeError(f"data must be a FrictionData (or pass velocity= and torque=), got {type(data).__name__}")
        source = data.source
        v = _samples(data.velocity, "data.velocity")
        t = _samples(data.torque, "data.torque")
    else:
        if velocity is None or torque is None:
            raise TypeError("fit_friction needs data, or velocity and torque")
        v = _samples(velocity, "velocity")
        t = _samples(torque, "torque")
    if v.shape != t.shape:
        raise FrictionDataError(f"{source}: velocity and torque must have the same length, got {v.size} and {t.size}")
    if directions not in ("both", "positive", "negative"):
        raise FrictionDataError(f"directions must be 'both', 'positive' or 'negative', got {directions!r}")
    if loss not in ("huber", "linear"):
        raise FrictionDataError(f"loss must be 'huber' or 'linear', got {loss!r}")
    if v.size == 0:
        raise FrictionDataError(f"{source}: no samples")
    if not (np.all(np.isfinite(v)) and np.all(np.isfinite(t))):
        bad = int(np.flatnonzero(~(np.isfinite(v) & np.isfinite(t)))[0])
        raise FrictionDataError(f"{source}: sample {bad} is not finite")

    wanted = {"both": ("positive", "negative"), "positive": ("positive",), "negative": ("negative",)}[directions]
    masks = {"positive": v > 0, "negative": v < 0}
    if not (masks["positive"].any() or masks["negative"].any()):
        raise FrictionDataError(f"{source}: every velocity is 0; friction needs samples in motion")
    if directions == "both":
        missing = [d for d in wanted if not masks[d].any()]
        if missing:
            raise FrictionDataError(
                f"{source}: only {'positive' if missing == ['negative'] else 'negative'} velocities, "
                f"but both directions are to be fitted (use directions='{'positive' if missing == ['negative'] else 'negative'}')"
            )
    needed = 4 if stribeck else 2
    params = {"coulomb_pos": math.nan, "viscous_pos": math.nan, "coulomb_neg": math.nan, "viscous_neg": math.nan}
    errors = dict.fromkeys(params, math.nan)
    fitted_parts, stribeck_params = [], {}
    for direction in wanted:
        mask = masks[direction]
        distinct = np.unique(v[mask]).size
        if distinct < needed:
            raise FrictionDataError(
                f"{source}: {distinct} distinct {direction} velocit{'y' if distinct == 1 else 'ies'}; "
                f"fitting the {direction} direction needs at least {needed}"
            )
        vv, tt = v[mask], t[mask]
        sign = 1.0 if direction == "positive" else -1.0
        suffix = "pos" if direction == "positive" else "neg"
        x = np.column_stack((np.full(vv.size, sign), vv))
        coef, residual, weights = _linear_fit(x, tt, loss)
        se = _stderr(x, residual, weights)
        if stribeck:
            coef, se, residual, extra = _fit_stribeck(vv, tt, sign, coef, loss)
            stribeck_params[f"static_{suffix}"] = extra[0]
            stribeck_params.setdefault("velocities", []).append(extra[1])
        params[f"coulomb_{suffix}"], params[f"viscous_{suffix}"] = float(coef[0]), float(coef[1])
        errors[f"coulomb_{suffix}"], errors[f"viscous_{suffix}"] = float(se[0]), float(se[1])
        fitted_parts.append((tt, residual))
    all_t = np.concatenate([p[0] for p in fitted_parts])
    all_r = np.concatenate([p[1] for p in fitted_parts])
    total = float(np.sum((all_t - all_t.mean()) ** 2))
    r2 = 1.0 - float(np.sum(all_r**2)) / total if total > 0 else 1.0
    strib = None
    if stribeck:
        strib = {
            "static_pos": stribeck_params.get("static_pos", math.nan),
            "static_neg": stribeck_params.get("static_neg", math.nan),
            "velocity": float(np.mean(stribeck_params["velocities"])),
        }
    return FrictionFit(**params, stderr=errors, r2=r2, n_samples=int(all_t.size), loss=loss, stribeck=strib)


def _fit_stribeck(v, t, sign, start, loss):
    """τ = sign·(F_c + (F_s − F_c) e^{−(v/v_s)²}) + D v by nonlinear least squares, through the
    same Huber fit as the linear model. Returns ((F_c, D), their standard errors, residual (n,),
    (F_s, v_s))."""
    try:
        from scipy.optimize import least_squares
    except ImportError as error:
        raise ImportError("the Stribeck fit needs scipy, which is not installed: "
                          "pip install 'twowheel[stribeck]' (or pip install scipy)") from error

    def model(p):
        fc, d, fs, vs = p
        return sign * (fc + (fs - fc) * np.exp(-((v / vs) ** 2))) + d * v

    vs0 = max(np.min(np.abs(v)), 1e-3)
    last = {"p": np.array([start[0], start[1], start[0] * 1.2, vs0]), "jac": None}

    def solve(weights):
        sw = np.sqrt(weights)
        result = least_squares(
            lambda p: sw * (model(p) - t), last["p"],
            bounds=([-np.inf, -np.inf, -np.inf, 1e-6], np.inf), xtol=1e-15, ftol=1e-15, gtol=1e-15,
        )
        # Each pass starts from the previous solution; the model's own Jacobian (the weights
        # divided out, all > 0) gives the standard errors.
        last["p"], last["jac"] = result.x, result.jac / sw[:, None]
        return result.x

    # _huber_fit returns the parameters of its last solve, so last["jac"] is taken at them.
    p, residual, weights = _huber_fit(solve, lambda p: t - model(p), t, loss)
    se = _stderr(last["jac"], residual, weights)
    return p[:2], se[:2], residual, (float(p[2]), float(p[3]))
