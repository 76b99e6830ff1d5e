"""Determinism: the same scenario and seed give bitwise identical results in-process, in a
fresh (spawned) process, on a thread pool and through run_sweep() with any number of workers."""

import concurrent.futures
import multiprocessing
import pickle

import numpy as np

import twowheel as tw

SIGNALS = ("time", "q", "dq", "measured_q", "measured_dq", "currents", "motor_torques", "wheel_force",
           "floor_force", "reaction_torque_estimate", "disturbance_estimates")


def noisy_scenario():
    scenario = tw.paper_scenario()
    scenario.options.duration = 1.0
    scenario.options.noise = tw.SensorNoise(angle_std=[1e-3] * 5, rate_std=[5e-3] * 5, seed=1234)
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=2, start_time=0.4, end_time=0.6)]
    scenario.floor = tw.FloorProfile().add_roughness(0.0, 2.0, 0.002, 0.05, 7)
    return scenario


def fingerprint(scenario_bytes: bytes) -> bytes:
    """The bytes of every logged signal: equal fingerprints are bitwise-equal results."""
    result = tw.simulate(pickle.loads(scenario_bytes))
    return b"".join(np.ascontiguousarray(getattr(result, name)).tobytes() for name in SIGNALS)


def test_the_same_seed_gives_bitwise_the_same_result_everywhere():
    data = pickle.dumps(noisy_scenario())
    reference = fingerprint(data)
    assert fingerprint(data) == reference  # in-process, twice
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:  # threads, concurrently
        assert list(pool.map(fingerprint, [data] * 4)) == [reference] * 4
    context = multiprocessing.get_context("spawn")  # a fresh interpreter: nothing inherited
    with concurrent.futures.ProcessPoolExecutor(max_workers=1, mp_context=context) as pool:
        assert pool.submit(fingerprint, data).result() == reference


def test_a_different_seed_changes_the_result():
    scenario = noisy_scenario()
    reference = fingerprint(pickle.dumps(scenario))
    scenario.options.noise.seed = 1235
    options = scenario.options
    noise = options.noise
    noise.seed = 1235
    options.noise = noise
    assert fingerprint(pickle.dumps(scenario)) != reference


def test_sweep_tables_do_not_depend_on_the_number_of_workers():
    from twowheel.sweep import random_overrides

    base = noisy_scenario()
    base.options.duration = 0.3
    runs = random_overrides(base, 4, seed=3, **{"options.initial_q[1]": (-0.05, 0.05)})
    one = tw.run_sweep(runs, workers=1, progress=False).drop(columns="wall_time")
    two = tw.run_sweep(runs, workers=2, progress=False).drop(columns="wall_time")
    assert one.equals(two)
