"""Faults the simulator survives and reports (docs/reliability.md): a sensor that freezes or
returns NaN, a motor saturated for seconds, the robot falling, the wheel leaving the floor, a
Python controller that raises, and a plant step far below the sample time."""

import traceback

import numpy as np
import pytest

import twowheel as tw


def short_paper(duration=2.0):
    scenario = tw.paper_scenario().replace(environment=tw.FreeFloor())
    scenario.options.duration = duration
    return scenario


def test_a_frozen_body_angle_sensor_holds_its_last_reading_and_the_robot_survives():
    scenario = short_paper(1.5)
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.5, end_time=0.7, mode="freeze")]
    result = tw.simulate(scenario)
    clean = tw.simulate(short_paper(1.5))
    k0, k1 = 500, 700  # samples at 0.5 s and 0.7 s (Ts = 1 ms)
    # During the fault the controller sees the reading of t = 0.499 s, angle and rate.
    assert np.all(result.measured_q[k0:k1, 1] == result.measured_q[k0 - 1, 1])
    assert np.all(result.measured_dq[k0:k1, 1] == result.measured_dq[k0 - 1, 1])
    assert np.any(result.q[k0:k1, 1] != result.measured_q[k0:k1, 1])  # the true angle moved on
    # Before it, nothing differs; the other coordinates are never touched; after it, the
    # sensor reads the truth again.
    np.testing.assert_array_equal(result.q[:k0], clean.q[:k0])
    np.testing.assert_array_equal(np.delete(result.measured_q, 1, axis=1), np.delete(result.q, 1, axis=1))
    np.testing.assert_array_equal(result.measured_q[k1:, 1], result.q[k1:, 1])
    assert result.outcome == "completed" and np.all(np.isfinite(result.q))


def test_freeze_under_noise_keeps_the_noise_of_the_other_coordinates():
    scenario = short_paper(0.5)
    scenario.options.noise = tw.SensorNoise(angle_std=[1e-3] * 5, rate_std=[1e-2] * 5, seed=3)
    noisy = tw.simulate(scenario)
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.2, end_time=0.3)]
    faulty = tw.simulate(scenario)
    k = 200
    np.testing.assert_array_equal(faulty.measured_q[:k], noisy.measured_q[:k])
    assert np.all(faulty.measured_q[k:300, 1] == faulty.measured_q[k - 1, 1])


def test_a_nan_sensor_ends_the_run_with_a_simulation_error_naming_step_time_signal_and_fault():
    scenario = short_paper()
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.3, end_time=0.5, mode="nan")]
    with pytest.raises(tw.SimulationError) as info:
        tw.simulate(scenario)
    message = str(info.value)
    assert message.startswith("controller rejected the measurement at step 300 (t = 0.3 s)"), message
    assert "q[1] = nan" in message and "sensor_faults[0]: nan on q[1] from 0.3 s to 0.5 s" in message


class Passthrough(tw.Controller):
    """Returns the measured body rate as the wheel current: a NaN reading becomes a NaN current."""

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        pass

    def update(self, measurement):
        return [0.0 * measurement.dq[1], 0.0, 0.0, 0.0]


def test_a_nan_current_from_a_nan_sensor_names_the_sensor_fault():
    scenario = short_paper(0.2).replace(controller=Passthrough())
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.05, mode="nan")]
    with pytest.raises(tw.SimulationError, match=r"controller returned current\[0\] = nan at step 50 \(t = 0.05 s\); "
                                                  r"the measurement had q\[1\] = nan \(sensor_faults\[0\]: nan on q\[1\] from 0.05 s to inf s\)"):
        tw.simulate(scenario)


def test_sensor_faults_load_from_a_scenario_file(tmp_path):
    path = tmp_path / "faults.toml"
    path.write_text('[simulation]\nduration = 1.0\n[[sensor_fault]]\ncoordinate = 1\nstart_time = 0.5\n'
                    'end_time = 0.7\nmode = "freeze"\n[[sensor_fault]]\ncoordinate = 3\nstart_time = 0.9\nmode = "nan"\n')
    scenario = tw.load_scenario(path)
    faults = scenario.options.sensor_faults
    assert [(f.coordinate, f.start_time, f.end_time, f.mode) for f in faults] == [(1, 0.5, 0.7, "freeze"), (3, 0.9, float("inf"), "nan")]
    with pytest.raises(tw.SimulationError, match=r"at step 900 \(t = 0.9 s\).*sensor_faults\[1\]: nan on q\[3\]"):
        tw.simulate(scenario)


