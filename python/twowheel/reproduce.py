"""Reproduce the paper's results: the simulation figures (Fig. 12-16), the experiment over
carpets in simulation (Fig. 18-22 analogues), and the step height at which each wheel
controller stops getting over.

Each figure has its own function taking the run(s) and returning a matplotlib Figure;
:func:`reproduce` runs everything and writes the figures and ``summary.json`` into a folder
(what ``twowheel reproduce`` does). The numbers in the summary are computed from the runs, never
typed in: see docs/reproduce.md for what they were when this was written.
"""

from __future__ import annotations

import importlib.util
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ._files import atomic_path
from .experiment import CONTROLLERS, CrossingOutcome, carpet_floor, crossing_outcome, crossing_scenario
from .simulation import Scenario, SimulationResult, paper_scenario, simulate

FORMATS = ("png", "pdf")
CONTACT_START, CONTACT_END = 4.5, 5.0  # s, the paper's force injection (Table 5)
CARPET_HEIGHT = 0.01  # m, the experiment's carpets
SWEEP_HEIGHTS = tuple(np.round(np.arange(0.002, 0.0161, 0.002), 4))  # m
# The §6B study as `twowheel reproduce` runs it, once with the default controller on the realistic
# sensors and once with the paper's own motion loop (cart_model_design(), whose reference winds
# up) on ideal ones: the default stops at every edge, so only the second can judge the claim
# (docs/reproduce.md). 2 x 5 controllers (the LQR row included) x 4 heights x 12 runs.
STUDY_RUNS = 12
STUDY_HEIGHTS = (0.008, 0.012, 0.014, 0.016)  # m
STUDY_COMPLIANCES = (5e-5, 5e-4, 7.5e-4)  # m/N: Table 7's as printed, 10 times it (a misprinted exponent), 15 times
STUDY_SEED = 0
# The LQR baseline (issue 16 item 5) is a row of both studies: 48 runs more in each.
STUDY_LQR = True
STUDIES = {"study": ("realistic", "default"), "study_cart_model": ("ideal", "cart_model")}  # key: sensors, design


# --- the paper's simulation (§6A) -------------------------------------------------------------


@dataclass
class PaperRun:
    """The paper's simulation and what the figures need from it.

    Parameters
    ----------
    scenario : Scenario
        The paper's scenario (Tables 5-7) as simulated.
    result : SimulationResult
        Its run.
    """

    scenario: Scenario
    result: SimulationResult

    @property
    def true_reaction_torque(self) -> np.ndarray:
        """The torque the contact exerts back on the wheel joint, ``−R·F`` (N·m), (n,): what
        the reaction torque observer estimates (τ̂_reac)."""
        return -self.scenario.plant.robot.wheel_radius * self.result.wheel_force

    @property
    def rtob_gain(self) -> float:
        """The observer's cut-off g, rad/s."""
        return float(self.scenario.controller.rtob_gain)

    def lagged_true_reaction_torque(self) -> np.ndarray:
        """The true torque through the observer's own first-order lag g/(s + g), discretized
        exactly at the sample time (what a perfect observer of that bandwidth reports)."""
        a = math.exp(-self.rtob_gain * self.result.sample_time)
        signal = self.true_reaction_torque
        out = np.zeros_like(signal)
        for k in range(1, signal.size):
            out[k] = a * out[k - 1] + (1.0 - a) * signal[k]
        return out


def run_paper_simulation(progress: bool = False, contact: str = "reference") -> PaperRun:
    """The paper's simulation: Table 5 environment, Table 7 gains, contact 4.5-5.0 s, 10 s.

    Parameters
    ----------
    progress : bool, optional
        Show a progress bar of the run.
    contact : str, optional
        The obstacle model, as :func:`twowheel.paper_scenario` takes it.
    """
    scenario = paper_scenario(contact)
    return PaperRun(scenario, simulate(scenario, progress=progress))


