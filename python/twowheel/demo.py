"""A first look at the dynamics: the unactuated robot released from a tilt falls over.

With no motor torque the upright robot is an inverted multiple pendulum on a rolling wheel:
it falls, the wheel rolling back as the body tips forward, and without friction its total
energy stays constant. The run ends when the body reaches the horizontal (it would strike the
floor there).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ._core import RobotModel, RobotParams, integrate
from ._files import atomic_path


@dataclass(frozen=True)
class FreeFallResult:
    """Samples of an unactuated fall.

    Attributes
    ----------
    time : numpy.ndarray, shape (n,)
        s.
    q, dq : numpy.ndarray, shape (n, 5)
        Coordinates, rad, and velocities, rad/s.
    kinetic_energy, potential_energy : numpy.ndarray, shape (n,)
        J; potential energy measured from the floor.
    axle_x : numpy.ndarray, shape (n,)
        Horizontal position of the wheel axle, m.
    fall_time : float or None
        First time the body angle reached ±π/2, s; None if it did not within the run.
    """

    time: np.ndarray
    q: np.ndarray
    dq: np.ndarray
    kinetic_energy: np.ndarray
    potential_energy: np.ndarray
    axle_x: np.ndarray
    fall_time: float | None

    @property
    def total_energy(self) -> np.ndarray:
        """Kinetic plus potential energy, J, shape (n,)."""
        return self.kinetic_energy + self.potential_energy

    @property
    def max_energy_error(self) -> float:
        """Largest |E(t) - E(0)| relative to the largest kinetic energy reached; released upright
        (no motion, no kinetic energy) 0 when the energy stays exact, inf otherwise."""
        error = float(np.max(np.abs(self.total_energy - self.total_energy[0])))
        peak = float(np.max(self.kinetic_energy))
        if peak == 0.0:
            return 0.0 if error == 0.0 else math.inf
        return error / peak


def free_fall(
    tilt: float = 0.05, duration: float = 3.0, dt: float = 1e-3, params: RobotParams | None = None
) -> FreeFallResult:
    """Release the robot at rest with the body tilted by ``tilt`` and no torque.

    Parameters
    ----------
    tilt : float, optional
        Initial body angle θ0, rad (positive leans forward, +X).
    duration : float, optional
        Longest simulated time, s; the run stops early when the body reaches the horizontal.
    dt : float, optional
        RK4 step, s.
    params : RobotParams, optional
        The paper's Table 6 by default.

    Returns
    -------
    FreeFallResult
    """
    if not np.isfinite(tilt) or abs(tilt) >= np.pi / 2:
        raise ValueError(f"tilt must be a finite angle with |tilt| < pi/2 rad, got {tilt!r}")
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be a finite number > 0, got {duration!r}")
    model = RobotModel(params)
    zero_torque = np.zeros(5)

    def derivative(t, x):
        return np.concatenate((x[5:], model.forward_dynamics(x[:5], x[5:], zero_torque)))

    x0 = np.zeros(10)
    x0[1] = tilt
    time, states = integrate(derivative, x0, dt, int(round(duration / dt)))
    fallen = np.flatnonzero(np.abs(states[:, 1]) >= np.pi / 2)
    end = fallen[0] + 1 if fallen.size else time.size
    time, states = time[:end], states[:end]
    q, dq = states[:, :5], states[:, 5:]
    return FreeFallResult(
        time=time,
        q=q,
        dq=dq,
        kinetic_energy=np.array([model.kinetic_energy(a, b) for a, b in zip(q, dq)]),
        potential_energy=np.array([model.potential_energy(a) for a in q]),
        axle_x=model.params.wheel_radius * (q[:, 0] + q[:, 1]),
        fall_time=float(time[-1]) if fallen.size else None,
    )


def plot_free_fall(result: FreeFallResult, path: str | Path) -> Path:
    """Write a two-panel figure of the fall (body angle; energies) to ``path``.

    Parameters
    ----------
    result : FreeFallResult
        The run of :func:`free_fall` to plot.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax_angle, ax_energy) = plt.subplots(2, 1, sharex=True, figsize=(7, 6), constrained_layout=True)
    ax_angle.plot(result.time, result.q[:, 1], label="body angle θ0")
    ax_angle.plot(result.time, result.q[:, 0] + result.q[:, 1], label="wheel angle θw + θ0")
    ax_angle.set_ylabel("angle (rad)")
    ax_angle.legend()
    ax_angle.set_title("Unactuated robot released from a tilt")
    ax_energy.plot(result.time, result.kinetic_energy, label="kinetic")
    ax_energy.plot(result.time, result.potential_energy - result.potential_energy[0], label="potential − initial")
    ax_energy.plot(result.time, result.total_energy - result.total_energy[0], label="total − initial")
    ax_energy.set_xlabel("time (s)")
    ax_energy.set_ylabel("energy (J)")
    ax_energy.legend()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120, format=Path(path).suffix.lstrip(".") or "png")
    plt.close(fig)
    return Path(path)
