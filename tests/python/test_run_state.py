"""Runs own their state (issue 17, build 1; issue 18, build 1): a run copies everything it reads
before it releases the GIL, so one Scenario, one controller object and one environment object
serve any number of runs at once, each giving the serial result bitwise; the environment acts on
the simulator's contact state with the plant's wheel radius."""

from __future__ import annotations

import copy
import math
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import twowheel as tw

sys.path.insert(0, str(Path(__file__).parent))
import interrupt_child  # noqa: E402


def short_paper(duration: float = 5.2) -> tw.Scenario:
    """The paper scenario through the contact (4.5 s to 5.0 s), with sensor noise; the obstacle
    the wall on the wheel's actual position, which PythonContact mirrors."""
    scenario = tw.paper_scenario("wall")
    scenario.options.duration = duration
    scenario.options.noise.angle_std = [1e-4] * 5
    scenario.options.noise.seed = 11
    return scenario


def assert_same_run(a: tw.SimulationResult, b: tw.SimulationResult) -> None:
    for field in ("q", "dq", "measured_q", "currents", "wheel_force", "environment_force_estimate"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field), err_msg=field)


def run_in_threads(function, count: int) -> list:
    results: list = [None] * count
    errors: list = []

    def work(i: int) -> None:
        try:
            results[i] = function()
        except BaseException as error:  # reported below, with the thread's traceback
            errors.append(error)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(count)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    if errors:
        raise errors[0]
    return results


class PythonContact(tw.Environment):
    """SpringDamperContact's law written in Python on the contact state: its surface is run state."""

    def __init__(self):
        super().__init__()
        self.surface = math.nan
        self.on = False

    def reset(self):
        self.surface, self.on = math.nan, False

    def sample(self, time, q, dq, contact):
        self.on = 4.5 <= time < 5.0
        if math.isnan(self.surface) and time >= 4.5:
            self.surface = contact.axle_position[0] + contact.wheel_radius

    def wheel_force(self, time, q, dq, contact):
        p = contact.axle_position[0] + contact.wheel_radius - self.surface
        if not self.on or not p > 0.0:
            return 0.0
        return min(0.0, -(6000.0 * p + 600.0 * min(1.0, p / 1e-3) * contact.axle_velocity[0]))


class Recorder(tw.Controller):
    """Open loop at zero current, counting its calls (state a shared instance would race on)."""

    def __init__(self):
        super().__init__()
        self.calls = 0

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        self.calls = 0

    def update(self, measurement):
        self.calls += 1
        return [0.0, 0.0, 0.0, 0.0]


def test_four_threads_simulating_one_scenario_give_the_serial_result_bitwise():
    scenario = short_paper()
    serial = tw.simulate(scenario)
    assert serial.wheel_force.min() < -1.0  # the contact acted: its state mattered
    for result in run_in_threads(lambda: tw.simulate(scenario), 4):
        assert_same_run(result, serial)


def test_one_paper_controller_and_one_python_environment_shared_by_four_threads():
    scenario = short_paper().replace(controller=tw.PaperController(short_paper().controller),
                                     environment=PythonContact())
    serial = tw.simulate(scenario)
    assert serial.wheel_force.min() < -1.0
    for result in run_in_threads(lambda: tw.simulate(scenario), 4):
        assert_same_run(result, serial)
    assert math.isnan(scenario.environment.surface)  # the instance given was never written


def test_the_python_contact_on_the_contact_state_equals_the_cpp_one():
    cpp = tw.simulate(short_paper())
    python = tw.simulate(short_paper().replace(environment=PythonContact()))
    np.testing.assert_allclose(python.q, cpp.q, rtol=0, atol=1e-12)
    np.testing.assert_allclose(python.wheel_force, cpp.wheel_force, rtol=0, atol=1e-9)


@pytest.mark.parametrize("controller", [lambda: tw.PaperController(short_paper().controller), Recorder],
                         ids=["PaperController", "python"])
def test_a_sweep_of_one_shared_controller_instance_gives_identical_rows(controller):
    scenario = short_paper(2.0).replace(controller=controller())
    table = tw.run_sweep([scenario] * 6, workers=2, progress=False)
    columns = [c for c in table.columns if c not in ("wall_time", "name")]
    assert table["error"].isna().all(), table["error"].tolist()
    for i in range(1, 6):
        assert table.loc[i, columns].equals(table.loc[0, columns]), table[columns]
    if isinstance(scenario.controller, Recorder):
        assert scenario.controller.calls == 0  # every run updated its own copy


