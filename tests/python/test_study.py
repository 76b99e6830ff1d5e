"""The §6B claim as a designed study (twowheel.crossing_study): the Wilson interval, the pass
definition, the paired draws, bitwise reproducibility across executors, the figure, bad input."""

from __future__ import annotations

import concurrent.futures
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import twowheel as tw
from twowheel import crossing_study as cs
from twowheel.experiment import crossing_outcome

from conftest import import_or_skip

# Short runs: one 30 cm carpet, driven over at 0.3 m/s (a run of about 5 s), by the controller
# designed for a real robot (the default one falls with the realistic sensors before issue 15).
SMALL = {"carpets": ((0.3, 0.3),), "speed": 0.3, "shift_range": (0.0, 0.1), "start_range": (0.5, 1.0),
         "design": "robot"}


def small_study(**changes):
    arguments = {"heights": [0.004, 0.03], "runs": 2, "controllers": cs.default_controllers([7.5e-4]), "seed": 3,
                 "progress": False, **SMALL, **changes}
    return tw.study(**arguments)


@pytest.fixture(scope="module")
def two_threads():
    return small_study(workers=2)


# --- the Wilson interval -------------------------------------------------------------------


@pytest.mark.parametrize(("passed", "runs", "low", "high"), [
    # Published values of the 95 % Wilson score interval (Newcombe 1998, Table I, and by hand:
    # 0 of n has the upper bound z²/(n + z²)).
    (0, 10, 0.0, 0.2775),
    (5, 10, 0.2366, 0.7634),
    (10, 10, 0.7225, 1.0),
    (81, 263, 0.2553, 0.3662),
    (15, 148, 0.0624, 0.1605),
])
def test_wilson_interval_matches_known_values(passed, runs, low, high):
    lo, hi = tw.wilson_interval(passed, runs)
    assert lo == pytest.approx(low, abs=5e-5) and hi == pytest.approx(high, abs=5e-5)


@pytest.mark.parametrize(("passed", "runs"), [(0, 1), (1, 1), (3, 7), (17, 20), (250, 1000)])
def test_wilson_bounds_are_where_the_score_test_statistic_equals_z(passed, runs):
    # The closed form's defining property: at each bound p, (p̂ − p)² = z² p (1 − p) / n, the
    # two roots of that quadratic in p; and the interval holds p̂.
    lo, hi = tw.wilson_interval(passed, runs)
    p_hat = passed / runs
    for p in (lo, hi):
        if p in (0.0, 1.0) and p == p_hat:  # the degenerate root at 0 or n passes
            continue
        assert (p_hat - p) ** 2 == pytest.approx(cs.Z95**2 * p * (1 - p) / runs, rel=1e-9, abs=1e-15)
    assert lo <= p_hat <= hi and 0.0 <= lo < hi <= 1.0


@pytest.mark.parametrize(("arguments", "match"), [
    ((0, 0), "runs must be >= 1, got 0"),
    ((5, 4), r"passed must be in \[0, runs = 4\], got 5"),
    ((-1, 4), "passed must be in"),
])
def test_wilson_interval_refuses_bad_counts(arguments, match):
    with pytest.raises(ValueError, match=match):
        tw.wilson_interval(*arguments)
    with pytest.raises(TypeError, match="passed must be an int"):
        tw.wilson_interval(0.5, 4)


# --- bad input -----------------------------------------------------------------------------


@pytest.mark.parametrize(("changes", "match"), [
    ({"heights": []}, "heights must list at least one"),
    ({"heights": [0.01, 0.0]}, r"heights must be finite and > 0 m, got 0.0"),
    ({"heights": [-0.01]}, r"heights must be finite and > 0 m, got -0.01"),
    ({"heights": [8.0]}, r"heights are in m and must be below the wheel radius 0.2 m .*, got 8.0"),
    ({"runs": 0}, "runs must be >= 1, got 0"),
    ({"controllers": []}, "controllers must list at least one"),
    ({"shift_range": (0.1, 0.0)}, "shift_range must be finite"),
    ({"start_range": (-1.0, 1.0)}, "start_range must be finite"),
    ({"seed": -1}, "seed must be an int >= 0, got -1"),
])
def test_bad_study_arguments_name_the_argument_and_value(changes, match):
    with pytest.raises(ValueError, match=match):
        small_study(**changes)


