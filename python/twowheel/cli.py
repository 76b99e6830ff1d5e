"""The ``twowheel`` command line."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _demo(args: argparse.Namespace) -> int:
    from .demo import free_fall, plot_free_fall

    result = free_fall(tilt=args.tilt, duration=args.duration)
    print(f"Unactuated robot (paper Table 6) released at rest with the body tilted {args.tilt} rad:")
    print(f"{'t (s)':>7} {'θ0 (rad)':>10} {'axle x (m)':>11} {'energy (J)':>11}")
    stride = max(1, len(result.time) // 10)
    for k in list(range(0, len(result.time), stride)) + [len(result.time) - 1]:
        print(
            f"{result.time[k]:7.3f} {result.q[k, 1]:10.4f} {result.axle_x[k]:11.4f} {result.total_energy[k]:11.6f}"
        )
    if result.fall_time is None:
        print(f"The body did not reach the horizontal within {args.duration} s.")
    else:
        print(f"The body reached the horizontal at t = {result.fall_time:.3f} s: with no control it falls.")
    print(f"Largest energy error (RK4, dt = 1 ms), relative to the peak kinetic energy: {result.max_energy_error:.2e}")
    figure = plot_free_fall(result, Path(args.out) / "demo_free_fall.png")
    print(f"Figure: {figure}")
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
    demo = commands.add_parser("demo", help="the unactuated robot falling from a tilt (dynamics demo)")
    demo.add_argument("--out", default="twowheel-demo", help="folder for the figure (default: %(default)s)")
    demo.add_argument("--tilt", type=float, default=0.05, help="initial body angle, rad (default: %(default)s)")
    demo.add_argument("--duration", type=float, default=3.0, help="longest run, s (default: %(default)s)")
    demo.set_defaults(handler=_demo)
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
