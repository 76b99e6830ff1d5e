"""Gain tuning for rough terrain: optuna's seeded TPE search over the balance, wheel PD,
compliance and motion gains, judged by the carpet study (:mod:`twowheel.crossing_study`).

:func:`tune` maximizes the pass rate over carpets of one height (``runs`` crossings with the
study's random carpet shifts, start times and sensor-noise seeds, realistic sensors), subject to
three constraints checked on a level floor with the realistic sensors:

- the robot does not fall (and the run does not fail),
- the wheel motor's torque stays below its limit (``nominal_torque_constants[0] ×
  current_limits[0]`` of the controller, or the plant's wheel actuator limit when lower): a
  run that reaches it saturates, which counts as a violation,
- the level-floor tracking error ``|x_ref − x|`` after the motion starts stays within
  ``tracking_bound`` m.

A candidate that violates a constraint scores ``−1 − violation`` (the violations in units of
their bounds), so every feasible candidate (score ≥ 0) ranks above every infeasible one and
infeasible ones are ranked by how far they miss. Every candidate's runs go through
:func:`twowheel.run_sweep` on the executor given; the trials are stored in an optuna RDB
(``storage``, e.g. ``"sqlite:///tune.db"``), and a call with the same storage and study name
resumes: it runs only the trials the budget has left.

The gains' worth is then measured as the study has it, not by the tuner's score: the paper's
gains and the tuned gains run the study at the tuned height on draws the tuner never saw
(``seed + 1``), and :class:`TuningResult` reports both pass rates with their Wilson intervals.

optuna is an optional dependency: ``pip install twowheel[tune]``.
"""

from __future__ import annotations

import concurrent.futures
import copy
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ._core import FloorProfile
from .crossing_study import CARPETS, StudyResult, WheelController, study, study_scenarios
from .simulation import Scenario, realistic_sensors
from .sweep import _pool_for

#: The searchable gains: name -> (how the range is given, low, high, log scale). "relative"
#: ranges multiply the base scenario's value; "absolute" ones are the values themselves.
SEARCH_SPACE: dict[str, tuple[str, float, float, bool]] = {
    "balance.kpd": ("relative", 0.5, 2.0, True),                 # Kpd of (15), s⁻²
    "balance.kvd": ("relative", 0.5, 2.0, True),                 # Kvd of (15), s⁻¹
    "wheel.kp": ("relative", 0.25, 4.0, True),                   # Kp of (22)/(25), s⁻²
    "wheel.kv": ("relative", 0.25, 4.0, True),                   # Kv of (22)/(25), s⁻¹
    "compliance.compliance": ("absolute", 1e-5, 5e-3, True),     # C_env of (27), m/N
    "compliance.natural_frequency": ("absolute", 2.0, 20.0, True),  # ω_env of (27), rad/s
    "motion_gains.position_gain": ("relative", 0.3, 3.0, True),  # k_x, s⁻²
    "motion_gains.velocity_gain": ("relative", 0.3, 3.0, True),  # k_v, s⁻¹
}


def _require_optuna():
    try:
        import optuna
    except ImportError:
        raise ImportError("twowheel.tuning needs optuna: pip install 'twowheel[tune]'") from None
    return optuna


def base_gains(scenario: Scenario) -> dict[str, float]:
    """The searchable gains of ``scenario``'s controller, by :data:`SEARCH_SPACE` name (the
    compliance's as C_env m/N and ω_env rad/s, from its fields by (27))."""
    config = scenario.controller
    compliance = config.compliance
    enabled = compliance.enabled
    return {
        "balance.kpd": float(config.balance.kpd), "balance.kvd": float(config.balance.kvd),
        "wheel.kp": float(config.wheel.kp), "wheel.kv": float(config.wheel.kv),
        "compliance.compliance": float(compliance.compliance) if enabled else math.nan,
        "compliance.natural_frequency": float(compliance.natural_frequency) if enabled else math.nan,
        "motion_gains.position_gain": float(config.motion_gains.position_gain),
        "motion_gains.velocity_gain": float(config.motion_gains.velocity_gain),
    }


