"""Gain tuning (twowheel.tuning): a small-budget optuna run on short carpets, its resumption from
the storage, the constraints, the tuned scenario file, and bad input."""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest

import twowheel as tw
from conftest import import_or_skip
from twowheel import tuning
from twowheel.experiment import crossing_scenario

SHORT = {"carpets": ((0.3, 0.3),), "speed": 0.3, "shift_range": (0.0, 0.1), "start_range": (0.5, 1.0)}


def base():
    # The controller designed for a real robot: the default one falls with the realistic
    # sensors before issue 15.
    return crossing_scenario("compliant", design="robot")


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    import_or_skip("optuna")
    storage = f"sqlite:///{tmp_path_factory.mktemp('tune') / 'tune.db'}"
    result = tw.tune(base(), height=0.012, runs=2, trials=3, params=["wheel.kp", "compliance.compliance"],
                     seed=1, storage=storage, study_options=SHORT, compare_runs=2, workers=2, progress=False)
    return result, storage


def test_a_small_budget_run_reports_trials_best_gains_and_the_held_out_study(tuned):
    result, _ = tuned
    assert len(result.trials) == 3
    # The first trial is the base's own gains (the reference point of the search).
    first = result.trials.iloc[0]
    assert first["wheel.kp"] == base().controller.wheel.kp
    assert first["compliance.compliance"] == pytest.approx(5e-5)
    assert set(result.best_gains) == {"wheel.kp", "compliance.compliance"}
    best = result.trials[result.trials.value == result.best_value].iloc[0]
    assert best["violation"] == 0.0 and best["pass_rate"] == result.best_value
    # The gains' worth is the study's on draws the tuner did not see, both rows with intervals.
    table = result.comparison.table
    assert list(table.controller) == ["base gains", "tuned gains"] and (table.runs == 2).all()
    assert result.comparison.settings["seed"] == 2
    for row in table.itertuples():
        assert (row.wilson_low, row.wilson_high) == tw.wilson_interval(int(row.passed), 2)


def test_a_second_call_resumes_from_the_storage(tuned):
    result, storage = tuned
    resumed = tw.tune(base(), height=0.012, runs=2, trials=4, params=["wheel.kp", "compliance.compliance"],
                      seed=1, storage=storage, study_name="twowheel-tune", study_options=SHORT, compare_runs=0,
                      workers=2, progress=False)
    assert len(resumed.trials) == 4  # one more trial, not four
    np.testing.assert_array_equal(resumed.trials.value[:3], result.trials.value)
    assert resumed.comparison is None


def _comparison(base_passed: int, tuned_passed: int, runs: int) -> tw.StudyResult:
    import pandas as pd

    rows = [{"controller": name, "compliance_m_per_N": 5e-5, "height_m": 0.008, "runs": runs, "passed": passed, "pass_rate": passed / runs,
             "wilson_low": tw.wilson_interval(passed, runs)[0], "wilson_high": tw.wilson_interval(passed, runs)[1]}
            for name, passed in (("base gains", base_passed), ("tuned gains", tuned_passed))]
    return tw.StudyResult(pd.DataFrame(), pd.DataFrame(rows), {})


@pytest.mark.parametrize(("base_passed", "tuned_passed", "verdict"), [
    (0, 8, True),   # 0-32 % against 68-100 %: disjoint
    (2, 6, False),  # 7-59 % against 41-93 %: the better rate, but the intervals overlap
    (4, 4, False),
])
def test_the_tuned_gains_beat_the_base_only_when_the_wilson_intervals_are_disjoint(base_passed, tuned_passed, verdict):
    import pandas as pd

    result = tuning.TuningResult({"wheel.kp": 1.0}, 1.0, pd.DataFrame(), None, _comparison(base_passed, tuned_passed, 8))
    assert result.beats_base is verdict and result.summary()["beats_base"] is verdict
    assert tuning.TuningResult({}, -1.0, pd.DataFrame(), None, None).beats_base is None


def test_the_tuning_figure_shows_every_trial_and_the_held_out_rows_with_labelled_axes(tuned):
    result, _ = tuned
    fig = result.plot()
    history, held_out = fig.axes
    assert history.get_xlabel() == "trial number" and "(%)" in history.get_ylabel()
    assert "(%)" in held_out.get_ylabel() and "Wilson" in held_out.get_ylabel()
    # Every trial is a marker, feasible or not (the infeasible drawn at 0 %).
    markers = sum(len(line.get_xdata()) for line in history.get_lines() if line.get_linestyle() == "None")
    assert markers == len(result.trials)
    bars = [patch.get_height() for patch in held_out.patches]
    np.testing.assert_allclose(bars, result.comparison.table.pass_rate.to_numpy() * 100)