def test_mutating_the_scenario_during_a_run_changes_nothing_in_that_run():
    scenario = short_paper()
    expected = tw.simulate(scenario)
    started, mutated = threading.Event(), threading.Event()

    def pause_once(done: int, total: int) -> None:  # called by the run, under the GIL
        if not started.is_set():
            started.set()
            assert mutated.wait(timeout=60)

    outcome: dict = {}
    worker = threading.Thread(target=lambda: outcome.update(result=tw.simulate(scenario, progress=pause_once)))
    worker.start()
    assert started.wait(timeout=60)
    # The run is parked after 1000 samples; change everything it reads.
    scenario.options.sensor_faults = [tw.SensorFault(coordinate=1, start_time=0.0, mode="nan")] * 50
    scenario.options.noise.seed = 12
    scenario.options.duration = 1.0
    scenario.plant.robot.wheel_radius = 0.3
    scenario.environment = tw.ConstantWheelForce(-50.0, 0.0)
    scenario.floor = tw.FloorProfile().add_step(0.05, 0.02)
    scenario.controller.wheel.kp = 1.0
    mutated.set()
    worker.join()
    assert_same_run(outcome["result"], expected)


def test_a_python_controller_that_cannot_be_copied_is_refused_naming_it():
    class Locked(Recorder):
        def __init__(self):
            super().__init__()
            self.lock = threading.Lock()

    scenario = short_paper(0.1).replace(controller=Locked())
    with pytest.raises(TypeError, match=r"scenario.controller \(Locked\) cannot be copied for the run"):
        tw.simulate(scenario)


def test_a_subclass_of_a_builtin_environment_is_refused_rather_than_shared():
    class Louder(tw.ConstantWheelForce):
        pass

    scenario = short_paper(0.1).replace(environment=Louder(-1.0, 0.0))
    with pytest.raises(TypeError, match=r"scenario.environment \(Louder\) subclasses the built-in ConstantWheelForce"):
        tw.simulate(scenario)


def test_a_copyable_python_environment_with_its_own_deepcopy_is_copied_by_it():
    class Counted(PythonContact):
        copies = 0

        def __deepcopy__(self, memo):
            type(self).copies += 1
            return Counted()

    tw.simulate(short_paper(0.1).replace(environment=Counted()))
    assert Counted.copies == 1


def test_the_contact_acts_with_the_plants_wheel_radius_across_a_grid():
    from twowheel.sweep import grid  # the module's grid (tw.sweep is the function)

    runs = tw.run_sweep(grid(short_paper(), {"plant.robot.wheel_radius": [0.2, 0.25]}), progress=False,
                    keep_results=True)
    for radius, result in zip((0.2, 0.25), runs["result"]):
        window = (result.time >= 4.5) & (result.time < 5.0)
        x = result.wheel_centre[:, 0]
        assert result.wheel_centre[0, 1] == radius  # the plant's radius, on the level floor
        start = np.flatnonzero(window)[0]
        penetration = x[window] - x[start]  # surface at the front at 4.5 s: x + R − (x(4.5) + R)
        rate = radius * (result.dq[window, 0] + result.dq[window, 1])
        law = np.where(penetration > 0.0,
                       np.minimum(0.0, -(6000.0 * penetration + 600.0 * np.minimum(1.0, penetration / 1e-3) * rate)),
                       0.0)
        assert np.min(law) < -1.0
        # With a 0.2 m contact on a 0.25 m plant, as before, x and ẋ were 20 % short: −13 N off.
        np.testing.assert_allclose(result.wheel_force[window], law, rtol=0, atol=1e-9)


def test_the_environments_repr_evaluates_to_an_equal_environment():
    for environment in (tw.FreeFloor(), tw.ConstantWheelForce(-10.0, 3.0),
                        tw.SpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=0.57),
                        tw.SpringDamperContact.paper_injection(),
                        tw.ReferenceSpringDamperContact(6000.0, 600.0, start_time=4.5, end_time=5.0, surface=0.57),
                        tw.ReferenceSpringDamperContact.paper_injection()):
        text = repr(environment)
        again = eval(text, {"nan": math.nan, "inf": math.inf, **vars(tw)})
        assert repr(again) == text and type(again) is type(environment)
        assert pickle_round_trip(environment) == text
    assert repr(tw.SpringDamperContact.paper_injection()) == (
        "SpringDamperContact(stiffness=6000.0, damping=600.0, start_time=4.5, end_time=5.0, surface=nan)")
    assert repr(tw.ContactState.level(0.2, 1.0, 0.5)) == (
        "ContactState(axle_position=(0.2, 0.2), axle_velocity=(0.1, 0.0), floor_point=(0.2, 0.0), "
        "wheel_radius=0.2, wedged=False, reference_position=nan, reference_velocity=nan)")