def apply_gains(scenario: Scenario, gains: Mapping[str, float]) -> Scenario:
    """A copy of ``scenario`` with ``gains`` (:data:`SEARCH_SPACE` names) set; the compliance
    is rebuilt from (C_env, ω_env, ζ_env) with ζ_env kept (1 if the base had the filter off)."""
    for name in gains:
        if name not in SEARCH_SPACE:
            raise ValueError(f"unknown gain name {name!r}; the gains are {sorted(SEARCH_SPACE)}")
    out = copy.deepcopy(scenario)
    config = out.controller
    balance = config.balance
    balance.kpd = float(gains.get("balance.kpd", balance.kpd))
    balance.kvd = float(gains.get("balance.kvd", balance.kvd))
    config.balance = balance
    wheel = config.wheel
    wheel.kp = float(gains.get("wheel.kp", wheel.kp))
    wheel.kv = float(gains.get("wheel.kv", wheel.kv))
    config.wheel = wheel
    motion = config.motion_gains
    motion.position_gain = float(gains.get("motion_gains.position_gain", motion.position_gain))
    motion.velocity_gain = float(gains.get("motion_gains.velocity_gain", motion.velocity_gain))
    config.motion_gains = motion
    if "compliance.compliance" in gains or "compliance.natural_frequency" in gains:
        current = WheelController.from_params(config.compliance)
        c = gains.get("compliance.compliance", current.compliance)
        if c is None or (isinstance(c, float) and math.isnan(c)):
            raise ValueError("compliance.natural_frequency needs a compliance C_env: the base has the filter off")
        config.compliance = WheelController(float(c), float(gains.get("compliance.natural_frequency",
                                                                        current.natural_frequency)),
                                            current.damping_ratio).params()
    config.validate()
    out.controller = config
    return out


def motor_torque_limit(scenario: Scenario) -> float:
    """The wheel motor's torque limit, N·m: the controller's Ktn × current limit, or the plant's
    actuator's Kt × current limit when that is lower.

    Parameters
    ----------
    scenario : Scenario
        The scenario whose wheel motor it is.
    """
    config = scenario.controller
    limit = float(config.nominal_torque_constants[0] * config.current_limits[0])
    actuator = scenario.plant.actuators[0]
    return min(limit, float(actuator.torque_constant * actuator.current_limit))


def level_floor_scenario(scenario: Scenario, seed: int = 0, travel: float = 2.2, speed: float | None = None) -> Scenario:
    """``scenario`` on a level floor with the realistic sensors (noise ``seed``), driving its
    motion (at ``speed`` m/s if given) for ``travel`` m and 2 s more."""
    out = copy.deepcopy(scenario)
    out.floor = FloorProfile()
    options = realistic_sensors(out.options, seed)
    config = out.controller
    motion = config.motion
    if speed is not None:
        motion.speed = speed
        config.motion = motion
        out.controller = config
    options.duration = motion.start_time + travel / motion.speed + 2.0
    out.options = options
    out.name = f"{scenario.name} (level floor)"
    return out


def level_floor_check(scenario: Scenario) -> dict[str, Any]:
    """Run ``scenario`` (a level-floor one) and measure the constraints: ``fell`` (or failed),
    ``peak_wheel_torque_Nm`` and ``max_tracking_error_m`` (max |x_ref − x|; inf if it fell),
    both from the motion's start, and ``torque_limit_Nm``. A module-level function, for any
    executor."""
    from .sweep import run_one

    summary, result = run_one(scenario, keep_result=True)
    limit = motor_torque_limit(scenario)
    if result is None or result.fell or result.outcome != "completed":
        return {"fell": True, "peak_wheel_torque_Nm": math.nan, "torque_limit_Nm": limit,
                "max_tracking_error_m": math.inf, "error": summary.get("error")}
    # From the motion's start: the start-up from the scenario's 0.05 rad tilt saturates the
    # motor for some 20 ms in every design (the paper's included), which is not what is tuned.
    started = result.time >= scenario.controller.motion.start_time
    error = np.abs(result.reference_position[started] - result.wheel_position[started])
    error = error[np.isfinite(error)]
    return {"fell": False, "peak_wheel_torque_Nm": float(np.max(np.abs(result.wheel_torque[started]), initial=0.0)),
            "torque_limit_Nm": limit, "max_tracking_error_m": float(np.max(error)) if error.size else 0.0,
            "error": None}