def test_the_tuned_gains_load_back_as_a_scenario_file(tuned, tmp_path):
    result, _ = tuned
    source = tmp_path / "base.toml"
    source.write_text('name = "short carpets"\n[controller.compliance]\npreset = "paper_experiment"\n'
                      '[controller.wheel]\nacceleration_feedforward = true\n[[floor]]\nkind = "step"\nstart = 0.3\n'
                      'height = 0.012\n[[floor]]\nkind = "step"\nstart = 0.6\nheight = -0.012\n', encoding="utf-8")
    text = tuning.tuned_scenario_toml(result.best_gains, source, comment="tuned\nin a test")
    (tmp_path / "tuned.toml").write_text(text, encoding="utf-8")
    renamed = tmp_path / "renamed.toml"
    renamed.write_text(tuning.tuned_scenario_toml(result.best_gains, source, name="short carpets (tuned)"), encoding="utf-8")
    assert tw.load_scenario(renamed).name == "short carpets (tuned)"
    assert tw.load_scenario(renamed).controller.wheel.kp == result.best_gains["wheel.kp"]
    loaded = tw.load_scenario(tmp_path / "tuned.toml")
    assert text.startswith("# tuned\n# in a test\n")
    assert loaded.name == "short carpets" and len(loaded.floor.features) == 2
    assert loaded.controller.wheel.kp == result.best_gains["wheel.kp"]
    assert loaded.controller.wheel.acceleration_feedforward
    assert loaded.controller.compliance.compliance == pytest.approx(result.best_gains["compliance.compliance"], rel=1e-12)
    assert loaded.controller.compliance.natural_frequency == pytest.approx(5.0, rel=1e-12)
    assert loaded.controller.balance.kpd == tw.load_scenario(source).controller.balance.kpd  # not searched
    # The sensors the search and the study used: the file simulates what was judged.
    realistic = tw.realistic_sensors(tw.SimulationOptions())
    assert loaded.options.sensors == realistic.sensors
    assert loaded.options.noise == realistic.noise


def test_the_shipped_tuned_scenario_stays_up_as_shipped():
    # It was tuned and judged with the realistic sensors; with exact rates the same gains fall
    # while balancing in place (docs/reproduce.md, "Tuning the gains for the carpets").
    from twowheel import scenarios

    scenario = tw.load_scenario(scenarios.path("carpet_steps_tuned_8mm"))
    assert scenario.options.sensors == tw.SensorModel.realistic()
    result = tw.simulate(scenario)
    assert not result.fell and result.outcome == "completed"
    assert result.wheel_centre[-1, 0] > 2.0  # over both carpets
    exact = scenario.replace()
    options = exact.options
    options.sensors = tw.SensorModel()
    options.noise = tw.SensorNoise()
    exact.options = options
    assert tw.simulate(exact).fell


def test_the_constraints_count_a_fall_saturation_and_a_tracking_error():
    ok = {"fell": False, "peak_wheel_torque_Nm": 10.0, "torque_limit_Nm": 60.0, "max_tracking_error_m": 0.1}
    assert tuning.constraint_violation(ok, 0.3) == 0.0
    assert tuning.constraint_violation({**ok, "fell": True}, 0.3) == 2.0
    assert tuning.constraint_violation({**ok, "peak_wheel_torque_Nm": 60.0}, 0.3) == pytest.approx(1e-3)
    assert tuning.constraint_violation({**ok, "max_tracking_error_m": 0.45}, 0.3) == pytest.approx(0.5)
    assert tuning.motor_torque_limit(base()) == 60.0  # Ktn 2 N·m/A × 30 A


def test_the_level_floor_check_of_the_paper_gains_is_feasible():
    scenario = tuning.level_floor_scenario(base(), seed=0, travel=0.6, speed=0.3)
    assert scenario.floor.is_flat and scenario.options.noise.seed == 0
    check = tuning.level_floor_check(scenario)
    assert not check["fell"] and 0.0 < check["peak_wheel_torque_Nm"] < check["torque_limit_Nm"]
    assert 0.0 < check["max_tracking_error_m"] < 0.3


