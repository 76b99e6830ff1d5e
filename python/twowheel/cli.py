"""The ``twowheel`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .simulation import paper_scenario


def _demo(args: argparse.Namespace) -> int:
    from .demo import free_fall, plot_free_fall

    out = Path(args.out)
    _run_and_report(paper_scenario(), out, "demo_paper_scenario")
    result = free_fall(tilt=args.tilt, duration=args.duration)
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
        "peak_wheel_force_N": float(abs(result.wheel_force).max()),
        "peak_wheel_torque_Nm": float(abs(result.wheel_torque).max()),
        "travel_m": float(result.wheel_position[-1] - result.wheel_position[0]),
    }
    print(f"Scenario {scenario.name!r}: {summary['duration_s']:.2f} s simulated, "
          + (f"the robot FELL at {result.fall_time:.3f} s." if result.fell else
             f"the wheel LEFT THE FLOOR at {result.left_floor_time:.3f} s." if result.left_floor else
             "the robot stayed up."))
    print(f"  peak |θ0| {summary['peak_body_angle_rad']:.4f} rad; "
          f"peak contact force {summary['peak_wheel_force_N']:.1f} N; travel {summary['travel_m']:.3f} m")
    axes = result.plot()
    with atomic_path(out / f"{stem}.png") as tmp:
        axes[0].figure.savefig(tmp, format="png", dpi=120)
    plt.close(axes[0].figure)
    with atomic_path(out / f"{stem}.json") as tmp:
        tmp.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    print(f"  Figure: {out / (stem + '.png')}; summary: {out / (stem + '.json')}")


def _simulate(args: argparse.Namespace) -> int:
    from .scenario_file import load_scenario

    scenario = load_scenario(args.scenario)
    _run_and_report(scenario, Path(args.out), Path(args.scenario).stem)
    return 0


def _animate(args: argparse.Namespace) -> int:
    from .animation import animate
    from .experiment import crossing_scenario
    from .scenario_file import load_scenario
    from .simulation import simulate

    if args.scenario:
        scenario = load_scenario(args.scenario)
        stem = Path(args.scenario).stem
    else:
        scenario = crossing_scenario("compliant")
        stem = "carpet_crossing"
    if args.duration is not None:
        scenario.options.duration = args.duration
    result = simulate(scenario, progress=True)
    path = Path(args.out) if args.out else Path(f"{stem}.gif")
    animate(result, scenario, path, fps=args.fps, speed=args.speed, progress=True)
    print(f"Scenario {scenario.name!r}: {result.outcome} after {result.time[-1]:.2f} s; animation: {path}")
    return 0


def _reproduce(args: argparse.Namespace) -> int:
    from .reproduce import reproduce

    summary = reproduce(args.out, format=args.format, experiment=not args.no_experiment,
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
    return 0


def _fit_friction(args: argparse.Namespace) -> int:
    import json

    from .friction import fit_friction, load_friction_data

    data = load_friction_data(args.data)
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
    if args.plot:
        _plot_friction(data, fit, args.plot)
        if not args.json:
            print(f"Figure: {args.plot}")
    return 0


def _plot_friction(data, fit, path) -> None:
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
        fig.savefig(tmp, format=str(path).rsplit(".", 1)[-1] if "." in str(path) else "png", dpi=120)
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
    sim = commands.add_parser("simulate", help="run a TOML scenario (see scenarios/)")
    sim.add_argument("scenario", help="a TOML scenario file")
    sim.add_argument("--out", default="twowheel-out", help="folder for the figure and summary (default: %(default)s)")
    sim.set_defaults(handler=_simulate)
    rep = commands.add_parser("reproduce", help="the paper's figures, the carpet experiment and the step-height sweep")
    rep.add_argument("--out", default="twowheel-reproduce", help="folder for figures and summary.json (default: %(default)s)")
    rep.add_argument("--format", choices=("png", "pdf"), default="png", help="figure format (default: %(default)s)")
    rep.add_argument("--no-experiment", action="store_true", help="only the paper's simulation (Fig. 12-16)")
    rep.set_defaults(handler=_reproduce)
    anim = commands.add_parser("animate", help="a GIF of a run: the robot over the floor, the floor's force")
    anim.add_argument("scenario", nargs="?", help="a TOML scenario file (default: the compliant wheel over two carpets)")
    anim.add_argument("--out", help="the GIF to write (default: <scenario>.gif)")
    anim.add_argument("--fps", type=float, default=20.0, help="frames per second (default: %(default)s)")
    anim.add_argument("--speed", type=float, default=1.0, help="simulated seconds per second shown (default: %(default)s)")
    anim.add_argument("--duration", type=float, help="simulate this long instead, s")
    anim.set_defaults(handler=_animate)
    fit = commands.add_parser("fit-friction", help="fit Coulomb + viscous friction to constant-velocity data")
    fit.add_argument("data", help="CSV (velocity, torque[, time]) or NPZ with the same names")
    fit.add_argument("--json", action="store_true", help="print the fit as JSON")
    fit.add_argument("--plot", metavar="FIG", help="write a figure of data and fit (png, pdf, svg)")
    fit.add_argument("--loss", choices=("huber", "linear"), default="huber", help="default: %(default)s")
    fit.add_argument("--directions", choices=("both", "positive", "negative"), default="both")
    fit.add_argument("--stribeck", action="store_true", help="also fit a Stribeck term")
    fit.set_defaults(handler=_fit_friction)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.handler(args)
    except ValueError as error:
        print(f"twowheel {args.command}: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
