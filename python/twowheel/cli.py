"""The ``twowheel`` command line.

Errors are one line on stderr, ``twowheel <command>: error: <message>``, with exit status 2 and
no traceback: a bad value (ValueError) names the argument and the value; a file that cannot be
read or written (any OSError: a missing input, an output folder that is a file or not writable,
a figure path that is a folder) names the path. Output folders and figure paths are checked
before the run, so a long run is not wasted on a path that cannot be written. A figure's format
is the suffix of its own file name (``--plot run.v2/fit`` writes PNG, the default, to ``fit``
in the folder ``run.v2``). Ctrl-C ends a command within milliseconds with
``twowheel <command>: interrupted`` and exit status 130.
"""

from __future__ import annotations

import argparse
import errno
import sys
import tempfile
from pathlib import Path

from .simulation import paper_scenario


def _output_folder(path: str | Path) -> Path:
    """``path`` as a folder that exists and takes new files (created if needed), else OSError
    naming it."""
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise NotADirectoryError(errno.ENOTDIR, "exists and is not a folder", str(folder))
    folder.mkdir(parents=True, exist_ok=True)
    # Writing is the only reliable test (os.access says yes to root, also on read-only mounts).
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:  # it names the temporary file; the user knows the folder
        raise type(error)(error.errno, f"cannot create files in this folder: {error.strerror}", str(folder)) from None
    return folder


def _output_file(path: str | Path) -> Path:
    """``path`` as a file that can be written: not a folder, in a folder that takes new files."""
    target = Path(path)
    if target.is_dir():
        raise IsADirectoryError(errno.EISDIR, "is a folder, not a file", str(target))
    _output_folder(target.parent)
    return target


def _figure_format(path: Path) -> str:
    """The figure format from the file's own suffix (PNG without one), checked against what
    matplotlib can write; ValueError naming the path otherwise."""
    import shutil

    import matplotlib
    from matplotlib.figure import Figure

    fmt = path.suffix[1:].lower() or "png"
    supported = Figure().canvas.get_supported_filetypes()
    # PGF is written through a TeX installation (pgf.texsystem, xelatex by default): without
    # one matplotlib fails only when saving, after the work that made the figure.
    if "pgf" in supported and shutil.which(matplotlib.rcParams["pgf.texsystem"]) is None:
        supported = {k: v for k, v in supported.items() if k != "pgf"}
        if fmt == "pgf":
            raise ValueError(f"{path}: the pgf format needs {matplotlib.rcParams['pgf.texsystem']}, which is "
                             f"not installed; use one of {', '.join(sorted(supported))}")
    if fmt not in supported:
        raise ValueError(f"{path}: unknown figure format {fmt!r} (from the file's suffix); "
                         f"use one of {', '.join(sorted(supported))}")
    return fmt


def _os_error_message(error: OSError) -> str:
    """``"<path>: <reason>"`` on one line. ``os.replace(tmp, target)`` names both paths: the
    target is the one the user gave, the first a temporary file beside it."""
    path = error.filename2 if error.filename2 is not None else error.filename
    reason = error.strerror or str(error).splitlines()[0]
    return f"{path}: {reason}" if path is not None else reason


def _scenario_file(name: str) -> str:
    """A scenario argument as a file: a path that exists, else a shipped scenario's name
    (``carpet_steps``, ``twowheel simulate --list``). A name with a folder in it, or one no
    shipped scenario has, is a file that is missing (FileNotFoundError naming it)."""
    from . import scenarios

    stem = name[:-5] if name.endswith(".toml") else name
    if Path(name).exists():
        return name
    if Path(name).name == name and stem in scenarios.names():
        return str(scenarios.path(stem))
    raise FileNotFoundError(errno.ENOENT, "no such file, nor a shipped scenario's name (twowheel simulate --list)",
                            name)


