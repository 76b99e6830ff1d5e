"""What switching the default controller to the robot design moved: both designs side by side.

Measures, with ``PaperControllerConfig.cart_model_design()`` (the default before issue 15) and
``robot_design_without_integral()`` (the default since), what ``twowheel reproduce`` reports and a few runs
beside it, on ideal sensors: on ``twowheel.paper_scenario()`` ((53)) and
``paper_scenario("wall")``, run for 16 s, the contact force above 1 N over 4.5-5.0 s (%), its
peak (N), the RTOB's RMS error (% of the peak torque), the peak θ0 (rad), θ0 just before the
contact (rad), how far the wheel is pushed back (cm) and when θ0 is back within 1 mrad of its
cruise value (s after the contact), all from ``twowheel.reproduce.paper_summary`` and
``wall_recovery.py``'s functions; over two 1 cm carpets both wheel controllers' outcome, final x
(m), impacts and max |θ0| (rad) (``twowheel.reproduce.experiment_summary``); which of the heights
2-16 mm each controller passes; cruising at 0.1 m/s from 1 s against a 10 N drag from 3 s, the
mean speed over 8-10 s (m/s, distance over time); and how high the wheel has climbed a 5 % ramp from x = 0.1 m by 6 s
(mm).

Quoted by docs/controller.md, "What switching the defaults moved" (its table). About 15 s.

    python tools/measure/design_switch.py
"""

from __future__ import annotations

import argparse

import numpy as np
from designs import RAMP_DURATION, paper_scenario, ramp_climb, ramp_scenario
from wall_recovery import back_to_cruise, pushed_back

import twowheel as tw
from twowheel.experiment import CONTROLLERS, carpet_floor, crossing_outcome, crossing_scenario
from twowheel.reproduce import CARPET_HEIGHT, SWEEP_HEIGHTS, ExperimentRun, PaperRun, experiment_summary, paper_summary

DESIGNS = {"cart_model_design": "cart_model", "robot_design_without_integral": "robot_without_integral"}  # name: crossing_scenario's design
DRAG_FORCE, DRAG_START = -10.0, 3.0  # N (against the travel), s


def contact_readings(design: str) -> None:
    """§6A on (53) and on the wall, 16 s runs."""
    for contact in ("reference", "wall"):
        scenario = paper_scenario(design, contact, duration=16.0)
        run = PaperRun(scenario, tw.simulate(scenario))
        s = paper_summary(run)
        _, settled = back_to_cruise(run.result)
        print(f"  {contact:9s}: {s['outcome']}; {100 * s['contact_force_above_1N_fraction_of_window']:.1f} % above 1 N, "
              f"peak {s['peak_contact_force_N']:.1f} N; RTOB RMS {100 * s['rtob_tracking_rms_fraction_of_peak']:.2f} %; "
              f"peak theta0 {s['peak_passive_angle_rad']:.3f} rad; theta0 before the contact "
              f"{s['passive_angle_before_contact_rad']:.2e} rad; pushed back {100 * pushed_back(run.result):.1f} cm; "
              f"back to the cruise theta0 {settled:.2f} s after the contact")


def crossing(controller: str, design: str, height: float) -> ExperimentRun:
    """One wheel controller over two carpets of ``height`` m with ``design`` (ideal sensors)."""
    scenario = crossing_scenario(controller, carpet_floor(height), design=DESIGNS[design])
    result = tw.simulate(scenario)
    return ExperimentRun(controller, scenario, result, crossing_outcome(result, scenario.floor))


def carpet_readings(design: str) -> None:
    """§6B: the 1 cm carpets, then the heights each wheel controller passes."""
    runs = {controller: crossing(controller, design, CARPET_HEIGHT) for controller in CONTROLLERS}
    for controller, s in experiment_summary(runs).items():
        print(f"  1 cm carpets, {controller:9s}: {s['description']}; final x {s['final_x_m']:.3f} m, "
              f"{s['impacts']} impacts, max |theta0| {s['max_incline_angle_rad']:.3f} rad")
    for controller in CONTROLLERS:
        passed = [f"{1000 * h:.0f}" for h in SWEEP_HEIGHTS if crossing(controller, design, float(h)).outcome.passed]
        print(f"  sweep 2-16 mm, {controller:9s}: passes {', '.join(passed) or 'none'} (mm)", flush=True)


def drag_speed(design: str) -> float:
    """The mean speed over 8-10 s, cruising at 0.1 m/s from 1 s against the drag, m/s."""
    scenario = paper_scenario(design)
    scenario.environment = tw.ConstantWheelForce(DRAG_FORCE, DRAG_START)
    motion = scenario.controller.motion
    motion.start_time = 1.0
    scenario.controller.motion = motion
    r = tw.simulate(scenario)
    late = np.searchsorted(r.time, 8.0)
    return float((r.wheel_centre[-1, 0] - r.wheel_centre[late, 0]) / (r.time[-1] - r.time[late]))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md, \"What switching the defaults moved\", quotes "
                                            "these numbers.")
    parser.parse_args(argv)
    for design in DESIGNS:
        print(f"{design}:")
        contact_readings(design)
        carpet_readings(design)
        print(f"  10 N drag from {DRAG_START:.0f} s: {drag_speed(design):.4f} m/s over 8-10 s; "
              f"5 % ramp: climbed {1000 * ramp_climb(ramp_scenario(design)):.1f} mm by {RAMP_DURATION:.0f} s", flush=True)


if __name__ == "__main__":
    main()
