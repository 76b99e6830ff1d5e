"""Property-based tests (hypothesis): the dynamics and the scenario loader never crash and
never return a silent NaN; every failure is the documented exception."""

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import twowheel as tw

MODEL = tw.RobotModel(tw.RobotParams(rotor_inertias=(0.5, 0.05, 0.05, 0.05)))
ranged = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False, width=64)
vectors = arrays(np.float64, 5, elements=ranged)
forces = st.floats(-1e4, 1e4, allow_nan=False)


@settings(max_examples=300, deadline=None)
@given(q=vectors, dq=vectors, tau=vectors, force=forces)
def test_forward_dynamics_is_finite_and_inverse_dynamics_gives_the_torque_back(q, dq, tau, force):
    tau[1] = 0.0  # the passive body joint
    try:
        ddq = MODEL.forward_dynamics(q, dq, tau, wheel_force=force)
    except (ValueError, tw.SimulationError) as error:  # documented failures only
        assert str(error)
        return
    assert np.all(np.isfinite(ddq))
    generalized = tau + force * MODEL.wheel_jacobian()
    recovered = MODEL.inverse_dynamics(q, dq, ddq)
    m = MODEL.mass_matrix(q)
    scale = np.linalg.cond(m) * (1.0 + np.max(np.abs(generalized)) + np.max(np.abs(dq)) ** 2)
    np.testing.assert_allclose(recovered, generalized, rtol=0, atol=1e-12 * scale)


@settings(max_examples=200, deadline=None)
@given(q=arrays(np.float64, 5, elements=st.floats(width=64)), dq=arrays(np.float64, 5, elements=st.floats(width=64)))
def test_any_float_input_gives_finite_terms_or_a_documented_error(q, dq):
    try:
        m, h, g = MODEL.dynamics_terms(q, dq)
    except ValueError as error:
        assert not (np.all(np.isfinite(q)) and np.all(np.isfinite(dq))), error
        assert "must be finite" in str(error)
        return
    except tw.SimulationError as error:
        assert "overflowed" in str(error)
        return
    assert np.all(np.isfinite(m)) and np.all(np.isfinite(h)) and np.all(np.isfinite(g))


# --- the scenario loader ------------------------------------------------------------------
KNOWN = {
    "robot": ["body_mass", "wheel_mass", "wheel_radius", "body_length", "gravity", "link_masses", "rotor_inertias"],
    "controller": ["sample_time", "dob_gain", "rtob_gain", "current_limits", "arm_cog_control"],
    "controller.balance": ["kpd", "kvd", "preset", "natural_frequency", "damping_ratio"],
    "controller.compliance": ["mass", "stiffness", "preset", "enabled"],
    "controller.motion": ["speed", "acceleration", "start_time", "distance"],
    "actuators.wheel": ["current_limit", "torque_constant", "friction"],
    "environment": ["type", "force", "start_time", "end_time", "stiffness"],
    "simulation": ["duration", "plant_step", "fall_angle", "initial_q", "initial_dq"],
    "noise": ["angle_std", "rate_std", "seed"],
    "bogus": ["x"],
}
ARRAYS = {"floor": ["kind", "start", "height", "length", "rise", "width"],
          "sensor_fault": ["coordinate", "start_time", "end_time", "mode"]}

scalars = st.one_of(
    st.floats(width=64),
    st.floats(-2.0, 2.0),
    st.integers(-10, 10),
    st.integers(-(2**70), 2**70),
    st.booleans(),
    st.sampled_from(["default", "off", "freeze", "nan", "step", "ramp", "free", "constant_force", ""]),
    st.text(max_size=5),
)
values = st.one_of(scalars, st.lists(st.one_of(st.floats(width=64), st.floats(-1.0, 1.0)), max_size=6))


def toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf") if math.isinf(value) else repr(value)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, str):
        return json.dumps(value)
    return "[" + ", ".join(toml_value(v) for v in value) + "]"


@st.composite
def scenario_texts(draw):
    lines = []
    if draw(st.booleans()):
        lines.append(f"name = {toml_value(draw(scalars))}")
    for table in draw(st.lists(st.sampled_from(sorted(KNOWN)), unique=True, max_size=4)):
        lines.append(f"[{table}]")
        keys = draw(st.lists(st.sampled_from(KNOWN[table]), unique=True, max_size=3))
        lines += [f"{key} = {toml_value(draw(values))}" for key in keys]
    for table in draw(st.lists(st.sampled_from(sorted(ARRAYS)), max_size=2)):
        lines.append(f"[[{table}]]")
        keys = draw(st.lists(st.sampled_from(ARRAYS[table]), unique=True, max_size=4))
        lines += [f"{key} = {toml_value(draw(values))}" for key in keys]
    return "\n".join(lines) + "\n"


@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=scenario_texts())
# Found by this test: a 3 m wheel on the level floor loaded, then simulate() raised ValueError
# (the centre path's 2 m limit applied to a floor without features too).
@example(text="[simulation]\n[actuators.wheel]\n[robot]\nwheel_radius = 3\n")
@example(text="[robot]\nwheel_radius = 3\n[[floor]]\nkind = \"step\"\nstart = 1.0\nheight = 0.01\n")
def test_the_loader_gives_a_scenario_or_a_scenario_file_error_and_runs_never_nan(tmp_path, text):
    path = tmp_path / "random.toml"
    path.write_text(text, encoding="utf-8")
    try:
        scenario = tw.load_scenario(path)
    except tw.ScenarioFileError as error:
        assert str(error).startswith(str(path)), error
        return
    assert isinstance(scenario, tw.Scenario)
    scenario.options.duration = min(scenario.options.duration, 0.02)
    try:
        result = tw.simulate(scenario)
    except tw.SimulationError as error:
        assert "step" in str(error) or " t = " in str(error), error
        return
    for name in ("q", "dq", "currents"):
        assert np.all(np.isfinite(getattr(result, name))), (name, text)


@pytest.mark.parametrize("text", ["[robot]\nbody_mass = 1e308\n", "[simulation]\ninitial_dq = [0, 1e200, 0, 0, 0]\n"])
def test_huge_scenario_values_fail_loudly_not_with_nan(tmp_path, text):
    path = tmp_path / "huge.toml"
    path.write_text(text)
    try:
        scenario = tw.load_scenario(path)
    except tw.ScenarioFileError:
        return
    scenario.options.duration = 0.05
    try:
        result = tw.simulate(scenario)
    except tw.SimulationError:
        return
    assert np.all(np.isfinite(result.q)) and np.all(np.isfinite(result.currents))