def _demo(args: argparse.Namespace) -> int:
    from .demo import free_fall, plot_free_fall

    out = _output_folder(args.out)
    # The free fall first: it checks --tilt and --duration before the paper scenario's run.
    result = free_fall(tilt=args.tilt, duration=args.duration)
    _run_and_report(paper_scenario(), out, "demo_paper_scenario")
    print()
    print(f"Without control: the robot released at rest with the body tilted {args.tilt} rad")
    if result.fall_time is None:
        print(f"  did not reach the horizontal within {args.duration} s.")
    else:
        print(f"  reaches the horizontal at t = {result.fall_time:.3f} s.")
    print(f"  Largest energy error (RK4, dt = 1 ms), relative to the peak kinetic energy: {result.max_energy_error:.2e}")
    print(f"  Figure: {plot_free_fall(result, out / 'demo_free_fall.png')}")
    return 0


def _run_and_report(scenario, out: Path, stem: str) -> None:
    """Simulate, print the outcome, write a figure and a JSON summary (atomically)."""
    import json

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ._files import atomic_path
    from .simulation import simulate

    result = simulate(scenario, progress=True)
    summary = {
        "scenario": scenario.name,
        "duration_s": float(result.time[-1]),
        "outcome": result.outcome,
        "fell": result.fell,
        "fall_time_s": result.fall_time,
        "left_floor_time_s": result.left_floor_time,
        "peak_body_angle_rad": float(abs(result.body_angle).max()),
        "peak_wheel_force_N": float(abs(result.wheel_force).max()),  # the environment's (obstacle)
        # The floor's reaction on the wheel (traction, and the steps' push on a floor with features).
        "peak_floor_horizontal_force_N": float(abs(result.floor_force_x).max()),
        "peak_floor_normal_force_N": float(abs(result.floor_normal_force).max()),
        "peak_wheel_torque_Nm": float(abs(result.wheel_torque).max()),
        "travel_m": float(result.wheel_position[-1] - result.wheel_position[0]),
    }
    print(f"Scenario {scenario.name!r}: {summary['duration_s']:.2f} s simulated, "
          + (f"the robot FELL at {result.fall_time:.3f} s." if result.fell else
             f"the wheel LEFT THE FLOOR at {result.left_floor_time:.3f} s." if result.left_floor else
             "the robot stayed up."))
    print(f"  peak |θ0| {summary['peak_body_angle_rad']:.4f} rad; "
          f"peak environment force {summary['peak_wheel_force_N']:.1f} N; "
          f"peak floor force {summary['peak_floor_horizontal_force_N']:.1f} N horizontal, "
          f"{summary['peak_floor_normal_force_N']:.1f} N normal; travel {summary['travel_m']:.3f} m")
    axes = result.plot()
    with atomic_path(out / f"{stem}.png") as tmp:
        axes[0].figure.savefig(tmp, format="png", dpi=120)
    plt.close(axes[0].figure)
    with atomic_path(out / f"{stem}.json") as tmp:
        tmp.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    print(f"  Figure: {out / (stem + '.png')}; summary: {out / (stem + '.json')}")


def _simulate(args: argparse.Namespace) -> int:
    from . import scenarios
    from .scenario_file import load_scenario

    if args.list:
        for name in scenarios.names():
            print(f"{name}\t{scenarios.path(name)}")
        return 0
    if args.scenario is None:
        raise ValueError("give a scenario file or a shipped scenario's name (twowheel simulate --list)")
    file = _scenario_file(args.scenario)
    scenario = load_scenario(file)
    if args.duration is not None:
        scenario.options.duration = args.duration
    _run_and_report(scenario, _output_folder(args.out), Path(file).stem)
    return 0


