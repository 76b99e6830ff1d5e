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