def test_a_bad_compliance_names_itself():
    with pytest.raises(ValueError, match=r"compliance must be None \(the PD\) or a finite C_env > 0 m/N, got -1"):
        tw.WheelController(-1.0)
    with pytest.raises(ValueError, match="natural_frequency must be a finite number > 0, got 0"):
        tw.WheelController(1e-4, natural_frequency=0)


# --- the design ----------------------------------------------------------------------------


def test_every_controller_sees_the_same_draws_and_realistic_sensors():
    scenarios, keys = cs.study_scenarios([0.004, 0.03], 3, cs.default_controllers([7.5e-4]), seed=3, **SMALL)
    frame = pd.DataFrame(keys)
    assert len(scenarios) == 2 * 2 * 3
    draws = ["height_m", "run", "shift_m", "start_time_s", "seed"]
    pd.testing.assert_frame_equal(frame[frame.controller == "pd"][draws].reset_index(drop=True),
                                  frame[frame.controller != "pd"][draws].reset_index(drop=True))
    assert frame.seed.nunique() == 6 and frame.shift_m.between(0.0, 0.1).all()
    for scenario, key in zip(scenarios, keys):
        assert scenario.options.noise.seed == key["seed"]
        np.testing.assert_array_equal(scenario.options.sensors.encoder_counts, tw.SensorModel.realistic().encoder_counts)
        assert scenario.controller.motion.start_time == key["start_time_s"]
        assert scenario.floor.features[0]["start"] == pytest.approx(0.3 + key["shift_m"])
        assert scenario.floor.end == key["last_carpet_end_m"]
        assert scenario.controller.compliance.enabled == (key["controller"] != "pd")
    compliant = scenarios[-1].controller.compliance
    assert compliant.compliance == pytest.approx(7.5e-4)
    assert compliant.natural_frequency == pytest.approx(5.0) and compliant.damping_ratio == pytest.approx(1.0)


def test_the_pass_column_is_the_crossing_outcome_of_each_run(two_threads):
    # An independent judge: the experiment's own crossing_outcome on the full run.
    scenarios, _ = cs.study_scenarios([0.004, 0.03], 2, cs.default_controllers([7.5e-4]), seed=3, **SMALL)
    for scenario, row in zip(scenarios, two_threads.runs.itertuples()):
        result = tw.simulate(scenario)
        assert crossing_outcome(result, scenario.floor).passed == row.passed, scenario.name
        assert result.wheel_centre[-1, 0] == row.final_x_m
    # Both verdicts occur: the low carpet is crossed, the 3 cm one stops every run.
    assert two_threads.runs[two_threads.runs.height_m == 0.004].passed.all()
    assert not two_threads.runs[two_threads.runs.height_m == 0.03].passed.any()


def test_the_table_counts_the_runs_and_carries_the_wilson_interval(two_threads):
    table = two_threads.table
    assert len(table) == 2 * 2 and (table.runs == 2).all()
    for row in table.itertuples():
        runs = two_threads.runs[(two_threads.runs.controller == row.controller) & (two_threads.runs.height_m == row.height_m)]
        assert row.passed == runs.passed.sum() and row.pass_rate == row.passed / 2
        assert (row.wilson_low, row.wilson_high) == tw.wilson_interval(int(row.passed), 2)
    record = json.loads(json.dumps(two_threads.to_dict()))
    assert record["pass_definition"] == cs.PASS_DEFINITION and record["seed"] == 3
    assert record["table"][0]["compliance_m_per_N"] is None and record["table"][-1]["compliance_m_per_N"] == 7.5e-4


# --- reproducibility -----------------------------------------------------------------------


def test_the_same_seed_gives_bitwise_the_same_tables(two_threads):
    again = small_study(workers=1)
    pd.testing.assert_frame_equal(again.runs, two_threads.runs, check_exact=True)
    pd.testing.assert_frame_equal(again.table, two_threads.table, check_exact=True)
    other = small_study(seed=4, workers=2)
    assert not np.array_equal(other.runs.shift_m, two_threads.runs.shift_m)


def test_a_process_pool_gives_bitwise_the_same_table(two_threads):
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        processes = small_study(executor=pool)
    pd.testing.assert_frame_equal(processes.runs, two_threads.runs, check_exact=True)


