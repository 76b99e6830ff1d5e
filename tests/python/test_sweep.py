"""twowheel.sweep: overrides reach the scenario, and the table does not depend on the executor.

200 short scenarios run on a thread pool of 2, on one worker and on a Dask LocalCluster of two
processes, and give bitwise the same summaries and trajectories. How much faster the threads
are is measured by benchmarks/compare.py (target sweep_two_threads_1_7x), not here: a speed-up
on a shared machine depends on the neighbours' load.
"""

import concurrent.futures
import copy
import dataclasses
import math
import pickle

import numpy as np
import pandas as pd
import pytest

import twowheel as tw
from conftest import import_or_skip
from twowheel.sweep import SUMMARY_COLUMNS, grid, random_overrides, set_path

#: Columns that must match bitwise: all but the wall time.
DETERMINISTIC = [c for c in SUMMARY_COLUMNS if c != "wall_time"]


def short_paper(duration=0.5):
    scenario = tw.paper_scenario()
    scenario.options.duration = duration
    return scenario


# --- overrides -------------------------------------------------------------------------------
def test_set_path_reaches_vector_elements_actuators_and_nested_structs():
    scenario = tw.paper_scenario()
    # initial_q is a view of the options and actuators a tuple of views: set in place.
    set_path(scenario, "options.initial_q[1]", 0.3)
    set_path(scenario, "plant.actuators[0].torque_constant", 2.5)
    set_path(scenario, "controller.compliance.stiffness", 50.0)
    set_path(scenario, "plant.robot.body_mass", 14.0)
    assert scenario.options.initial_q[1] == 0.3
    assert scenario.options.initial_q[2] == 0.8  # the neighbours are kept
    assert scenario.plant.actuators[0].torque_constant == 2.5
    assert scenario.plant.actuators[1].torque_constant == 1.0
    assert scenario.controller.compliance.stiffness == 50.0
    assert scenario.plant.robot.body_mass == 14.0


@pytest.mark.parametrize("path, error", [
    ("options.durration", AttributeError),
    ("nmae", AttributeError),
    ("options..duration", ValueError),
    ("options.initial_q[x]", ValueError),
])
def test_set_path_rejects_unknown_fields_and_malformed_paths(path, error):
    with pytest.raises(error):
        set_path(tw.paper_scenario(), path, 1.0)


def test_an_override_changes_the_outcome_and_the_base_is_untouched():
    base = short_paper(1.0)
    scenarios = grid(base, {"options.initial_q[1]": [0.0, 0.1]})
    table = tw.run_sweep(scenarios, progress=False)
    assert list(table["options.initial_q[1]"]) == [0.0, 0.1]
    assert table["max_abs_body_angle"][1] > table["max_abs_body_angle"][0] + 0.04
    assert base.options.initial_q[1] == 0.05


def test_grid_is_the_cartesian_product_in_order():
    base = short_paper()
    scenarios = grid(base, {"options.duration": [0.2, 0.3], "controller.compliance.stiffness": [50.0, 80.0, 100.0]})
    assert len(scenarios) == 6
    assert scenarios.overrides[1] == {"options.duration": 0.2, "controller.compliance.stiffness": 80.0}
    assert scenarios[4].options.duration == 0.3 and scenarios[4].controller.compliance.stiffness == 80.0
    assert [s.name for s in scenarios] == [f"paper[{i}]" for i in range(6)]


def test_random_overrides_are_reproducible_within_their_ranges():
    a = random_overrides(short_paper(), 50, seed=3, **{"options.initial_q[1]": (-0.1, 0.1)})
    b = random_overrides(short_paper(), 50, seed=3, **{"options.initial_q[1]": (-0.1, 0.1)})
    values = [o["options.initial_q[1]"] for o in a.overrides]
    assert values == [o["options.initial_q[1]"] for o in b.overrides]
    assert all(-0.1 <= v <= 0.1 for v in values) and len(set(values)) == 50
    assert [s.options.initial_q[1] for s in a] == values
    clone = pickle.loads(pickle.dumps(a))
    assert clone.overrides == a.overrides and clone[7].options.initial_q[1] == values[7]


def test_a_failing_run_is_reported_not_raised():
    bad = short_paper()
    bad.options.plant_step = 1e-12  # a million times below Ts = 1 ms: simulate raises ValueError
    table = tw.run_sweep([short_paper(), bad], progress=False, workers=1)
    assert pd.isna(table["error"][0]) and "plant_step" in table["error"][1]
    assert math.isnan(table["duration"][1])


def test_a_run_too_large_to_log_is_a_row_with_its_error_and_the_others_are_kept():
    huge = short_paper()
    huge.options.duration = 1e5  # would log 50.4 GB: refused before anything is allocated
    table = tw.run_sweep([short_paper(), huge, short_paper()], progress=False, workers=1)
    assert list(table["outcome"]) == ["completed", "error", "completed"]
    assert table["error"][1].startswith("ValueError: duration = 1e+05 s") and "GB" in table["error"][1]
    assert table["duration"][0] == table["duration"][2] > 0


