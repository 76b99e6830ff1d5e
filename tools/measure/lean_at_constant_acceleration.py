"""The lean that realizes a constant travel acceleration: the formula against the simulation.

Measures, with ``PaperControllerConfig.robot_design_without_integral()`` on a free floor (the paper's robot and
arm posture, the travel profile accelerating at 0.2 m/s² from 1 s to 0.8 m/s): the lean of the
passive row of (4), θ0 = asin(M10·a / (R·g·Σm·l0)) (rad), against the simulated steady θ0 over
3-4.8 s; the controller's lean command against that formula less the balance law's lag
a/(R·K_pd) (rad); the cart model's lean atan(a·z/(g·l0)) (rad); and M10/R in units of Σm·l0. With
``--acceleration`` the formulas alone at other accelerations (m/s²).

Quoted by docs/controller.md, "Lean" (and the clip's "1 m/s² asks for a 0.39 rad lean" in its
"Choices" table: ``--acceleration 1``). About 1 s.

    python tools/measure/lean_at_constant_acceleration.py [--acceleration 1 0.3]
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from designs import design_config

import twowheel as tw

MEASURED_ACCELERATION = 0.2  # m/s², the profile's acceleration of the simulated run


def lean_formulas(acceleration: float, design: str = "robot_design_without_integral") -> dict[str, float]:
    """The leans for ``acceleration`` (m/s²) at the paper scenario's arm posture, rad: ``true``
    (the passive row of (4) with the wheel's reaction), ``command`` (that less the balance
    law's lag a/(R·K_pd) with ``design``'s K_pd), ``cart`` (the cart model's atan(a·z/(g·l0)));
    and ``m10_per_carried_l0``, M10/R in units of Σm·l0 (1)."""
    scenario = tw.paper_scenario()
    robot = scenario.plant.robot
    model = tw.RobotModel(robot)
    q = scenario.options.initial_q.copy()
    q[1] = 0.0
    m10_over_r = model.mass_matrix(q)[1, 0] / robot.wheel_radius
    carried_l0 = (robot.body_mass + sum(robot.link_masses)) * robot.body_length
    true = math.asin(m10_over_r * acceleration / (robot.gravity * carried_l0))
    kpd = design_config(design, robot).balance.kpd
    cog_height = model.cog(q)[1]
    return {
        "true": true,
        "command": true - acceleration / (robot.wheel_radius * kpd),
        "cart": math.atan2(acceleration * cog_height, robot.gravity * robot.body_length),
        "m10_per_carried_l0": m10_over_r / carried_l0,
    }


def simulated_lean(design: str = "robot_design_without_integral") -> tuple[float, float]:
    """The steady θ0 and its command (rad), means over 3-4.8 s of a run accelerating at
    :data:`MEASURED_ACCELERATION` from 1 s on a free floor."""
    scenario = tw.paper_scenario()
    scenario.environment = tw.FreeFloor()
    config = design_config(design, scenario.plant.robot)
    motion = config.motion
    motion.start_time, motion.acceleration, motion.speed = 1.0, MEASURED_ACCELERATION, 0.8
    config.motion = motion
    scenario.controller = config
    scenario.options.duration = 4.5
    result = tw.simulate(scenario)
    steady = (result.time > 3.0) & (result.time < 4.8)
    return float(np.mean(result.body_angle[steady])), float(np.mean(result.body_angle_command[steady]))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md, \"Lean\", quotes these numbers.")
    parser.add_argument("--acceleration", type=float, nargs="+", metavar="A",
                        help="only the formulas at these accelerations, m/s² (no simulation)")
    args = parser.parse_args(argv)
    for a in args.acceleration or []:
        f = lean_formulas(a)
        print(f"a {a} m/s²: lean {f['true']:.4f} rad, command (less a/(R K_pd)) {f['command']:.4f} rad, "
              f"cart model's lean {f['cart']:.4f} rad")
    if args.acceleration:
        return
    f = lean_formulas(MEASURED_ACCELERATION)
    theta0, command = simulated_lean()
    print(f"robot_design_without_integral at a = {MEASURED_ACCELERATION} m/s²: formula {f['true']:.4f} rad, simulated steady "
          f"theta0 {theta0:.4f} rad ({100 * abs(theta0 / f['true'] - 1):.1f} % off)")
    print(f"  command {command:.4f} rad against the formula less a/(R K_pd) {f['command']:.4f} rad")
    print(f"  cart model's lean {f['cart']:.4f} rad (the true lean is {f['true'] / f['cart']:.1f} times it); "
          f"M10/R = {f['m10_per_carried_l0']:.2f} Σm·l0")


if __name__ == "__main__":
    main()
