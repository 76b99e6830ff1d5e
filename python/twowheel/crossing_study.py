"""The paper's §6B claim as a designed study: pass rates over carpets, with intervals.

The paper reports that the conventional PD "failed to get over the carpets" while the
compliance-controlled wheel passed. One deterministic run per controller cannot support a claim
about robustness (shifting the carpets by a few centimetres or changing the noise seed flips
single outcomes), so :func:`study` runs, for each wheel controller and each carpet height,
``runs`` crossings that differ in

- the carpets' position (both carpets shifted together by a uniform draw from ``shift_range``, m),
- the start time of the motion (a uniform draw from ``start_range``, s), and
- the seed of the realistic sensors' noise (``tw.realistic_sensors``),

and reports the pass rate with its 95 % Wilson interval.

**Pass** (:data:`PASS_DEFINITION`): the run ended by reaching its duration (it did not fall,
the wheel did not leave the floor, the simulation did not fail) with the axle's x beyond the
end of the last carpet. The duration is the crossing scenario's own: the motion's start time
plus the time the reference needs to pass the last carpet by 0.5 m, plus 2 s.

The draws are common to the controllers (a paired design): run ``i`` at a height has the same
shift, start time and noise seed for every controller, so the controllers are compared on the
same floors and the same noise. They come from ``numpy.random.default_rng(seed)``, so the table
is bitwise the same for the same seed on any executor (every run is deterministic).

The module is named ``crossing_study`` and not ``study`` so that no module hides the function
``twowheel.experiment.study`` (the trouble ``twowheel.sweep`` had: docs/api/index.md).
"""

from __future__ import annotations

import concurrent.futures
import copy
import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ._core import ComplianceParams, ContactParams
from .simulation import Scenario, realistic_sensors

#: Table 7's compliance C_env of the experiment, m/N (as printed).
TABLE7_COMPLIANCE = 5e-5
#: Table 7's ω_env (rad/s) and ζ_env of the experiment's compliance filter.
TABLE7_NATURAL_FREQUENCY, TABLE7_DAMPING_RATIO = 5.0, 1.0
#: z of the two-sided 95 % interval, the 0.975 quantile of the standard normal.
Z95 = 1.959963984540054

PASS_DEFINITION = ("passed: the run reached its duration (not fallen, the wheel still on the floor, "
                   "no simulation error) with the axle's x beyond the end of the last carpet")

#: The default carpets: (start, length) m, the experiment's two carpets (experiment.carpet_floor).
CARPETS = ((0.5, 0.4), (1.3, 0.4))


