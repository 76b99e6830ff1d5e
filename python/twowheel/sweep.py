"""Many scenarios at once, on a thread pool or any ``concurrent.futures.Executor``.

:func:`run_sweep` runs each scenario with :func:`twowheel.simulate` (which releases the GIL for
the whole C++ run, so threads use every core) and returns a pandas DataFrame with one row of
summary numbers per scenario, in input order. The executor is the default thread pool over the
machine's cores, or any other: a ``ProcessPoolExecutor``, or a Dask distributed client's
``client.get_executor()`` to run the same call on a cluster. Scenarios and results pickle.

Each run is deterministic (the same scenario and seed give bitwise the same log), so the table
does not depend on the executor or the number of workers, apart from the ``wall_time`` column.

:func:`grid` and :func:`random_overrides` build the scenario list from a base scenario and
overrides named by dotted paths into it, e.g. ``"options.duration"``,
``"controller.compliance.stiffness"``, ``"options.initial_q[1]"`` or
``"plant.actuators[0].torque_constant"``; the overridden values become columns of the table.

The names: the function is :func:`run_sweep` (``tw.run_sweep``), and ``twowheel.sweep`` is this
module, so ``tw.sweep.grid`` works. The function used to be called ``sweep`` and hid the module
(``tw.sweep.grid`` raised AttributeError). Calling the module, ``tw.sweep(...)``, and calling
``twowheel.sweep.sweep(...)`` still run :func:`run_sweep`, with a DeprecationWarning. The module
keeps its name and the function got a new one because the other way round does not work:
a module file kept at the old path ``twowheel/sweep.py`` would replace the package's ``sweep``
attribute with itself when first imported, so ``tw.sweep`` would be a function or a module
depending on what had been imported before.
"""

from __future__ import annotations

import concurrent.futures
import copy
import itertools
import math
import os
import re
import sys
import time
import types
import warnings
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from ._core import CancelToken
from .simulation import Scenario, SimulationResult, simulate

__all__ = ["ScenarioSet", "grid", "random_overrides", "run_sweep", "set_path", "summarize"]

#: The summary columns of :func:`run_sweep`'s table, after ``name`` and the override columns.
SUMMARY_COLUMNS = (
    "outcome",               # "completed", "fell", "left_floor", or "error" (the run raised: the
                             # error column says why, the numbers are NaN, fell False, impacts 0)
    "fell",                  # bool: |θ0| passed the fall angle
    "fall_time",             # s, NaN if it did not fall
    "duration",              # s simulated (the last sample's time)
    "max_abs_body_angle",    # rad, max |θ0|
    "final_wheel_position",  # m, R (θw + θ0) at the last sample
    "final_x",               # m, the axle's x at the last sample (differs on a floor profile)
    "impacts",               # impacts at kinks of the floor (every strike counts)
    "peak_abs_wheel_force",  # N, max |true force on the wheel|
    "rtob_force_error_rms",  # N, RMS of (RTOB estimate − true force); NaN without an RTOB
    "error",                 # str: the SimulationError / ValueError message; missing if none
    "wall_time",             # s of this run (varies from run to run; not part of the result)
)


class ScenarioSet(Sequence):
    """Scenarios with the override values that made each, for :func:`run_sweep`'s columns.

    Attributes
    ----------
    scenarios : list of Scenario
    overrides : list of dict
        Per scenario, {dotted path: value}; the same keys for every scenario.
    """

    def __init__(self, scenarios: Iterable[Scenario], overrides: Iterable[Mapping[str, Any]]):
        self.scenarios = list(scenarios)
        self.overrides = [dict(o) for o in overrides]
        if len(self.scenarios) != len(self.overrides):
            raise ValueError(
                f"got {len(self.scenarios)} scenarios and {len(self.overrides)} override rows"
            )

    def __len__(self) -> int:
        return len(self.scenarios)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return ScenarioSet(self.scenarios[index], self.overrides[index])
        return self.scenarios[index]

    def __repr__(self) -> str:
        keys = list(self.overrides[0]) if self.overrides else []
        return f"ScenarioSet({len(self)} scenarios, overrides {keys})"