def paper_summary(run: PaperRun) -> dict[str, Any]:
    """The key numbers of the paper's simulation (SI units; names say which).

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    r = run.result
    t = r.time
    true = run.true_reaction_torque
    lagged = run.lagged_true_reaction_torque()
    window = (t >= CONTACT_START) & (t < CONTACT_END + 0.5)
    peak = float(np.max(np.abs(true[window])))
    rms = float(np.sqrt(np.mean((r.reaction_torque_estimate[window] - lagged[window]) ** 2)))
    rms_raw = float(np.sqrt(np.mean((r.reaction_torque_estimate[window] - true[window]) ** 2)))
    contact = (t >= CONTACT_START) & (t < CONTACT_END)
    pushing = np.flatnonzero(np.abs(r.wheel_force) > 0.0)
    theta0 = r.body_angle
    before = float(theta0[np.searchsorted(t, CONTACT_START) - 1])
    # Recovered: from this time on θ0 stays within 1 mrad of its value before the contact.
    tolerance = 1e-3
    # None if it never settled back; 0 if it was back by the end of the contact (or never left).
    away = np.flatnonzero((t >= CONTACT_START) & (np.abs(theta0 - before) > tolerance))
    if not away.size:
        recovery = 0.0
    elif away[-1] + 1 < t.size:
        recovery = max(0.0, float(t[away[-1] + 1]) - CONTACT_END)
    else:
        recovery = None
    cog_error = np.abs(r.arm_cog - r.arm_cog_command)
    settled = t >= 1.0
    return {
        "duration_s": float(t[-1]),
        "outcome": r.outcome,
        "peak_environment_torque_Nm": peak,
        "peak_contact_force_N": float(np.max(np.abs(r.wheel_force))),
        "rtob_cutoff_rad_s": run.rtob_gain,
        "rtob_tracking_rms_Nm": rms,
        "rtob_tracking_rms_fraction_of_peak": rms / peak,
        # Against the true torque itself, without the observer's lag.
        "rtob_raw_rms_Nm": rms_raw,
        "rtob_raw_rms_fraction_of_peak": rms_raw / peak,
        "contact_model": type(run.scenario.environment).__name__,
        "contact_force_above_1N_fraction_of_window": float(np.mean(np.abs(r.wheel_force[contact]) > 1.0)),
        "contact_force_first_s": float(t[pushing[0]]) if pushing.size else None,
        "contact_force_last_s": float(t[pushing[-1]]) if pushing.size else None,
        "contact_force_outside_window_N": float(np.max(np.abs(r.wheel_force[~contact]), initial=0.0)),
        "peak_passive_angle_rad": float(np.max(np.abs(theta0))),
        "peak_passive_angle_during_contact_rad": float(np.max(np.abs(theta0[window]))),
        "fall_angle_rad": float(run.scenario.options.fall_angle),
        "passive_angle_before_contact_rad": before,
        "recovery_tolerance_rad": tolerance,
        "recovery_time_s": recovery,
        # After the first second's transient from the tilted start; the band is 1 % of the
        # virtual pendulum's length l_d.
        "cog_deviation_x_m": float(np.max(cog_error[settled, 0])),
        "cog_deviation_z_m": float(np.max(cog_error[settled, 1])),
        "cog_band_m": float(0.01 * np.mean(r.pendulum_length[settled])),
    }


def _new_axes(figsize=(6.4, 3.6)):
    # A Figure outside pyplot: no global state, no backend to choose, safe from threads; a
    # notebook shows it as the cell's value.
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.subplots()


def _shade_contact(ax) -> None:
    ax.axvspan(CONTACT_START, CONTACT_END, color="0.9", zorder=0, label="contact 4.5-5.0 s")


def _paper_figure(run: PaperRun, curves, ylabel: str, title: str, xlim=None, zoom=None):
    """One time plot of the paper's run: ``curves`` are (signal (n,), line style, label);
    ``zoom`` (t0, t1) s adds an inset over that window with its own y range (where the start-up
    transient sets the main scale)."""
    fig, ax = _new_axes()
    _shade_contact(ax)
    for i, (signal, style, label) in enumerate(curves):
        ax.plot(run.result.time, signal, style, label=label, color="k" if "--" in style else f"C{i}")
    if xlim is not None:
        ax.set_xlim(*xlim)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, wrap=True)  # long titles wrap instead of running off the figure
    if zoom is not None:
        # The deviation of the first curve from the second (its command) in mm, where the
        # start-up transient sets the main scale.
        time = run.result.time
        deviation = [(time, (curves[0][0] - curves[1][0]) * 1e3, {"color": "C0", "linewidth": 1.0})]
        inset = _inset(ax, zoom, deviation, "deviation (mm)", note="deviation from the command")
        inset.axvspan(CONTACT_START, CONTACT_END, color="0.9", zorder=0)
        ax.legend(loc="lower left", fontsize="small")
    else:
        ax.legend(loc="best")
    return fig


def fig12_environment_torque(run: PaperRun):
    """Fig. 12: the contact model's torque on the wheel joint, −R·F (N·m), itself and through
    the RTOB's own lag g/(s + g) (what the RMS figure of the summary compares with), against the
    RTOB estimate.

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    return _paper_figure(run, [(run.true_reaction_torque, "-", "contact model, −R·F (true)"),
                               (run.lagged_true_reaction_torque(), ":", "true through the RTOB's lag g/(s+g)"),
                               (run.result.reaction_torque_estimate, "--", "RTOB estimate τ̂_reac")],
                         "environment torque (N·m)", "Fig. 12: environment torque and its RTOB estimate",
                         xlim=(4.0, 6.5))