def wilson_interval(passed: int, runs: int, z: float = Z95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion: the ``p`` with
    ``|p̂ − p| ≤ z √(p (1 − p) / n)``, p̂ = passed / runs.

    (p̂ + z²/2n ± z √(p̂(1 − p̂)/n + z²/4n²)) / (1 + z²/n). Unlike the normal approximation it
    stays inside [0, 1] and is not empty at 0 or n passes (0 of 10: [0, 0.278]).

    Parameters
    ----------
    passed : int
        Successes, 0 <= passed <= runs.
    runs : int
        Trials, >= 1.
    z : float, optional
        The normal quantile (1.96 for 95 %), > 0.

    Returns
    -------
    (float, float)
        The lower and upper bound, fractions in [0, 1].
    """
    for name, value in (("passed", passed), ("runs", runs)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
            raise TypeError(f"{name} must be an int, got {type(value).__name__} {value!r}")
    if runs < 1:
        raise ValueError(f"runs must be >= 1, got {runs}")
    if not 0 <= passed <= runs:
        raise ValueError(f"passed must be in [0, runs = {runs}], got {passed}")
    if isinstance(z, bool) or not isinstance(z, numbers.Real):
        raise TypeError(f"z must be a finite number > 0, got {type(z).__name__} {z!r}")
    if not (math.isfinite(z) and z > 0):
        raise ValueError(f"z must be a finite number > 0, got {z!r}")
    z = float(z)
    n = float(runs)
    p = passed / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    # At 0 and n passes one bound is exactly 0 or 1; round-off must not move it.
    low = 0.0 if passed == 0 else max(0.0, centre - half)
    high = 1.0 if passed == runs else min(1.0, centre + half)
    return low, high


@dataclass(frozen=True)
class WheelController:
    """One row of the study: the conventional PD (``compliance=None``) or the compliant wheel
    (24) with this static compliance C_env and (by default Table 7's) ω_env and ζ_env.

    Attributes
    ----------
    compliance : float or None
        C_env, m/N, > 0; None: the conventional PD (the compliance filter off).
    natural_frequency : float
        ω_env, rad/s, > 0 (Table 7: 5).
    damping_ratio : float
        ζ_env, > 0 (Table 7: 1).
    """

    compliance: float | None = None
    natural_frequency: float = TABLE7_NATURAL_FREQUENCY
    damping_ratio: float = TABLE7_DAMPING_RATIO

    def __post_init__(self):
        c = self.compliance
        if c is not None and not (isinstance(c, (int, float)) and math.isfinite(c) and c > 0):
            raise ValueError(f"compliance must be None (the PD) or a finite C_env > 0 m/N, got {c!r}")
        for name in ("natural_frequency", "damping_ratio"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value!r}")

    @classmethod
    def from_params(cls, params: ComplianceParams) -> WheelController:
        """The row that runs with ``params`` (the PD when it is switched off)."""
        if not params.enabled:
            return cls(None)
        return cls(float(params.compliance), float(params.natural_frequency), float(params.damping_ratio))

    @property
    def label(self) -> str:
        """``"pd"``, ``"compliant C=5e-05"`` (C in m/N), with ``" w=…, z=…"`` when ω_env or ζ_env
        differ from Table 7's: the ``controller`` column."""
        if self.compliance is None:
            return "pd"
        label = f"compliant C={self.compliance:.3g}"
        if (self.natural_frequency, self.damping_ratio) != (TABLE7_NATURAL_FREQUENCY, TABLE7_DAMPING_RATIO):
            label += f" w={self.natural_frequency:.3g} z={self.damping_ratio:.3g}"
        return label

    def params(self) -> ComplianceParams:
        """The ComplianceParams this row runs with."""
        if self.compliance is None:
            return ComplianceParams.off()
        return ComplianceParams.from_response(float(self.natural_frequency), float(self.damping_ratio),
                                              float(self.compliance))


@dataclass(frozen=True)
class LqrRow:
    """A row of the study run by the LQR baseline instead of the paper's controller: the
    :class:`~twowheel.LqrController` that :func:`twowheel.lqr_design` designs on the base
    scenario (Bryson's weights of :mod:`twowheel.lqr`, about the upright equilibrium of the
    initial arm posture), with each run's motion profile (start time, speed) and the base's
    tracking-error bound; the wheel has no compliance. The ``controller`` column reads ``"lqr"``
    (``"lqr continuous"`` for the continuous design).

    Attributes
    ----------
    method : {"discrete", "continuous"}
        The Riccati design (:func:`twowheel.lqr.lqr_gain`).
    """

    method: str = "discrete"

    def __post_init__(self):
        if self.method not in ("discrete", "continuous"):
            raise ValueError(f"method must be 'discrete' or 'continuous', got {self.method!r}")

    #: No compliance: the ``compliance_m_per_N`` column is NaN, as for the PD.
    compliance = None

    @property
    def label(self) -> str:
        """``"lqr"`` or ``"lqr continuous"``: the ``controller`` column."""
        return "lqr" if self.method == "discrete" else "lqr continuous"

    def design(self, base: Scenario):
        """The LqrControllerConfig for ``base`` (:func:`twowheel.lqr_design`)."""
        from .lqr import lqr_design

        return lqr_design(base, method=self.method, sample_time=float(base.controller.sample_time))


def default_controllers(compliances: Sequence[float] = (TABLE7_COMPLIANCE, 2.5e-4, 7.5e-4)) -> list[WheelController]:
    """The PD and the compliant wheel at each C_env (m/N); Table 7's C first by default.

    Parameters
    ----------
    compliances : sequence of float
        C_env of each compliant row, m/N, > 0 (with Table 7's ω_env and ζ_env).
    """
    return [WheelController(None), *(WheelController(float(c)) for c in compliances)]


def _check_range(name: str, value: Any, low_bound: float = -math.inf) -> tuple[float, float]:
    try:
        low, high = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be (low, high), two numbers, got {value!r}") from None
    if not (math.isfinite(low) and math.isfinite(high) and low_bound <= low <= high):
        raise ValueError(f"{name} must be finite with {low_bound:g} <= low <= high, got {value!r}")
    return low, high


@dataclass
class StudyResult:
    """What :func:`study` found.

    Attributes
    ----------
    runs : pandas.DataFrame
        One row per run: ``controller`` (label), ``compliance_m_per_N`` (NaN for the PD and the LQR),
        ``height_m``, ``run`` (index of the draw), ``shift_m``, ``start_time_s``, ``seed``,
        ``passed``, ``outcome``, ``final_x_m``, ``last_carpet_end_m``, ``fall_time_s``,
        ``max_abs_body_angle_rad``, ``error``. Bitwise the same for the same arguments.
    table : pandas.DataFrame
        One row per (controller, height): ``controller``, ``compliance_m_per_N``, ``height_m``,
        ``runs``, ``passed``, ``pass_rate``, ``wilson_low``, ``wilson_high`` (fractions).
    settings : dict
        The study's arguments (seed, runs, heights, ranges, design, contact), for the record.
    """

    runs: Any
    table: Any
    settings: dict = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        """The table and the settings, JSON-ready (``summary.json``'s ``study``)."""
        rows = []
        for row in self.table.itertuples(index=False):
            c = row.compliance_m_per_N
            rows.append({"controller": row.controller, "compliance_m_per_N": None if math.isnan(c) else float(c),
                         "height_m": float(row.height_m), "runs": int(row.runs), "passed": int(row.passed),
                         "pass_rate": float(row.pass_rate), "wilson_low": float(row.wilson_low),
                         "wilson_high": float(row.wilson_high)})
        return {"pass_definition": PASS_DEFINITION, **self.settings, "table": rows}

    def pass_rate(self, controller: str, height: float) -> tuple[float, float, float]:
        """(pass rate, Wilson low, Wilson high) of ``controller`` (a label) at ``height`` (m)."""
        rows = self.table[(self.table.controller == controller) & np.isclose(self.table.height_m, height)]
        if rows.empty:
            raise ValueError(f"no row for controller {controller!r} at height {height!r} m")
        row = rows.iloc[0]
        return float(row.pass_rate), float(row.wilson_low), float(row.wilson_high)

    def plot(self, ax=None):
        """Pass rate (%) against carpet height (mm), one line per controller, the 95 % Wilson
        intervals as bands (:func:`plot_study`). Returns the Axes.

        Parameters
        ----------
        ax : matplotlib Axes, optional
            Where to draw (a new Figure's by default).
        """
        return plot_study(self.table, ax=ax)


def plot_study(table, ax=None, title: str | None = None):
    """Pass rate (%) against carpet height (mm) from a study's ``table``, one line per
    controller with its 95 % Wilson interval as a band and as error bars, each controller
    offset a little along the height axis so that equal results do not hide each other.
    Returns the Axes (on a new Figure outside pyplot when ``ax`` is None).

    Parameters
    ----------
    table : pandas.DataFrame
        :attr:`StudyResult.table`.
    ax : matplotlib Axes, optional
        Where to draw.
    title : str, optional
        The axes' title (a default names what is shown).
    """
    if ax is None:
        from matplotlib.figure import Figure

        ax = Figure(figsize=(6.4, 4.0), layout="constrained").subplots()
    markers, styles = "osD^v<>", ("-", "--", "-.", ":")
    groups = list(table.groupby("controller", sort=False))
    heights_mm = np.unique(table.height_m.to_numpy() * 1e3)
    # Lines that coincide would hide each other: each controller is drawn a little to the side
    # of the true height (a fifth of the smallest spacing, split between them).
    spacing = float(np.min(np.diff(heights_mm))) if heights_mm.size > 1 else 1.0
    step = 0.2 * spacing / max(1, len(groups) - 1)
    for i, (controller, rows) in enumerate(groups):
        rows = rows.sort_values("height_m")
        color = f"C{i}"
        heights = rows.height_m.to_numpy() * 1e3 + (i - (len(groups) - 1) / 2) * step
        runs = int(rows.runs.iloc[0])
        ax.fill_between(heights, rows.wilson_low * 100, rows.wilson_high * 100, color=color, alpha=0.12, linewidth=0)
        if controller == "pd":
            name = "conventional PD"
        elif controller.startswith("lqr"):
            name = "LQR state feedback" + (" (continuous design)" if controller != "lqr" else "")
        elif controller.startswith("compliant C="):
            extra = controller.partition(" w=")[2]
            name = f"compliant, C = {rows.compliance_m_per_N.iloc[0]:.3g} m/N" + (f" (ω_env={extra.replace(' z=', ', ζ_env=')})" if extra else "")
        else:
            name = controller  # a label of the caller's own (e.g. "base gains")
        ax.errorbar(heights, rows.pass_rate * 100, yerr=[(rows.pass_rate - rows.wilson_low) * 100,
                                                         (rows.wilson_high - rows.pass_rate) * 100],
                    linestyle=styles[i % len(styles)], marker=markers[i % len(markers)], color=color, capsize=3,
                    label=f"{name} (n = {runs})")
    ax.set_xlabel("carpet height (mm)")
    ax.set_ylabel("pass rate (%), 95 % Wilson band")
    ax.set_ylim(-3, 103)
    ax.set_title(title or "Carpet crossings passed, per wheel controller")
    ax.legend(loc="best", fontsize="small", title_fontsize="x-small",
              title="drawn side by side at each height" if len(groups) > 1 else None)
    return ax


def _run_scenario(base: Scenario, compliance: ComplianceParams, height: float, shift: float, start_time: float,
                  seed: int, carpets, speed: float | None, sensors: str) -> Scenario:
    from .experiment import carpet_floor

    scenario = copy.deepcopy(base)
    floor = carpet_floor(height, [(start + shift, length) for start, length in carpets])
    scenario.floor = floor
    config = scenario.controller
    config.compliance = compliance
    motion = config.motion
    motion.start_time = start_time
    if speed is not None:
        motion.speed = speed
    config.motion = motion
    # The base's own sensors with "ideal" (the paper's true state unless the base says otherwise).
    options = realistic_sensors(scenario.options, seed) if sensors == "realistic" else scenario.options.replace()
    options.duration = start_time + (floor.end + 0.5) / motion.speed + 2.0
    scenario.options = options
    return scenario


def study_scenarios(heights: Sequence[float], runs: int, controllers: Sequence[WheelController | LqrRow] | None = None,
                    seed: int = 0, base: Scenario | None = None, shift_range=(0.0, 0.2), start_range=(1.0, 2.0),
                    carpets=CARPETS, speed: float | None = None, contact: ContactParams | None = None,
                    design: str = "default", sensors: str = "realistic"):
    """The study's scenarios and their keys, without running them: (list of Scenario, list of
    dict, one per scenario: the per-run table's key columns). Checks every argument.

    Parameters
    ----------
    heights : sequence of float
        Carpet heights, m, > 0.
    runs : int
        Runs per controller and height, >= 1.
    controllers : sequence of WheelController or LqrRow, optional
        The rows (default :func:`default_controllers`).
    seed : int
        Seed of the draws, >= 0.
    base : Scenario, optional
        The scenario each run starts from.
    shift_range : (float, float)
        m, the carpets' shift.
    start_range : (float, float)
        s, the motion's start time.
    carpets : sequence of (float, float)
        (start, length) of each carpet, m.
    speed : float, optional
        The motion's speed, m/s.
    contact : ContactParams, optional
        The wheel's contact.
    design : {"default", "robot", "cart_model"}
        The controller design (without a ``base``).
    sensors : {"realistic", "ideal"}
        The sensors.

    See :func:`study` for each in full.
    """
    from .experiment import DESIGNS, SENSORS, crossing_scenario

    if sensors not in SENSORS:
        raise ValueError(f"sensors must be one of {SENSORS}, got {sensors!r}")
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}, got {design!r}")
    heights = list(heights) if heights is not None else []
    if not heights:
        raise ValueError(f"heights must list at least one carpet height (m), got {heights!r}")
    for h in heights:
        if not (isinstance(h, (int, float, np.floating, np.integer)) and math.isfinite(h) and h > 0):
            raise ValueError(f"heights must be finite and > 0 m, got {h!r}")
    if isinstance(runs, bool) or not isinstance(runs, (int, np.integer)):
        raise TypeError(f"runs must be an int >= 1, got {type(runs).__name__} {runs!r}")
    if runs < 1:
        raise ValueError(f"runs must be >= 1, got {runs}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an int >= 0, got {seed!r}")
    controllers = default_controllers() if controllers is None else list(controllers)
    if not controllers:
        raise ValueError("controllers must list at least one WheelController, got an empty list")
    for i, c in enumerate(controllers):
        if not isinstance(c, (WheelController, LqrRow)):
            raise TypeError(f"controllers[{i}] must be a WheelController or an LqrRow, got {type(c).__name__}")
    labels = [c.label for c in controllers]
    if len(set(labels)) != len(labels):
        raise ValueError(f"controllers must differ, got {labels}")
    shift_low, shift_high = _check_range("shift_range", shift_range)
    start_low, start_high = _check_range("start_range", start_range, 0.0)
    carpets = [(float(a), float(b)) for a, b in carpets]
    if not carpets or any(not (math.isfinite(a) and math.isfinite(b) and b > 0) for a, b in carpets):
        raise ValueError(f"carpets must be (start, length > 0) pairs in m, got {carpets!r}")
    if base is None:
        base = crossing_scenario("pd", contact=contact, design=design)
    elif not isinstance(base, Scenario):
        raise TypeError(f"base must be a Scenario, got {type(base).__name__}")
    elif contact is not None:
        base = copy.deepcopy(base)
        options = base.options
        options.contact = contact
        base.options = options

    # A carpet at or above the axle is a wall no wheel climbs: mostly millimetres typed as metres.
    radius = float(base.plant.robot.wheel_radius)
    for h in heights:
        if h >= radius:
            raise ValueError(f"heights are in m and must be below the wheel radius {radius:g} m (a step at or above "
                             f"the axle cannot be climbed), got {h!r}")
    # One draw per (height, run), shared by every controller (the paired design).
    rng = np.random.default_rng(seed)
    shifts = rng.uniform(shift_low, shift_high, size=(len(heights), runs))
    starts = rng.uniform(start_low, start_high, size=(len(heights), runs))
    seeds = rng.integers(0, 2**31 - 1, size=(len(heights), runs))
    scenarios, keys = [], []
    for controller in controllers:
        if isinstance(controller, LqrRow):
            lqr_config, params = controller.design(base), ComplianceParams.off()
        else:
            lqr_config, params = None, controller.params()
        for i, height in enumerate(heights):
            for k in range(runs):
                scenario = _run_scenario(base, params, float(height), float(shifts[i, k]), float(starts[i, k]),
                                         int(seeds[i, k]), carpets, speed, sensors)
                if lqr_config is not None:  # the run's motion profile (start time, speed) on the LQR
                    scenario.controller = lqr_config.replace(motion=scenario.controller.motion)
                scenario.name = f"{controller.label} h={float(height):g} run {k}"
                scenarios.append(scenario)
                keys.append({"controller": controller.label,
                             "compliance_m_per_N": math.nan if controller.compliance is None else float(controller.compliance),
                             "height_m": float(height), "run": k, "shift_m": float(shifts[i, k]),
                             "start_time_s": float(starts[i, k]), "seed": int(seeds[i, k]),
                             "last_carpet_end_m": float(scenario.floor.end)})
    return scenarios, keys


def study(heights: Sequence[float] = (0.004, 0.008, 0.012, 0.016), runs: int = 20,
          controllers: Sequence[WheelController | LqrRow] | None = None, *, seed: int = 0, base: Scenario | None = None,
          shift_range=(0.0, 0.2), start_range=(1.0, 2.0), carpets=CARPETS, speed: float | None = None,
          contact: ContactParams | None = None, design: str = "default", sensors: str = "realistic",
          executor: concurrent.futures.Executor | None = None, workers: int | None = None,
          progress: bool = True) -> StudyResult:
    """The §6B experiment as a designed study: each wheel controller over carpets of each
    height, ``runs`` times with the carpets' position, the start time and the sensor-noise seed
    drawn at random (the same draws for every controller), realistic sensors throughout.

    Parameters
    ----------
    heights : sequence of float
        Carpet heights, m, each > 0 (at least one).
    runs : int
        Runs per controller and height, >= 1.
    controllers : sequence of WheelController or LqrRow, optional
        The rows (an :class:`LqrRow` runs the LQR baseline); default :func:`default_controllers`: the PD, and the compliant wheel at
        Table 7's C = 5e-5 m/N, 2.5e-4 and 7.5e-4 m/N, all with Table 7's ω_env = 5 rad/s,
        ζ_env = 1).
    seed : int
        Seed of the draws (>= 0): the same seed gives bitwise the same tables.
    base : Scenario, optional
        The scenario each run starts from (its robot, gains, contact); its floor, compliance,
        motion start time, sensors and duration are set per run. Default:
        ``experiment.crossing_scenario("pd", contact=contact, design=design)``.
    shift_range : (float, float)
        m, the range both carpets are shifted by (from :data:`CARPETS`).
    start_range : (float, float)
        s, the range of the motion's start time, >= 0.
    carpets : sequence of (float, float)
        (start, length) of each carpet before the shift, m.
    speed : float, optional
        m/s, the motion's speed (default: the base scenario's, 0.1 m/s).
    contact : ContactParams, optional
        The wheel's contact (default: the base scenario's).
    design : {"default", "robot", "cart_model"}
        The controller design, as for :func:`twowheel.experiment.crossing_scenario` (without a
        ``base``).
    sensors : {"realistic", "ideal"}
        ``"realistic"`` (the default): ``tw.realistic_sensors`` with each run's noise seed;
        ``"ideal"``: the base scenario's sensors (the true state by default), the seed unused.
    executor, workers, progress
        As for :func:`twowheel.run_sweep` (any executor; Dask's ``client.get_executor()``).

    Returns
    -------
    StudyResult
    """
    import pandas as pd

    from .sweep import run_sweep

    scenarios, keys = study_scenarios(heights, runs, controllers, seed, base, shift_range, start_range, carpets,
                                      speed, contact, design, sensors)
    frame = run_sweep(scenarios, executor=executor, workers=workers, progress=progress)
    rows = []
    for key, summary in zip(keys, frame.to_dict("records")):
        error = summary["error"]
        error = error if isinstance(error, str) else None
        passed = (summary["outcome"] == "completed" and error is None
                  and summary["final_x"] > key["last_carpet_end_m"])
        rows.append({**key, "passed": bool(passed), "outcome": summary["outcome"], "final_x_m": summary["final_x"],
                     "fall_time_s": summary["fall_time"], "max_abs_body_angle_rad": summary["max_abs_body_angle"],
                     "error": error})
    per_run = pd.DataFrame(rows)
    return StudyResult(per_run, summarize_study(per_run), {
        "seed": int(seed), "runs": int(runs), "heights_m": [float(h) for h in heights],
        "shift_range_m": [float(v) for v in shift_range], "start_range_s": [float(v) for v in start_range],
        "carpets_m": [[float(a), float(b)] for a, b in carpets], "sensors": sensors,
        "design": design if base is None else "base scenario",
        "contact": "default" if contact is None else repr(contact),
        "compliance_filter": {"natural_frequency_rad_s": TABLE7_NATURAL_FREQUENCY,
                              "damping_ratio": TABLE7_DAMPING_RATIO}})


def summarize_study(per_run):
    """The per-(controller, height) table of a per-run table: runs, passes, the pass rate and
    its 95 % Wilson interval, in the order the rows first appear.

    Parameters
    ----------
    per_run : pandas.DataFrame
        A table like :attr:`StudyResult.runs` (``controller``, ``compliance_m_per_N``,
        ``height_m``, ``passed`` at least).
    """
    import pandas as pd

    rows = []
    for (controller, height), group in per_run.groupby(["controller", "height_m"], sort=False):
        n, k = len(group), int(group.passed.sum())
        low, high = wilson_interval(k, n)
        rows.append({"controller": controller, "compliance_m_per_N": float(group.compliance_m_per_N.iloc[0]),
                     "height_m": float(height), "runs": n, "passed": k, "pass_rate": k / n,
                     "wilson_low": low, "wilson_high": high})
    return pd.DataFrame(rows)