def constraint_violation(check: Mapping[str, Any], tracking_bound: float) -> float:
    """How far a level-floor check misses the constraints, ≥ 0 (0: feasible): 2 for a fall,
    else the torque's and the tracking error's excess over their bounds, relative to them. A
    torque at the limit (saturated) counts as a violation of at least 1e-3.

    Parameters
    ----------
    check : mapping
        What :func:`level_floor_check` returned.
    tracking_bound : float
        The largest tracking error allowed, m.
    """
    if check["fell"]:
        return 2.0  # more than a near-miss of the other two
    torque = check["peak_wheel_torque_Nm"] / check["torque_limit_Nm"]
    violation = max(0.0, torque - (1.0 - 1e-3)) if torque >= 1.0 - 1e-9 else 0.0
    violation += max(0.0, check["max_tracking_error_m"] / tracking_bound - 1.0)
    return violation


@dataclass
class TuningResult:
    """What :func:`tune` found.

    Attributes
    ----------
    best_gains : dict
        The best feasible trial's gains, by :data:`SEARCH_SPACE` name (empty if none was).
    best_value : float
        Its tuner objective (the pass rate on the tuning draws); < 0 if no trial was feasible.
    trials : pandas.DataFrame
        Every trial: number, value, the gains, pass_rate, violation, the level-floor numbers.
    scenario : Scenario or None
        The base scenario with the best gains (None if no trial was feasible).
    comparison : StudyResult or None
        The study at the tuned height on held-out draws, two rows: ``"base gains"`` (the scenario's own, the paper's for a paper scenario) and
        ``"tuned gains"`` (None if no trial was feasible or ``compare_runs=0``).
    """

    best_gains: dict
    best_value: float
    trials: Any
    scenario: Scenario | None
    comparison: StudyResult | None

    def summary(self) -> dict[str, Any]:
        """JSON-ready: the best gains and value, the comparison's rows and its verdict."""
        out: dict[str, Any] = {"best_gains": self.best_gains, "best_value": self.best_value,
                               "trials": int(len(self.trials))}
        if self.comparison is not None:
            out["comparison"] = self.comparison.to_dict()["table"]
            out["beats_base"] = self.beats_base
        return out

    @property
    def beats_base(self) -> bool | None:
        """Whether the tuned gains beat the base gains by more than the intervals: on the held-out
        draws, the tuned row's Wilson interval lies wholly above the base row's (the intervals
        are disjoint). None without a comparison."""
        if self.comparison is None:
            return None
        table = self.comparison.table.set_index("controller")
        return bool(table.wilson_low["tuned gains"] > table.wilson_high["base gains"])

    def plot(self, fig=None):
        """The run in two panels: every trial's tuning pass rate (%) against its number, the
        infeasible ones (a level-floor constraint violated) marked apart, and the best so far;
        and the held-out comparison, the base and tuned gains' pass rates (%) with their 95 %
        Wilson intervals. Returns the Figure (a new one outside pyplot when ``fig`` is None).

        Parameters
        ----------
        fig : matplotlib Figure, optional
            Where to draw (two axes side by side are added to it).
        """
        if fig is None:
            from matplotlib.figure import Figure

            fig = Figure(figsize=(10.0, 4.0), layout="constrained")
        history, held_out = fig.subplots(1, 2, width_ratios=(2.2, 1.0))
        trials = self.trials.sort_values("number")
        numbers = trials.number.to_numpy()
        values = trials.value.to_numpy(dtype=float)
        feasible = values >= 0.0
        history.plot(numbers[feasible], values[feasible] * 100, "o", color="C0", label="feasible trial")
        history.plot(numbers[~feasible], np.zeros(int((~feasible).sum())), "x", color="C3",
                     label="infeasible: a level-floor constraint violated (drawn at 0)")
        best = np.maximum.accumulate(np.where(feasible, values, -np.inf))
        shown = np.isfinite(best)
        history.step(numbers[shown], best[shown] * 100, where="post", color="C0", alpha=0.6, label="best so far")
        history.set_xlabel("trial number")
        history.set_ylabel("pass rate on the tuning draws (%)")
        history.set_ylim(-5, 105)
        history.set_title("The search (trial 0: the base gains)")
        history.legend(loc="best", fontsize="small")
        if self.comparison is not None:
            table = self.comparison.table
            x = np.arange(len(table))
            rate = table.pass_rate.to_numpy() * 100
            low, high = table.wilson_low.to_numpy() * 100, table.wilson_high.to_numpy() * 100
            held_out.bar(x, rate, color=["C7", "C0"][: len(table)], width=0.6)
            held_out.errorbar(x, rate, yerr=[rate - low, high - rate], fmt="none", color="k", capsize=6)
            held_out.set_xticks(x, [f"{c}\n({p}/{n})" for c, p, n in zip(table.controller, table.passed, table.runs)])
            height_mm = float(table.height_m.iloc[0]) * 1e3
            held_out.set_title(f"Held-out study at {height_mm:g} mm")
        else:
            held_out.text(0.5, 0.5, "no held-out comparison", ha="center", va="center", transform=held_out.transAxes)
        held_out.set_ylabel("pass rate (%), 95 % Wilson interval")
        held_out.set_ylim(0, 105)
        return fig