def test_a_dask_cluster_gives_bitwise_the_same_table(two_threads):
    distributed = import_or_skip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        on_dask = small_study(executor=client.get_executor())
    pd.testing.assert_frame_equal(on_dask.runs, two_threads.runs, check_exact=True)


# --- the figure and the command ------------------------------------------------------------


def test_the_figure_has_a_line_and_a_band_per_controller_and_labelled_axes(two_threads):
    ax = two_threads.plot()
    assert ax.get_xlabel() == "carpet height (mm)" and "(%)" in ax.get_ylabel()
    bars = ax.containers
    assert [bar.get_label() for bar in bars] == ["conventional PD (n = 2)", "compliant, C = 0.00075 m/N (n = 2)"]
    line = bars[0].lines[0]
    # Drawn side by side: within a fifth of the spacing of the true heights (4 and 30 mm).
    np.testing.assert_allclose(line.get_xdata(), [4.0, 30.0], atol=0.2 * 26.0)
    assert bars[0].lines[0].get_xdata()[0] < bars[1].lines[0].get_xdata()[0]
    np.testing.assert_array_equal(line.get_ydata(), [100.0, 0.0])
    # The Wilson bands: 2 of 2 passed is [34.2 %, 100 %], 0 of 2 is [0, 65.8 %].
    band = ax.collections[0].get_paths()[0].vertices[:, 1]
    _, high = tw.wilson_interval(0, 2)
    assert band.min() == pytest.approx(0.0) and band.max() == pytest.approx(100.0)
    assert np.isclose(band, high * 100).any() and np.isclose(band, (1 - high) * 100).any()