def test_a_motor_saturated_for_seconds_never_gives_nan():
    # 300 N pushing the robot for 3 s: the wheel motor sits at its 30 A limit for more than 2 s.
    scenario = tw.paper_scenario().replace(environment=tw.ConstantWheelForce(300.0, 0.5, 3.5))
    scenario.options.duration = 4.0
    result = tw.simulate(scenario)
    limit = scenario.plant.actuators[0].current_limit
    saturated = np.abs(result.currents[:, 0]) >= limit
    assert saturated.sum() * result.sample_time > 2.0 or result.fell
    assert result.outcome in ("completed", "fell")
    for name in ("q", "dq", "currents", "motor_torques", "wheel_force", "floor_force", "disturbance_estimates"):
        assert np.all(np.isfinite(getattr(result, name))), name
    assert np.max(np.abs(result.motor_torques[:, 0])) <= scenario.plant.actuators[0].torque_constant * limit


def test_the_robot_falling_is_an_outcome_not_an_error():
    scenario = short_paper(3.0)
    scenario.controller.current_limits = (0.5, 20.0, 20.0, 20.0)  # too weak to balance
    result = tw.simulate(scenario)
    assert result.fell and result.outcome == "fell" and result.time[-1] == pytest.approx(result.fall_time)
    assert np.all(np.isfinite(result.q))


def test_the_wheel_leaving_the_floor_ends_the_run_and_is_reported():
    scenario = short_paper(2.0)
    scenario.plant.robot = tw.RobotParams(rotor_inertias=(0.5, 0.05, 0.05, 0.05), gravity=0.5)
    scenario.controller.model = scenario.plant.robot
    scenario.options.initial_dq = [0.0, 0.0, 0.0, 30.0, 0.0]  # a violent arm swing in low gravity
    result = tw.simulate(scenario)
    if not result.left_floor:
        pytest.skip("this swing kept the wheel down; the C++ closed-loop tests cover leaving the floor")
    assert result.outcome == "left_floor" and result.time[-1] == pytest.approx(result.left_floor_time)
    assert np.all(np.isfinite(result.q))


class Raising(tw.Controller):
    def __init__(self):
        super().__init__()
        self.fail_at = 0.05
        self.calls = 0

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        self.calls = 0

    def update(self, measurement):
        self.calls += 1
        if self.fail_at is not None and measurement.time >= self.fail_at:
            raise ZeroDivisionError("the controller divided by zero")
        return [0.0, 0.0, 0.0, 0.0]


def test_a_python_controller_that_raises_reaches_the_caller_and_everything_stays_usable():
    controller = Raising()
    scenario = short_paper(0.2).replace(controller=controller)
    for _ in range(2):  # the same objects raise the same way again
        with pytest.raises(ZeroDivisionError, match="divided by zero") as info:
            tw.simulate(scenario)
        assert "update" in [frame.name for frame in traceback.extract_tb(info.value.__traceback__)]
        assert controller.calls == 0  # each run updates its own copy of the controller
    controller.fail_at = None  # read by the next run's copy
    result = tw.simulate(scenario)
    assert result.time.size == 201 and controller.calls == 0


def test_a_plant_step_far_below_the_sample_time_is_rejected_before_the_run():
    controller = Raising()
    scenario = short_paper(0.2).replace(controller=controller)
    scenario.options.plant_step = 1e-12
    with pytest.raises(ValueError, match=r"plant_step must be >= sample_time / 1e\+06 \(1e-09 s\), got 1e-12 s"):
        tw.simulate(scenario)
    assert controller.calls == 0  # rejected up front: the controller never ran


def test_a_controller_whose_own_signals_blow_up_gives_a_simulation_error_not_a_value_error():
    # A valid but absurd compliance mass (1e-5 kg): the filter diverges inside the controller.
    scenario = tw.paper_scenario()
    scenario.options.duration = 1.0
    scenario.controller.compliance.mass = 1e-5
    with pytest.raises(tw.SimulationError, match=r"^controller failed at step \d+ \(t = [\d.e-]+ s\): .* must be finite, got nan"):
        tw.simulate(scenario)