def fig13_wheel_torque(run: PaperRun):
    """Fig. 13: the wheel motor's torque.

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    return _paper_figure(run, [(run.result.wheel_torque, "-", "wheel motor torque")],
                         "wheel motor torque (N·m)", "Fig. 13: wheel motor torque")


def fig14_passive_angle(run: PaperRun):
    """Fig. 14: the passive body joint's angle θ0 and its command.

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    return _paper_figure(run, [(run.result.body_angle, "-", "θ0"),
                               (run.result.body_angle_command, "--", "θ0 command")],
                         "passive joint angle θ0 (rad)", "Fig. 14: passive joint angle")


def _cog_figure(run: PaperRun, axis: int, title: str):
    name = "xz"[axis]
    return _paper_figure(run, [(run.result.arm_cog[:, axis], "-", f"{name} of the pendulum's COG"),
                               (run.result.arm_cog_command[:, axis], "--", "command")],
                         f"COG {name} relative to the shoulder (m)", title, zoom=(CONTACT_START - 0.5, CONTACT_END + 1.5))


def fig15_cog_x(run: PaperRun):
    """Fig. 15: x of the virtual second pendulum's COG (the arm's COG relative to the
    shoulder), the command dashed.

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    return _cog_figure(run, 0, "Fig. 15: COG x")


def fig16_cog_z(run: PaperRun):
    """Fig. 16: z of the virtual second pendulum's COG, the command dashed.

    Parameters
    ----------
    run : PaperRun
        The result of :func:`run_paper_simulation`.
    """
    return _cog_figure(run, 1, "Fig. 16: COG z")


PAPER_FIGURES: dict[str, Callable[[PaperRun], Any]] = {
    "fig12_environment_torque": fig12_environment_torque,
    "fig13_wheel_torque": fig13_wheel_torque,
    "fig14_passive_angle": fig14_passive_angle,
    "fig15_cog_x": fig15_cog_x,
    "fig16_cog_z": fig16_cog_z,
}


# --- the experiment (§6B) in simulation --------------------------------------------------------


@dataclass
class ExperimentRun:
    """One controller's run over the carpets.

    Parameters
    ----------
    controller : str
        The wheel controller, ``"pd"`` (conventional PD) or ``"compliant"``.
    scenario : Scenario
        The crossing scenario as simulated.
    result : SimulationResult
        Its run.
    outcome : CrossingOutcome
        How the crossing went (:func:`twowheel.experiment.crossing_outcome`).
    """

    controller: str
    scenario: Scenario
    result: SimulationResult
    outcome: CrossingOutcome


def run_experiment(height: float = CARPET_HEIGHT, progress: bool = False) -> dict[str, ExperimentRun]:
    """Both controllers (conventional PD, compliant wheel) over two carpets of ``height`` m.

    Parameters
    ----------
    progress : bool, optional
        Show a progress bar of each run.
    """
    runs = {}
    for controller in CONTROLLERS:
        scenario = crossing_scenario(controller, carpet_floor(height))
        result = simulate(scenario, progress=progress)
        runs[controller] = ExperimentRun(controller, scenario, result, crossing_outcome(result, scenario.floor))
    return runs


_LABELS = {"pd": "conventional PD", "compliant": "compliant wheel"}
_EDGE_STYLE = {"color": "0.35", "linestyle": ":", "linewidth": 0.9}


def carpet_edge_times(run: ExperimentRun) -> list[tuple[float, str]]:
    """When the wheel first touches each step edge of the floor: (time s, ``"up"`` or
    ``"down"``), in order; an edge the run never reached is left out. A wheel of radius R meets
    a step up of height h with its axle sqrt(2Rh − h²) before the edge; it starts down a step
    down when its axle passes over the edge.

    Parameters
    ----------
    run : ExperimentRun
        One controller's run over the carpets.
    """
    x = run.result.wheel_centre[:, 0]
    t = run.result.time
    radius = float(run.scenario.plant.robot.wheel_radius)
    out = []
    for feature in run.scenario.floor.features:
        if feature.get("kind") != "step":
            continue
        start, height = float(feature["start"]), float(feature["height"])
        reach = math.sqrt(max(0.0, 2 * radius * height - height * height)) if height > 0 else 0.0
        reached = np.flatnonzero(x >= start - reach)
        if reached.size:
            out.append((float(t[reached[0]]), "up" if height > 0 else "down"))
    return out


def _shade_carpets(ax, floor, run: ExperimentRun) -> None:
    """Shade the times the axle is over a carpet, and mark when the wheel's front first reaches
    each edge (dotted lines)."""
    x = run.result.wheel_centre[:, 0]
    over = floor.height(x) > 1e-9
    edges = np.flatnonzero(np.diff(over.astype(int)))
    t = run.result.time
    starts = [t[0]] if over[0] else []
    starts += [t[i + 1] for i in edges if not over[i]]
    ends = [t[i] for i in edges if over[i]] + ([t[-1]] if over[-1] else [])
    for a, b in zip(starts, ends):
        ax.axvspan(a, b, color="0.85", alpha=0.6, zorder=0, linewidth=0)
    for time, _ in carpet_edge_times(run):
        ax.axvline(time, **_EDGE_STYLE, zorder=1)


def _carpet_extents(floor) -> list[tuple[float, float]]:
    """(start, end) in x, m, of each raised stretch of a floor of steps (a carpet)."""
    out, level, begin = [], 0.0, None
    for feature in floor.features:
        if feature.get("kind") != "step":
            continue
        new_level = level + float(feature["height"])
        if level <= 1e-12 < new_level:
            begin = float(feature["start"])
        elif new_level <= 1e-12 < level and begin is not None:
            out.append((begin, float(feature["start"])))
        level = new_level
    return out


def _zoom_window(runs: dict[str, ExperimentRun]) -> tuple[float, float]:
    """The time window of the first carpet edge (s): from 1 s before the first run meets it to
    4 s after."""
    firsts = [times[0][0] for times in (carpet_edge_times(r) for r in runs.values()) if times]
    first = min(firsts) if firsts else min(float(r.result.time[-1]) for r in runs.values()) / 2
    return first - 1.0, first + 4.0


def _inset(ax, window, series, ylabel: str, edges=(), note: str = ""):
    """A zoomed inset of ``series`` [(time, signal, style kwargs)] over ``window`` (s), its y
    range from the data in the window, placed in the upper right, with the zoom marked and the
    ``edges`` (times, s) dotted."""
    lo, hi = window
    inset = ax.inset_axes([0.60, 0.55, 0.38, 0.40])
    for time in edges:
        if lo <= time <= hi:
            inset.axvline(time, **_EDGE_STYLE)
    ymin, ymax = np.inf, -np.inf
    for time, signal, style in series:
        inside = (time >= lo) & (time <= hi)
        if inside.any():
            inset.plot(time[inside], signal[inside], **style)
            finite = signal[inside][np.isfinite(signal[inside])]
            if finite.size:
                ymin, ymax = min(ymin, finite.min()), max(ymax, finite.max())
    if np.isfinite(ymin):
        pad = 0.1 * (ymax - ymin) or 1e-6
        inset.set_ylim(ymin - pad, ymax + pad)
    inset.set_xlim(lo, hi)
    inset.set_xlabel("time (s)", fontsize="x-small", labelpad=1)
    inset.set_ylabel(ylabel, fontsize="x-small", labelpad=1)
    inset.tick_params(labelsize="xx-small")
    if note:  # another quantity than the main axes': the window is named, not drawn
        inset.set_title(f"{lo:.1f}-{hi:.1f} s, {note}", fontsize="x-small", pad=2)
    else:
        inset.set_title("zoom", fontsize="x-small", pad=2)
        ax.indicate_inset_zoom(inset, edgecolor="0.3")
    return inset


def _unit(label: str) -> str:
    """``"incline angle θ0 (rad)"`` -> ``"(rad)"``: an inset's short axis label."""
    return "(" + label.rsplit("(", 1)[-1] if "(" in label else label


