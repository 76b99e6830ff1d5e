"""The result's python-control shape: labelled states, inputs and outputs, the names of earlier
versions as views of them, to_pandas from the labels, plot's artists, a short repr, and the
signals a Python controller declares."""

import pickle

import numpy as np
import pytest

import twowheel as tw

STATES = ["theta_w", "theta_0", "theta_1", "theta_2", "theta_3",
          "dtheta_w", "dtheta_0", "dtheta_1", "dtheta_2", "dtheta_3"]
PAPER_SIGNALS = ["reference_position", "body_angle_command", "wheel_position_command",
                 "reaction_torque_estimate", "environment_force_estimate", "compliance_position",
                 "disturbance_estimate_wheel", "disturbance_estimate_arm_1",
                 "disturbance_estimate_arm_2", "disturbance_estimate_arm_3",
                 "cog_command_x", "cog_command_z", "pendulum_length", "pendulum_angle",
                 "wheel_reference_position", "wheel_reference_velocity",
                 "pendulum_acceleration", "reference_clock_rate", "load_integral"]


@pytest.fixture(scope="module")
def result():
    scenario = tw.paper_scenario()
    scenario.options.duration = 2.5  # into the motion profile (from 2 s)
    return tw.simulate(scenario)


def test_the_shape_is_python_controls_one_row_per_label(result):
    n = result.time.size
    assert n == 2501
    assert result.state_labels == STATES
    assert result.input_labels == ["current_wheel", "current_arm_1", "current_arm_2", "current_arm_3"]
    assert result.output_labels[-len(PAPER_SIGNALS):] == PAPER_SIGNALS
    assert result.output_labels[:2] == ["measured_theta_w", "measured_theta_0"]
    assert result.states.shape == (10, n) and result.inputs.shape == (4, n)
    assert result.outputs.shape == (len(result.output_labels), n)
    assert (result.nstates, result.ninputs, result.noutputs) == (10, 4, len(result.output_labels))
    labels = result.state_labels + result.input_labels + result.output_labels
    assert len(set(labels)) == len(labels)


def test_the_names_of_earlier_versions_are_views_of_the_labelled_rows(result):
    n = result.time.size
    assert result.q.shape == (n, 5) and result.dq.shape == (n, 5)
    assert np.shares_memory(result.q, result.states) and np.shares_memory(result.dq, result.states)
    np.testing.assert_array_equal(result.q[:, 1], result.states[STATES.index("theta_0")])
    np.testing.assert_array_equal(result.dq[:, 4], result.states[STATES.index("dtheta_3")])
    np.testing.assert_array_equal(result.currents, result.inputs.T)
    out = dict(zip(result.output_labels, result.outputs))
    for old, labels in {
        "measured_q": [f"measured_theta_{j}" for j in "w0123"],
        "motor_torques": ["motor_torque_wheel", "motor_torque_arm_1", "motor_torque_arm_2", "motor_torque_arm_3"],
        "wheel_centre": ["wheel_centre_x", "wheel_centre_z"],
        "floor_force": ["floor_force_x", "floor_force_z"],
        "cog": ["cog_x", "cog_z"],
        "arm_cog": ["arm_cog_x", "arm_cog_z"],
        "disturbance_estimates": PAPER_SIGNALS[6:10],
        "arm_cog_command": ["cog_command_x", "cog_command_z"],
    }.items():
        value = getattr(result, old)
        assert value.shape == (n, len(labels)), old
        np.testing.assert_array_equal(value, np.stack([out[label] for label in labels], axis=1), err_msg=old)
        assert np.shares_memory(value, result.outputs), old
    for label in PAPER_SIGNALS + ["wheel_force", "floor_normal_force", "wheel_position"]:
        np.testing.assert_array_equal(getattr(result, label), out[label], err_msg=label)
    np.testing.assert_array_equal(result.wheel_force_estimate, -out["environment_force_estimate"])
    np.testing.assert_array_equal(result.wedged, out["wedged"] > 0.5)
    assert result.wedged.dtype == bool
    np.testing.assert_array_equal(result.theta_0, result.body_angle)
    assert result.q is result.q  # one array per name: `t, q = result` relies on it
    # The motion starts at 2 s: no reference before, a reference after.
    assert np.isnan(result.reference_position[result.time < 2.0]).all()
    assert np.isfinite(result.reference_position[result.time >= 2.0]).all()


