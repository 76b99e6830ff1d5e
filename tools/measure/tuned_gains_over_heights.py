"""The tuned gains judged over carpet heights, against the default's gains and against the tuned
gains with the compliance switched off.

Runs the carpet study (``twowheel.study``, realistic sensors) on draws the tuner never saw
(seed 1, 12 runs per cell) over 4-12 mm carpets for three rows: ``scenarios/carpet_steps.toml``
(the default's gains, the compliant wheel at the experiment's C), ``scenarios/
carpet_steps_tuned_8mm.toml`` (what ``twowheel tune`` wrote for 8 mm), and the same tuned gains
with the compliance off (the conventional PD). Prints passed/runs and the 95 % Wilson interval of
each cell, and with ``--figure`` draws the pass rates against the height.

Quoted by docs/reproduce.md, "Tuning the gains for the carpets" (the table over heights). About
1 min on 2 cores.

    python tools/measure/tuned_gains_over_heights.py [--figure tuned_heights.png]
"""

from __future__ import annotations

import argparse
from pathlib import Path

import twowheel as tw
from twowheel.crossing_study import WheelController, summarize_study

ROOT = Path(__file__).resolve().parents[2]
HEIGHTS = (0.004, 0.006, 0.008, 0.010, 0.012)  # m
RUNS = 12
SEED = 1  # the tuner's held-out draws (it tuned on seed 0)


def rows() -> list[tuple[str, tw.Scenario, WheelController]]:
    """(label, base scenario, wheel controller) of each row."""
    base = tw.load_scenario(ROOT / "scenarios" / "carpet_steps.toml")
    tuned = tw.load_scenario(ROOT / "scenarios" / "carpet_steps_tuned_8mm.toml")
    return [("the default's gains, compliant", base, WheelController.from_params(base.controller.compliance)),
            ("the tuned gains, compliant", tuned, WheelController.from_params(tuned.controller.compliance)),
            ("the tuned gains, compliance off (PD)", tuned, WheelController(None))]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="docs/reproduce.md quotes these numbers.")
    parser.add_argument("--figure", help="also draw the pass rates against the height into this image")
    parser.add_argument("--workers", type=int, default=2, help="threads (default: %(default)s)")
    args = parser.parse_args(argv)
    import pandas as pd

    runs = []
    for label, scenario, controller in rows():
        result = tw.study(HEIGHTS, RUNS, [controller], seed=SEED, base=scenario, workers=args.workers, progress=False)
        result.runs["controller"] = label
        runs.append(result.runs)
    per_run = pd.concat(runs, ignore_index=True)
    table = summarize_study(per_run)
    for row in table.itertuples(index=False):
        print(f"{row.controller:<38} {row.height_m * 1e3:4.0f} mm: {row.passed:2d}/{row.runs} "
              f"(95 % Wilson {row.wilson_low:.0%}-{row.wilson_high:.0%})")
    if args.figure:
        ax = tw.StudyResult(per_run, table, {}).plot()
        ax.set_title("Gains tuned for 8 mm, on held-out draws (seed 1)")
        ax.figure.savefig(args.figure, dpi=100)
        print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