_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_PATH = re.compile(rf"{_NAME}(\[-?\d+\])*(\.{_NAME}(\[-?\d+\])*)*")
_TOKEN = re.compile(rf"({_NAME})|\[(-?\d+)\]")


def _parse_path(path: str) -> list[str | int]:
    """``"plant.actuators[0].torque_constant"`` -> ["plant", "actuators", 0, "torque_constant"]."""
    if not isinstance(path, str) or not _PATH.fullmatch(path):
        raise ValueError(f"bad override path {path!r}: use dotted field names with [index]")
    return [name if name else int(index) for name, index in _TOKEN.findall(path)]


def _get(obj: Any, token: str | int, path: str) -> Any:
    if isinstance(token, int):
        return obj[token]
    if token.startswith("_") or not hasattr(obj, token):
        raise AttributeError(f"{type(obj).__name__} has no field {token!r} (in {path!r})")
    return getattr(obj, token)


def set_path(scenario: Scenario, path: str, value: Any) -> None:
    """Set the field at the dotted ``path`` of ``scenario`` in place.

    Every getter on the way returns a live view (a nested struct, a numpy array such as
    ``options.initial_q``, the elements of ``plant.actuators``), so the last one is set
    directly. Raises AttributeError for a field that does not exist or is read-only (a tuple
    such as ``plant.robot.link_masses`` is set as a whole: ``"plant.robot.link_masses"``; a
    JointFriction is replaced whole), and ValueError (from the bindings) for a value they
    reject.

    Parameters
    ----------
    value : object
        The value to set at ``path``.

    Examples
    --------
    >>> import twowheel as tw
    >>> scenario = tw.paper_scenario()
    >>> tw.sweep.set_path(scenario, "options.initial_q[1]", 0.1)
    >>> float(scenario.options.initial_q[1])
    0.1
    """
    tokens = _parse_path(path)
    try:
        target: Any = scenario  # then a field of it: any of the scenario's types
        for token in tokens[:-1]:
            target = _get(target, token, path)
        last = tokens[-1]
        if isinstance(last, int):
            if isinstance(target, tuple):
                raise AttributeError(f"{path}: a tuple's element cannot be set; set the whole field")
            target[last] = value
        elif last.startswith("_") or not hasattr(target, last):
            raise AttributeError(f"{type(target).__name__} has no field {last!r} (in {path!r})")
        else:
            setattr(target, last, value)
    except IndexError as error:
        raise IndexError(f"{path}: index out of range ({error}), setting it to {value!r}") from None
    except TypeError as error:
        first = str(error).splitlines()[0]
        raise TypeError(f"{path} cannot be set to {value!r} ({type(value).__name__}): {first}") from None
    except ValueError as error:
        raise ValueError(f"{path} cannot be set to {value!r}: {error}") from None
    except AttributeError as error:
        if path in str(error):
            raise
        # A read-only field of the bindings ("property of 'JointFriction' object has no setter").
        first = str(error).splitlines()[0]
        raise AttributeError(f"{path} cannot be set ({first}): it is read-only; set the field that holds it "
                             "as a whole") from None


def _with_overrides(base: Scenario, overrides: Mapping[str, Any], name: str) -> Scenario:
    scenario = copy.deepcopy(base)
    scenario.name = name
    for path, value in overrides.items():
        set_path(scenario, path, value)
    return scenario


def _override_mapping(overrides: Mapping[str, Any] | None, kwargs: Mapping[str, Any]) -> dict:
    merged = dict(overrides or {})
    duplicate = set(merged) & set(kwargs)
    if duplicate:
        raise TypeError(f"override paths given twice: {sorted(duplicate)}")
    merged.update(kwargs)
    if not merged:
        raise TypeError("give at least one override path")
    for path in merged:
        _parse_path(path)
    return merged


