"""The motion loop's drift damping k_hold while balancing in place: how still the body stays.

Measures, on ``twowheel.paper_scenario()`` with the obstacle and the travel taken away (a free
floor, the motion never started: the robot balances from the 0.05 rad start for 10 s), with
``PaperControllerConfig.robot_design_without_integral()``'s motion gains at ``hold_velocity_gain`` k_hold = 0.1,
0.05, 0.03 s⁻¹ and the clip the doc names (``--clip``, 1 m/s²): the largest |θ0| over 3-10 s
(rad), and the same with Table 7's printed balance gains (``BalanceGains.paper_printed()``),
which fall (the fall time, s).

Quoted by docs/controller.md's "Choices" table (the row "its motion gains": k_hold). About 1 s.

    python tools/measure/hold_gain_sweep.py [--clip 1.0]
"""

from __future__ import annotations

import argparse

import numpy as np
from designs import paper_scenario

import twowheel as tw

HOLD_GAINS = (0.1, 0.05, 0.03)  # s⁻¹


def balancing_in_place(hold_gain: float, clip: float, printed_balance: bool = False) -> tw.SimulationResult:
    """robot_design_without_integral balancing in place for 10 s with k_hold = ``hold_gain`` (s⁻¹) and the clip
    ``clip`` (m/s²); with ``printed_balance``, Table 7's printed balance gains."""
    scenario = paper_scenario("robot_design_without_integral")
    scenario.environment = tw.FreeFloor()
    config = scenario.controller
    motion = config.motion
    motion.start_time = float("inf")
    config.motion = motion
    config.motion_gains = config.motion_gains.replace(hold_velocity_gain=hold_gain, max_acceleration=clip)
    if printed_balance:
        config.balance = tw.BalanceGains.paper_printed()
    return tw.simulate(scenario)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md (\"its motion gains\") quotes these numbers.")
    parser.add_argument("--clip", type=float, default=1.0, help="the motion clip, m/s² (default: %(default)s)")
    args = parser.parse_args(argv)
    for hold_gain in HOLD_GAINS:
        for printed in (False, True):
            r = balancing_in_place(hold_gain, args.clip, printed)
            balance = "printed balance gains" if printed else "robot_design_without_integral's balance"
            ending = "completed" if r.outcome == "completed" else f"{r.outcome} at {r.time[-1]:.2f} s"
            print(f"k_hold {hold_gain} 1/s, {balance}: {ending}; "
                  f"max |theta0| over 3-10 s {np.max(np.abs(r.body_angle[r.time >= 3.0])):.2e} rad")


if __name__ == "__main__":
    main()