def pickle_round_trip(environment) -> str:
    import pickle

    return repr(pickle.loads(pickle.dumps(environment)))


def test_the_deprecated_radius_is_ignored_with_a_warning_and_gives_the_same_run():
    with pytest.warns(DeprecationWarning, match="radius is ignored"):
        old = tw.SpringDamperContact(6000.0, 600.0, 0.3, 4.5, 5.0)
    with pytest.warns(DeprecationWarning, match="radius is ignored"):
        old_paper = tw.SpringDamperContact.paper_injection(0.3)
    new = tw.SpringDamperContact.paper_injection()
    assert repr(old) == repr(old_paper) == repr(new)
    assert copy.deepcopy(old) is not old and repr(copy.deepcopy(old)) == repr(new)


class ArrayForce(tw.Environment):
    def wheel_force(self, time, q, dq, contact):
        return np.zeros(2)


def test_an_environment_returning_an_array_is_a_type_error_naming_the_method():
    with pytest.raises(TypeError, match=r"ArrayForce.wheel_force must return a float \(N\), got ndarray"):
        tw.simulate(short_paper(0.1).replace(environment=ArrayForce()))


def test_an_environment_of_the_older_three_argument_form_runs_as_before():
    class OldDrag(tw.Environment):
        def sample(self, time, q, dq):
            self.on = time >= 0.05

        def wheel_force(self, time, q, dq):
            return -10.0 if getattr(self, "on", False) else 0.0

    old = tw.simulate(short_paper(0.2).replace(environment=OldDrag()))
    new = tw.simulate(short_paper(0.2).replace(environment=tw.ConstantWheelForce(-10.0, 0.05)))
    assert_same_run(old, new)


def test_an_environment_without_wheel_force_is_a_type_error_naming_it():
    class Forgetful(tw.Environment):
        pass

    with pytest.raises(TypeError, match=r"Forgetful must define wheel_force\(time, q, dq, contact\)"):
        tw.simulate(short_paper(0.1).replace(environment=Forgetful()))


# A Python controller that delegates to a PaperController it holds (its run state).
HoldsPaperController = interrupt_child.Delegating


def test_a_python_controller_holding_a_paper_controller_is_copied_per_run_with_it():
    scenario = short_paper()
    native = tw.simulate(scenario)
    scenario.controller = HoldsPaperController()
    # The held PaperController is deep-copied for each run (it used to refuse: "cannot pickle"),
    # so one instance serves concurrent runs, each the native controller's run bitwise.
    for result in run_in_threads(lambda: tw.simulate(scenario), 3):
        assert_same_run(result, native)


def test_a_paper_controller_copy_is_a_separate_controller_and_a_subclass_must_copy_itself():
    original = tw.PaperController()
    measurement = tw.Measurement(0.0, [0.0, 0.05, 0.8, -1.4, 0.6], np.zeros(5))
    original.reset(measurement)
    twin = copy.deepcopy(original)
    assert type(twin) is tw.PaperController and twin is not original
    step = tw.Measurement(1e-3, [0.0, 0.05, 0.8, -1.4, 0.6], np.zeros(5))
    np.testing.assert_array_equal(twin.update(step), original.update(step))  # same state, copied

    class Tuned(tw.PaperController):
        pass

    with pytest.raises(TypeError, match="Tuned subclasses PaperController: define its own __copy__"):
        copy.copy(Tuned())


def test_what_a_controller_was_given_refuses_writes_instead_of_dropping_them():
    measurement = tw.Measurement(0.0, np.zeros(5), np.zeros(5))
    for name in ("q", "dq"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(measurement, name)[0] = 1.0
    balance = tw.BalanceController(tw.BalanceGains(), 1e-3)
    with pytest.raises(AttributeError, match="read-only copy"):
        balance.gains.kpd = 1.0
    assert balance.gains == tw.BalanceGains()
