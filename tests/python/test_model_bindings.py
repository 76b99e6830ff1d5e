"""Bindings of RobotParams and RobotModel: shapes, dtypes, errors, round trips.

The numerical physics is proven in the C++ suite and by the Pinocchio cross-check; these tests
check what Python adds: conversions, messages, ownership, pickling.
"""

import copy
import math
import pickle

import numpy as np
import pytest

import twowheel as tw

Q = np.array([0.4, 0.1, 0.3, -0.2, 0.5])
DQ = np.array([1.0, -0.5, 0.2, 0.7, -1.1])


# --- RobotParams --------------------------------------------------------------------------

def test_params_defaults_are_table_6():
    p = tw.RobotParams()
    assert (p.wheel_mass, p.body_mass, p.link_masses) == (8.5, 13.0, (1.06, 0.84, 0.5))
    assert (p.wheel_radius, p.body_length, p.link_lengths) == (0.2, 0.125, (0.2, 0.2, 0.18))
    assert p.wheel_inertia == pytest.approx(0.5 * 8.5 * 0.2**2)
    assert p.rotor_inertias == (0.0, 0.0, 0.0, 0.0)
    assert p == tw.RobotParams.paper()
    assert p.total_mass == pytest.approx(8.5 + 13.0 + 1.06 + 0.84 + 0.5)


def test_wheel_inertia_defaults_to_a_disk_of_the_given_wheel():
    p = tw.RobotParams(wheel_mass=4.0, wheel_radius=0.1)
    assert p.wheel_inertia == pytest.approx(0.5 * 4.0 * 0.1**2)
    assert tw.RobotParams(wheel_inertia=0.3).wheel_inertia == 0.3


@pytest.mark.parametrize(
    ("field", "value", "shown"),
    [
        ("wheel_mass", 0.0, "0"),
        ("wheel_mass", -2.0, "-2"),
        ("body_mass", math.nan, "nan"),
        ("wheel_radius", math.inf, "inf"),
        ("body_length", -math.inf, "-inf"),
        ("gravity", -9.81, "-9.81"),
        ("wheel_inertia", -0.1, "-0.1"),
        ("body_inertia", math.nan, "nan"),
    ],
)
def test_invalid_scalar_fields_name_the_field_and_value(field, value, shown):
    with pytest.raises(ValueError, match=rf"^{field} must be .*, got {shown}$"):
        tw.RobotParams(**{field: value})
    p = tw.RobotParams()
    before = getattr(p, field)
    with pytest.raises(ValueError, match=rf"^{field} must be .*, got {shown}$"):
        setattr(p, field, value)
    assert getattr(p, field) == before  # a rejected value leaves the object unchanged


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("link_masses", (1.0, 0.0, 1.0), r"link_masses\[1\] must be a finite number > 0, got 0"),
        ("link_lengths", (0.2, 0.2, math.nan), r"link_lengths\[2\] must be .*, got nan"),
        ("link_inertias", (-1.0, 0.0, 0.0), r"link_inertias\[0\] must be .*, got -1"),
        ("rotor_inertias", (0.0, 0.0, 0.0, math.inf), r"rotor_inertias\[3\] must be .*, got inf"),
        ("link_masses", (1.0, 1.0), r"link_masses must have 3 elements, got 2"),
        ("rotor_inertias", [[0.0] * 4], r"rotor_inertias must be 1-D with 4 elements, got shape \(1, 4\)"),
    ],
)
def test_invalid_array_fields(field, value, message):
    with pytest.raises(ValueError, match=message):
        tw.RobotParams(**{field: value})
    p = tw.RobotParams()
    with pytest.raises(ValueError, match=message):
        setattr(p, field, value)


def test_array_fields_are_immutable_tuples():
    p = tw.RobotParams()
    with pytest.raises(TypeError):
        p.link_masses[0] = 2.0  # a tuple: no silent write to a temporary copy
    p.link_masses = np.array([2.0, 1.0, 0.5])
    assert p.link_masses == (2.0, 1.0, 0.5)


def test_unknown_keywords_and_wrong_types_raise_type_error():
    with pytest.raises(TypeError):
        tw.RobotParams(body_weight=3.0)
    with pytest.raises(TypeError):
        tw.RobotParams(13.0)  # keyword-only
    with pytest.raises(TypeError, match="link_masses must be an array-like of 3 numbers, got str"):
        tw.RobotParams(link_masses="abc")
    with pytest.raises(TypeError, match="unexpected keyword argument 'mass'"):
        tw.RobotParams().replace(mass=1.0)


def test_params_round_trips():
    p = tw.RobotParams(body_mass=10.0, link_inertias=(0.01, 0.02, 0.03), rotor_inertias=(0.5, 0.05, 0.05, 0.05))
    assert tw.RobotParams(**p.to_dict()) == p
    assert pickle.loads(pickle.dumps(p)) == p
    assert eval(repr(p), {"RobotParams": tw.RobotParams}) == p
    assert copy.deepcopy(p) == p and copy.copy(p) is not p
    q = p.replace(gravity=0.0)
    assert q.gravity == 0.0 and p.gravity == 9.81 and q != p


# --- RobotModel ---------------------------------------------------------------------------

