"""Property-based tests: no finite input crashes the dynamics or yields a silent NaN."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import twowheel as tw

MODEL = tw.RobotModel()
finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
vectors = arrays(np.float64, 5, elements=finite)
moderate = arrays(np.float64, 5, elements=st.floats(-1e3, 1e3))


@settings(max_examples=300, deadline=None)
@given(q=vectors, dq=vectors, tau=vectors, force=finite)
def test_any_finite_input_gives_a_finite_answer_or_a_simulation_error(q, dq, tau, force):
    try:
        ddq = MODEL.forward_dynamics(q, dq, tau, wheel_force=force)
    except tw.SimulationError as error:
        assert "overflowed" in str(error)
    else:
        assert np.all(np.isfinite(ddq))


@settings(max_examples=200, deadline=None)
@given(q=moderate, dq=moderate, ddq=moderate)
def test_inverse_dynamics_inverts_forward_dynamics_wherever_both_are_finite(q, dq, ddq):
    tau = MODEL.inverse_dynamics(q, dq, ddq)
    recovered = MODEL.forward_dynamics(q, dq, tau)
    scale = 1.0 + np.max(np.abs(ddq)) + np.max(np.abs(dq)) ** 2
    np.testing.assert_allclose(recovered, ddq, rtol=0, atol=1e-9 * scale)


@settings(max_examples=200, deadline=None)
@given(q=vectors)
def test_the_mass_matrix_is_symmetric_positive_definite_at_any_angle(q):
    try:
        m = MODEL.mass_matrix(q)
    except tw.SimulationError as error:  # absolute angles θ0 + … + θi beyond the float range
        assert "overflowed" in str(error) and np.any(np.abs(q) > 1e307)
        return
    np.testing.assert_array_equal(m, m.T)
    assert np.all(np.linalg.eigvalsh(m) > 0)


@given(q=arrays(np.float64, 5, elements=st.one_of(st.floats(-1e6, 1e6), st.sampled_from([np.nan, np.inf, -np.inf]))))
def test_non_finite_coordinates_are_rejected_by_name(q):
    if np.all(np.isfinite(q)):
        MODEL.gravity(q)
    else:
        with pytest.raises(ValueError, match=r"^q must be finite, got (nan|inf|-inf) at index \d$"):
            MODEL.gravity(q)