def _animate(args: argparse.Namespace) -> int:
    from .animation import animate, check_animation_options
    from .experiment import crossing_scenario
    from .scenario_file import load_scenario
    from .simulation import simulate

    if args.scenario:
        scenario = load_scenario(_scenario_file(args.scenario))
        stem = Path(args.scenario).stem
    else:
        scenario = crossing_scenario("compliant")
        stem = "carpet_crossing"
    if args.duration is not None:
        scenario.options.duration = args.duration
    # The animation's options and path are checked before the run, not after it.
    path = check_animation_options(_output_file(args.out if args.out else f"{stem}.gif"), fps=args.fps,
                                   speed=args.speed)
    result = simulate(scenario, progress=True)
    animate(result, scenario, path, fps=args.fps, speed=args.speed, progress=True)
    print(f"Scenario {scenario.name!r}: {result.outcome} after {result.time[-1]:.2f} s; animation: {path}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    summary = reproduce(_output_folder(args.out), format=args.format, experiment=not args.no_experiment,
                        progress=True, log=lambda line: print(line, flush=True))
    paper = summary["paper_simulation"]
    print(f"Paper simulation: {paper['outcome']}; peak environment torque {paper['peak_environment_torque_Nm']:.2f} N·m, "
          f"RTOB RMS error {paper['rtob_tracking_rms_fraction_of_peak']:.2%} of it; "
          f"peak |θ0| {paper['peak_passive_angle_rad']:.3f} rad")
    for controller, outcome in summary.get("experiment", {}).items():
        print(f"Experiment, {controller}: {outcome['description']}")
    sweep = summary.get("step_height_sweep")
    if sweep:
        for controller in ("pd", "compliant"):
            height = sweep[f"{controller}_first_failing_height_m"]
            print(f"Step-height sweep, {controller}: "
                  + (f"first fails at {height * 1e3:g} mm" if height is not None else "got over every height swept"))
    for key in ("study", "study_cart_model"):
        for row in summary.get(key, {}).get("table", []):
            print(f"Study ({summary[key]['design']} design, {summary[key]['sensors']} sensors), "
                  f"{row['controller']} at {row['height_m'] * 1e3:g} mm: "
                  f"{row['passed']}/{row['runs']} passed (95 % Wilson [{row['wilson_low']:.2f}, {row['wilson_high']:.2f}])")
    return 0


def _numbers(text: str, name: str) -> list[float]:
    """``"0.004,0.008"`` as floats; ValueError naming the option otherwise."""
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"{name} must be comma-separated numbers, got {text!r}") from None
    if not values:
        raise ValueError(f"{name} must list at least one number, got {text!r}")
    return values


def _carpet_heights_mm(values: list[float], option: str) -> list[float]:
    """Carpet heights given in mm, checked as the user typed them, in m."""
    import math

    for value in values:
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{option} must be carpet heights in mm, finite and > 0, got {value:g}")
    return [value * 1e-3 for value in values]


def _study(args: argparse.Namespace) -> int:
    import json

    from ._files import atomic_path
    from .crossing_study import PASS_DEFINITION, LqrRow, WheelController, default_controllers, study

    heights = _carpet_heights_mm(_numbers(args.heights, "--heights"), "--heights")
    compliances = _numbers(args.compliances, "--compliances") if args.compliances else []
    controllers: list[WheelController | LqrRow] = [*default_controllers(compliances)]
    base = None
    if args.scenario:
        if args.design != "default":
            raise ValueError(f"--scenario gives the controller's design; --design {args.design} cannot be used with it")
        from .scenario_file import load_scenario

        base = load_scenario(_scenario_file(args.scenario))
        own = WheelController.from_params(base.controller.compliance)
        if own not in controllers:
            controllers.insert(1, own)  # the scenario's own compliance, after the PD
    if args.lqr:
        controllers.append(LqrRow())
    out = _output_folder(args.out)
    result = study(heights, args.runs, controllers, seed=args.seed, base=base, sensors=args.sensors,
                   design=args.design, workers=args.workers, progress=True)
    fig = result.plot().figure
    with atomic_path(out / "study.png") as tmp:
        fig.savefig(tmp, format="png", dpi=100)
    with atomic_path(out / "study.json") as tmp:
        tmp.write_text(json.dumps(result.to_dict(), indent=2) + "\n", encoding="utf-8")
    with atomic_path(out / "study_runs.csv") as tmp:
        result.runs.to_csv(tmp, index=False)
    design = f"the gains of {args.scenario}" if args.scenario else f"{args.design} controller design"
    print(f"{PASS_DEFINITION}; {args.runs} runs per cell, seed {args.seed}, {args.sensors} sensors, {design}")
    for row in result.table.itertuples(index=False):
        print(f"  {row.controller:<24} h = {row.height_m * 1e3:5.1f} mm: {row.passed:3d}/{row.runs:<3d} passed "
              f"({row.pass_rate:6.1%}, 95 % Wilson [{row.wilson_low:.1%}, {row.wilson_high:.1%}])")
    print(f"Figure: {out / 'study.png'}; table: {out / 'study.json'}; runs: {out / 'study_runs.csv'}")
    return 0


