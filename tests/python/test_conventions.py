"""Python conventions (issue 18, item 7): keyword-only options, and the sweep module reachable.

``simulate``, ``run_sweep`` and ``animate`` take their scenarios (and ``animate`` its result and
path) positionally and every option by keyword; an option given positionally is a TypeError.
``twowheel.sweep`` is the module; the function that used to shadow it is ``run_sweep``, and the
old spellings still run it with a DeprecationWarning.
"""

import importlib
import inspect
import warnings

import numpy as np
import pandas as pd
import pytest

import twowheel as tw
from twowheel import animation


def short_paper(duration=0.2):
    scenario = tw.paper_scenario()
    scenario.options.duration = duration
    return scenario


@pytest.mark.parametrize("function, positional", [
    (tw.simulate, ["scenario"]),
    (tw.run_sweep, ["scenarios"]),
    (animation.animate, ["result", "scenario", "path"]),
    (animation.frame_indices, ["result"]),
])
def test_only_the_scenarios_are_positional(function, positional):
    parameters = inspect.signature(function).parameters.values()
    assert [p.name for p in parameters if p.kind is p.POSITIONAL_OR_KEYWORD] == positional
    options = [p for p in parameters if p.name not in positional]
    assert options and all(p.kind is p.KEYWORD_ONLY for p in options)


def test_an_option_given_positionally_is_a_type_error(tmp_path):
    scenario = short_paper()
    with pytest.raises(TypeError, match="positional"):
        tw.simulate(scenario, True)
    with pytest.raises(TypeError, match="positional"):
        tw.run_sweep([scenario], None, False)
    result = tw.simulate(scenario, progress=False)
    with pytest.raises(TypeError, match="positional"):
        animation.animate(result, scenario, tmp_path / "a.gif", 10)
    with pytest.raises(TypeError, match="positional"):
        animation.frame_indices(result, 10)
    assert not (tmp_path / "a.gif").exists()


def test_the_sweep_module_is_reachable_from_the_package():
    module = importlib.import_module("twowheel.sweep")
    assert tw.sweep is module
    assert tw.sweep.grid is module.grid and tw.sweep.random_overrides is module.random_overrides
    assert tw.run_sweep is module.run_sweep
    # Importing the submodule again (as a user's script would) does not rebind the name.
    import twowheel.sweep  # noqa: F401

    assert tw.sweep is module
    assert "run_sweep" in tw.__all__ and "sweep" in tw.__all__
    assert "run_sweep" in module.__all__ and "sweep" not in module.__all__


def test_the_new_spelling_runs_without_a_warning():
    scenarios = tw.sweep.grid(short_paper(), {"options.initial_q[1]": [0.0, 0.1]})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        table = tw.run_sweep(scenarios, workers=1, progress=False)
    assert list(table["options.initial_q[1]"]) == [0.0, 0.1]
    assert table["error"].isna().all()


@pytest.mark.parametrize("old", [
    pytest.param(lambda scenarios, **kw: tw.sweep(scenarios, **kw), id="tw.sweep(...)"),
    pytest.param(lambda scenarios, **kw: importlib.import_module("twowheel.sweep").sweep(scenarios, **kw),
                 id="twowheel.sweep.sweep(...)"),
])
def test_the_deprecated_spellings_warn_and_give_the_same_table(old):
    scenarios = tw.sweep.grid(short_paper(), {"options.initial_q[1]": [0.0, 0.1]})
    new = tw.run_sweep(scenarios, workers=1, progress=False)
    with pytest.warns(DeprecationWarning, match="run_sweep") as caught:
        table = old(scenarios, workers=1, progress=False)
    # The warning points at the caller (this file), not at sweep.py.
    assert caught[0].filename == __file__
    pd.testing.assert_frame_equal(table.drop(columns="wall_time"), new.drop(columns="wall_time"),
                                  check_exact=True)


def test_the_deprecated_call_still_checks_its_arguments():
    with pytest.warns(DeprecationWarning), pytest.raises(TypeError, match=r"run_sweep\(\) takes 1 positional"):
        tw.sweep([short_paper()], None)
    with pytest.warns(DeprecationWarning), pytest.raises(ValueError, match=r"workers must be an integer >= 1 \(or None: all cores\), got 0"):
        tw.sweep([short_paper()], workers=0)


# --- the docstrings that had gone stale (issue 18, item 7) ----------------------------------
def test_plant_step_is_the_largest_step_as_its_docstring_says():
    doc = tw.SimulationOptions.__doc__
    assert "whole multiple" not in doc and "ceil(Ts / plant_step)" in doc
    scenario = short_paper()
    scenario.options.plant_step = 0.4e-3  # Ts = 1 ms is not a whole multiple of it
    result = tw.simulate(scenario)
    assert result.plant_step == pytest.approx(1e-3 / 3, rel=1e-12)  # ceil(2.5) = 3 equal steps


def test_the_result_views_its_own_log_as_its_docstring_says():
    assert "owned" not in tw.SimulationResult.__doc__ and "view" in tw.SimulationResult.__doc__
    a, b = tw.simulate(short_paper()), tw.simulate(short_paper())
    assert a.q.base is not None and a.time.base is not None  # views, not copies
    assert not np.shares_memory(a.q, b.q)  # no other result shares them


def test_free_floor_and_robot_model_no_longer_claim_a_flat_floor_only():
    assert "flat floor with nothing" not in tw.FreeFloor.__doc__
    assert "FloorProfile" in tw.FreeFloor.__doc__
    assert "on a flat\nfloor" not in tw.RobotModel.__doc__ and "CentrePathPoint" in tw.RobotModel.__doc__