def test_the_travel_is_logged_with_the_plants_own_radius(result):
    radius = tw.paper_scenario().plant.robot.wheel_radius
    np.testing.assert_array_equal(result.wheel_position, radius * (result.q[:, 0] + result.q[:, 1]))


def test_an_unknown_name_raises_attribute_error_naming_it(result):
    with pytest.raises(AttributeError, match="no attribute or signal 'wheel_forse'"):
        result.wheel_forse  # noqa: B018


def test_to_pandas_names_every_column_by_its_label(result):
    frame = result.to_pandas()
    assert list(frame.columns) == result.state_labels + result.input_labels + result.output_labels
    assert frame.index.name == "time (s)"
    np.testing.assert_array_equal(frame["dtheta_0"].to_numpy(), result.dq[:, 1])
    np.testing.assert_array_equal(frame["current_wheel"].to_numpy(), result.currents[:, 0])
    np.testing.assert_array_equal(frame["pendulum_angle"].to_numpy(), result.pendulum_angle)
    assert not any(name.startswith("dq[") for name in frame.columns)


def test_plot_returns_its_lines_axes_and_figure(result):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drawn = result.plot()
    try:
        assert len(drawn.axes) == 3 and drawn.figure is drawn.axes[0].figure
        assert [len(lines) for lines in drawn.lines] == [2, 1, 3]
        np.testing.assert_array_equal(drawn.lines[0][0].get_ydata(), result.body_angle)
        np.testing.assert_array_equal(drawn.lines[2][1].get_ydata(), result.wheel_force_estimate)
        np.testing.assert_array_equal(drawn.lines[2][2].get_ydata(), result.wheel_load_force)
        assert drawn[0] is drawn.axes[0] and list(drawn) == list(drawn.axes)  # as the axes were
    finally:
        plt.close(drawn.figure)
    with pytest.raises(TypeError, match="ax must hold 3 matplotlib Axes .*, got object"):
        result.plot(ax=[object()])
    with pytest.raises(TypeError, match="ax must hold 3 matplotlib Axes .*, got int"):
        result.plot(ax=5)
    figure, row = plt.subplots(1, 2)
    with pytest.raises(ValueError, match="ax must hold 3 axes .*, got 2"):
        result.plot(ax=row)
    plt.close(figure)
    # Stacked with a shared x, time labels the bottom axis only; side by side, every axis.
    assert [a.get_xlabel() for a in result.plot().axes] == ["", "", "time (s)"]
    figure, row = plt.subplots(1, 3)
    assert [a.get_xlabel() for a in result.plot(ax=row).axes] == ["time (s)"] * 3
    plt.close("all")


def test_the_repr_is_a_few_lines(result):
    text = repr(result)
    assert len(text.splitlines()) == 4 and len(text) < 500, text
    assert text.startswith("SimulationResult('paper': completed, 2501 samples")
    assert f"outputs ({result.noutputs})" in text and result.output_labels[-1] in text


def test_a_pickled_result_keeps_its_values_and_labels(result):
    clone = pickle.loads(pickle.dumps(result))
    assert clone.output_labels == result.output_labels
    np.testing.assert_array_equal(clone.outputs, result.outputs)
    np.testing.assert_array_equal(clone.q, result.q)
    np.testing.assert_array_equal(clone.arm_cog_command, result.arm_cog_command)


class SignalController(tw.Controller):
    """Zero currents; logs the measured body angle doubled and the sample count."""

    def __init__(self, names=("double_body_angle", "samples"), values=None):
        super().__init__()
        self.names, self.values, self.count, self.angle = names, values, 0, 0.0

    def sample_time(self):
        return 1e-3

    def reset(self, measurement):
        self.count = 0

    def update(self, measurement):
        self.count += 1
        self.angle = measurement.q[1]
        return [0.0, 0.0, 0.0, 0.0]

    def signal_names(self):
        return self.names

    def signals(self):
        return self.values if self.values is not None else [2.0 * self.angle, float(self.count)]


