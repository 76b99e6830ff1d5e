"""benchmarks/compare.py: its NumPy reference is the package's plant, and its targets hold.

The reference (benchmarks/numpy_reference.py) is checked against twowheel.simulate on the paper
plant with the same state-feedback controller on both sides, so the timings compare the same
computation. Then ``compare.py --quick`` runs once, with no target checked, and its JSON is
checked for form; the verdicts on its targets are judged from that report against thresholds
that any machine meets or none can. The speed targets themselves are compare.py's to check (its
own exit status): no test here passes or fails with the machine's load.
"""

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import twowheel as tw
from conftest import import_or_skip

import_or_skip("scipy")
import_or_skip("pinocchio")  # compare.py's forward-dynamics target is against pin.aba
import_or_skip("mujoco")  # and its MuJoCo rows run the exported robot

BENCHMARKS = Path(__file__).resolve().parents[2] / "benchmarks"
sys.path.insert(0, str(BENCHMARKS))
import numpy_reference as ref  # noqa: E402

#: Agreement of the NumPy reference with the package, rad, over 5.5 s (through the contact).
#: Both integrate the same equations by the same RK4 at the same steps; they differ only in the
#: order of floating-point operations (NumPy's LU against the package's LDLᵀ, other sums), ~1e-16
#: relative per step, and the closed loop is stable, so the gap stays near round-off (measured:
#: 8.9e-16 rad over 10 s at the default h = 1 ms, 1.3e-15 at 0.25 ms). 1e-9 rad leaves room for
#: other BLAS or compilers, yet a 1 % change of one mass moves q by far more (checked below), so
#: a wrong term cannot pass.
ROUND_OFF_TOLERANCE = 1e-9


@pytest.fixture(scope="module")
def setup():
    return ref.reference_setup(duration=5.5)


@pytest.fixture(scope="module")
def package_run(setup):
    scenario = setup[0]
    return tw.simulate(scenario)


def test_numpy_reference_follows_the_package_to_round_off_through_the_contact(setup, package_run):
    scenario, model, law, contact, x0 = setup
    numpy_run = ref.simulate_rk4(model, law, contact, x0, scenario.options.duration)
    assert not package_run.fell and not numpy_run.fell
    assert package_run.wheel_force.min() < -20.0, "the run must reach the obstacle"
    np.testing.assert_array_equal(numpy_run.time, package_run.time)
    np.testing.assert_allclose(numpy_run.q, package_run.q, rtol=0, atol=ROUND_OFF_TOLERANCE)
    np.testing.assert_allclose(numpy_run.wheel_force, package_run.wheel_force, rtol=0, atol=1e-6)

    # The tolerance discriminates: a plant 1 % heavier in the body is far outside it.
    heavier = tw.PlantParams.paper()
    heavier.robot.body_mass *= 1.01
    other = ref.simulate_rk4(ref.NumpyPlant(heavier), law, ref.NumpyContact(), x0, 5.5)
    assert np.max(np.abs(other.q - package_run.q)) > 1e3 * ROUND_OFF_TOLERANCE


def test_solve_ivp_reference_agrees_with_the_fixed_step_loop(setup, package_run):
    # RK45 at rtol 1e-8 against RK4 at the default h = 1 ms: over this first second (no contact)
    # the RK4 run is 5.2e-7 rad from one at h = 0.125 ms, and RK45 is 4.7e-10 rad from that
    # (measured); so the two integrators of the same sampled loop agree to the coarser one's
    # accuracy, 5.2e-7 < 1e-6. (At the earlier default 0.25 ms the gap was 8.3e-9.)
    scenario, model, law, contact, x0 = setup
    run = ref.simulate_solve_ivp(model, law, contact, x0, 1.0)
    n = run.q.shape[0]
    np.testing.assert_allclose(run.q, package_run.q[:n], rtol=0, atol=1e-6)


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    """compare.py --quick with no target checked: its verdict cannot depend on the machine.

    The timeout only guards against a hang (a quick run takes ~30 s on an idle 2-core machine).
    """
    path = tmp_path_factory.mktemp("compare") / "compare.json"
    completed = subprocess.run(
        [sys.executable, str(BENCHMARKS / "compare.py"), "--quick", "--json", str(path), "--targets", ""],
        capture_output=True, text=True, timeout=900,
    )
    print(completed.stdout, completed.stderr)
    return completed, path


def judge(report_path, *arguments):
    """compare.py judging an earlier report again (no measuring): (exit status, stdout)."""
    completed = subprocess.run(
        [sys.executable, str(BENCHMARKS / "compare.py"), "--report", str(report_path), *arguments],
        capture_output=True, text=True, timeout=120,
    )
    return completed.returncode, completed.stdout + completed.stderr