def _experiment_figure(runs: dict[str, ExperimentRun], signal: Callable[[ExperimentRun], np.ndarray],
                       ylabel: str, title: str, reference: Callable[[ExperimentRun], np.ndarray] | None = None,
                       reference_label: str = "command", zoom: bool = False, zoom_ylabel: str | None = None,
                       carpets_in_x: bool = False):
    """One panel per controller (the traces would hide each other on one axes), the same
    scales, the carpets shaded (axle over a carpet) and the edges dotted (the wheel's front
    reaching them); ``reference`` dashed black; ``zoom``: an inset at the first edge."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 2.3 + 2.2 * len(runs)), layout="constrained")
    axes = fig.subplots(len(runs), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    window = _zoom_window(runs) if zoom else None
    for ax, (controller, run) in zip(axes, runs.items()):
        color = f"C{CONTROLLERS.index(controller)}"
        t = run.result.time
        _shade_carpets(ax, run.scenario.floor, run)
        ax.plot(t, signal(run), color=color, linewidth=1.2, label=_LABELS[controller])
        series = [(t, signal(run), {"color": color, "linewidth": 1.0})]
        if reference is not None:
            ax.plot(t, reference(run), "--", color="k", linewidth=0.9, label=reference_label)
            series.append((t, reference(run), {"color": "k", "linestyle": "--", "linewidth": 0.8}))
        ax.plot([], [], color="0.85", linewidth=6, label="axle over a carpet")
        ax.plot([], [], **_EDGE_STYLE, label="wheel reaches an edge")
        if carpets_in_x:
            ax.plot([], [], color="tan", alpha=0.5, linewidth=6, label="carpets' x extent")
        ax.set_title(f"{_LABELS[controller]}: {run.outcome.describe()}", fontsize="medium")
        ax.set_ylabel(ylabel)
        ax.legend(loc="upper left", fontsize="x-small")
        if window is not None:
            edges = [time for time, _ in carpet_edge_times(run)]
            if reference is not None:  # the deviation from the command is the event: in mm
                deviation = [(t, (signal(run) - reference(run)) * 1e3, {"color": color, "linewidth": 1.0})]
                _inset(ax, window, deviation, "deviation (mm)", edges, "deviation from the command")
            else:
                _inset(ax, window, series, zoom_ylabel or _unit(ylabel), edges)
        if carpets_in_x:  # the carpets where the signal is a position along the floor
            for start, end in _carpet_extents(run.scenario.floor):
                ax.axhspan(start, end, color="tan", alpha=0.25, zorder=0, linewidth=0)
    for ax in axes:  # every panel labelled, though they share the axis
        ax.set_xlabel("time (s)")
        ax.tick_params(labelbottom=True)
    fig.suptitle(title, wrap=True)
    return fig


def fig18_incline_angle(runs):
    """Fig. 18 analogue: the body's incline θ0 (rad) for both controllers; shading: axle over a
    carpet.

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    return _experiment_figure(runs, lambda r: r.result.body_angle, "incline angle θ0 (rad)",
                              "Fig. 18 (simulated): incline angle over the carpets")


