"""The paper scenario under the three readings of (53)'s x^ref, for two controller designs.

Measures, for each ``PaperControllerConfig.obstacle_reference`` ("acceleration", "motion",
"compliance") with ``PaperControllerConfig.robot_design_without_integral()`` and ``cart_model_design()`` on
``twowheel.paper_scenario()`` (10 s): the outcome and the end time (s), the fraction of the
injection window 4.5-5.0 s with the contact force above 1 N (%), the first and last instants of
contact (s), the peak force (N) and the peak passive angle θ0 (rad); for the motion reading the
trace of the force, the reference clock σ and θ0 over the window; x^ref's lead over the wheel at
4.5 s (m, m/s); and the static limit of a horizontal push on the axle at the fall angle (N).

Quoted by docs/reproduce.md, "Which x^ref" (its table and the paragraphs after it). About 1 s.

    python tools/measure/paper_scenario_readings.py
"""

from __future__ import annotations

import argparse
import math

import numpy as np
from designs import paper_scenario

import twowheel as tw
from twowheel.reproduce import CONTACT_START, PaperRun, paper_summary

READINGS = ("acceleration", "motion", "compliance")
DESIGNS = ("robot_design_without_integral", "cart_model_design")


def reading_run(design: str, reading: str) -> PaperRun:
    """The paper scenario with ``design`` and x^ref read as ``reading``."""
    scenario = paper_scenario(design)
    scenario.controller.obstacle_reference = reading
    return PaperRun(scenario, tw.simulate(scenario))


def describe(run: PaperRun) -> str:
    """One table cell of docs/reproduce.md's "Which x^ref" from ``paper_summary``'s numbers."""
    s = paper_summary(run)
    ending = "completes" if s["outcome"] == "completed" else f"{s['outcome']} at {s['duration_s']:.2f} s"
    first, last = s["contact_force_first_s"], s["contact_force_last_s"]
    contact = f"{first:.3f}-{last:.3f} s" if first is not None else "no contact"
    return (f"{ending}; {100 * s['contact_force_above_1N_fraction_of_window']:.1f} % above 1 N, {contact}, "
            f"peak {s['peak_contact_force_N']:.1f} N, peak theta0 {s['peak_passive_angle_rad']:.3f} rad")


def motion_trace(run: PaperRun) -> None:
    """Force (N), wheel x and x_ref (m), the reference clock σ, θ0 (rad) and the wheel torque
    (N·m) every 0.1 s over the window."""
    r = run.result
    for instant in (4.5, 4.6, 4.7, 4.8, 4.9, 5.0):
        k = int(np.searchsorted(r.time, instant))
        if k < r.time.size:
            print(f"    t {r.time[k]:.2f} s: F {r.wheel_force[k]:.1f} N, x {r.wheel_centre[k, 0]:.3f} m, "
                  f"x_ref {r.reference_position[k]:.3f} m, sigma {r.reference_clock_rate[k]:.2f}, "
                  f"theta0 {r.body_angle[k]:.3f} rad, wheel torque {r.motor_torque_wheel[k]:.1f} N·m")


def reference_lead(run: PaperRun) -> str:
    """(53)'s x^ref against the wheel at the contact's start: its velocity (m/s) against the
    wheel's, and how far ahead it is (m)."""
    r = run.result
    k = int(np.searchsorted(r.time, CONTACT_START))
    x_ref, v_ref = r.wheel_reference_position[k], r.wheel_reference_velocity[k]
    wheel_v = float(np.gradient(r.wheel_centre[:, 0], r.time)[k])
    return (f"x^ref velocity {v_ref:.2f} m/s against the wheel's {wheel_v:.2f} m/s, "
            f"{x_ref - r.wheel_centre[k, 0]:.2f} m ahead")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/reproduce.md, \"Which x^ref\", quotes these numbers.")
    parser.parse_args(argv)
    robot = tw.RobotParams()
    carried = robot.body_mass + sum(robot.link_masses)
    fall_angle = tw.SimulationOptions().fall_angle
    limit = carried * robot.gravity * robot.body_length * math.sin(fall_angle) / robot.wheel_radius
    print(f"static limit of a push on the axle at the fall angle {fall_angle} rad, {carried:.1f} kg "
          f"carried at l0: {limit:.0f} N")
    for reading in READINGS:
        for design in DESIGNS:
            run = reading_run(design, reading)
            print(f"{reading:12s} {design:17s}: {describe(run)}")
            if reading == "motion" and design == "robot_design_without_integral":
                motion_trace(run)
            if reading == "acceleration":
                print(f"    {reference_lead(run)}")


if __name__ == "__main__":
    main()
