"""Friction identification: recovery from the simulator and from synthetic data, files, CLI,
and the identified model in the reaction torque observer."""

import json
import math

import numpy as np
import pytest

import twowheel as tw
from twowheel.cli import main
from twowheel.friction import (
    FrictionDataError,
    constant_velocity_test,
    fit_friction,
    load_friction_data,
    steady_segments,
)

TRUE = {"coulomb_pos": 0.96, "viscous_pos": 13.6, "coulomb_neg": 0.96, "viscous_neg": 13.6}


@pytest.fixture(scope="module")
def simulated():
    return constant_velocity_test(seed=3)  # default friction, velocity noise 1e-3 rad/s


def test_fit_recovers_the_simulators_friction_within_two_percent(simulated):
    fit = fit_friction(simulated)
    for name, value in TRUE.items():
        error = abs(getattr(fit, name) / value - 1)
        print(f"{name}: {getattr(fit, name):.5f} ± {fit.stderr[name]:.2g} (true {value}, error {error:.2e})")
        assert error < 0.02
        assert 0 < fit.stderr[name] < 0.02 * value
    assert fit.r2 > 0.999


def test_noise_free_synthetic_data_are_fitted_exactly():
    v = np.array([-2.0, -1.5, -0.7, -0.2, 0.3, 0.8, 1.1, 2.4])
    true = {"coulomb_pos": 0.8, "viscous_pos": 12.0, "coulomb_neg": 1.1, "viscous_neg": 14.5}
    torque = np.where(v > 0, true["coulomb_pos"] + true["viscous_pos"] * v, -true["coulomb_neg"] + true["viscous_neg"] * v)
    for loss in ("huber", "linear"):
        fit = fit_friction(velocity=v, torque=torque, loss=loss)
        for name, value in true.items():
            assert getattr(fit, name) == pytest.approx(value, rel=1e-6)
        assert fit.r2 == pytest.approx(1.0, abs=1e-12)


def test_huber_shrugs_off_an_outlier_that_pulls_least_squares():
    rng = np.random.default_rng(0)
    v = np.tile(np.array([-2, -1.5, -1, -0.5, 0.5, 1, 1.5, 2.0]), 5)
    torque = np.sign(v) * 0.96 + 13.6 * v + 0.02 * rng.standard_normal(v.size)
    torque[3] += 5.0  # one reading logged during a transient
    robust = fit_friction(velocity=v, torque=torque, loss="huber")
    plain = fit_friction(velocity=v, torque=torque, loss="linear")
    assert abs(robust.coulomb_neg - 0.96) < 0.05
    assert abs(plain.coulomb_neg - 0.96) > 2 * abs(robust.coulomb_neg - 0.96)


def test_stribeck_term_is_recovered():
    v = np.concatenate([np.linspace(0.05, 2, 20), -np.linspace(0.05, 2, 20)])
    fc, fs, vs, d = 0.9, 1.5, 0.2, 10.0
    torque = np.sign(v) * (fc + (fs - fc) * np.exp(-((v / vs) ** 2))) + d * v
    fit = fit_friction(velocity=v, torque=torque, stribeck=True, loss="linear")
    assert fit.coulomb_pos == pytest.approx(fc, rel=1e-5) and fit.viscous_neg == pytest.approx(d, rel=1e-5)
    assert fit.stribeck["static_pos"] == pytest.approx(fs, rel=1e-5)
    assert fit.stribeck["velocity"] == pytest.approx(vs, rel=1e-5)
    np.testing.assert_allclose(fit.torque(v), torque, atol=1e-6)


def test_raw_logs_are_cut_into_steady_segments(tmp_path):
    data, (t, v, tau) = constant_velocity_test(seed=1, return_log=True)
    segments = steady_segments(t, v, tau)
    assert segments.velocity.size == data.velocity.size
    fit = fit_friction(segments)
    for name, value in TRUE.items():
        assert abs(getattr(fit, name) / value - 1) < 0.02
    path = tmp_path / "log.csv"
    np.savetxt(path, np.column_stack((t, v, tau)), delimiter=",", header="time,velocity,torque", comments="")
    from_file = load_friction_data(path)
    np.testing.assert_allclose(from_file.velocity, segments.velocity)
    npz = tmp_path / "log.npz"
    np.savez(npz, time=t, velocity=v, torque=tau)
    np.testing.assert_allclose(load_friction_data(npz).torque, segments.torque)