def test_output_shapes_and_dtypes(model):
    outputs = {
        "mass_matrix": (model.mass_matrix(Q), (5, 5)),
        "coriolis_centrifugal": (model.coriolis_centrifugal(Q, DQ), (5,)),
        "gravity": (model.gravity(Q), (5,)),
        "forward_dynamics": (model.forward_dynamics(Q, DQ, np.zeros(5)), (5,)),
        "inverse_dynamics": (model.inverse_dynamics(Q, DQ, np.zeros(5)), (5,)),
        "cog": (model.cog(Q), (2,)),
        "mass_positions": (model.mass_positions(Q), (5, 2)),
        "wheel_jacobian": (model.wheel_jacobian(), (5,)),
    }
    for name, (value, shape) in outputs.items():
        assert isinstance(value, np.ndarray) and value.dtype == np.float64, name
        assert value.shape == shape, name
    assert isinstance(model.kinetic_energy(Q, DQ), float)
    assert isinstance(model.potential_energy(Q), float)


def test_array_likes_of_any_numeric_kind_are_accepted(model):
    expected = model.mass_matrix(Q)
    for like in (list(Q), tuple(Q), Q[::-1][::-1], Q.reshape(1, 5)[0]):
        np.testing.assert_array_equal(model.mass_matrix(like), expected)
    np.testing.assert_array_equal(model.mass_matrix([0, 1, 0, 0, 0]), model.mass_matrix([0.0, 1.0, 0.0, 0.0, 0.0]))
    strided = np.zeros(10)
    strided[::2] = Q
    np.testing.assert_array_equal(model.mass_matrix(strided[::2]), expected)


BAD_INPUTS = [
    ([0.0] * 4, ValueError, "q must have 5 elements, got 4"),
    ([0.0] * 6, ValueError, "q must have 5 elements, got 6"),
    (np.zeros((5, 1)), ValueError, r"q must be 1-D with 5 elements, got shape \(5, 1\)"),
    (3.0, ValueError, r"q must be 1-D with 5 elements, got shape \(\)"),
    ([0, 0, math.nan, 0, 0], ValueError, "q must be finite, got nan at index 2"),
    ([0, 0, 0, 0, -math.inf], ValueError, "q must be finite, got -inf at index 4"),
    ("abcde", TypeError, "q must be an array-like of 5 numbers, got str"),
    (None, TypeError, "q must be an array-like of 5 numbers, got NoneType"),
    (np.ones(5, dtype=complex), TypeError, "q must be an array-like of 5 numbers, got ndarray"),
    ([object()] * 5, TypeError, "q must be an array-like of 5 numbers, got list"),
]


@pytest.mark.parametrize(("q", "error", "message"), BAD_INPUTS)
def test_bad_q_raises_with_a_clear_message(model, q, error, message):
    with pytest.raises(error, match=f"^{message}$"):
        model.mass_matrix(q)
    with pytest.raises(error, match=f"^{message}$"):
        model.forward_dynamics(q, np.zeros(5), np.zeros(5))


@pytest.mark.parametrize("argument", ["dq", "tau"])
def test_each_argument_is_named_in_its_error(model, argument):
    args = {"q": Q, "dq": DQ, "tau": np.zeros(5)}
    args[argument] = [0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match=f"^{argument} must have 5 elements, got 3$"):
        model.forward_dynamics(**args)
    with pytest.raises(ValueError, match="^wheel_force must be finite, got nan$"):
        model.forward_dynamics(Q, DQ, np.zeros(5), wheel_force=math.nan)


def test_forward_and_inverse_dynamics_round_trip(model, rng):
    for _ in range(50):
        q, dq, tau = rng.uniform(-3, 3, 5), rng.uniform(-5, 5, 5), rng.uniform(-20, 20, 5)
        force = rng.uniform(-30, 30)
        ddq = model.forward_dynamics(q, dq, tau, wheel_force=force)
        np.testing.assert_allclose(
            model.inverse_dynamics(q, dq, ddq), tau + force * model.wheel_jacobian(), rtol=0, atol=1e-10
        )


def test_dynamics_terms_equal_the_separate_calls(model):
    m, h, g = model.dynamics_terms(Q, DQ)
    np.testing.assert_array_equal(m, model.mass_matrix(Q))
    np.testing.assert_array_equal(h, model.coriolis_centrifugal(Q, DQ))
    np.testing.assert_array_equal(g, model.gravity(Q))


def test_returned_arrays_are_owned_copies(model):
    q = Q.copy()
    first = model.mass_matrix(q)
    first[:] = 0.0
    q[1] = 99.0  # the model kept no view of its input either
    np.testing.assert_array_equal(model.mass_matrix(Q), tw.RobotModel().mass_matrix(Q))
    assert first.flags.owndata or first.base is not None
    assert not np.shares_memory(model.gravity(Q), model.gravity(Q))


def test_geometry_of_the_upright_robot(model):
    p = model.params
    positions = model.mass_positions(np.zeros(5))
    heights = p.wheel_radius + np.cumsum([p.body_length, *p.link_lengths])
    np.testing.assert_allclose(positions[:, 0], 0.0, atol=1e-15)
    np.testing.assert_allclose(positions[:, 1], [p.wheel_radius, *heights], rtol=1e-15)
    # Rolling: one wheel turn relative to an upright body moves the axle 2πR forward.
    rolled = model.mass_positions([2 * np.pi, 0, 0, 0, 0])
    assert rolled[0, 0] == pytest.approx(2 * np.pi * p.wheel_radius)
    # A positive body angle leans the body towards +X.
    assert model.mass_positions([0, 0.1, 0, 0, 0])[1, 0] > 0


def test_model_pickles_and_reports_its_params():
    params = tw.RobotParams(body_mass=9.0)
    model = tw.RobotModel(params)
    clone = pickle.loads(pickle.dumps(model))
    assert clone.params == params
    np.testing.assert_array_equal(clone.mass_matrix(Q), model.mass_matrix(Q))
    assert "body_mass=9.0" in repr(model)
    assert model.total_mass == pytest.approx(params.total_mass)
    with pytest.raises(TypeError):
        tw.RobotModel(params="paper")