def _suggest(trial, name: str, base: float) -> float:
    kind, low, high, log = SEARCH_SPACE[name]
    if kind == "relative":
        low, high = low * base, high * base
    return float(trial.suggest_float(name, low, high, log=log))


def tune(scenario: Scenario, *, height: float = 0.012, runs: int = 8, trials: int = 40,
         params: Sequence[str] | None = None, tracking_bound: float = 0.3, seed: int = 0,
         storage: str | None = None, study_name: str = "twowheel-tune",
         executor: concurrent.futures.Executor | None = None, workers: int | None = None,
         compare_runs: int | None = None, study_options: Mapping[str, Any] | None = None,
         progress: bool = True) -> TuningResult:
    """Search the gains of ``scenario``'s controller for the highest pass rate over carpets of
    ``height`` m, subject to the level-floor constraints (module doc).

    Parameters
    ----------
    scenario : Scenario
        The base: robot, contact, gains to start from (e.g. ``load_scenario("carpet_steps.toml")``).
        Its floor is replaced by the study's carpets; its compliance, if on, is the first C tried.
    height : float
        Carpet height, m, > 0.
    runs : int
        Study runs per candidate (>= 1): its carpet shifts, start times and noise seeds.
    trials : int
        The budget: trials in the storage after this call, >= 1 (a resumed study runs the rest).
    params : sequence of str, optional
        The gains to search, :data:`SEARCH_SPACE` names (default: all).
    tracking_bound : float
        m, > 0: the largest level-floor tracking error allowed.
    seed : int
        Seeds the TPE sampler, the study's draws (``seed``) and the held-out comparison's
        (``seed + 1``).
    storage : str, optional
        An optuna RDB URL (``"sqlite:///tune.db"``) to keep and resume the trials; None: in memory.
    study_name : str
        The optuna study's name in ``storage``.
    executor, workers, progress
        As for :func:`twowheel.run_sweep`.
    compare_runs : int, optional
        Runs per row of the held-out comparison (default ``runs``; 0 skips it).
    study_options : mapping, optional
        More arguments of :func:`twowheel.study` for every study the tuner runs: ``carpets``,
        ``speed``, ``shift_range``, ``start_range``. The level floor is driven as far as the
        last carpet's end plus 0.5 m, at the same speed.

    Returns
    -------
    TuningResult
    """
    import pandas as pd

    optuna = _require_optuna()
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a Scenario, got {type(scenario).__name__}")
    if not (isinstance(height, (int, float)) and math.isfinite(height) and height > 0):
        raise ValueError(f"height must be a finite number > 0 m, got {height!r}")
    for name, value in (("runs", runs), ("trials", trials)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name} must be an int >= 1, got {type(value).__name__} {value!r}")
        if value < 1:
            raise ValueError(f"{name} must be >= 1, got {value}")
    if not (isinstance(tracking_bound, (int, float)) and tracking_bound > 0):
        raise ValueError(f"tracking_bound must be > 0 m, got {tracking_bound!r}")
    names = list(SEARCH_SPACE) if params is None else list(params)
    if not names:
        raise ValueError("params must name at least one gain, got an empty list")
    for name in names:
        if name not in SEARCH_SPACE:
            raise ValueError(f"unknown gain name {name!r} in params; the gains are {sorted(SEARCH_SPACE)}")
    compare_runs = runs if compare_runs is None else compare_runs
    if isinstance(compare_runs, bool) or not isinstance(compare_runs, (int, np.integer)) or compare_runs < 0:
        raise ValueError(f"compare_runs must be an int >= 0, got {compare_runs!r}")
    start = base_gains(scenario)
    if not scenario.controller.compliance.enabled:
        # The PD as the base: the compliance starts at Table 7's when it is searched.
        start["compliance.compliance"], start["compliance.natural_frequency"] = 5e-5, 5.0
    extra = dict(study_options or {})
    allowed = {"carpets", "speed", "shift_range", "start_range"}
    if set(extra) - allowed:
        raise ValueError(f"unknown study_options {sorted(set(extra) - allowed)}; use {sorted(allowed)}")
    study_scenarios([height], 1, None, seed, scenario, **extra)  # checks the options before any trial
    travel = max(a + b for a, b in extra.get("carpets", CARPETS)) + 0.5
    level_base = level_floor_scenario(scenario, seed, travel, extra.get("speed"))
    pool, owned = _pool_for(executor, workers)

    def evaluate(gains: dict[str, float]) -> tuple[float, dict[str, Any]]:
        candidate = apply_gains(scenario, gains)
        level = pool.submit(level_floor_check, apply_gains(level_base, gains))
        row = WheelController.from_params(candidate.controller.compliance)
        crossing = study([height], runs, [row], seed=seed, base=candidate, executor=pool, progress=False, **extra)
        check = level.result()
        violation = constraint_violation(check, tracking_bound)
        pass_rate = float(crossing.table.pass_rate.iloc[0])
        value = pass_rate if violation == 0.0 else -1.0 - violation
        return value, {"pass_rate": pass_rate, "violation": violation, **{k: v for k, v in check.items() if k != "error"}}

    def objective(trial) -> float:
        gains = {name: _suggest(trial, name, start[name]) for name in names}
        value, attrs = evaluate(gains)
        for key, item in attrs.items():
            trial.set_user_attr(key, item if not isinstance(item, float) or math.isfinite(item) else str(item))
        return value

    try:
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        sampler = optuna.samplers.TPESampler(seed=seed, n_startup_trials=min(10, max(1, trials // 4)))
        try:
            tuner = optuna.create_study(direction="maximize", sampler=sampler, storage=storage,
                                        study_name=study_name, load_if_exists=True)
        except Exception as error:  # SQLAlchemy's own errors: a bad URL, a folder that is missing
            if storage is None:
                raise
            reason = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
            raise ValueError(f"storage {storage!r} cannot be opened: {reason}") from error
        done = sum(1 for t in tuner.trials if t.state == optuna.trial.TrialState.COMPLETE)
        if not tuner.trials:
            # The base's own gains first: the tuner's reference point, and a feasible start.
            tuner.enqueue_trial({name: min(max(start[name], _low(name, start[name])), _high(name, start[name]))
                                 for name in names})
        remaining = max(0, trials - done)
        if remaining:
            tuner.optimize(objective, n_trials=remaining, show_progress_bar=progress)

        rows = []
        for t in tuner.trials:
            if t.state != optuna.trial.TrialState.COMPLETE:
                continue
            rows.append({"number": t.number, "value": t.value, **t.params, **t.user_attrs})
        table = pd.DataFrame(rows)
        feasible = [t for t in tuner.trials if t.state == optuna.trial.TrialState.COMPLETE and t.value >= 0]
        if not feasible:
            best_value = max((t.value for t in tuner.trials if t.value is not None), default=-math.inf)
            return TuningResult({}, float(best_value), table, None, None)
        best = max(feasible, key=lambda t: (t.value, -t.number))
        best_gains = {name: float(best.params[name]) for name in names}
        tuned = apply_gains(scenario, best_gains)
        tuned.name = f"{scenario.name} (tuned)"
        comparison = None
        if compare_runs:
            paper = study([height], compare_runs, [WheelController.from_params(scenario.controller.compliance)],
                          seed=seed + 1, base=scenario, executor=pool, progress=False, **extra)
            mine = study([height], compare_runs, [WheelController.from_params(tuned.controller.compliance)],
                         seed=seed + 1, base=tuned, executor=pool, progress=False, **extra)
            paper.runs["controller"] = "base gains"
            mine.runs["controller"] = "tuned gains"
            from .crossing_study import summarize_study

            runs_table = pd.concat([paper.runs, mine.runs], ignore_index=True)
            comparison = StudyResult(runs_table, summarize_study(runs_table), {**paper.settings, "seed": seed + 1})
        return TuningResult(best_gains, float(best.value), table, tuned, comparison)
    finally:
        if owned:
            pool.shutdown(wait=True, cancel_futures=True)


def _low(name: str, base: float) -> float:
    kind, low, _, _ = SEARCH_SPACE[name]
    return low * base if kind == "relative" else low


def _high(name: str, base: float) -> float:
    kind, _, high, _ = SEARCH_SPACE[name]
    return high * base if kind == "relative" else high


# --- writing the tuned gains as a scenario file --------------------------------------------------


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a JSON string is a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"cannot write {type(value).__name__} {value!r} as TOML")


def _toml_key(key: str) -> str:
    return key if key.replace("_", "").replace("-", "").isalnum() else json.dumps(key)


def _toml_table(lines: list[str], data: Mapping[str, Any], prefix: str) -> None:
    scalars = {k: v for k, v in data.items() if not isinstance(v, dict) and not _is_table_array(v)}
    tables = {k: v for k, v in data.items() if isinstance(v, dict)}
    arrays = {k: v for k, v in data.items() if _is_table_array(v)}
    if prefix and (scalars or not (tables or arrays)):
        lines += ["", f"[{prefix}]"]
    for key, value in scalars.items():
        lines.append(f"{_toml_key(key)} = {_toml_value(value)}")
    for key, value in tables.items():
        _toml_table(lines, value, f"{prefix}.{_toml_key(key)}" if prefix else _toml_key(key))
    for key, items in arrays.items():
        name = f"{prefix}.{_toml_key(key)}" if prefix else _toml_key(key)
        for item in items:
            lines += ["", f"[[{name}]]"]
            lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in item.items()]


def _is_table_array(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)


def tuned_scenario_toml(gains: Mapping[str, float], base_file: str | Path | None = None,
                        scenario: Scenario | None = None, comment: str = "", name: str | None = None) -> str:
    """The TOML text of a scenario file: ``base_file``'s tables (or none: the paper's
    scenario) with the controller's ``gains`` set and the realistic sensors the gains were
    tuned with (``[sensors] preset = "realistic"``), loadable by :func:`twowheel.load_scenario`.

    Parameters
    ----------
    gains : mapping of str to float
        :data:`SEARCH_SPACE` names and values.
    base_file : str or Path, optional
        The scenario file tuned (its other tables are kept).
    scenario : Scenario, optional
        The scenario the gains apply to, for the values not searched (ζ_env, the other
        compliance fields); default: ``base_file`` loaded.
    comment : str
        Lines put first, as TOML comments.
    name : str, optional
        The scenario's ``name`` in the file (default: the base file's, or none).
    """
    from .scenario_file import load_scenario, tomllib

    for gain in gains:
        if gain not in SEARCH_SPACE:
            raise ValueError(f"unknown gain name {gain!r}; the gains are {sorted(SEARCH_SPACE)}")
    data: dict[str, Any] = {}
    if base_file is not None:
        data = tomllib.loads(Path(base_file).read_text(encoding="utf-8"))
    if scenario is None:
        if base_file is not None:
            scenario = load_scenario(base_file)
        else:
            from .simulation import paper_scenario

            scenario = paper_scenario()
    tuned = apply_gains(scenario, gains)
    config = tuned.controller
    controller = data.setdefault("controller", {})
    controller["balance"] = {"kpd": float(config.balance.kpd), "kvd": float(config.balance.kvd)}
    wheel = controller.setdefault("wheel", {})
    wheel.update({"kp": float(config.wheel.kp), "kv": float(config.wheel.kv)})
    motion_gains = controller.setdefault("motion_gains", {})
    motion_gains.update({"position_gain": float(config.motion_gains.position_gain),
                         "velocity_gain": float(config.motion_gains.velocity_gain)})
    compliance = config.compliance
    if compliance.enabled:
        controller["compliance"] = {"natural_frequency": float(compliance.natural_frequency),
                                    "damping_ratio": float(compliance.damping_ratio),
                                    "compliance": float(compliance.compliance)}
    # The search and the held-out study ran with the realistic sensors (level_floor_scenario,
    # study): the file says so, so that it simulates what was judged. The rates from encoder
    # counts are part of the loop the gains were chosen for: the shipped
    # carpet_steps_tuned_8mm.toml balances with them and falls with exact rates.
    data["sensors"] = {"preset": "realistic"}
    if name is not None:
        data = {"name": str(name), **{k: v for k, v in data.items() if k != "name"}}
    lines = [f"# {line}" if line else "#" for line in comment.splitlines()]
    top = {k: v for k, v in data.items()}
    _toml_table(lines, top, "")
    return "\n".join(lines).lstrip("\n") + "\n"
