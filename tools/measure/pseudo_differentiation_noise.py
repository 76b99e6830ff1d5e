"""Sensor noise through the controller's differentiation: the wheel torque's spread and falls.

Measures, on ``twowheel.paper_scenario(contact)`` (10 s; ``--contact``, (53) by default): the
wheel torque's standard deviation (N·m) without noise, with ``PaperControllerConfig.robot_design_without_integral()`` (pseudo-differentiation at
100 rad/s) and ``cart_model_design()`` (raw backward differences); then, for seeds 1-3, with
2e-4 rad on every angle and 2e-3 rad/s on every rate (``SensorNoise``) and with the
``realistic`` sensors (``twowheel.realistic_sensors``), robot_design_without_integral's standard deviation as a
ratio of its noise-free one, and whether (and when, s) cart_model_design falls under the same
noise. With ``--cutoff-sweep``: the same ratios for the cut-off g = 30, 100, 300 rad/s
(``differentiator_cutoff``) on the intermediate version the cut-off was chosen on
(robot_design_without_integral with ``tracking_error_bound`` = 0.05 m, ``hold_velocity_gain`` = 0.1 s⁻¹,
``max_acceleration`` = 1 m/s²).

Quoted by docs/controller.md, "Pseudo-differentiation", measured on the wall (``--contact
wall``, the paper scenario when the numbers were first written). About 1 s (``--cutoff-sweep``:
2 s).

    python tools/measure/pseudo_differentiation_noise.py --contact wall [--cutoff-sweep]
"""

from __future__ import annotations

import argparse
from collections.abc import Mapping

import numpy as np
from designs import paper_scenario

import twowheel as tw
from twowheel.simulation import PAPER_CONTACTS

SEEDS = (1, 2, 3)
CUTOFFS = (30.0, 100.0, 300.0)  # rad/s
# The version the cut-off was chosen on: robot_design_without_integral's motion gains with these (m, s⁻¹, m/s²).
INTERMEDIATE = {"tracking_error_bound": 0.05, "hold_velocity_gain": 0.1, "max_acceleration": 1.0}
Changes = Mapping[str, float]
NO_CHANGES: Changes = {}


def angle_and_rate_noise(seed: int) -> tw.SensorNoise:
    """2e-4 rad on every angle, 2e-3 rad/s on every rate."""
    return tw.SensorNoise(angle_std=np.full(5, 2e-4), rate_std=np.full(5, 2e-3), seed=seed)


def noisy_scenario(design: str, contact: str, sensors: str, seed: int, changes: Changes) -> tw.Scenario:
    """The paper scenario with the obstacle ``contact`` and ``design`` on ``sensors`` ("ideal",
    "noise": the angle and rate noise, "realistic"), with ``changes``: ``differentiator_cutoff``
    (rad/s) and motion gains' fields."""
    scenario = paper_scenario(design, contact)
    config = scenario.controller
    gains = dict(changes)
    if "differentiator_cutoff" in gains:
        config.differentiator_cutoff = gains.pop("differentiator_cutoff")
    if gains:
        config.motion_gains = config.motion_gains.replace(**gains)
    if sensors == "noise":
        scenario.options.noise = angle_and_rate_noise(seed)
    elif sensors == "realistic":
        scenario.options = tw.realistic_sensors(scenario.options, seed)
    return scenario


def torque_spread(design: str, contact: str, sensors: str = "ideal", seed: int = 0,
                  changes: Changes = NO_CHANGES) -> tuple[float, tw.SimulationResult]:
    """The wheel torque's standard deviation over the run (N·m) and the run."""
    result = tw.simulate(noisy_scenario(design, contact, sensors, seed, changes))
    return float(np.std(result.wheel_torque)), result


def ratios(design: str, contact: str, changes: Changes = NO_CHANGES) -> str:
    """The noisy runs' torque spreads as ratios of the noise-free one, seeds :data:`SEEDS`."""
    free, free_run = torque_spread(design, contact, changes=changes)
    parts = [f"noise-free std {free:.2f} N·m ({free_run.outcome})"]
    for sensors in ("noise", "realistic"):
        cells = []
        for seed in SEEDS:
            spread, run = torque_spread(design, contact, sensors, seed, changes)
            cells.append(f"{spread / free:.3f}" + ("" if run.outcome == "completed" else f" ({run.outcome})"))
        parts.append(f"{sensors} seeds {SEEDS}: {', '.join(cells)}")
    return "; ".join(parts)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/controller.md, \"Pseudo-differentiation\", quotes these numbers.")
    parser.add_argument("--cutoff-sweep", action="store_true",
                        help="the cut-offs 30, 100, 300 rad/s on the version the cut-off was chosen on")
    parser.add_argument("--contact", choices=PAPER_CONTACTS, default="reference",
                        help="the paper scenario's obstacle: (53) as printed, or the wall on the wheel, the paper "
                             "scenario before issue 14, on which docs/controller.md's numbers were measured "
                             "(default: %(default)s)")
    args = parser.parse_args(argv)
    if args.cutoff_sweep:
        for cutoff in CUTOFFS:
            print(f"g {cutoff:.0f} rad/s: " + ratios("robot_design_without_integral", args.contact, {**INTERMEDIATE, "differentiator_cutoff": cutoff}))
        return
    print("robot_design: " + ratios("robot_design_without_integral", args.contact))
    free, _ = torque_spread("cart_model_design", args.contact)
    falls = []
    for sensors in ("noise", "realistic"):
        for seed in SEEDS:
            _, run = torque_spread("cart_model_design", args.contact, sensors, seed)
            falls.append(f"{sensors} {seed}: " + (f"fell at {run.time[-1]:.2f} s" if run.fell else run.outcome))
    print(f"cart_model_design: noise-free std {free:.2f} N·m; " + "; ".join(falls))


if __name__ == "__main__":
    main()
