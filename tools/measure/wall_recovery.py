"""The contact and the recovery after it, on the wall and on (53), for two controller designs.

Measures, on ``twowheel.paper_scenario(contact)`` run for 16 s with ``contact`` "wall" (the
obstacle on the wheel's actual position) and "reference" ((53) as printed), each with
``PaperControllerConfig.robot_design_without_integral()`` and ``cart_model_design()``: the peak contact force (N);
the RTOB's RMS error over 4.5-5.5 s against the true torque through its own lag (% of the peak
torque); the peak passive angle θ0 (rad); θ0 just before the contact (rad); the cruise θ0 (its
mean over 15-16 s, rad) and from when on θ0 stays within 1 mrad of it (s after the contact's
end, 5.0 s); from when on it stays within 1 mrad of its value before the contact
(``paper_summary``'s ``recovery_time_s``, s after 5.0 s; None: not by 16 s); and how far the
wheel is pushed back (its position at 4.5 s less its least over 4.5-6 s, cm).

Quoted by docs/controller.md, "The paper's scenario" and "What switching the defaults moved"
(the rows of §6A), and docs/reproduce.md's table of the paper's simulation (the recovery to the
cruise value, the push back). About 1 s.

    python tools/measure/wall_recovery.py
"""

from __future__ import annotations

import argparse

import numpy as np
from designs import paper_scenario

import twowheel as tw
from twowheel.reproduce import CONTACT_END, CONTACT_START, PaperRun, paper_summary

DURATION = 16.0  # s: the cruise value is θ0's mean over its last second
CRUISE_FROM = 15.0  # s
TOLERANCE = 1e-3  # rad, as paper_summary's recovery
CONTACTS = ("wall", "reference")
DESIGNS = ("robot_design_without_integral", "cart_model_design")


def back_to_cruise(result: tw.SimulationResult) -> tuple[float, float]:
    """θ0's cruise value (rad, the mean from :data:`CRUISE_FROM` on) and the time after the
    contact's end from which θ0 stays within :data:`TOLERANCE` of it (s; 0 if it never left)."""
    t, theta0 = result.time, result.body_angle
    cruise = float(np.mean(theta0[t >= CRUISE_FROM]))
    away = t[(t >= CONTACT_END) & (np.abs(theta0 - cruise) >= TOLERANCE)]
    return cruise, (float(away[-1]) - CONTACT_END if away.size else 0.0)


def pushed_back(result: tw.SimulationResult) -> float:
    """How far the wheel is pushed back by the contact: its x at 4.5 s less its least x over
    4.5-6 s, m."""
    t, x = result.time, result.wheel_centre[:, 0]
    after = (t >= CONTACT_START) & (t < 6.0)
    return float(x[np.searchsorted(t, CONTACT_START)] - np.min(x[after]))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md and docs/reproduce.md quote these numbers.")
    parser.parse_args(argv)
    for contact in CONTACTS:
        for design in DESIGNS:
            scenario = paper_scenario(design, contact, duration=DURATION)
            run = PaperRun(scenario, tw.simulate(scenario))
            s = paper_summary(run)
            cruise, settled = back_to_cruise(run.result)
            recovery = s["recovery_time_s"]
            to_before = "not by 16 s" if recovery is None else f"{recovery:.2f} s after the contact"
            print(f"{contact:9s} {design:17s}: {s['outcome']}; peak force {s['peak_contact_force_N']:.1f} N; "
                  f"RTOB RMS {100 * s['rtob_tracking_rms_fraction_of_peak']:.2f} % of the peak; "
                  f"peak theta0 {s['peak_passive_angle_rad']:.3f} rad; pushed back {100 * pushed_back(run.result):.1f} cm")
            print(f"    theta0 before the contact {s['passive_angle_before_contact_rad']:.2e} rad, back within "
                  f"1 mrad of it {to_before}; cruise theta0 {cruise:.2e} rad, within 1 mrad of it from "
                  f"{settled:.2f} s after the contact ({CONTACT_END + settled:.2f} s) on")


if __name__ == "__main__":
    main()