def fig19_reaction_torque(runs):
    """Fig. 19 analogue: the RTOB's reaction torque estimate (N·m, positive for a load that
    resists the wheel), and (dashed) the floor's torque on the wheel about the axle with its sign
    turned the same way. They are not the same quantity: the RTOB sees everything the flat-floor
    model leaves out of the wheel joint (on a 3° ramp 2.454 N·m, against 2.515 N·m of floor
    torque), but they rise and fall together at every edge.

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    return _experiment_figure(runs, lambda r: r.result.reaction_torque_estimate, "reaction torque (N·m)",
                              "Fig. 19 (simulated): RTOB estimate (solid), −floor torque on the wheel (dashed)",
                              reference=lambda r: -r.result.floor_axle_torque,
                              reference_label="−floor torque on the wheel")


def fig20_position(runs):
    """Fig. 20 analogue: the axle's x (m), the motion reference dashed (from its start; it is
    the travel along the floor, which on the carpets exceeds x by the steps' heights).

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    return _experiment_figure(runs, lambda r: r.result.wheel_centre[:, 0], "wheel position x (m)",
                              "Fig. 20 (simulated): position, reference dashed",
                              reference=lambda r: r.result.reference_position, reference_label="reference x_ref",
                              carpets_in_x=True)


def fig21_cog_x(runs):
    """Fig. 21 analogue: x of the arm's COG relative to the shoulder (m), command dashed.

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    return _experiment_figure(runs, lambda r: r.result.arm_cog[:, 0], "COG x relative to the shoulder (m)",
                              "Fig. 21 (simulated): COG x, command dashed",
                              reference=lambda r: r.result.arm_cog_command[:, 0], zoom=True)


def fig22_cog_z(runs):
    """Fig. 22 analogue: z of the arm's COG relative to the shoulder (m), command dashed.

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    return _experiment_figure(runs, lambda r: r.result.arm_cog[:, 1], "COG z relative to the shoulder (m)",
                              "Fig. 22 (simulated): COG z, command dashed",
                              reference=lambda r: r.result.arm_cog_command[:, 1], zoom=True)


EXPERIMENT_FIGURES: dict[str, Callable[[dict], Any]] = {
    "fig18_incline_angle": fig18_incline_angle,
    "fig19_reaction_torque": fig19_reaction_torque,
    "fig20_position": fig20_position,
    "fig21_cog_x": fig21_cog_x,
    "fig22_cog_z": fig22_cog_z,
}


def experiment_summary(runs: dict[str, ExperimentRun]) -> dict[str, Any]:
    """The key numbers of the experiment, per controller (SI units; names say which).

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_experiment`, by controller.
    """
    out = {}
    for controller, run in runs.items():
        o = run.outcome
        out[controller] = {
            "passed": o.passed,
            "outcome": o.outcome,
            "description": o.describe(),
            "end_time_s": o.end_time,
            "final_x_m": o.final_x,
            "max_incline_angle_rad": o.max_body_angle,
            "impacts": o.impacts,
            "carpet_height_m": float(run.scenario.floor.features[0]["height"]),
        }
    return out


