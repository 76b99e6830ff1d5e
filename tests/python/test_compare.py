"""benchmarks/compare.py: its NumPy reference is the package's plant, and its targets hold.

The reference (benchmarks/numpy_reference.py) is checked against twowheel.simulate on the paper
plant with the same state-feedback controller on both sides, so the timings compare the same
computation. Then ``compare.py --quick`` runs once and its exit status and JSON are checked.
"""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import twowheel as tw
from conftest import import_or_skip

import_or_skip("scipy")
import_or_skip("pinocchio")  # compare.py's forward-dynamics target is against pin.aba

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


#: Rounds of compare.py --quick before the targets count as missed. The machine is shared: in
#: one CI run every row of a round came out 20-55 % slower than usual (the paper scenario 13 ms
#: against 9.5-9.8 ms in the rounds before and after), which no margin on a single round covers.
#: Load only ever adds time, so the best round is what the code can do; a real regression (2x)
#: fails all three.
ROUNDS = 3


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory):
    path = tmp_path_factory.mktemp("compare") / "compare.json"
    checked = "fd_vs_pinocchio,real_time_1000x,vs_solve_ivp_50x"
    for _ in range(ROUNDS):
        completed = subprocess.run(
            [sys.executable, str(BENCHMARKS / "compare.py"), "--quick", "--json", str(path),
             "--targets", checked],
            capture_output=True, text=True, timeout=120,
        )
        print(completed.stdout, completed.stderr)
        if completed.returncode == 0:
            break
    return completed, json.loads(path.read_text())


def test_compare_quick_meets_the_checked_targets(quick_report):
    completed, report = quick_report
    assert completed.returncode == 0, completed.stdout + completed.stderr
    assert report["quick"] and report["failed"] == []
    assert report["checked"] == ["fd_vs_pinocchio", "real_time_1000x", "vs_solve_ivp_50x"]
    for name in report["checked"]:
        target = report["targets"][name]
        assert target["passed_with_margin"], (name, target)
    names = [row["name"] for row in report["rows"]]
    assert any(n.startswith("NumPy reference + solve_ivp") for n in names)
    assert "Pinocchio: pin.aba (Python call)" in names


def test_compare_exits_nonzero_when_a_target_is_missed(quick_report):
    # The same report judged against an unreachable threshold: compare.py must fail.
    completed = subprocess.run(
        [sys.executable, str(BENCHMARKS / "compare.py"), "--quick", "--targets",
         "real_time_1000x", "--rtf-target", "1e9"],
        capture_output=True, text=True, timeout=120,
    )
    assert completed.returncode == 1
    assert "FAILED targets" in completed.stdout and "real_time_1000x" in completed.stdout