def short(controller):
    scenario = tw.paper_scenario().replace(controller=controller)
    scenario.options.duration = 0.05
    return scenario


def test_a_python_controller_declares_and_logs_its_own_signals():
    result = tw.simulate(short(SignalController()))
    assert result.output_labels[-2:] == ["double_body_angle", "samples"]
    np.testing.assert_array_equal(result.double_body_angle, 2.0 * result.measured_q[:, 1])
    np.testing.assert_array_equal(result.samples, np.arange(1, result.time.size + 1))
    assert "samples" in result.to_pandas()
    # The paper controller's signals are not there: all NaN, as before named signals.
    assert np.isnan(result.body_angle_command).all() and np.isnan(result.disturbance_estimates).all()
    assert result.disturbance_estimates.shape == (result.time.size, 4)
    assert SignalController().signal_names() == ("double_body_angle", "samples")


def test_a_controllers_signals_are_read_from_cpp_and_python_alike():
    config = tw.paper_scenario().controller
    controller = tw.PaperController(config)
    assert controller.signal_names() == PAPER_SIGNALS
    assert np.isnan(controller.signals()).all()  # before the first update
    plain = SignalController(names=())
    assert plain.signal_names() == () and plain.signals() == [2.0 * 0.0, 0.0]
    assert tw.Controller.signals(plain).shape == (0,)


@pytest.mark.parametrize(
    ("controller", "error", "message"),
    [
        (SignalController(names=("a", "a")), ValueError, r"signal_names\(\)\[1\] = 'a' repeats signal_names\(\)\[0\]"),
        (SignalController(names=("a", "")), ValueError, r"signal_names\(\)\[1\] must not be empty"),
        (SignalController(names=("wheel_force",)), ValueError, "is a label of the log's own"),
        (SignalController(names="ab"), TypeError, r"signal_names\(\) must return a sequence of str, got str"),
        (SignalController(names=("a", 3)), TypeError, r"signal_names\(\)\[1\] must be a str, got int"),
        (SignalController(values=[1.0]), ValueError, "the values returned by signals"),
        (SignalController(values="x"), TypeError, "the values returned by signals"),
    ],
    ids=["repeated", "empty", "reserved", "str", "not-str", "too-few-values", "not-numbers"],
)
def test_bad_signal_declarations_raise_naming_the_method_and_the_value(controller, error, message):
    with pytest.raises(error, match=message):
        tw.simulate(short(controller))


def test_declaring_signals_without_signals_method_is_a_clear_type_error():
    class Declares(tw.Controller):
        def sample_time(self):
            return 1e-3

        def reset(self, measurement):
            pass

        def update(self, measurement):
            return [0.0] * 4

        def signal_names(self):
            return ["a"]

    with pytest.raises(TypeError, match=r"must define signals\(\)"):
        tw.simulate(short(Declares()))


def test_same_seed_gives_bitwise_the_same_signals():
    scenario = tw.paper_scenario()
    scenario.options.duration = 0.5
    noise = tw.SensorNoise()
    noise.angle_std, noise.seed = [1e-4] * 5, 7
    scenario.options.noise = noise  # (a nested field's getter returns a copy)
    a, b = tw.simulate(scenario), tw.simulate(scenario)
    np.testing.assert_array_equal(a.outputs, b.outputs)


def test_the_results_strided_columns_reach_the_bindings_as_their_values(result):
    # Every column of the result steps a whole sample in the log; a binding that read its
    # argument's memory as contiguous would read other channels (the controller's NaNs).
    x = result.wheel_centre[:, 0]
    assert not x.flags.c_contiguous
    floor = tw.FloorProfile().add_step(0.01, 0.004)
    np.testing.assert_array_equal(floor.height(x), floor.height(np.ascontiguousarray(x)))
    friction = tw.JointFriction.symmetric(0.96, 13.6)
    rate = result.dq[:, 0]
    np.testing.assert_array_equal(friction.torque(rate), friction.torque(np.ascontiguousarray(rate)))
    path = tw.CentrePath(floor, 0.2)
    np.testing.assert_array_equal(path.centre(x), path.centre(np.ascontiguousarray(x)))
