"""How fast the waiting reference lets the robot go over carpets, and how far it lags.

Measures, with ``PaperControllerConfig.robot_design_without_integral()`` on the ``realistic`` sensors
(``twowheel.experiment.crossing_scenario(..., sensors="realistic", design="robot_without_integral")``, a 0.1 m/s
command from 1 s), for both wheel controllers over two carpets of 14 and 20 mm: the outcome, the
largest forward and backward axle speeds after the start (m/s; the backward one is an edge
throwing the wheel back), the largest lag of the wheel behind the profile's reference (m) and
the final x (m).

Quoted by docs/controller.md, "Motion". About 3 s.

    python tools/measure/carpet_speed_and_lag.py [--heights 0.014 0.02]
"""

from __future__ import annotations

import argparse

import numpy as np

import twowheel as tw
from twowheel.experiment import CONTROLLERS, carpet_floor, crossing_scenario

HEIGHTS = (0.014, 0.02)  # m


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md, \"Motion\", quotes these numbers.")
    parser.add_argument("--heights", type=float, nargs="+", default=HEIGHTS, metavar="H",
                        help="the carpets' heights, m (default: %(default)s)")
    args = parser.parse_args(argv)
    for height in args.heights:
        for controller in CONTROLLERS:
            scenario = crossing_scenario(controller, carpet_floor(height), sensors="realistic", design="robot_without_integral")
            r = tw.simulate(scenario)
            x = r.wheel_centre[:, 0]
            moving = r.time >= scenario.controller.motion.start_time
            speed = np.gradient(x, r.time)[moving]
            lag = np.nanmax(r.reference_position - x)
            print(f"{1000 * height:.0f} mm {controller:9s}: {r.outcome}; forward speed <= {speed.max():.3f} m/s, "
                  f"thrown back at up to {-speed.min():.3f} m/s; lag <= {lag:.3f} m; final x {x[-1]:.3f} m")


if __name__ == "__main__":
    main()
