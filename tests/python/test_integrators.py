"""The C++ integrators called with Python state-derivative functions."""

import math
import traceback

import numpy as np
import pytest

import twowheel as tw

OMEGA = 2.0


def oscillator(t, x):
    return np.array([x[1], -OMEGA**2 * x[0]])


def closed_form(t):
    return np.array([np.cos(OMEGA * t), -OMEGA * np.sin(OMEGA * t)])


def test_rk4_matches_the_harmonic_oscillator_at_fourth_order():
    errors = []
    for dt in (0.02, 0.01):
        t, x = tw.integrate(oscillator, [1.0, 0.0], dt, round(10.0 / dt))
        assert t.shape == (round(10.0 / dt) + 1,) and x.shape == (t.size, 2)
        errors.append(np.max(np.abs(x - closed_form(t[:, None]).T.reshape(-1, 2))))
    assert errors[1] <= 1e-6
    assert errors[0] / errors[1] == pytest.approx(16.0, abs=1.5)


def test_euler_is_first_order_and_steps_agree_with_integrate():
    finals = []
    for dt in (1e-3, 5e-4):
        _, x = tw.integrate(oscillator, [1.0, 0.0], dt, round(1.0 / dt), method="euler")
        finals.append(np.linalg.norm(x[-1] - closed_form(1.0)))
    assert finals[0] / finals[1] == pytest.approx(2.0, abs=0.1)
    _, x = tw.integrate(oscillator, [1.0, 0.0], 0.01, 1, t0=0.5)
    np.testing.assert_array_equal(tw.rk4_step(oscillator, 0.5, [1.0, 0.0], 0.01), x[1])
    _, x = tw.integrate(oscillator, [1.0, 0.0], 0.01, 1, method="euler")
    np.testing.assert_array_equal(tw.euler_step(oscillator, 0.0, [1.0, 0.0], 0.01), x[1])


def test_time_samples_are_exact_multiples_of_the_step():
    t, _ = tw.integrate(oscillator, [1.0, 0.0], 0.1, 30, t0=1.0)
    np.testing.assert_array_equal(t, 1.0 + 0.1 * np.arange(31))


def test_f_receives_a_private_copy_of_the_state():
    def vandal(t, x):
        dx = -x.copy()
        x[:] = 1e6  # must not corrupt the integration
        return dx

    _, x = tw.integrate(vandal, [1.0, 2.0], 0.01, 100)
    np.testing.assert_allclose(x[-1], np.exp(-1.0) * np.array([1.0, 2.0]), rtol=1e-9)


def test_exceptions_from_f_reach_the_caller_with_their_traceback():
    def broken(t, x):
        if t > 0.05:
            raise KeyError("sensor 3")
        return -x

    with pytest.raises(KeyError, match="sensor 3") as info:
        tw.integrate(broken, [1.0], 0.01, 10)
    frames = [frame.name for frame in traceback.extract_tb(info.value.__traceback__)]
    assert "broken" in frames
    # The integrator is still usable afterwards.
    assert tw.integrate(lambda t, x: -x, [1.0], 0.01, 1)[1].shape == (2, 1)


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"dt": 0.0}, ValueError, "dt must be a finite number > 0, got 0"),
        ({"dt": -0.1}, ValueError, "dt must be a finite number > 0, got -0.1"),
        ({"dt": math.nan}, ValueError, "dt must be a finite number > 0, got nan"),
        ({"n_steps": -1}, ValueError, "n_steps must be >= 0, got -1"),
        ({"n_steps": 10**15}, ValueError, "n_steps too large"),
        ({"x0": []}, ValueError, r"x0 must be 1-D with at least 1 element, got shape \(0,\)"),
        ({"x0": [1.0, math.inf]}, ValueError, "x0 must be finite, got inf at index 1"),
        ({"t0": math.inf}, ValueError, "t0 must be finite, got inf"),
        ({"method": "rk45"}, ValueError, "method must be 'rk4' or 'euler', got 'rk45'"),
        ({"f": lambda t, x: [1.0]}, ValueError, "the return value of f must have 2 elements, got 1"),
        ({"f": lambda t, x: None}, TypeError, "the return value of f must be an array-like of 2 numbers"),
    ],
)
def test_bad_arguments(kwargs, error, message):
    args = {"f": oscillator, "x0": [1.0, 0.0], "dt": 0.01, "n_steps": 10}
    args.update({k: v for k, v in kwargs.items() if k not in ("t0", "method")})
    options = {k: v for k, v in kwargs.items() if k in ("t0", "method")}
    with pytest.raises(error, match=message):
        tw.integrate(args["f"], args["x0"], args["dt"], args["n_steps"], **options)


def test_a_blow_up_raises_simulation_error_naming_the_step():
    with pytest.raises(tw.SimulationError, match=r"state component 0 became inf at step \d+ \(t = .* s\)"):
        tw.integrate(lambda t, x: [float(x[0]) * float(x[0]) * 1e10], [1.0], 0.1, 100)
    assert issubclass(tw.SimulationError, RuntimeError)