def step_height_sweep(heights: Sequence[float] = SWEEP_HEIGHTS, executor=None, progress: bool = False):
    """Both controllers over the carpets at each height (m), run in parallel by
    :func:`twowheel.run_sweep`. Returns a DataFrame: controller, height_m, passed, outcome,
    final_x_m, max_incline_angle_rad.

    Parameters
    ----------
    heights : sequence of float, optional
        The carpet heights to try, m.
    executor : concurrent.futures.Executor, optional
        Where the runs go (threads over all cores by default), as for :func:`twowheel.run_sweep`.
    progress : bool, optional
        Show a progress bar over the runs.
    """
    import pandas as pd

    from .sweep import run_sweep

    scenarios, keys = [], []
    for height in heights:
        for controller in CONTROLLERS:
            scenario = crossing_scenario(controller, carpet_floor(float(height)))
            scenario.name = f"{controller} h={height:g}"
            scenarios.append(scenario)
            keys.append((controller, float(height)))
    table = run_sweep(scenarios, executor=executor, progress=progress, keep_results=True)
    rows = []
    for (controller, height), scenario, result, error in zip(keys, scenarios, table["result"], table["error"]):
        if result is None:  # the run raised: a failure to cross, with the reason kept
            rows.append({"controller": controller, "height_m": height, "passed": False, "outcome": f"error: {error}",
                         "final_x_m": math.nan, "max_incline_angle_rad": math.nan})
            continue
        o = crossing_outcome(result, scenario.floor)
        rows.append({"controller": controller, "height_m": height, "passed": o.passed, "outcome": o.outcome,
                     "final_x_m": o.final_x, "max_incline_angle_rad": o.max_body_angle})
    return pd.DataFrame(rows)


def first_failing_height(table, controller: str) -> float | None:
    """The lowest swept height (m) at which ``controller`` did not get over (None: passed all).

    Parameters
    ----------
    table : pandas.DataFrame
        The result of :func:`step_height_sweep`.
    """
    rows = table[(table.controller == controller) & ~table.passed]
    return None if rows.empty else float(rows.height_m.min())


def fig_step_height_sweep(table):
    """Final position (m) against carpet height (mm) for both controllers; filled markers
    passed, open ones did not.

    Parameters
    ----------
    table : pandas.DataFrame
        The result of :func:`step_height_sweep`.
    """
    fig, ax = _new_axes((6.4, 4.0))
    for controller in CONTROLLERS:
        rows = table[table.controller == controller]
        color = f"C{CONTROLLERS.index(controller)}"
        ax.plot(rows.height_m * 1e3, rows.final_x_m, "-", color=color, label=_LABELS[controller])
        passed = rows[rows.passed]
        failed = rows[~rows.passed]
        ax.plot(passed.height_m * 1e3, passed.final_x_m, "o", color=color)
        ax.plot(failed.height_m * 1e3, failed.final_x_m, "o", mfc="white", color=color)
    ax.plot([], [], "ko", label="got over both carpets")
    ax.plot([], [], "ko", mfc="white", label="did not")
    ax.set_xlabel("carpet height (mm)")
    ax.set_ylabel("final wheel position x (m)")
    ax.set_title("Step-height sweep: where each controller stops getting over")
    ax.legend(loc="best", fontsize="small")
    return fig


# --- everything --------------------------------------------------------------------------------


def _save(fig, path: Path, fmt: str) -> Path:
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=fmt, dpi=100)
    return path


def run_reproduce_study(runs: int = STUDY_RUNS, heights: Sequence[float] = STUDY_HEIGHTS,
                        compliances: Sequence[float] = STUDY_COMPLIANCES, seed: int = STUDY_SEED,
                        sensors: str = "realistic", design: str = "default", executor=None,
                        progress: bool = False, lqr: bool = STUDY_LQR):
    """The §6B study at the size ``twowheel reproduce`` runs it (docs/reproduce.md, "The claim
    as a study"): the PD and the compliant wheel at each C (m/N) over each height (m), ``runs``
    draws each, with ``sensors`` (``"realistic"`` or ``"ideal"``) and the controller ``design``.
    Returns the :class:`twowheel.StudyResult`.

    Parameters
    ----------
    runs : int
        Runs per controller and height.
    heights : sequence of float
        Carpet heights, m.
    compliances : sequence of float
        C_env of the compliant rows, m/N (the PD is always a row).
    seed : int
        Seed of the draws.
    sensors : {"realistic", "ideal"}
        The sensors.
    design : {"default", "robot", "cart_model"}
        The controller design, as for :func:`twowheel.experiment.crossing_scenario`.
    executor : concurrent.futures.Executor, optional
        Where the runs go, as for :func:`twowheel.run_sweep`.
    progress : bool
        Show a progress bar.
    lqr : bool
        Add the LQR baseline's row (:class:`twowheel.LqrRow`, designed on the same scenario).
    """
    from .crossing_study import LqrRow, WheelController, default_controllers, study

    controllers: list[WheelController | LqrRow] = [*default_controllers(compliances)]
    if lqr:
        controllers.append(LqrRow())
    return study(heights, runs, controllers, seed=seed, sensors=sensors, design=design,
                 executor=executor, progress=progress)