def test_sweep_rejects_a_single_scenario_and_workers_with_an_executor():
    with pytest.raises(TypeError):
        tw.run_sweep(short_paper(), progress=False)
    with concurrent.futures.ThreadPoolExecutor(1) as pool, pytest.raises(TypeError):
        tw.run_sweep([short_paper()], executor=pool, workers=2, progress=False)


# --- executors -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def two_hundred():
    return random_overrides(
        short_paper(), 200, seed=20261212,
        **{"options.initial_q[1]": (-0.15, 0.15), "options.duration": (0.3, 0.6),
           "controller.compliance.stiffness": (50.0, 150.0)},
    )


@pytest.fixture(scope="module")
def threaded(two_hundred):
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        return tw.run_sweep(two_hundred, executor=pool, keep_results=True, progress=True)


def assert_same(table, reference):
    pd.testing.assert_frame_equal(table[["name", *two_hundred_paths(), *DETERMINISTIC]],
                                  reference[["name", *two_hundred_paths(), *DETERMINISTIC]],
                                  check_exact=True)
    if "result" in table and "result" in reference:
        for ours, theirs in zip(table["result"], reference["result"]):
            np.testing.assert_array_equal(ours.q, theirs.q)
            np.testing.assert_array_equal(ours.currents, theirs.currents)


def two_hundred_paths():
    return ["options.initial_q[1]", "options.duration", "controller.compliance.stiffness"]


def test_the_table_has_one_row_per_scenario_in_input_order(two_hundred, threaded):
    assert len(threaded) == 200
    assert list(threaded["name"]) == [s.name for s in two_hundred]
    assert list(threaded.columns[:4]) == ["name", *two_hundred_paths()]
    assert threaded["error"].isna().all()
    np.testing.assert_allclose(threaded["duration"][~threaded["fell"]],
                               np.floor(threaded["options.duration"][~threaded["fell"]] * 1e3) / 1e3)
    for row, result in zip(threaded.itertuples(), threaded["result"]):
        assert row.max_abs_body_angle == np.max(np.abs(result.q[:, 1]))


def test_one_worker_gives_bitwise_the_same_table(two_hundred, threaded):
    assert_same(tw.run_sweep(two_hundred, workers=1, keep_results=True, progress=False), threaded)


def test_scenarios_sharing_one_environment_give_the_same_results_on_any_number_of_threads():
    # One ConstantWheelForce in every scenario (dataclasses.replace shares it): its switch state
    # is set at each sample, so runs on two threads at once would see each other's without the
    # per-run copy (measured before it: 11 of 12 runs differed, by up to 0.35 rad).
    shared = tw.ConstantWheelForce(15.0, 1.0, 1.2)
    base = short_paper(2.0).replace(environment=shared)
    scenarios = []
    for i in range(12):
        scenario = dataclasses.replace(base, name=f"run{i}", options=copy.deepcopy(base.options))
        scenario.options.duration = 2.0 + 0.0625 * i
        scenarios.append(scenario)
    assert all(s.environment is shared for s in scenarios)
    one = tw.run_sweep(scenarios, workers=1, keep_results=True, progress=False)
    two = tw.run_sweep(scenarios, workers=2, keep_results=True, progress=False)
    for a, b in zip(one["result"], two["result"]):
        np.testing.assert_array_equal(a.q, b.q)
        np.testing.assert_array_equal(a.wheel_force, b.wheel_force)
    assert max(np.max(np.abs(r.wheel_force)) for r in one["result"]) == 15.0  # the push acted


def test_a_dask_process_cluster_gives_bitwise_the_same_table(two_hundred, threaded):
    distributed = import_or_skip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        table = tw.run_sweep(two_hundred, executor=client.get_executor(), keep_results=True,
                         progress=False)
    assert_same(table, threaded)


def test_an_override_of_the_name_is_the_name_column_not_a_second_one():
    base = tw.paper_scenario()
    base.options.duration = 0.05
    table = tw.run_sweep(tw.sweep.grid(base, name=["a", "b"]), progress=False)
    assert list(table.columns).count("name") == 1
    assert table["name"].tolist() == ["a", "b"]


def test_sweep_inputs_that_were_taken_or_refused_without_their_name():
    base = tw.paper_scenario()
    with pytest.raises(TypeError, match=r"grid: the values of 'options.duration' must be a list of values, got float 1.0"):
        tw.sweep.grid(base, {"options.duration": 1.0})
    with pytest.raises(AttributeError, match=r"controller.rtob_friction.coulomb_pos cannot be set .*read-only"):
        tw.sweep.set_path(base, "controller.rtob_friction.coulomb_pos", 1.0)
    with pytest.raises(TypeError, match=r"progress must be True or False, got str 'no'"):
        tw.run_sweep([base], progress="no")
    with pytest.raises(ValueError, match=r"workers must be an integer >= 1 \(or None: all cores\), got 1.5"):
        tw.run_sweep([base], workers=1.5, progress=False)
