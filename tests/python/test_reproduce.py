"""`twowheel reproduce` as a user runs it: the files, and the paper's claims checked from
summary.json."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys

import math

import numpy as np
import pytest

import twowheel as tw
from twowheel import reproduce as rp

PAPER_FIGURES = ["fig12_environment_torque", "fig13_wheel_torque", "fig14_passive_angle", "fig15_cog_x", "fig16_cog_z"]
EXPERIMENT_FIGURES = ["fig18_incline_angle", "fig19_reaction_torque", "fig20_position", "fig21_cog_x", "fig22_cog_z"]


def _console_script() -> list[str]:
    script = shutil.which("twowheel")
    return [script] if script else [sys.executable, "-m", "twowheel.cli"]


@pytest.fixture(scope="module")
def reproduced(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce")
    completed = subprocess.run([*_console_script(), "reproduce", "--out", str(out)], capture_output=True, text=True,
                               timeout=600, env={**os.environ, "MPLBACKEND": "Agg"})
    assert completed.returncode == 0, completed.stderr
    return out, json.loads((out / "summary.json").read_text()), completed.stdout


def test_every_figure_is_written_with_its_number_in_the_name(reproduced):
    out, summary, _ = reproduced
    expected = [f"{name}.png" for name in PAPER_FIGURES + EXPERIMENT_FIGURES] + [
        "step_height_sweep.png", "study_pass_rate.png", "study_pass_rate_cart_model.png", "study_mechanism.png"]
    assert summary["files"] == expected
    for name in expected:
        data = (out / name).read_bytes()
        assert data.startswith(b"\x89PNG") and len(data) > 5000, name
    assert not [p for p in out.iterdir() if p.name.startswith(".")], "temporary files left behind"


def test_rtob_tracks_the_contact_torque_after_its_lag(reproduced):
    paper = reproduced[1]["paper_simulation"]
    assert paper["peak_environment_torque_Nm"] > 5.0  # the contact did happen
    assert paper["rtob_tracking_rms_fraction_of_peak"] < 0.05


def test_passive_angle_stays_below_the_fall_limit(reproduced):
    # Whether and when θ0 recovers: test_simulation.py (a longer run than the paper's 10 s).
    paper = reproduced[1]["paper_simulation"]
    assert paper["outcome"] == "completed"
    assert paper["peak_passive_angle_rad"] < paper["fall_angle_rad"]


def test_the_summary_names_the_contact_model_and_both_rtob_errors(reproduced):
    paper = reproduced[1]["paper_simulation"]
    assert paper["contact_model"] == "ReferenceSpringDamperContact"
    assert paper["contact_force_outside_window_N"] == 0.0
    assert 4.5 <= paper["contact_force_first_s"] <= paper["contact_force_last_s"] < 5.0
    # Against the raw truth the observer's own lag dominates the error.
    assert paper["rtob_raw_rms_fraction_of_peak"] > 5 * paper["rtob_tracking_rms_fraction_of_peak"]


def test_fig12_shows_the_true_torque_and_the_lagged_one_beside_the_estimate():
    run = rp.run_paper_simulation()
    lines = rp.fig12_environment_torque(run).axes[0].get_lines()
    assert len(lines) == 3
    for line, expected in zip(lines, (run.true_reaction_torque, run.lagged_true_reaction_torque(),
                                      run.result.reaction_torque_estimate)):
        np.testing.assert_array_equal(line.get_ydata(), expected)
    assert "lag" in lines[1].get_label() and "true" in lines[0].get_label()


def test_cog_stays_within_its_command_band(reproduced):
    paper = reproduced[1]["paper_simulation"]
    assert paper["cog_deviation_x_m"] < paper["cog_band_m"]
    assert paper["cog_deviation_z_m"] < paper["cog_band_m"]


def test_experiment_outcomes_as_the_simulation_has_them(reproduced):
    # The paper: the conventional PD failed to get over the carpets, the compliant wheel
    # passed. This model with the default controller (issue 15, with the motion loop's load
    # integral) on the default tyre contact (issue 14; docs/reproduce.md): neither gets over the
    # 1 cm carpets, both stop at the first edge upright, without an impact (the tyre envelops the
    # edge): a rigid wheel needs 78 N to be pushed over 1 cm, more than the 68 N a lean at the
    # fall angle holds, and the integral's limit allows a lean command of 0.31 rad. Pushing and
    # thrown back by the edge, the robot rocks against it, so it ends up to 6 cm short of where
    # a rigid wheel touches (without the integral, pressed at the edge, within 2 cm of it). Of
    # the sweep both pass 2 mm (33.5 N for a rigid wheel, less for the tyre) and neither from
    # 4 mm. (The design before issue 15 passed 1 cm only because its reference wound up:
    # test_the_cart_model_design_passes_the_carpets_by_winding_up.)
    summary = reproduced[1]
    for controller in ("pd", "compliant"):
        outcome = summary["experiment"][controller]
        assert not outcome["passed"] and outcome["outcome"] == "completed", outcome
        # The axle where the rigid wheel would touch the 1 cm edge at 0.5 m: 0.5 − sqrt(R² − (R − h)²);
        # the tyre, pressed into the carpet, stops short of it.
        touching = 0.5 - math.sqrt(0.2**2 - 0.19**2)
        assert touching - 0.065 < outcome["final_x_m"] < touching, outcome
        assert outcome["impacts"] == 0
    sweep = summary["step_height_sweep"]
    assert sweep["pd_first_failing_height_m"] == pytest.approx(0.004)
    assert sweep["compliant_first_failing_height_m"] == pytest.approx(0.004)
    assert sweep["pd_passed"][0] and sweep["compliant_passed"][0]  # 2 mm
    assert not any(sweep["pd_passed"][1:]) and not any(sweep["compliant_passed"][1:])


def test_the_cart_model_design_passes_the_carpets_by_winding_up():
    # The claim of the defaults before issue 15: both wheel controllers got over 1 cm carpets
    # after several attempts at the first edge, as their reference ran on (docs/controller.md);
    # on rigid rolling by name, whose impacts count the attempts.
    from twowheel.experiment import carpet_floor, crossing_outcome, crossing_scenario
    for controller in ("pd", "compliant"):
        scenario = crossing_scenario(controller, carpet_floor(0.01), design="cart_model",
                                     contact=tw.ContactParams(compliant=False))
        result = tw.simulate(scenario)
        outcome = crossing_outcome(result, scenario.floor)
        assert outcome.passed, outcome
        assert outcome.impacts >= 4
        lag = result.reference_position - result.wheel_centre[:, 0]
        assert np.nanmax(lag) > 0.5  # the wound-up error that carried it over


def test_the_command_prints_the_outcomes(reproduced):
    stdout = reproduced[2]
    assert "Experiment, pd: did not get over" in stdout
    assert re.search(r"RTOB RMS error \d+\.\d+% of it", stdout)


def test_pdf_format_and_the_paper_figures_alone(tmp_path):
    summary = rp.reproduce(tmp_path, format="pdf", experiment=False)
    assert summary["files"] == [f"{name}.pdf" for name in PAPER_FIGURES]
    assert all((tmp_path / f).read_bytes().startswith(b"%PDF") for f in summary["files"])
    with pytest.raises(ValueError, match="format must be one of"):
        rp.reproduce(tmp_path, format="svg")


def test_every_figure_has_labelled_axes_with_units():
    run = rp.run_paper_simulation()
    runs = rp.run_experiment(height=0.004)
    figures = [f(run) for f in rp.PAPER_FIGURES.values()] + [f(runs) for f in rp.EXPERIMENT_FIGURES.values()]
    for fig in figures:
        for ax in fig.axes:
            assert re.search(r"\(.+\)", ax.get_xlabel()), ax.get_title()
            assert re.search(r"\(.+\)", ax.get_ylabel()), ax.get_title()


@pytest.mark.parametrize(("key", "sensors", "design"), [("study", "realistic", "default"),
                                                       ("study_cart_model", "ideal", "cart_model")])
def test_the_summary_holds_the_study_table_with_its_intervals(reproduced, key, sensors, design):
    from twowheel import crossing_study as cs

    study = reproduced[1][key]
    assert study["sensors"] == sensors and study["design"] == design
    assert study["runs"] == rp.STUDY_RUNS and study["pass_definition"] == cs.PASS_DEFINITION
    rows = {(row["controller"], row["height_m"]): row for row in study["table"]}
    labels = [c.label for c in cs.default_controllers(rp.STUDY_COMPLIANCES)] + (["lqr"] if rp.STUDY_LQR else [])
    assert set(rows) == {(c, h) for c in labels for h in rp.STUDY_HEIGHTS}
    for row in rows.values():
        assert row["runs"] == rp.STUDY_RUNS and row["pass_rate"] == row["passed"] / row["runs"]
        assert (row["wilson_low"], row["wilson_high"]) == pytest.approx(cs.wilson_interval(row["passed"], row["runs"]))
    stdout = reproduced[2]
    assert f"Study ({design} design, {sensors} sensors), pd at 8 mm: " in stdout


def test_the_studies_verdicts_on_the_claim(reproduced):
    # docs/reproduce.md, "The claim as a study". With the default controller every run stops at
    # the first edge (its waiting reference pushes with at most k_x·b = 0.3 m/s²): no row passes
    # anything, so the claim cannot be judged with it.
    default = reproduced[1]["study"]["table"]
    assert all(row["passed"] == 0 for row in default)
    # With the paper's own motion loop (cart_model_design(), its reference winds up) on ideal
    # sensors the claim holds at 8 mm: the compliant wheel at Table 7's C passes where the PD
    # mostly fails, with disjoint 95 % intervals (measured 12/12 against 4/12); at 12 mm only
    # the largest C passes (the compliance's offset C·F must reach centimetres).
    rows = {(row["controller"], row["height_m"]): row for row in reproduced[1]["study_cart_model"]["table"]}
    from twowheel import crossing_study as cs

    labels = [c.label for c in cs.default_controllers(rp.STUDY_COMPLIANCES)]
    pd_row, table7, largest = labels[0], labels[1], labels[-1]
    assert rows[(table7, 0.008)]["wilson_low"] > rows[(pd_row, 0.008)]["wilson_high"]
    assert rows[(largest, 0.012)]["passed"] > 0
    assert rows[(pd_row, 0.012)]["passed"] == rows[(table7, 0.012)]["passed"] == 0


def test_the_lqr_rows_verdicts(reproduced):
    # docs/reproduce.md, "The claim as a study": the LQR baseline (twowheel.LqrRow) on the same
    # draws. With the default scenario's waiting reference it stops at the first edge like every
    # row (0 of 12 everywhere, asserted above for the whole table); with the cart-model scenario's
    # reference, which winds up (the travel error unbounded, the wheel at its torque limit), it
    # passes 14 mm, where no row of the paper's controller passes any run (measured 12/12
    # against 0/12), and none passes 16 mm.
    if not rp.STUDY_LQR:
        pytest.skip("the LQR row is off in twowheel reproduce")
    rows = {(row["controller"], row["height_m"]): row for row in reproduced[1]["study_cart_model"]["table"]}
    others = [key for key in rows if key[0] != "lqr" and key[1] == 0.014]
    assert others and all(rows[("lqr", 0.014)]["wilson_low"] > rows[key]["wilson_high"] for key in others)
    assert rows[("lqr", 0.016)]["passed"] == 0


def test_without_scipy_the_study_leaves_the_lqr_row_out_and_says_so(tmp_path, monkeypatch):
    # The README's `pip install . && twowheel reproduce` installs no scipy (an optional
    # dependency, the 'lqr' extra): the command stopped at the study with an ImportError.
    monkeypatch.setitem(sys.modules, "scipy", None)  # import scipy fails
    lines: list[str] = []
    summary = rp.reproduce(tmp_path, sweep_heights=None, study_runs=1, log=lines.append)
    assert summary["study_lqr_row"] is False
    assert any("the study's LQR row is left out: it needs scipy" in line for line in lines)
    for key in rp.STUDIES:
        controllers = {row["controller"] for row in summary[key]["table"]}
        assert "pd" in controllers and not any("lqr" in name for name in controllers)