def test_compare_quick_runs_and_writes_a_well_formed_report(quick_report):
    completed, path = quick_report
    assert completed.returncode == 0, completed.stdout + completed.stderr
    report = json.loads(path.read_text())
    assert report["quick"] is True and report["checked"] == [] and report["failed"] == []
    assert set(report["machine"]) >= {"cpu", "cores", "python", "numpy", "twowheel"}
    names = [row["name"] for row in report["rows"]]
    assert names[0] == "twowheel: paper scenario (PaperController, C++)"
    assert any(n.startswith("NumPy reference + solve_ivp") for n in names)
    assert "Pinocchio: pin.aba (Python call)" in names
    if (report["machine"]["cores"] or 1) >= 2:
        assert {"twowheel: run_sweep, 1 worker", "twowheel: run_sweep, 2 threads"} <= set(names)
    for row in report["rows"]:
        assert set(row) >= {"name", "seconds", "per", "real_time_factor", "ratio", "note"}
        if "overhead" not in row["name"]:  # a difference of two timings may come out < 0
            assert math.isfinite(row["seconds"]) and row["seconds"] > 0, row
    assert report["rows"][0]["ratio"] == 1.0
    paper = report["rows"][0]
    assert paper["real_time_factor"] == pytest.approx(10.0 / paper["seconds"], rel=1e-12)
    # Every target is reported, each with a value, its threshold and a verdict.
    assert set(report["targets"]) == {"fd_vs_pinocchio", "real_time_1000x", "vs_solve_ivp_50x",
                                      "sweep_two_threads_1_7x", "vs_mujoco_rk4_5x", "vs_mujoco_euler_1x",
                                      "compliant_paper_1000x", "compliant_carpet_300x",
                                      "compliant_vs_mujoco_rk4_5x", "compliant_vs_mujoco_euler_1x",
                                      "interrupt_within_0_2s"}
    # MuJoCo on the exported robot, beside the paper scenario: the same 10 s, the same step.
    assert {"MuJoCo: exported robot, RK4", "MuJoCo: exported robot, Euler (its default)"} <= set(names)
    # The compliant contact's rows, and its comparison with MuJoCo from their two times.
    by_name = {row["name"]: row for row in report["rows"]}
    compliant = by_name["twowheel: paper scenario, compliant contact"]
    assert "twowheel: carpet crossing, compliant contact" in by_name
    assert report["targets"]["compliant_vs_mujoco_rk4_5x"]["value"] == pytest.approx(
        by_name["MuJoCo: exported robot, RK4"]["seconds"] / compliant["seconds"], rel=1e-12)
    for name, target in report["targets"].items():
        assert isinstance(target["met"], bool) and isinstance(target["passed_with_margin"], bool), name
        assert target["threshold"] > 0 and target["description"]
        assert target["value"] is None or math.isfinite(target["value"]), (name, target)
        if target["value"] is not None:
            at_most = name == "interrupt_within_0_2s"  # a delay: smaller is better
            assert target["met"] == ((target["value"] <= target["threshold"]) if at_most
                                     else (target["value"] >= target["threshold"]))
    # Ctrl-C, measured in subprocesses: each answered (a note would say what came instead).
    interrupts = [row for row in report["rows"] if row["per"] == "interrupt"]
    assert [row["name"].rsplit(", ", 1)[1] for row in interrupts] == ["cpp", "sweep"]
    assert all(row["note"] == "" for row in interrupts), interrupts
    assert report["targets"]["interrupt_within_0_2s"]["value"] == max(row["seconds"] for row in interrupts)
    assert report["targets"]["real_time_1000x"]["value"] == paper["real_time_factor"]
    for name in report["targets"]:
        assert f"target {name}:" in completed.stdout


def test_compare_exits_nonzero_when_a_target_is_missed(quick_report):
    # The same report judged again: against a threshold no finite time can meet it fails,
    # against one every time meets it passes. Neither verdict depends on the machine.
    _, path = quick_report
    status, out = judge(path, "--targets", "real_time_1000x", "--rtf-target", "inf")
    assert status == 1, out
    assert "FAILED targets" in out and "real_time_1000x" in out
    status, out = judge(path, "--targets", "real_time_1000x", "--rtf-target", "0")
    assert status == 0, out
    assert "FAILED" not in out and "target real_time_1000x:" in out


@pytest.mark.parametrize("arguments, message", [
    (["--targets", "fastest"], "unknown targets"),
    (["--rtf-target", "nan"], "--rtf-target must be a number >= 0"),
    (["--speedup-target", "-1"], "--speedup-target must be a number >= 0"),
])
def test_compare_refuses_bad_arguments(quick_report, arguments, message):
    _, path = quick_report
    status, out = judge(path, *arguments)
    assert status == 2 and message in out, out


def test_compare_refuses_a_report_that_is_not_one(tmp_path):
    path = tmp_path / "not_a_report.json"
    path.write_text('{"rows": []}')
    status, out = judge(path)
    assert status == 2 and "not a report of this script" in out and "not_a_report.json" in out, out