def test_the_study_command_writes_its_files_and_refuses_bad_input(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    bad = subprocess.run([sys.executable, "-m", "twowheel.cli", "study", "--runs", "0", "--out", str(tmp_path)],
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "runs must be >= 1, got 0" in bad.stderr
    bad = subprocess.run([sys.executable, "-m", "twowheel.cli", "study", "--heights", "4,x", "--out", str(tmp_path)],
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "--heights must be comma-separated numbers, got '4,x'" in bad.stderr
    assert not list(tmp_path.iterdir())
    ran = subprocess.run([sys.executable, "-m", "twowheel.cli", "study", "--heights", "4", "--runs", "1",
                          "--compliances", "7.5e-4", "--design", "robot", "--sensors", "ideal", "--out", str(tmp_path)],
                         capture_output=True, text=True, env=env)
    assert ran.returncode == 0, ran.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.json", "study.png", "study_runs.csv"]
    record = json.loads((tmp_path / "study.json").read_text())
    assert [row["controller"] for row in record["table"]] == ["pd", "compliant C=0.00075"]
    assert record["sensors"] == "ideal" and record["design"] == "robot"
    assert len(pd.read_csv(tmp_path / "study_runs.csv")) == 2
    assert "pd                       h =   4.0 mm:" in ran.stdout


def test_the_study_is_exported_from_experiment_and_the_package():
    from twowheel import experiment

    assert experiment.study is tw.study is cs.study
    assert experiment.wilson_interval is tw.wilson_interval
    assert math.isclose(cs.TABLE7_COMPLIANCE, tw.ComplianceParams.paper_experiment().compliance)


# --- the LQR baseline's row ----------------------------------------------------------------


def test_an_lqr_row_runs_the_lqr_controller_on_the_same_draws():
    controllers = [tw.WheelController(None), tw.LqrRow()]
    scenarios, keys = cs.study_scenarios([0.004], 2, controllers, seed=3, **{**SMALL, "design": "cart_model"})
    frame = pd.DataFrame(keys)
    assert list(frame.controller) == ["pd", "pd", "lqr", "lqr"]
    draws = ["height_m", "run", "shift_m", "start_time_s", "seed"]
    pd.testing.assert_frame_equal(frame[frame.controller == "pd"][draws].reset_index(drop=True),
                                  frame[frame.controller == "lqr"][draws].reset_index(drop=True))
    assert frame.compliance_m_per_N.isna().all()
    for scenario, key in zip(scenarios[2:], keys[2:]):
        config = scenario.controller
        assert isinstance(config, tw.LqrControllerConfig)
        # The run's motion (its start time and the study's speed) on the LQR, the gain designed
        # on the base scenario.
        assert config.motion.start_time == key["start_time_s"] and config.motion.speed == SMALL["speed"]
        assert np.abs(config.gain_wheel).max() > 0
        assert config.tracking_error_bound == tw.PaperControllerConfig.cart_model_design().motion_gains.tracking_error_bound
    with pytest.raises(ValueError, match="method must be 'discrete' or 'continuous', got 'x'"):
        tw.LqrRow("x")
    with pytest.raises(TypeError, match=r"controllers\[0\] must be a WheelController or an LqrRow, got str"):
        cs.study_scenarios([0.004], 1, ["lqr"], **SMALL)


def test_the_lqr_row_in_a_study_and_its_figure(two_threads):
    result = small_study(controllers=[tw.WheelController(None), tw.LqrRow()], heights=[0.004], runs=1,
                         design="cart_model", sensors="ideal")
    assert list(result.table.controller) == ["pd", "lqr"]
    assert result.runs[result.runs.controller == "lqr"].outcome.iloc[0] in ("completed", "fallen")
    labels = [text.get_text() for text in result.plot().get_legend().get_texts()]
    assert any(label.startswith("LQR state feedback") for label in labels)


def test_the_study_command_adds_the_lqr_row(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    ran = subprocess.run([sys.executable, "-m", "twowheel.cli", "study", "--heights", "4", "--runs", "1",
                          "--compliances", "", "--lqr", "--design", "robot", "--sensors", "ideal", "--out", str(tmp_path)],
                         capture_output=True, text=True, env=env)
    assert ran.returncode == 0, ran.stderr
    record = json.loads((tmp_path / "study.json").read_text())
    assert [row["controller"] for row in record["table"]] == ["pd", "lqr"]
    assert "lqr                      h =   4.0 mm:" in ran.stdout


def test_the_figure_names_a_row_of_the_callers_own_by_its_label():
    rows = [{"controller": label, "compliance_m_per_N": c, "height_m": h, "runs": 4, "passed": p, "pass_rate": p / 4,
             "wilson_low": tw.wilson_interval(p, 4)[0], "wilson_high": tw.wilson_interval(p, 4)[1]}
            for label, c in (("tuned gains", 1.8e-3), ("compliant C=5e-05", 5e-5)) for h, p in ((0.004, 4), (0.008, 1))]
    labels = [text.get_text() for text in cs.plot_study(pd.DataFrame(rows)).get_legend().get_texts()]
    assert labels == ["tuned gains (n = 4)", "compliant, C = 5e-05 m/N (n = 4)"]


def test_the_study_command_starts_from_a_scenario_file_with_its_own_compliance_as_a_row(tmp_path):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    tuned = Path(__file__).resolve().parents[2] / "scenarios" / "carpet_steps_tuned_8mm.toml"
    command = [sys.executable, "-m", "twowheel.cli", "study", "--heights", "4", "--runs", "1", "--compliances", "",
               "--sensors", "ideal", "--scenario", str(tuned), "--out", str(tmp_path)]
    refused = subprocess.run([*command, "--design", "robot"], capture_output=True, text=True, env=env)
    assert refused.returncode == 2 and "--design robot cannot be used with it" in refused.stderr
    ran = subprocess.run(command, capture_output=True, text=True, env=env)
    assert ran.returncode == 0, ran.stderr
    record = json.loads((tmp_path / "study.json").read_text())
    own = tw.load_scenario(tuned).controller.compliance
    assert [row["controller"] for row in record["table"]] == ["pd", tw.WheelController.from_params(own).label]
    assert record["table"][1]["compliance_m_per_N"] == pytest.approx(own.compliance, rel=1e-12)
    assert record["design"] == "base scenario" and f"the gains of {tuned}" in ran.stdout


def test_wilson_interval_takes_any_real_z_and_refuses_a_bool():
    # np.float32(1.96) was refused as "not a finite number > 0"; True was taken as z = 1.
    assert tw.wilson_interval(1, 2, z=np.float32(1.96)) == pytest.approx(tw.wilson_interval(1, 2, z=1.96), rel=1e-7)
    with pytest.raises(TypeError, match="z must be a finite number > 0, got bool True"):
        tw.wilson_interval(1, 2, z=True)
    with pytest.raises(ValueError, match="z must be a finite number > 0, got -1"):
        tw.wilson_interval(1, 2, z=-1)
