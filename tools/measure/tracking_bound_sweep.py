"""The waiting reference's error bound b: climbing a ramp against racing over carpets.

Measures, with ``PaperControllerConfig.robot_design_without_integral()``'s motion gains at (k_x, k_v) = (1, 2),
k_hold = 0.03 s⁻¹, the clip the doc names (``--clip``, 1 m/s²) and ``tracking_error_bound`` b =
0.05, 0.2, 0.3, 0.5 m: on ``twowheel.paper_scenario()`` with a 5 % ramp (rising 5 cm over 1 m
from x = 0.1 m) instead of the obstacle, how high the wheel has climbed by 6 s (mm); and with the
conventional PD over two carpets of 10, 14 and 20 mm (``twowheel.experiment.crossing_scenario``,
ideal sensors) the outcome, the final x (m) and the largest forward axle speed after the start
(m/s).

Quoted by docs/controller.md's "Choices" table (the row "its motion gains": b). About 5 s.

    python tools/measure/tracking_bound_sweep.py [--clip 1.0] [--bounds 0.05 0.3]
"""

from __future__ import annotations

import argparse

import numpy as np
from designs import RAMP_DURATION, ramp_climb, ramp_scenario

import twowheel as tw
from twowheel.experiment import carpet_floor, crossing_scenario

BOUNDS = (0.05, 0.2, 0.3, 0.5)  # m
CARPETS = (0.01, 0.014, 0.02)  # m


def set_motion_gains(scenario: tw.Scenario, bound: float, clip: float) -> tw.Scenario:
    """``scenario`` with its controller's motion gains at (1, 2), k_hold 0.03, the error bound
    ``bound`` (m) and the clip ``clip`` (m/s²)."""
    config = scenario.controller
    config.motion_gains = config.motion_gains.replace(position_gain=1.0, velocity_gain=2.0, hold_velocity_gain=0.03,
                                                      tracking_error_bound=bound, max_acceleration=clip)
    return scenario


def ramp_climb_with(bound: float, clip: float) -> float:
    """How high the wheel centre has risen by the end of the 5 % ramp's run, m."""
    return ramp_climb(set_motion_gains(ramp_scenario("robot_design_without_integral"), bound, clip))


def carpet_crossing(bound: float, clip: float, height: float) -> str:
    """The conventional PD over two carpets of ``height`` m: outcome, final x (m), the largest
    forward axle speed after the start (m/s)."""
    scenario = set_motion_gains(crossing_scenario("pd", carpet_floor(height), design="robot_without_integral"), bound, clip)
    r = tw.simulate(scenario)
    moving = r.time >= scenario.controller.motion.start_time
    speed = np.gradient(r.wheel_centre[:, 0], r.time)[moving]
    return f"{1000 * height:.0f} mm: {r.outcome}, x {r.wheel_centre[-1, 0]:.2f} m, forward speed <= {speed.max():.3f} m/s"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md (\"its motion gains\") quotes these numbers.")
    parser.add_argument("--clip", type=float, default=1.0, help="the motion clip, m/s² (default: %(default)s)")
    parser.add_argument("--bounds", type=float, nargs="+", default=BOUNDS, metavar="B",
                        help="the error bounds b, m (default: %(default)s)")
    args = parser.parse_args(argv)
    for bound in args.bounds:
        cells = [f"ramp climbed {1000 * ramp_climb_with(bound, args.clip):.1f} mm in {RAMP_DURATION:.0f} s"]
        cells += [carpet_crossing(bound, args.clip, height) for height in CARPETS]
        print(f"b {bound} m: " + " | ".join(cells), flush=True)


if __name__ == "__main__":
    main()