def _tune(args: argparse.Namespace) -> int:
    import json

    from ._files import atomic_path
    from .scenario_file import load_scenario
    from .tuning import tune, tuned_scenario_toml

    base_file = _scenario_file(args.scenario)
    scenario = load_scenario(base_file)
    out = _output_file(args.out)
    params = args.params.split(",") if args.params else None
    figure = _output_file(args.figure) if args.figure else None
    if figure is not None:
        _figure_format(figure)  # a bad suffix fails before the search, not after it
    (height,) = _carpet_heights_mm([args.height], "--height")
    result = tune(scenario, height=height, runs=args.runs, trials=args.trials, params=params,
                  tracking_bound=args.tracking_bound, seed=args.seed, storage=args.storage,
                  study_name=args.study_name, workers=args.workers, compare_runs=args.compare_runs, progress=True)
    if not result.best_gains:
        raise ValueError(f"no trial of {len(result.trials)} met the level-floor constraints "
                         f"(best score {result.best_value:.4g}: see twowheel.tuning.constraint_violation); nothing written")
    lines = [f"Tuned by `twowheel tune {args.scenario}` for {args.height:g} mm carpets "
             f"({args.trials} trials, {args.runs} runs each, seed {args.seed})."]
    if result.comparison is not None:
        for row in result.comparison.table.itertuples(index=False):
            lines.append(f"Held-out study ({row.runs} runs): {row.controller} passed {row.passed}/{row.runs}, "
                         f"95 % Wilson [{row.wilson_low:.2f}, {row.wilson_high:.2f}]")
        lines.append("Verdict: the tuned gains " + ("beat the base gains by more than the intervals (the Wilson "
                     "intervals are disjoint)." if result.beats_base else "do not beat the base gains by more than "
                     "the intervals (the Wilson intervals overlap)."))
    text = tuned_scenario_toml(result.best_gains, base_file, scenario, comment="\n".join(lines),
                               name=f"{scenario.name} (tuned for {args.height:g} mm)")
    with atomic_path(out) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
    if figure is not None:
        with atomic_path(figure) as tmp:
            result.plot().savefig(tmp, dpi=120, format=_figure_format(figure))
        print(f"wrote {figure}")
    print("\n".join(lines))
    print(json.dumps(result.best_gains, indent=2))
    print(f"wrote {out}")
    return 0


def _export(args: argparse.Namespace) -> int:
    from ._files import atomic_path
    from .export import to_mjcf, to_urdf

    plant, floor = None, None
    if args.scenario is not None:
        from .scenario_file import load_scenario

        scenario = load_scenario(_scenario_file(args.scenario))
        plant, floor = scenario.plant, scenario.floor
    # Built before the file is opened: a floor that cannot be exported writes nothing.
    text = to_mjcf(plant, floor) if args.format == "mjcf" else to_urdf(plant)
    out = _output_file(args.out)
    with atomic_path(out) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
    print(f"wrote {out} ({args.format})")
    return 0


def _fit_friction(args: argparse.Namespace) -> int:
    import json

    from .friction import fit_friction, load_friction_data

    data = load_friction_data(args.data)
    plot = None
    if args.plot:
        _figure_format(Path(args.plot))
        plot = _output_file(args.plot)
    fit = fit_friction(data, directions=args.directions, loss=args.loss, stribeck=args.stribeck)
    if args.json:
        print(json.dumps(fit.to_dict(), indent=2))
    else:
        print(f"{data.source}: {fit.n_samples} samples, {args.loss} loss, R² = {fit.r2:.6f}")
        rows = (("coulomb_pos", "N·m"), ("viscous_pos", "N·m·s/rad"), ("coulomb_neg", "N·m"), ("viscous_neg", "N·m·s/rad"))
        for name, unit in rows:
            value, error = getattr(fit, name), fit.stderr[name]
            if value == value:  # not NaN: fitted
                print(f"  {name:<12} {value:12.6g} ± {error:.3g} {unit}")
        if fit.stribeck:
            print(f"  stribeck     {fit.stribeck}")
    if plot is not None:
        _plot_friction(data, fit, plot)
        if not args.json:
            print(f"Figure: {plot}")
    return 0


