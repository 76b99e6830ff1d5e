"""The public API as a user's typed code calls it: run by pytest, and checked by mypy
(scripts/lint.sh; pyproject.toml's [tool.mypy] lists this file) against the extension's stub.

Each annotation below is what the stub promises; the asserts check that the objects returned have
the shapes the stub's annotations name (``(5,)`` for a column vector, ``(5, 5)`` for M).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

import twowheel as tw


def test_the_model_returns_what_the_stub_annotates() -> None:
    model: tw.RobotModel = tw.RobotModel()
    q = np.array([0.0, 0.05, 0.3, -0.2, 0.1])
    dq = np.zeros(5)
    ddq: npt.NDArray[np.float64] = model.forward_dynamics(q, dq, np.zeros(5), wheel_force=-20.0)
    terms: tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]
    terms = model.dynamics_terms(q, dq)
    mass, coriolis, gravity = terms
    assert ddq.shape == (5,) and mass.shape == (5, 5) and coriolis.shape == (5,) and gravity.shape == (5,)
    tau: npt.NDArray[np.float64] = model.inverse_dynamics(q, dq, ddq)
    assert tau.shape == (5,)


def test_a_run_returns_what_the_stub_annotates() -> None:
    scenario: tw.Scenario = tw.paper_scenario()
    scenario.options.duration = 0.05
    result: tw.SimulationResult = tw.simulate(scenario)
    fell: bool = bool(result.fell)
    time: npt.NDArray[np.float64] = result.time
    assert not fell and time.ndim == 1 and result.states.shape == (10, time.size)
