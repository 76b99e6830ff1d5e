"""The motion loop's acceleration clip on the paper scenario: which clips keep the robot up.

Measures, on ``twowheel.paper_scenario()`` (10 s, (53) read as printed, ``obstacle_reference =
"acceleration"``) with ``PaperControllerConfig.robot_design_without_integral()`` and its motion gains' clip
``max_acceleration`` set to 1.0, 0.7, 0.5 and 0.3 m/s²: the outcome (and the fall time, s), the
peak passive angle θ0 (rad), and the spells from the contact on (4.5 s) in which the wheel motor
stays at its torque limit (s; N·m) for 10 ms or longer. The leans each clip asks for are
``lean_at_constant_acceleration.py --acceleration``'s.

Quoted by docs/controller.md's "Choices" table (the row "its motion gains": the clip) and
docs/reproduce.md ("Why the default controller fell here before its clip was retuned"). About
1 s.

    python tools/measure/motion_clip.py [--clips 1.0 0.7 0.5 0.3]
"""

from __future__ import annotations

import argparse

import numpy as np
from designs import paper_scenario

import twowheel as tw
from twowheel.reproduce import CONTACT_START

CLIPS = (1.0, 0.7, 0.5, 0.3)  # m/s²
MIN_SPELL = 0.01  # s: a spell at the torque limit shorter than this is not listed


def clip_run(clip: float, design: str = "robot_design_without_integral") -> tuple[tw.Scenario, tw.SimulationResult]:
    """The paper scenario with ``design``'s motion clip set to ``clip`` (m/s²)."""
    scenario = paper_scenario(design)
    config = scenario.controller
    config.obstacle_reference = "acceleration"
    config.motion_gains = config.motion_gains.replace(max_acceleration=clip)
    return scenario, tw.simulate(scenario)


def limit_spells(result: tw.SimulationResult, limit: float) -> list[tuple[float, float]]:
    """The spells from the contact on (4.5 s) in which the wheel motor's torque stays at its limit
    ``limit`` (N·m) for :data:`MIN_SPELL` or longer: (first, last) instants, s."""
    t = result.time
    at_limit = (t >= CONTACT_START) & (np.abs(result.wheel_torque) >= limit * (1 - 1e-9))
    edges = np.flatnonzero(np.diff(np.concatenate(([0], at_limit.astype(int), [0]))))
    spells = [(float(t[a]), float(t[b - 1])) for a, b in zip(edges[::2], edges[1::2])]
    return [(a, b) for a, b in spells if b - a >= MIN_SPELL]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md (\"its motion gains\") and docs/reproduce.md quote "
                                            "these numbers.")
    parser.add_argument("--clips", type=float, nargs="+", default=CLIPS, metavar="A",
                        help="the clips to run, m/s² (default: %(default)s)")
    args = parser.parse_args(argv)
    for clip in args.clips:
        scenario, r = clip_run(clip)
        wheel = scenario.plant.actuators[0]
        limit = wheel.torque_constant * wheel.current_limit  # N·m
        spells = limit_spells(r, limit)
        saturated = (f"at its {limit:.0f} N·m limit over " + ", ".join(f"{a:.3f}-{b:.3f}" for a, b in spells) + " s"
                     if spells else f"never at its {limit:.0f} N·m limit for {MIN_SPELL * 1e3:.0f} ms after {CONTACT_START} s")
        ending = "completed" if r.outcome == "completed" else f"{r.outcome} at {r.time[-1]:.2f} s"
        print(f"clip {clip} m/s²: {ending}; peak theta0 {np.max(np.abs(r.body_angle)):.3f} rad; wheel {saturated}")


if __name__ == "__main__":
    main()