def grid(base: Scenario, overrides: Mapping[str, Iterable[Any]] | None = None,
         **more: Iterable[Any]) -> ScenarioSet:
    """Every combination of the given values (the last path varies fastest).

    ``grid(base, {"options.duration": [1, 2], "controller.compliance.stiffness": [50, 100]})``
    gives four scenarios named ``"<base.name>[0]"`` … ``"[3]"``. Paths may also be keyword
    arguments when they have no dots (``grid(base, name=[...])``).

    Parameters
    ----------
    base : Scenario
        The scenario each combination starts from (copied, never changed).
    overrides : mapping of str to iterable, optional
        Each dotted path (``"options.duration"``) and the values it takes.
    **more : iterable
        More paths without dots, as keyword arguments.

    Examples
    --------
    >>> import twowheel as tw
    >>> runs = tw.sweep.grid(tw.paper_scenario(), {"options.duration": [1.0, 2.0]})
    >>> [scenario.name for scenario in runs]
    ['paper[0]', 'paper[1]']
    """
    axes = {}
    for path, values in _override_mapping(overrides, more).items():
        if isinstance(values, (str, bytes)) or not isinstance(values, Iterable):
            raise TypeError(f"grid: the values of {path!r} must be a list of values, got {type(values).__name__} "
                            f"{values!r} (one value: [{values!r}])")
        axes[path] = list(values)
    paths = list(axes)
    rows = [dict(zip(paths, combination)) for combination in itertools.product(*axes.values())]
    scenarios = [_with_overrides(base, row, f"{base.name}[{i}]") for i, row in enumerate(rows)]
    return ScenarioSet(scenarios, rows)