def write(tmp_path, text, name="data.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", r"data.csv: empty file"),
        ("velocity,torque\n", r"data.csv: empty \(a header but no samples\)"),
        ("speed,torque\n1,2\n", r"data.csv, line 1: missing column 'velocity'"),
        ("velocity,load\n1,2\n", r"data.csv, line 1: missing column 'torque'"),
        ("time\n1\n", r"missing columns 'velocity', 'torque'"),
        ("velocity,torque\n1,2\n1.5,abc\n", r"data.csv, line 3: column 'torque': not a number: 'abc'"),
        ("velocity,torque\n1,2\nnan,3\n", r"data.csv, line 3: column 'velocity': nan is not a finite number"),
        ("velocity,torque\n1,2\n2\n", r"data.csv, line 3: 1 values for 2 columns"),
    ],
)
def test_bad_files_are_named_with_line_and_problem(tmp_path, text, message):
    with pytest.raises(FrictionDataError, match=message):
        load_friction_data(write(tmp_path, text))


def test_a_missing_file_and_bad_npz(tmp_path):
    with pytest.raises(FrictionDataError, match=r"nowhere.csv: no such file"):
        load_friction_data(tmp_path / "nowhere.csv")
    npz = tmp_path / "d.npz"
    np.savez(npz, velocity=[1.0, np.nan], torque=[1.0, 2.0])
    with pytest.raises(FrictionDataError, match=r"d.npz: velocity\[1\] is not a finite number"):
        load_friction_data(npz)
    np.savez(npz, velocity=[1.0, 2.0], torque=[1.0])
    with pytest.raises(FrictionDataError, match=r"arrays of different lengths"):
        load_friction_data(npz)


@pytest.mark.parametrize(
    ("velocity", "kwargs", "message"),
    [
        ([1.0, 1.0, -1.0, -2.0], {}, r"1 distinct positive velocity; fitting the positive direction needs at least 2"),
        ([1.0, 2.0, -1.0, -1.0], {}, r"1 distinct negative velocity"),
        ([1.0, 2.0, 3.0], {}, r"only positive velocities, but both directions are to be fitted"),
        ([-1.0, -2.0], {}, r"only negative velocities"),
        ([1.0, 2.0, 3.0], {"stribeck": True, "directions": "positive"}, r"needs at least 4"),
        ([1.0, 2.0], {"directions": "up"}, r"directions must be"),
    ],
)
def test_fits_that_cannot_be_made_are_refused(velocity, kwargs, message):
    torque = np.ones(len(velocity))
    with pytest.raises(FrictionDataError, match=message):
        fit_friction(velocity=velocity, torque=torque, source="run.csv", **kwargs)


def test_one_direction_can_be_fitted_alone():
    fit = fit_friction(velocity=[0.5, 1.0, 2.0], torque=[2.0, 3.0, 5.0], directions="positive")
    assert fit.viscous_pos == pytest.approx(2.0) and math.isnan(fit.coulomb_neg)
    friction = fit.to_joint_friction()
    assert friction.coulomb_neg == friction.coulomb_pos  # the unfitted side mirrors the other


def test_cli_prints_json_and_plots(tmp_path, capsys, simulated):
    path = tmp_path / "tests.csv"
    np.savetxt(path, np.column_stack((simulated.velocity, simulated.torque)), delimiter=",",
               header="velocity,torque", comments="")
    figure = tmp_path / "fit.png"
    assert main(["fit-friction", str(path), "--json", "--plot", str(figure)]) == 0
    result = json.loads(capsys.readouterr().out)
    for key in ("coulomb_pos", "viscous_pos", "coulomb_neg", "viscous_neg", "r2",
                "stderr_coulomb_pos", "stderr_viscous_neg"):
        assert key in result
    assert abs(result["viscous_pos"] / 13.6 - 1) < 0.02
    assert figure.read_bytes()[:4] == b"\x89PNG"
    assert main(["fit-friction", str(path)]) == 0
    assert "viscous_pos" in capsys.readouterr().out
    assert main(["fit-friction", str(tmp_path / "missing.csv")]) == 2
    assert "no such file" in capsys.readouterr().err


def rtob_rms_error(rtob_friction):
    scenario = tw.paper_scenario().replace(environment=tw.ConstantWheelForce(-10.0, 3.0))
    scenario.controller.motion.start_time = 1.0
    scenario.controller.rtob_friction = rtob_friction
    scenario.options.duration = 8.0
    result = tw.simulate(scenario)
    window = result.time >= 3.0
    return float(np.sqrt(np.mean((result.wheel_force_estimate[window] - result.wheel_force[window]) ** 2)))


def test_the_identified_friction_makes_the_rtob_estimate_better(simulated):
    identified = fit_friction(simulated).to_joint_friction()
    with_fit = rtob_rms_error(identified)
    without = rtob_rms_error(tw.JointFriction())
    print(f"RTOB RMS error of a 10 N drag: {with_fit:.3f} N with the identified friction, {without:.2f} N without")
    assert with_fit < 1.0
    assert without > 10 * with_fit