def _plot_friction(data, fit, path: Path) -> None:
    """Data and fit, torque (N·m) against velocity (rad/s), written to ``path`` in the format of
    its suffix (PNG without one)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ._files import atomic_path

    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    ax.plot(data.velocity, data.torque, "o", label="data")
    for mask in (data.velocity > 0, data.velocity < 0):
        if mask.any():
            v = np.linspace(data.velocity[mask].min(), data.velocity[mask].max(), 200)
            ax.plot(v, fit.torque(v), "-", color="C1")
    ax.plot([], [], "-", color="C1", label="fit")
    ax.set_xlabel("velocity (rad/s)")
    ax.set_ylabel("friction torque (N·m)")
    ax.set_title("Coulomb + viscous friction per direction")
    ax.legend()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=_figure_format(path), dpi=120)
    plt.close(fig)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = argparse.ArgumentParser(prog="twowheel", description="Two-wheel mobile manipulator simulator.")
    parser.add_argument("--version", action="version", version=f"twowheel {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    demo = commands.add_parser("demo", help="the paper's scenario, and the robot falling without control")
    demo.add_argument("--out", default="twowheel-demo", help="folder for the figure (default: %(default)s)")
    demo.add_argument("--tilt", type=float, default=0.05, help="initial body angle, rad (default: %(default)s)")
    demo.add_argument("--duration", type=float, default=3.0, help="longest run, s (default: %(default)s)")
    demo.set_defaults(handler=_demo)
    sim = commands.add_parser("simulate", help="run a TOML scenario (--list: the shipped examples)")
    sim.add_argument("scenario", nargs="?", help="a TOML scenario file, or a shipped scenario's name")
    sim.add_argument("--list", action="store_true", help="list the shipped scenarios and their files")
    sim.add_argument("--duration", type=float, help="simulate this long instead of the scenario's duration, s")
    sim.add_argument("--out", default="twowheel-out", help="folder for the figure and summary (default: %(default)s)")
    sim.set_defaults(handler=_simulate)
    rep = commands.add_parser("reproduce", help="the paper's figures, the carpet experiment and the step-height sweep")
    rep.add_argument("--out", default="twowheel-reproduce", help="folder for figures and summary.json (default: %(default)s)")
    rep.add_argument("--format", choices=("png", "pdf"), default="png", help="figure format (default: %(default)s)")
    rep.add_argument("--no-experiment", action="store_true", help="only the paper's simulation (Fig. 12-16)")
    rep.set_defaults(handler=_reproduce)
    stu = commands.add_parser("study", help="the carpet experiment as a study: pass rates with 95 %% intervals")
    stu.add_argument("--heights", default="4,8,12,16", help="carpet heights, mm, comma-separated (default: %(default)s)")
    stu.add_argument("--runs", type=int, default=20, help="runs per controller and height (default: %(default)s)")
    stu.add_argument("--compliances", default="5e-5,2.5e-4,7.5e-4",
                     help="C_env of the compliant rows, m/N, comma-separated; the PD is always a row (default: %(default)s)")
    stu.add_argument("--seed", type=int, default=0, help="seed of the draws (default: %(default)s)")
    stu.add_argument("--sensors", choices=("realistic", "ideal"), default="realistic",
                     help="the realistic preset with each run's noise seed, or ideal (default: %(default)s)")
    stu.add_argument("--design", choices=("default", "robot", "cart_model"), default="default",
                     help="the default PaperControllerConfig(), its robot_design() or its cart_model_design() "
                          "(default: %(default)s)")
    stu.add_argument("--scenario", help="a TOML scenario file or a shipped scenario's name, each run's start: its robot, "
                     "gains and contact (e.g. what twowheel tune wrote); its own compliance becomes a row")
    stu.add_argument("--lqr", action="store_true",
                     help="add a row for the LQR baseline (twowheel.lqr_design on the same scenario; needs scipy)")
    stu.add_argument("--workers", type=int, help="threads (default: the machine's cores)")
    stu.add_argument("--out", default="twowheel-study", help="folder for study.png, study.json, study_runs.csv (default: %(default)s)")
    stu.set_defaults(handler=_study)
    tun = commands.add_parser("tune", help="tune the gains of a TOML scenario for carpets (needs twowheel[tune])")
    tun.add_argument("scenario", help="the TOML scenario file (or a shipped scenario's name) whose gains to tune")
    tun.add_argument("--height", type=float, default=12.0, help="carpet height, mm (default: %(default)s)")
    tun.add_argument("--runs", type=int, default=8, help="study runs per trial (default: %(default)s)")
    tun.add_argument("--trials", type=int, default=40, help="the budget of trials (default: %(default)s)")
    tun.add_argument("--params", help="comma-separated gain names (default: all of twowheel.tuning.SEARCH_SPACE)")
    tun.add_argument("--tracking-bound", type=float, default=0.3, help="level-floor tracking error bound, m (default: %(default)s)")
    tun.add_argument("--seed", type=int, default=0, help="seed of the sampler and the draws (default: %(default)s)")
    tun.add_argument("--storage", help="optuna storage to keep and resume the trials, e.g. sqlite:///tune.db")
    tun.add_argument("--study-name", default="twowheel-tune", help="the study's name in the storage (default: %(default)s)")
    tun.add_argument("--workers", type=int, help="threads (default: the machine's cores)")
    tun.add_argument("--out", default="tuned.toml", help="the scenario file to write with the best gains (default: %(default)s)")
    tun.add_argument("--compare-runs", type=int, help="runs per row of the held-out comparison (default: --runs)")
    tun.add_argument("--figure", help="also draw the search and the held-out comparison into this image (e.g. tune.png)")
    tun.set_defaults(handler=_tune)
    anim = commands.add_parser("animate", help="a GIF of a run: the robot over the floor, the floor's force")
    anim.add_argument("scenario", nargs="?", help="a TOML scenario file or a shipped scenario's name (default: the "
                      "compliant wheel over two carpets)")
    anim.add_argument("--out", help="the GIF to write (default: <scenario>.gif)")
    anim.add_argument("--fps", type=float, default=20.0, help="frames per second (default: %(default)s)")
    anim.add_argument("--speed", type=float, default=1.0, help="simulated seconds per second shown (default: %(default)s)")
    anim.add_argument("--duration", type=float, help="simulate this long instead, s")
    anim.set_defaults(handler=_animate)
    exp = commands.add_parser("export", help="the robot as MJCF (MuJoCo, with its floor) or URDF (docs/export.md)")
    exp.add_argument("--format", choices=("mjcf", "urdf"), required=True, help="MJCF or URDF")
    exp.add_argument("--out", required=True, help="the file to write")
    exp.add_argument("--scenario", help="take the plant's robot (and, for MJCF, the floor) from this "
                     "TOML scenario file or shipped scenario (default: Table 6, RobotParams(), on a level floor)")
    exp.set_defaults(handler=_export)
    fit = commands.add_parser("fit-friction", help="fit Coulomb + viscous friction to constant-velocity data")
    fit.add_argument("data", help="CSV (velocity, torque[, time]) or NPZ with the same names")
    fit.add_argument("--json", action="store_true", help="print the fit as JSON")
    fit.add_argument("--plot", metavar="FIG", help="write a figure of data and fit, in the format of "
                     "its suffix (png, pdf, svg, ...; png without one)")
    fit.add_argument("--loss", choices=("huber", "linear"), default="huber", help="default: %(default)s")
    fit.add_argument("--directions", choices=("both", "positive", "negative"), default="both")
    fit.add_argument("--stribeck", action="store_true", help="also fit a Stribeck term")
    fit.set_defaults(handler=_fit_friction)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except (ValueError, ImportError) as error:  # ImportError: an optional extra is missing
        print(f"twowheel {args.command}: error: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"twowheel {args.command}: error: {_os_error_message(error)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # Ctrl-C stops a run within milliseconds (simulate checks for it every 256 plant steps);
        # files are written whole or not at all, so there is nothing to clean up.
        print(f"twowheel {args.command}: interrupted", file=sys.stderr)
        return 130  # 128 + SIGINT, the shell's convention


if __name__ == "__main__":
    sys.exit(main())