def fig_study(result):
    """The study's pass rate (%) against carpet height (mm), one line per controller, the 95 %
    Wilson intervals as bands.

    Parameters
    ----------
    result : StudyResult
        The result of :func:`run_reproduce_study` (or :func:`twowheel.study`).
    """
    runs = int(result.table.runs.iloc[0])
    sensors = result.settings.get("sensors", "realistic")
    varied = "shifted carpets, start times, noise seeds" if sensors == "realistic" else "shifted carpets, start times"
    ax = result.plot()
    design = result.settings.get("design", "default")
    ax.set_title(f"§6B as a study, {design} controller design, {sensors} sensors: {runs} runs per point ({varied})",
                 wrap=True)
    return ax.figure


MECHANISM_HEIGHT = 0.012  # m: where the cart-model study's rows part (docs/reproduce.md)


def run_study_mechanism(height: float = MECHANISM_HEIGHT, compliances: Sequence[float] = (5e-5, 7.5e-4),
                        seed: int = STUDY_SEED, sensors: str = "ideal",
                        design: str = "cart_model") -> dict[str, ExperimentRun]:
    """One run of each controller on the study's first draw at ``height`` (the same carpets,
    start time and noise for all), kept whole to show why the rows differ: the compliance's
    offset x_e of the position command (``compliance_position``) against the axle's x.

    Parameters
    ----------
    height : float
        Carpet height, m.
    compliances : sequence of float
        C_env of the compliant runs, m/N (the PD is always run).
    seed : int
        Seed of the study's draws.
    sensors : {"ideal", "realistic"}
        The sensors (ideal by default: the mechanism without the noise).
    design : {"cart_model", "default", "robot"}
        The controller design (the paper's own motion loop by default: the default controller
        stops at every edge).
    """
    from .crossing_study import default_controllers, study_scenarios

    controllers = default_controllers(compliances)
    scenarios, keys = study_scenarios([height], 1, controllers, seed, sensors=sensors, design=design)
    runs = {}
    for controller, scenario in zip(controllers, scenarios):
        result = simulate(scenario)
        runs[controller.label] = ExperimentRun(controller.label, scenario, result, crossing_outcome(result, scenario.floor))
    return runs


def study_mechanism_summary(runs: dict[str, ExperimentRun]) -> dict[str, Any]:
    """Per run of :func:`run_study_mechanism`: passed, the outcome's description, the largest
    compliance offset |x_e| (m) and the largest RTOB force estimate |F_env| (N).

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_study_mechanism`.
    """
    out = {}
    for label, run in runs.items():
        offset = run.result.compliance_position
        force = run.result.environment_force_estimate
        out[label] = {"passed": bool(run.outcome.passed), "description": run.outcome.describe(),
                      "max_compliance_offset_m": float(np.nanmax(np.abs(offset))) if np.isfinite(offset).any() else 0.0,
                      "max_environment_force_estimate_N": float(np.nanmax(np.abs(force))),
                      "carpet_height_m": float(run.scenario.floor.features[0]["height"]),
                      "start_time_s": float(run.scenario.controller.motion.start_time),
                      "first_carpet_start_m": float(run.scenario.floor.features[0]["start"])}
    return out