def random_overrides(base: Scenario, n: int, seed: int,
                     ranges: Mapping[str, tuple[float, float]] | None = None,
                     **more: tuple[float, float]) -> ScenarioSet:
    """``n`` scenarios with each path drawn uniformly from its (low, high).

    The draws come from ``numpy.random.default_rng(seed)``, path by path in the order given,
    ``n`` values each, so the same call gives the same scenarios everywhere.

    Parameters
    ----------
    base : Scenario
        The scenario each draw starts from (copied, never changed).
    seed : int
        Seed of the random generator.
    ranges : mapping of str to (float, float), optional
        Each dotted path and the (low, high) it is drawn from.
    **more : (float, float)
        More paths without dots, as keyword arguments.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise TypeError(f"n must be an int >= 0, got {type(n).__name__} {n!r}")
    if n < 0:
        raise ValueError(f"n must be >= 0, got {n}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise TypeError(f"seed must be an int >= 0, got {type(seed).__name__} {seed!r}")
    bounds = _override_mapping(ranges, more)
    rng = np.random.default_rng(seed)
    columns = {}
    for path, bound in bounds.items():
        try:
            low, high = (float(b) for b in bound)
        except (TypeError, ValueError):
            raise ValueError(f"range of {path!r} must be (low, high), two numbers, got {bound!r}") from None
        if not (math.isfinite(low) and math.isfinite(high) and low <= high):
            raise ValueError(f"range of {path!r} must be finite with low <= high, got {bound!r}")
        columns[path] = rng.uniform(low, high, size=n)
    rows = [{path: float(values[i]) for path, values in columns.items()} for i in range(n)]
    scenarios = [_with_overrides(base, row, f"{base.name}[{i}]") for i, row in enumerate(rows)]
    return ScenarioSet(scenarios, rows)


def summarize(result: SimulationResult) -> dict[str, Any]:
    """The summary numbers of one run (the table's columns, without name and wall time).

    Parameters
    ----------
    result : SimulationResult
        A run.
    """
    error = result.wheel_force_estimate - result.wheel_force
    error = error[np.isfinite(error)]
    return {
        "outcome": result.outcome,
        "fell": bool(result.fell),
        "fall_time": math.nan if result.fall_time is None else float(result.fall_time),
        "duration": float(result.time[-1]),
        "max_abs_body_angle": float(np.max(np.abs(result.body_angle))),
        "final_wheel_position": float(result.wheel_position[-1]),
        "final_x": float(result.wheel_centre[-1, 0]),
        "impacts": int(result.impact_count),
        "peak_abs_wheel_force": float(np.max(np.abs(result.wheel_force))),
        "rtob_force_error_rms": float(np.sqrt(np.mean(error**2))) if error.size else math.nan,
    }


def _failed_summary() -> dict[str, Any]:
    return {"outcome": "error", "fell": False, "fall_time": math.nan, "duration": math.nan,
            "max_abs_body_angle": math.nan, "final_wheel_position": math.nan, "final_x": math.nan, "impacts": 0,
            "peak_abs_wheel_force": math.nan, "rtob_force_error_rms": math.nan}


def run_one(scenario: Scenario, keep_result: bool = False, cancel: CancelToken | None = None):
    """Simulate one scenario: (summary dict, the SimulationResult or None).

    A module-level function, so that process pools and Dask workers can unpickle it. A
    SimulationError, ValueError or MemoryError of the run is caught and reported in the
    ``error`` entry: one run that fails never costs the other rows.

    Parameters
    ----------
    scenario : Scenario
        The scenario to simulate.
    keep_result : bool, optional
        Return the SimulationResult too (else None).
    cancel : CancelToken, optional
        Stops the run with RunCancelled when set (only for runs in this process: a token
        cannot be pickled).
    """
    from ._core import SimulationError

    start = time.perf_counter()
    # No copy here: simulate() gives the run its own copy of everything it reads, so scenarios
    # sharing one object give the same rows on any number of threads.
    try:
        result = simulate(scenario, cancel=cancel)
    except (SimulationError, ValueError, MemoryError) as exc:
        summary = _failed_summary()
        summary["error"] = f"{type(exc).__name__}: {exc}"
        summary["wall_time"] = time.perf_counter() - start
        return summary, None
    summary = summarize(result)
    summary["error"] = None
    summary["wall_time"] = time.perf_counter() - start
    return summary, result if keep_result else None


def _pool_for(executor: concurrent.futures.Executor | None,
              workers: int | None) -> tuple[concurrent.futures.Executor, bool]:
    """The executor runs go to, and whether it is ours to shut down: ``executor`` as given, or
    a thread pool of ``workers`` threads (None: one per core). TypeError for both at once,
    ValueError for a ``workers`` that is not an integer >= 1 (run_sweep, tuning.tune)."""
    if executor is not None and workers is not None:
        raise TypeError("workers applies to the default thread pool; size your executor instead")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"workers must be an integer >= 1 (or None: all cores), got {workers!r}")
    if executor is not None:
        return executor, False
    return concurrent.futures.ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1), True


def run_sweep(scenarios, *, executor: concurrent.futures.Executor | None = None, progress: bool = True,
              keep_results: bool = False, workers: int | None = None):
    """Run many scenarios and tabulate them.

    The scenarios are positional, the options keyword-only:
    ``run_sweep(scenarios, workers=2, progress=False)``.

    Parameters
    ----------
    scenarios : sequence of Scenario, or ScenarioSet
        A list, or what :func:`grid` / :func:`random_overrides` built (its override values
        become columns).
    executor : concurrent.futures.Executor, optional
        Where the runs go: any executor with ``submit`` (``ThreadPoolExecutor``,
        ``ProcessPoolExecutor``, Dask's ``client.get_executor()``). Default: a thread pool of
        ``workers`` threads, shut down at the end.
    progress : bool
        Show a tqdm progress bar (one tick per finished run).
    keep_results : bool
        Add a ``result`` column holding each run's full :class:`SimulationResult`.
    workers : int, optional
        Threads of the default pool (default ``os.cpu_count()``); only without ``executor``.

    Returns
    -------
    pandas.DataFrame
        One row per scenario in input order: ``name``, the override columns, then
        ``SUMMARY_COLUMNS`` (and ``result``). Everything except ``wall_time`` is the same
        for any executor and number of workers.

    Raises
    ------
    KeyboardInterrupt
        On Ctrl-C, within milliseconds: the runs not yet started are cancelled, and the
        running ones stop too when they run in this process (the default pool, any
        ``ThreadPoolExecutor``). A process pool's running runs end in their workers.
    """
    import pandas as pd
    from tqdm.auto import tqdm

    if isinstance(scenarios, Scenario):
        raise TypeError("scenarios must be a sequence of Scenario; wrap one scenario in a list")
    overrides = scenarios.overrides if isinstance(scenarios, ScenarioSet) else None
    scenarios = list(scenarios)
    for i, scenario in enumerate(scenarios):
        if not isinstance(scenario, Scenario):
            raise TypeError(f"scenarios[{i}] must be a Scenario, got {type(scenario).__name__}")
    if not isinstance(progress, bool):
        raise TypeError(f"progress must be True or False, got {type(progress).__name__} {progress!r}")
    pool, owned = _pool_for(executor, workers)
    # Runs in this process's threads see the token; one in another process could not.
    in_process = isinstance(pool, concurrent.futures.ThreadPoolExecutor)
    cancel = CancelToken() if in_process else None
    outcomes: list[Any] = [None] * len(scenarios)
    futures: dict[concurrent.futures.Future, int] = {}
    try:
        for i, s in enumerate(scenarios):
            futures[pool.submit(run_one, s, keep_results, cancel)] = i
        with tqdm(total=len(scenarios), disable=not progress, desc="sweep", unit="run") as bar:
            for future in concurrent.futures.as_completed(futures):
                outcomes[futures[future]] = future.result()
                bar.update(1)
    except BaseException:
        # Ctrl-C, or a run's unexpected error: nothing more of this sweep is wanted. The
        # queued runs are cancelled first, so that no worker freed by the token starts one;
        # then the running ones in this process stop at their next interrupt check (every 256
        # plant steps).
        for future in futures:
            future.cancel()
        if cancel is not None:
            cancel.cancel()
        raise
    finally:
        if owned:
            pool.shutdown(wait=True, cancel_futures=True)

    rows = []
    for i, (scenario, (summary, _)) in enumerate(zip(scenarios, outcomes)):
        row = {"name": scenario.name}
        if overrides is not None:
            row.update(overrides[i])
        row.update({column: summary[column] for column in SUMMARY_COLUMNS})
        rows.append(row)
    # An override of the name itself is the name column (grid(base, name=[...])), not a second one.
    columns = ["name", *(path for path in (overrides[0] if overrides else []) if path != "name"), *SUMMARY_COLUMNS]
    frame = pd.DataFrame(rows, columns=columns)
    if keep_results:
        frame["result"] = pd.Series([result for _, result in outcomes], dtype=object)
    return frame


def sweep(scenarios, *args, **options):
    """Deprecated: :func:`run_sweep` under its old name (the same arguments, keyword-only options).

    Warns with a DeprecationWarning, then runs :func:`run_sweep`.

    Parameters
    ----------
    scenarios : iterable of Scenario
        As for :func:`run_sweep`.
    *args
        Passed on to :func:`run_sweep`, whose options are keyword-only (so any is refused).
    **options
        The options of :func:`run_sweep`.
    """
    warnings.warn("twowheel.sweep.sweep() is deprecated; call twowheel.run_sweep()",
                  DeprecationWarning, stacklevel=2)
    return run_sweep(scenarios, *args, **options)


class _CallableModule(types.ModuleType):
    """This module, callable as the function that once shadowed it: ``tw.sweep(scenarios)``
    still runs a sweep (with a DeprecationWarning) while ``tw.sweep.grid`` reaches the module."""

    def __call__(self, scenarios, *args, **options):
        warnings.warn("calling twowheel.sweep(...) is deprecated: twowheel.sweep is the module; "
                      "call twowheel.run_sweep(...)", DeprecationWarning, stacklevel=2)
        return run_sweep(scenarios, *args, **options)  # options given positionally: its TypeError


sys.modules[__name__].__class__ = _CallableModule
