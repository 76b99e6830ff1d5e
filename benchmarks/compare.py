"""Times twowheel against the alternatives in one run on one machine and checks the targets.

    python benchmarks/compare.py [--quick] [--json PATH] [--report PATH] [--targets NAME,NAME]
                                 [--rtf-target X] [--speedup-target X]

Rows (best of N repeats each; see BEST_OF):

- twowheel, the 10 s paper scenario: ``twowheel.simulate(twowheel.paper_scenario())``, the
  paper's controller in C++;
- twowheel, 10 s with the reference controller: the same plant and obstacle with
  ``numpy_reference.StateFeedbackController`` as a Python ``twowheel.Controller`` subclass, the
  like-for-like counterpart of the two NumPy rows;
- NumPy + plain RK4: ``numpy_reference`` (the same plant, controller and obstacle in NumPy)
  integrated by a Python RK4 loop at the package's default plant step (h = 1 ms, one step per
  sample; the label shows the step used);
- NumPy + solve_ivp: the same, with ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-8,
  atol 1e-10) from each 1 ms sample to the next (zero-order-hold currents);
- forward dynamics per Python call: ``RobotModel.forward_dynamics`` and Pinocchio's
  ``pin.aba`` on the model tests/python/test_pinocchio_crosscheck.py builds (the same robot as
  an unconstrained 6-joint tree);
- the Python call overhead of ``forward_dynamics``: the Python call minus the C++ kernel's time
  from ``kernels_benchmark`` (only when that binary is found, see --kernels-benchmark);
- MuJoCo on the robot ``twowheel.to_mjcf`` exports (the paper scenario's plant, level floor, the
  file's contact: MuJoCo's defaults), ``mujoco.rollout`` (a loop of ``mj_step`` where the
  installed MuJoCo has no rollout) over the same 10 s at the same step as the paper scenario
  (its plant step, 1 ms), from the same tilted start, with MuJoCo's RK4 and with its default
  Euler integrator. MuJoCo runs no controller and no obstacle (it has neither the paper's
  controller nor its spring-damper wall) and its rollout records the state at every step as
  twowheel logs every sample: the comparison leaves out the cost of twowheel's controller, in
  MuJoCo's favour. Without ``mujoco`` installed the rows are absent and their targets
  "not applicable";
- the compliant contact (issue 14): the paper scenario with ``ContactParams(compliant=True)``
  and the carpet crossing (``experiment.crossing_scenario``, two 1 cm carpets at 0.1 m/s),
  each against its real-time target and the paper scenario's against MuJoCo's RK4 and Euler
  (like for like: both the axle free in the plane on a soft contact, MuJoCo still without the
  controller); and what the contact costs per step, from ``kernels_benchmark`` when it is
  found: one ``CompliantContact::forces`` call on the level floor, at a carpet's edge and on
  its top, one ``free_plane_acceleration`` (the 7-coordinate solve) and the rigid model's
  ``forward_dynamics``, C++ time per call;
- ``twowheel.run_sweep`` of 64 short paper scenarios (5 s each; 32 with ``--quick``) on one
  worker and on a pool of two threads (only on a machine with at least 2 cores): the speed-up
  from releasing the GIL for the C++ run.

``--quick`` simulates 1 s of the NumPy references instead of 10 s and multiplies by 10 (said in
the table); the first second has no contact, which the slow references spend more steps on, so
the quick estimate of their time is low and the ratios against them are conservative.

Exit status 1 when a checked target is missed by more than NOISE_MARGIN, 2 for bad arguments.
``--report PATH`` judges the numbers of an earlier ``--json PATH`` again instead of measuring
(other thresholds, other targets), which takes no time and does not depend on the machine.

The targets are checked here and not in the test suite: a timing on a shared machine says as
much about the neighbours as about the code, and a correct change must not fail its tests
because another build was running. tests/python/test_compare.py only checks that this script
runs and writes a well-formed report, and that a missed target gives exit status 1.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import platform
import subprocess
import sys
import time
import timeit
from pathlib import Path

import numpy as np

import twowheel as tw
from twowheel import experiment

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
import numpy_reference as ref  # noqa: E402

#: Repeats per measurement; the minimum is reported. On a shared 2-core machine the other
#: processes only ever add time, so the best of N is the estimate least polluted by them.
BEST_OF = 5
#: The paper scenario takes ~10 ms a run, so it gets more repeats: a neighbour's burst that
#: slows five runs in a row is common, twenty much less so.
SCENARIO_BEST_OF = 20

#: A target counts as missed only when missed by more than this fraction. Four --quick runs in a
#: row of the same build on the shared 2-core machine this was written on gave real-time factors
#: of 185-207 and solve_ivp ratios of 74-84: a spread of ~12 % of best-of-N timings (a
#: neighbour's compile takes a core for seconds, clocks vary), and the quick mode's 1 s
#: extrapolation adds a few per cent. 25 % is twice the observed spread, so noise alone does not
#: fail the suite, while a real regression (a 2x slowdown) still does.
NOISE_MARGIN = 0.25

#: The targets of issue 8, as (name, description, threshold). Ratios are "how many times the
#: package is faster", so each must be >= its threshold.
TARGETS = {
    "fd_vs_pinocchio": "forward dynamics no slower than Pinocchio's ABA (ratio pin.aba / ours >= 1)",
    "real_time_1000x": "10 s paper scenario at >= 1000x real time on one core",
    "vs_solve_ivp_50x": "10 s paper scenario >= 50x faster than NumPy + solve_ivp",
    "sweep_two_threads_1_7x": "run_sweep on 2 threads >= 1.7x faster than on 1 worker (needs 2 cores)",
    "vs_mujoco_rk4_5x": "10 s paper scenario >= 5x faster per simulated second than MuJoCo's RK4 on the exported robot",
    "vs_mujoco_euler_1x": "10 s paper scenario faster than MuJoCo's Euler on the exported robot (ratio >= 1)",
    "compliant_paper_1000x": "10 s paper scenario with the compliant contact at >= 1000x real time",
    "compliant_carpet_300x": "carpet crossing (two 1 cm carpets) with the compliant contact at >= 300x real time",
    "compliant_vs_mujoco_rk4_5x": "10 s paper scenario with the compliant contact >= 5x faster per simulated second than MuJoCo's RK4 on the exported robot",
    "compliant_vs_mujoco_euler_1x": "10 s paper scenario with the compliant contact faster than MuJoCo's Euler on the exported robot (ratio >= 1)",
    "interrupt_within_0_2s": "Ctrl-C stops simulate and run_sweep within 0.2 s in every mode (worst, s)",
}
DEFAULT_THRESHOLDS = {"fd_vs_pinocchio": 1.0, "real_time_1000x": 1000.0, "vs_solve_ivp_50x": 50.0,
                      "sweep_two_threads_1_7x": 1.7, "vs_mujoco_rk4_5x": 5.0, "vs_mujoco_euler_1x": 1.0,
                      "compliant_paper_1000x": 1000.0, "compliant_carpet_300x": 300.0,
                      "compliant_vs_mujoco_rk4_5x": 5.0, "compliant_vs_mujoco_euler_1x": 1.0,
                      "interrupt_within_0_2s": 0.2}
#: Targets whose value must be at most the threshold (the others: at least).
AT_MOST = {"interrupt_within_0_2s"}
#: The MuJoCo rows' names, by integrator.
MUJOCO_ROWS = {"RK4": "MuJoCo: exported robot, RK4", "Euler": "MuJoCo: exported robot, Euler (its default)"}

COMPLIANT_PAPER = "twowheel: paper scenario, compliant contact"
COMPLIANT_CARPET = "twowheel: carpet crossing, compliant contact"

#: The sweep rows: runs of this many simulated seconds. A 5 s run is ~5 ms of C++ with the GIL
#: released at the default 1 ms plant step, and the Python around each run, which holds the GIL,
#: measured 0.5 ms, so Amdahl allows about 1.8x on 2 threads. 64 runs make a round last ~0.35 s,
#: long enough for the pool's start-up not to count. (10 s runs would not do: their Python part
#: measured 2.4 ms.)
SWEEP_RUN_DURATION = 5.0
SWEEP_RUNS = 64
SWEEP_RUNS_QUICK = 32

DURATION = 10.0  # s, the paper scenario


def best_of(run, repeats=BEST_OF):
    """Minimum wall time of ``run()`` over ``repeats`` calls after one untimed call, s.

    The untimed call pays what only a first call pays (lazy imports, the allocator growing its
    heap for the first log): the first paper-scenario run in a fresh process took 22 ms and the
    second 62 ms (an import on first use), the later ones 9.6-10.7 ms.
    """
    run()
    best = math.inf
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def per_call(statement, number, repeats=BEST_OF):
    """Minimum time per call of ``statement()`` over ``repeats`` loops of ``number`` calls, s."""
    return min(timeit.repeat(statement, number=number, repeat=repeats)) / number


def sweep_seconds(quick: bool, rounds: int):
    """Best wall time of ``run_sweep`` on 1 worker and on 2 threads, s, as (one, two).

    The rounds interleave the two, so a neighbour's burst of load falls on both alike; the
    minimum of each is kept, since load only ever adds time.
    """
    runs = SWEEP_RUNS_QUICK if quick else SWEEP_RUNS
    base = tw.paper_scenario()
    base.options.duration = SWEEP_RUN_DURATION
    scenarios = tw.sweep.grid(base, {"options.initial_q[1]": list(np.linspace(-0.1, 0.1, runs))})

    def timed(workers):
        start = time.perf_counter()
        table = tw.run_sweep(scenarios, workers=workers, progress=False)
        seconds = time.perf_counter() - start
        assert table["error"].isna().all(), table["error"].dropna().iloc[0]
        return seconds

    timed(2)  # warm-up: thread start-up and first-call costs
    one = two = math.inf
    for _ in range(rounds):
        one = min(one, timed(1))
        two = min(two, timed(2))
    return runs, one, two


def load_pinocchio_builder():
    """``build_pinocchio`` and ``rolling_map`` from the Pinocchio cross-check test, or None."""
    try:
        sys.path.insert(0, str(ROOT / "tests" / "python"))
        spec = importlib.util.spec_from_file_location(
            "twowheel_pinocchio_crosscheck", ROOT / "tests" / "python" / "test_pinocchio_crosscheck.py"
        )
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module
    except Exception as error:  # pinocchio or pytest missing: the row is reported as absent
        print(f"note: Pinocchio row skipped ({type(error).__name__}: {error})", file=sys.stderr)
        return None


def mujoco_seconds(integrator, repeats=BEST_OF):
    """Best wall time of MuJoCo over the paper scenario's 10 s at its plant step on the exported
    robot, s, and a note naming what ran; None (and a note on stderr) without ``mujoco``."""
    try:
        import mujoco
    except ImportError as error:
        print(f"note: MuJoCo rows skipped ({type(error).__name__}: {error})", file=sys.stderr)
        return None, ""
    from twowheel.mujoco_check import Case, initial_mujoco_state

    paper = tw.paper_scenario()
    step = paper.options.plant_step
    model = mujoco.MjModel.from_xml_string(tw.to_mjcf(paper.plant.robot))
    model.opt.timestep = step
    model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{integrator.upper()}")
    data = mujoco.MjData(model)
    start = Case("paper", DURATION, step, initial_q=tuple(paper.options.initial_q),
                 initial_dq=tuple(paper.options.initial_dq))
    data.qpos[:], data.qvel[:] = initial_mujoco_state(start, paper.plant.robot)
    nstep = int(round(DURATION / step))
    try:
        from mujoco import rollout
    except ImportError:
        rollout = None
    if rollout is not None:
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        state = np.empty(mujoco.mj_stateSize(model, spec))
        mujoco.mj_getState(model, data, state, spec)
        initial = state[None, :]

        def run():
            return rollout.rollout(model, data, initial, nstep=nstep)[0]
        how = "mujoco.rollout"
    else:
        qpos, qvel = data.qpos.copy(), data.qvel.copy()

        def run():
            mujoco.mj_resetData(model, data)
            data.qpos[:], data.qvel[:] = qpos, qvel
            for _ in range(nstep):
                mujoco.mj_step(model, data)
            return data.qpos
        how = "loop of mj_step"
    # What is timed is a run that stays finite and keeps the wheel on the floor.
    final = np.asarray(run())
    assert np.all(np.isfinite(final)), f"MuJoCo's {integrator} run diverged"
    seconds = best_of(run, repeats)
    return seconds, (f"MuJoCo {mujoco.__version__}, {how}, {nstep} steps of {step * 1e3:g} ms, "
                     "no controller")


def find_kernels_benchmark(explicit):
    if explicit:
        return Path(explicit)
    for candidate in sorted(ROOT.glob("build/*/benchmarks/kernels_benchmark")):
        return candidate
    return None


#: The C++ kernels timed from kernels_benchmark: its benchmark name -> this table's row name.
#: BM_CompliantContact's cases are its argument (benchmarks/kernels_benchmark.cpp).
KERNELS = {
    "BM_ForwardDynamics": "RobotModel::forward_dynamics (rigid rolling, 5 coordinates)",
    "BM_FreePlaneAcceleration": "free_plane_acceleration (compliant, 7 coordinates)",
    "BM_CompliantContact/case:0": "CompliantContact::forces, level floor",
    "BM_CompliantContact/case:1": "CompliantContact::forces, at a carpet's edge",
    "BM_CompliantContact/case:2": "CompliantContact::forces, on a carpet's top",
}


def cpp_kernel_seconds(binary, repetitions=5):
    """Per-call C++ time of each of KERNELS from kernels_benchmark, s, by benchmark name (the
    median of ``repetitions``; {} if the binary is absent)."""
    if binary is None or not binary.exists():
        return {}
    names = "|".join(f"^{name}$" for name in KERNELS)
    out = subprocess.run(
        [str(binary), f"--benchmark_filter={names}", "--benchmark_format=json",
         f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"],
        capture_output=True, text=True, check=True,
    )
    seconds = {}
    for run in json.loads(out.stdout)["benchmarks"]:
        if run.get("aggregate_name") == "median":
            factor = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3}[run["time_unit"]]
            seconds[run["run_name"]] = run["real_time"] * factor
    return seconds


def machine_description():
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "twowheel": tw.__version__,
        "platform": platform.platform(),
    }


def measure(quick: bool, kernels_benchmark):
    rows = []  # dicts: name, seconds, unit ("scenario" or "call"), note
    kernels = cpp_kernel_seconds(kernels_benchmark, repetitions=3 if quick else 5)

    def scenario_row(name, seconds, note=""):
        rows.append({"name": name, "seconds": seconds, "per": "10 s scenario",
                     "real_time_factor": DURATION / seconds, "note": note})

    paper = tw.paper_scenario()
    result = tw.simulate(paper)  # warm-up, and a sanity check of what is timed
    assert not result.fell
    rigid_seconds = best_of(lambda: tw.simulate(paper), repeats=SCENARIO_BEST_OF)
    scenario_row("twowheel: paper scenario (PaperController, C++)", rigid_seconds)

    # The compliant contact (issue 14): the paper scenario and the carpet crossing, and what the
    # contact costs per plant step against rigid rolling (the same run, the same steps).
    compliant = paper.replace()
    options = compliant.options
    options.contact = tw.ContactParams(compliant=True)
    compliant.options = options
    run = tw.simulate(compliant)
    steps = round(DURATION / run.plant_step)
    rigid_steps = round(DURATION / result.plant_step)
    compliant_seconds = best_of(lambda: tw.simulate(compliant), repeats=SCENARIO_BEST_OF)
    contact_note = ""
    if "BM_CompliantContact/case:0" in kernels and "BM_FreePlaneAcceleration" in kernels:
        contact_note = (f"; of a step, four contacts {4e9 * kernels['BM_CompliantContact/case:0']:.0f} ns "
                        f"and four solves {4e9 * kernels['BM_FreePlaneAcceleration']:.0f} ns (C++ kernels)")
    scenario_row(COMPLIANT_PAPER, compliant_seconds,
                 f"{steps} RK4 steps of {run.plant_step * 1e3:g} ms, {compliant_seconds / steps * 1e9:.0f} ns "
                 f"each, against rigid rolling's {rigid_steps} of "
                 f"{rigid_seconds / rigid_steps * 1e9:.0f} ns (controller samples included in both)"
                 + contact_note)
    carpet = experiment.crossing_scenario("compliant", contact=tw.ContactParams(compliant=True))
    carpet_duration = carpet.options.duration
    carpet_seconds = best_of(lambda: tw.simulate(carpet), repeats=2 if quick else 3)
    rows.append({"name": COMPLIANT_CARPET, "seconds": carpet_seconds,
                 "per": f"{carpet_duration:g} s carpet crossing",
                 "real_time_factor": carpet_duration / carpet_seconds,
                 "note": "experiment.crossing_scenario, two 1 cm carpets at 0.1 m/s"})

    for integrator, name in MUJOCO_ROWS.items():
        seconds, note = mujoco_seconds(integrator)
        if seconds is not None:
            scenario_row(name, seconds, note)

    scenario, model, law, contact, x0 = ref.reference_setup(DURATION)
    scenario_row(
        "twowheel: reference controller (Python subclass)",
        best_of(lambda: tw.simulate(scenario), repeats=3),
        "same plant and controller as the NumPy rows",
    )

    numpy_duration = 1.0 if quick else DURATION
    scale = DURATION / numpy_duration
    note = f"{numpy_duration:g} s simulated, x{scale:g}" if quick else ""
    repeats = 3 if quick else 2
    seconds = best_of(lambda: ref.simulate_rk4(model, law, contact, x0, numpy_duration), repeats)
    step = tw.SimulationOptions().plant_step  # simulate_rk4's default, the package's
    scenario_row(f"NumPy reference + plain RK4 loop (h = {step * 1e3:g} ms)", seconds * scale, note)
    seconds = best_of(lambda: ref.simulate_solve_ivp(model, law, contact, x0, numpy_duration), repeats)
    scenario_row(
        f"NumPy reference + solve_ivp RK45 (rtol {ref.SOLVE_IVP_RTOL:g}, atol {ref.SOLVE_IVP_ATOL:g})",
        seconds * scale,
        note,
    )

    # Forward dynamics per Python call, on Table 6's robot (RobotParams()) on both sides.
    rng = np.random.default_rng(8)
    q, dq = rng.uniform(-1, 1, 5), rng.uniform(-2, 2, 5)
    tau = np.array([3.0, 0.0, 1.0, -0.5, 0.2])
    ours = tw.RobotModel(tw.RobotParams())
    calls = 20000 if quick else 100000
    fd = per_call(lambda: ours.forward_dynamics(q, dq, tau, -20.0), calls)
    rows.append({"name": "twowheel: RobotModel.forward_dynamics (Python call)", "seconds": fd,
                 "per": "call", "real_time_factor": None, "note": "5 coordinates, rolling constraint"})
    crosscheck = load_pinocchio_builder()
    if crosscheck is not None:
        pin = crosscheck.pin
        pmodel = crosscheck.build_pinocchio(tw.RobotParams())
        pdata = pmodel.createData()
        a = crosscheck.rolling_map(0.2)
        p, dp, tau_p = a @ q, a @ dq, np.array([-20.0, 3.0, 0.0, 1.0, -0.5, 0.2])
        aba = per_call(lambda: pin.aba(pmodel, pdata, p, dp, tau_p), calls)
        rows.append({"name": "Pinocchio: pin.aba (Python call)", "seconds": aba, "per": "call",
                     "real_time_factor": None, "note": "same robot as a 6-joint tree, unconstrained"})
    kernel = kernels.get("BM_ForwardDynamics")
    if kernel is not None:
        rows.append({"name": "twowheel: forward_dynamics call overhead (Python - C++)",
                     "seconds": fd - kernel, "per": "call", "real_time_factor": None,
                     "note": f"C++ kernel {kernel * 1e9:.0f} ns (kernels_benchmark)"})
    # What a plant step costs in C++: four RK4 stages, each one contact and one solve.
    for name, label in KERNELS.items():
        if name in kernels:
            rows.append({"name": f"twowheel C++: {label}", "seconds": kernels[name],
                         "per": "C++ call", "real_time_factor": None,
                         "note": "kernels_benchmark, median"})
    if (os.cpu_count() or 1) >= 2:
        runs, one, two = sweep_seconds(quick, rounds=3 if quick else BEST_OF)
        per = f"sweep of {runs} x {SWEEP_RUN_DURATION:g} s runs"
        rows.append({"name": "twowheel: run_sweep, 1 worker", "seconds": one, "per": per,
                     "real_time_factor": None, "note": ""})
        rows.append({"name": "twowheel: run_sweep, 2 threads", "seconds": two, "per": per,
                     "real_time_factor": None, "note": f"speed-up {one / two:.2f}"})
    # Ctrl-C: the delay from SIGINT to KeyboardInterrupt, each mode in a subprocess whose run
    # would take minutes (tests/python/interrupt_child.py; the test suite checks only that the
    # interrupt comes long before the run's end).
    sys.path.insert(0, str(ROOT / "tests" / "python"))
    import interrupt_child

    for mode in ("cpp", "sweep") if quick else interrupt_child.MODES:
        # The timeout only detects a child that never answers; the delay is what is measured.
        # 60 s was once too short for the sweep child at a load average of about 10.
        delay, answer = interrupt_child.measure(mode, timeout=180.0)
        rows.append({"name": f"twowheel: Ctrl-C to KeyboardInterrupt, {mode}", "seconds": delay,
                     "per": "interrupt", "real_time_factor": None,
                     "note": "" if answer.startswith("interrupted") else f"answer {answer!r}"})
    return rows


def ratios(rows):
    """Each row's time relative to the package's first row of the same kind ("x slower"): the
    paper scenario, forward_dynamics, the C++ forward_dynamics kernel, or the sweep on one
    worker."""
    first_of_kind = {}
    for r in rows:
        first_of_kind.setdefault(r["per"], r["seconds"])
        r["ratio"] = r["seconds"] / first_of_kind[r["per"]]
    return {r["name"]: r for r in rows}


def evaluate_targets(rows, thresholds, margin):
    by_name = {r["name"]: r for r in rows}
    package = rows[0]
    pin_row = by_name.get("Pinocchio: pin.aba (Python call)")
    ivp_row = next(r for r in rows if r["name"].startswith("NumPy reference + solve_ivp"))
    one, two = by_name.get("twowheel: run_sweep, 1 worker"), by_name.get("twowheel: run_sweep, 2 threads")
    rk4, euler = (by_name.get(MUJOCO_ROWS[i]) for i in ("RK4", "Euler"))
    compliant = by_name.get(COMPLIANT_PAPER)
    values = {
        "vs_mujoco_rk4_5x": None if rk4 is None else rk4["ratio"],
        "vs_mujoco_euler_1x": None if euler is None else euler["ratio"],
        "fd_vs_pinocchio": None if pin_row is None else pin_row["ratio"],
        "real_time_1000x": package["real_time_factor"],
        "vs_solve_ivp_50x": ivp_row["ratio"],
        "sweep_two_threads_1_7x": None if one is None or two is None else one["seconds"] / two["seconds"],
        "interrupt_within_0_2s": max((r["seconds"] if not r["note"] else math.inf)
                                     for r in rows if r["per"] == "interrupt"),
        "compliant_paper_1000x": by_name[COMPLIANT_PAPER]["real_time_factor"] if COMPLIANT_PAPER in by_name else None,
        "compliant_carpet_300x": by_name[COMPLIANT_CARPET]["real_time_factor"] if COMPLIANT_CARPET in by_name else None,
        "compliant_vs_mujoco_rk4_5x": None if rk4 is None or compliant is None else rk4["seconds"] / compliant["seconds"],
        "compliant_vs_mujoco_euler_1x": None if euler is None or compliant is None else euler["seconds"] / compliant["seconds"],
    }
    # Targets that cannot apply on this machine: not measured, and not a miss.
    not_applicable = {"sweep_two_threads_1_7x": "needs 2 cores"} if values["sweep_two_threads_1_7x"] is None else {}
    for name in ("vs_mujoco_rk4_5x", "vs_mujoco_euler_1x", "compliant_vs_mujoco_rk4_5x",
                 "compliant_vs_mujoco_euler_1x"):
        if values[name] is None:
            not_applicable[name] = "mujoco not installed"
    results = {}
    for name, threshold in thresholds.items():
        value = values[name]
        if name in AT_MOST:
            met = value is not None and value <= threshold
            within_noise = value is not None and value <= threshold * (1.0 + margin)
        else:
            met = value is not None and value >= threshold
            within_noise = value is not None and value >= threshold / (1.0 + margin)
        results[name] = {"description": TARGETS[name], "value": value, "threshold": threshold,
                         "met": met, "passed_with_margin": within_noise or name in not_applicable,
                         "not_applicable": not_applicable.get(name)}
    return results


def format_seconds(seconds):
    for unit, factor in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if abs(seconds) >= factor:
            return f"{seconds / factor:.3g} {unit}"
    return f"{seconds * 1e9:.3g} ns"


def print_table(rows, targets, machine, quick):
    header = ("what", "time", "per", "× real time", "ratio vs twowheel", "note")
    lines = [header]
    for r in rows:
        rtf = "" if r["real_time_factor"] is None else f"{r['real_time_factor']:.0f}"
        lines.append((r["name"], format_seconds(r["seconds"]), r["per"], rtf,
                      f"{r['ratio']:.2f}", r["note"]))
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    print(f"Machine: {machine['cpu']}, {machine['cores']} cores; Python {machine['python']}, "
          f"numpy {machine['numpy']}, twowheel {machine['twowheel']}"
          + ("; --quick" if quick else ""))
    print("Ratios: time / the package's time of the same kind (scenario rows against the paper "
          "scenario, call rows against forward_dynamics, C++ call rows against its kernel); > 1 means slower than twowheel.")
    print("The NumPy rows use numpy_reference.StateFeedbackController, not the paper's controller.")
    for i, line in enumerate(lines):
        print("  ".join(cell.ljust(w) for cell, w in zip(line, widths)).rstrip())
        if i == 0:
            print("  ".join("-" * w for w in widths))
    print()
    for name, t in targets.items():
        value = "n/a" if t["value"] is None else f"{t['value']:.3g}"
        status = ("met" if t["met"] else f"not applicable ({t['not_applicable']})" if t["not_applicable"]
                  else "within noise margin" if t["passed_with_margin"] else "MISSED")
        print(f"target {name}: {value} vs {'<=' if name in AT_MOST else '>='} {t['threshold']:g} -> {status}  ({t['description']})")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true",
                        help="simulate 1 s of the NumPy references and scale (whole run < 60 s)")
    parser.add_argument("--json", type=Path, help="write the numbers to this file")
    parser.add_argument("--report", type=Path, help="judge the rows of an earlier --json file "
                        "instead of measuring")
    parser.add_argument("--targets", default=",".join(TARGETS),
                        help="comma-separated targets whose miss fails the run (default: all; "
                             f"'' for none): {', '.join(TARGETS)}")
    parser.add_argument("--rtf-target", type=float, default=DEFAULT_THRESHOLDS["real_time_1000x"],
                        help="real-time factor the paper scenario must reach (default 1000)")
    parser.add_argument("--speedup-target", type=float,
                        default=DEFAULT_THRESHOLDS["sweep_two_threads_1_7x"],
                        help="speed-up of run_sweep on 2 threads over 1 worker (default 1.7)")
    parser.add_argument("--margin", type=float, default=NOISE_MARGIN,
                        help=f"noise margin, a fraction (default {NOISE_MARGIN})")
    parser.add_argument("--kernels-benchmark", help="path of the kernels_benchmark binary "
                        "(default: build/*/benchmarks/kernels_benchmark if present)")
    args = parser.parse_args(argv)
    checked = [t for t in args.targets.split(",") if t]
    unknown = sorted(set(checked) - set(TARGETS))
    if unknown:
        parser.error(f"unknown targets {unknown}; choose from {list(TARGETS)}")

    for name in ("rtf_target", "speedup_target", "margin"):
        value = getattr(args, name)
        if math.isnan(value) or value < 0:
            parser.error(f"--{name.replace('_', '-')} must be a number >= 0, got {value!r}")
    thresholds = dict(DEFAULT_THRESHOLDS, real_time_1000x=args.rtf_target,
                      sweep_two_threads_1_7x=args.speedup_target)
    if args.report is not None:
        try:
            earlier = json.loads(args.report.read_text(encoding="utf-8"))
            machine, quick, rows = earlier["machine"], earlier["quick"], earlier["rows"]
            targets = evaluate_targets(rows, thresholds, args.margin)
        except (OSError, ValueError, KeyError, TypeError, IndexError, StopIteration) as error:
            parser.error(f"--report {str(args.report)!r} is not a report of this script: "
                         f"{type(error).__name__}: {error}")
    else:
        machine, quick = machine_description(), args.quick
        rows = measure(args.quick, find_kernels_benchmark(args.kernels_benchmark))
        ratios(rows)
        targets = evaluate_targets(rows, thresholds, args.margin)
    print_table(rows, targets, machine, quick)
    failed = [name for name in checked if not targets[name]["passed_with_margin"]]
    if args.json:
        args.json.write_text(json.dumps(
            {"machine": machine, "quick": quick, "margin": args.margin, "rows": rows,
             "targets": targets, "checked": checked, "failed": failed}, indent=2))
    if failed:
        print(f"FAILED targets (beyond the {args.margin:.0%} noise margin): {', '.join(failed)}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