def fig_study_mechanism(runs: dict[str, ExperimentRun]):
    """The mechanism behind the study's rows: one run per controller on the same draw, the
    axle's x (m, the carpets' x extent shaded) and the compliance's offset of the position
    command x_e (mm).

    Parameters
    ----------
    runs : dict of str to ExperimentRun
        The result of :func:`run_study_mechanism`.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 6.0), layout="constrained")
    top, bottom = fig.subplots(2, 1, sharex=True)
    first = next(iter(runs.values()))
    for start, end in _carpet_extents(first.scenario.floor):
        top.axhspan(start, end, color="tan", alpha=0.25, linewidth=0)
    top.plot([], [], color="tan", alpha=0.5, linewidth=6, label="carpets' x extent")
    styles = ("-", "--", "-.", ":")
    for i, (label, run) in enumerate(runs.items()):
        name = "conventional PD" if label == "pd" else label.replace("compliant C=", "compliant, C = ") + " m/N"
        t = run.result.time
        top.plot(t, run.result.wheel_centre[:, 0], styles[i % 4], color=f"C{i}", label=f"{name}: {run.outcome.describe()}")
        offset = run.result.compliance_position
        bottom.plot(t, np.nan_to_num(offset) * 1e3, styles[i % 4], color=f"C{i}", label=name)
    top.set_ylabel("axle x (m)")
    bottom.set_ylabel("compliance offset x_e (mm)")
    for ax in (top, bottom):
        ax.set_xlabel("time (s)")
        ax.tick_params(labelbottom=True)
        ax.legend(loc="best", fontsize="x-small")
    height = float(first.scenario.floor.features[0]["height"]) * 1e3
    fig.suptitle(f"Why the rows differ: one draw over {height:g} mm carpets, the compliance backing "
                 "the position command off by x_e = C·F", wrap=True)
    return fig


def reproduce(out: str | Path = "twowheel-reproduce", format: str = "png", experiment: bool = True,
              sweep_heights: Sequence[float] | None = SWEEP_HEIGHTS, progress: bool = False,
              log: Callable[[str], None] | None = None, study_runs: int = STUDY_RUNS) -> dict[str, Any]:
    """Run the paper's simulation (and, by default, the experiment and the step-height sweep),
    write every figure as ``<out>/figNN_<name>.<format>`` and ``<out>/summary.json``, and return
    the summary.

    Parameters
    ----------
    out : str or Path
        The folder (created if needed).
    format : {"png", "pdf"}
    experiment : bool
        Also run the carpet experiment (Fig. 18-22 analogues).
    sweep_heights : sequence of float or None
        Carpet heights (m) for the sweep; None or empty skips it.
    progress : bool
        Progress bars for the runs.
    log : callable, optional
        Called with one line of text per step (the CLI prints them).
    study_runs : int
        Runs per controller and height of the §6B study (:func:`run_reproduce_study`, with the
        realistic and with ideal sensors); 0 skips it (it runs only with ``experiment``).
    """
    if format not in FORMATS:
        raise ValueError(f"format must be one of {FORMATS}, got {format!r}")
    out = Path(out)
    say = log or (lambda line: None)
    files: list[str] = []

    say("the paper's simulation (Tables 5-7, contact 4.5-5.0 s) ...")
    paper = run_paper_simulation(progress=progress)
    summary: dict[str, Any] = {"paper_simulation": paper_summary(paper)}
    for name, figure in PAPER_FIGURES.items():
        files.append(_save(figure(paper), out / f"{name}.{format}", format).name)

    if experiment:
        say(f"the experiment: both controllers over two {CARPET_HEIGHT * 1e3:g} mm carpets ...")
        runs = run_experiment(progress=progress)
        summary["experiment"] = experiment_summary(runs)
        for name, experiment_figure in EXPERIMENT_FIGURES.items():
            files.append(_save(experiment_figure(runs), out / f"{name}.{format}", format).name)
        if sweep_heights is not None and len(sweep_heights):
            say(f"the step-height sweep ({len(sweep_heights)} heights x 2 controllers) ...")
            table = step_height_sweep(sweep_heights, progress=progress)
            summary["step_height_sweep"] = {
                "heights_m": [float(h) for h in sweep_heights],
                **{f"{c}_passed": [bool(v) for v in table[table.controller == c].passed] for c in CONTROLLERS},
                **{f"{c}_first_failing_height_m": first_failing_height(table, c) for c in CONTROLLERS},
            }
            files.append(_save(fig_step_height_sweep(table), out / f"step_height_sweep.{format}", format).name)
        # The LQR row is designed with scipy, an optional dependency (the 'lqr' extra): without
        # it the study runs its other rows and says so, as the README's command must work on
        # the core install.
        lqr = STUDY_LQR and importlib.util.find_spec("scipy") is not None
        if study_runs:
            summary["study_lqr_row"] = lqr
            if STUDY_LQR and not lqr:
                say("the study's LQR row is left out: it needs scipy (the 'lqr' extra: pip install 'twowheel[lqr]')")
        for key, (sensors, design) in STUDIES.items() if study_runs else ():
            say(f"the §6B study ({study_runs} runs x {len(STUDY_HEIGHTS)} heights x {len(STUDY_COMPLIANCES) + 1 + lqr} "
                f"controllers, {sensors} sensors, {design} controller design) ...")
            result = run_reproduce_study(study_runs, sensors=sensors, design=design, progress=progress, lqr=lqr)
            summary[key] = result.to_dict()
            name = key.replace("study", "study_pass_rate", 1)
            files.append(_save(fig_study(result), out / f"{name}.{format}", format).name)
        if study_runs:
            say(f"the study's mechanism: one draw over {MECHANISM_HEIGHT * 1e3:g} mm carpets per controller ...")
            mechanism = run_study_mechanism()
            summary["study_mechanism"] = study_mechanism_summary(mechanism)
            files.append(_save(fig_study_mechanism(mechanism), out / f"study_mechanism.{format}", format).name)
    summary["files"] = files
    with atomic_path(out / "summary.json") as tmp:
        tmp.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    say(f"wrote {len(files)} figures and summary.json to {out}")
    return summary