@pytest.mark.parametrize(("changes", "error", "match"), [
    ({"trials": 0}, ValueError, "trials must be >= 1, got 0"),
    ({"runs": 0}, ValueError, "runs must be >= 1, got 0"),
    ({"height": 0.0}, ValueError, r"height must be a finite number > 0 m, got 0.0"),
    ({"params": ["wheel.kq"]}, ValueError, r"unknown gain name 'wheel.kq' in params"),
    ({"params": []}, ValueError, "params must name at least one gain"),
    ({"workers": 0}, ValueError, r"workers must be an integer >= 1 \(or None: all cores\), got 0"),
    ({"workers": -2}, ValueError, r"workers must be an integer >= 1 \(or None: all cores\), got -2"),
    ({"study_options": {"carpet": ()}}, ValueError, r"unknown study_options \['carpet'\]"),
])
def test_bad_tuning_arguments_name_the_argument_and_value(changes, error, match):
    import_or_skip("optuna")
    with pytest.raises(error, match=match):
        tw.tune(base(), **{"trials": 1, "runs": 1, "progress": False, **changes})


def test_an_unknown_gain_name_is_refused_when_applied():
    with pytest.raises(ValueError, match=r"unknown gain name 'wheel.kd'"):
        tuning.apply_gains(base(), {"wheel.kd": 1.0})
    assert math.isnan(tuning.base_gains(crossing_scenario("pd"))["compliance.compliance"])


def test_without_optuna_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "optuna", None)
    with pytest.raises(ImportError, match=r"twowheel\[tune\]"):
        tw.tune(base(), trials=1, runs=1, progress=False)


ROBOT_DESIGN_TOML = """name = "carpet steps, robot design"
[controller]
pseudo_differentiation = true
wheel_reaction_lean = true
[controller.balance]
kpd = 82.45527163898419
kvd = 13.745857021488261
[controller.motion_gains]
position_gain = 1.0
velocity_gain = 2.0
hold_velocity_gain = 0.03
tracking_error_bound = 0.3
[controller.compliance]
preset = "paper_experiment"
[environment]
type = "free"
"""


def test_the_tune_command_writes_a_loadable_scenario_and_refuses_bad_input(tmp_path):
    import_or_skip("optuna")
    source = tmp_path / "robot.toml"
    source.write_text(ROBOT_DESIGN_TOML, encoding="utf-8")
    command = [sys.executable, "-m", "twowheel.cli", "tune", str(source)]
    env = {**os.environ, "MPLBACKEND": "Agg"}
    bad = subprocess.run([*command, "--params", "wheel.kq", "--out", str(tmp_path / "x.toml")],
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "unknown gain name 'wheel.kq' in params" in bad.stderr
    assert not (tmp_path / "x.toml").exists()
    out = tmp_path / "tuned.toml"
    bad_figure = subprocess.run([*command, "--trials", "1", "--runs", "1", "--figure", str(tmp_path / "f.xyz"),
                                 "--out", str(tmp_path / "x.toml")], capture_output=True, text=True, env=env)
    assert bad_figure.returncode != 0 and "unknown figure format 'xyz'" in bad_figure.stderr
    assert not (tmp_path / "x.toml").exists()  # refused before the search
    out, figure = tmp_path / "tuned.toml", tmp_path / "tune.png"
    ran = subprocess.run([*command, "--trials", "1", "--runs", "1", "--params", "wheel.kp", "--out", str(out),
                          "--compare-runs", "2", "--figure", str(figure)], capture_output=True, text=True, env=env)
    assert ran.returncode == 0, ran.stderr
    loaded = tw.load_scenario(out)
    # One trial is the base's own gains: the file holds them, with the held-out study's rows.
    assert loaded.controller.wheel.kp == tw.load_scenario(source).controller.wheel.kp
    assert loaded.controller.pseudo_differentiation and loaded.name == "carpet steps, robot design (tuned for 12 mm)"
    text = out.read_text(encoding="utf-8")
    assert "# Held-out study (2 runs): base gains passed" in text and "tuned gains passed" in text
    assert "# Verdict: the tuned gains" in text
    assert figure.read_bytes().startswith(b"\x89PNG")


def test_a_storage_that_cannot_be_opened_is_a_value_error_naming_it(tmp_path):
    # SQLAlchemy's own errors (not ValueErrors) came out of `twowheel tune` as tracebacks.
    import_or_skip("optuna")
    missing_folder = f"sqlite:///{tmp_path / 'no' / 'such' / 'folder' / 'tune.db'}"
    for storage in ("bogus://x", "not a url", missing_folder):
        with pytest.raises(ValueError, match=r"storage '.*' cannot be opened: "):
            tw.tune(base(), trials=1, runs=1, storage=storage, progress=False)
