// The controller's configuration, the controller interface (subclassable from Python), the
// plant, and simulate(). The environments are in bind_environments.cpp.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/control/paper_controller.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/cancel_token.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel::bindings {

namespace {

// Numpy views of the log `owner` holds, with `owner` as the array's base so the log lives as
// long as the view: a channel as (n,); a group of k channels as (k, n), python-control's
// orientation (the log is sample-major, so both step a whole sample along time).
py::array_t<double> log_view(const py::object& owner, const SimulationLog::Vector& channel) {
  if (channel.size() == 0) return py::array_t<double>(0);
  return py::array_t<double>({channel.size()},
                             {static_cast<py::ssize_t>(channel.innerStride() * sizeof(double))},
                             channel.data(), owner);
}

py::array_t<double> log_view(const py::object& owner, const SimulationLog::Table& channels) {
  const py::ssize_t rows = channels.cols(), samples = channels.rows();
  if (channels.size() == 0) return py::array_t<double>({rows, samples});
  return py::array_t<double>({rows, samples},
                             {static_cast<py::ssize_t>(sizeof(double)),
                              static_cast<py::ssize_t>(channels.outerStride() * sizeof(double))},
                             channels.data(), owner);
}

// Python subclasses of Controller. Each call into Python takes the GIL (simulate() runs
// without it), so a Python controller costs a GIL round trip per sample.
class PyController : public Controller, public py::trampoline_self_life_support {
 public:
  std::unique_ptr<Controller> clone() const override;
  double sample_time() const override {
    py::gil_scoped_acquire gil;
    py::object value = required("sample_time", "sample_time()")();
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))) {
      throw py::type_error("sample_time() must return a number (s), got " +
                           std::string(py::str(py::type::handle_of(value).attr("__name__"))) + " " +
                           std::string(py::repr(value)));
    }
    return value.cast<double>();
  }
  void reset(const Measurement& measurement) override {
    py::gil_scoped_acquire gil;
    required("reset", "reset(measurement)")(measurement);
  }
  Vector4 update(const Measurement& measurement) override {
    py::gil_scoped_acquire gil;
    py::object currents = required("update", "update(measurement)")(measurement);
    return to_vector(currents, "the currents returned by update", 4);
  }
  // Named signals: signal_names() once per run, signals() once per sample after update().
  std::vector<std::string> signal_names() const override {
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(static_cast<const Controller*>(this), "signal_names");
    if (!override) return {};
    py::object names = override();
    const auto type_name = [](const py::handle& value) {
      return std::string(py::str(py::type::handle_of(value).attr("__name__")));
    };
    if (!py::isinstance<py::sequence>(names) || py::isinstance<py::str>(names)) {
      throw py::type_error("signal_names() must return a sequence of str, got " + type_name(names));
    }
    const auto items = names.cast<py::sequence>();
    std::vector<std::string> result;
    for (std::size_t i = 0; i < items.size(); ++i) {
      py::object item = items[i];
      if (!py::isinstance<py::str>(item)) {
        throw py::type_error("signal_names()[" + std::to_string(i) + "] must be a str, got " +
                             type_name(item));
      }
      result.push_back(item.cast<std::string>());
    }
    return result;
  }

 private:
  // The subclass's method, or a TypeError naming it: a missing method is the subclass's
  // mistake, not a call of a pure virtual function. Called with the GIL held.
  py::function required(const char* name, const char* signature) const {
    py::function override = py::get_override(static_cast<const Controller*>(this), name);
    if (!override) {
      throw py::type_error(std::string("Controller subclasses must define ") + signature +
                           " (sample_time(), reset(measurement) and update(measurement))");
    }
    return override;
  }

 public:
  void write_signals(SignalValues values) const override {
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(static_cast<const Controller*>(this), "signals");
    if (!override) {
      throw py::type_error(
          "a Controller subclass that declares signal_names() must define "
          "signals() returning one value per name");
    }
    values = to_vector(override(), "the values returned by signals()", values.size());
  }
};

// A run's handle on a Python controller: forwards to the object (kept alive by the caller of
// simulate) rather than copying it. twowheel.simulate has already given the run its own copy,
// made under the GIL by the Python rules (simulation._copy_for_run: the class's __deepcopy__,
// or a fresh instance with a deep copy of its attributes), which clone(), called by simulate()
// without the GIL, cannot apply; copying again here would copy every run twice.
class ForwardToPythonController : public Controller {
 public:
  explicit ForwardToPythonController(Controller& target) : target_(&target) {}
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<ForwardToPythonController>(*this);
  }
  double sample_time() const override { return target_->sample_time(); }
  void reset(const Measurement& measurement) override { target_->reset(measurement); }
  Vector4 update(const Measurement& measurement) override { return target_->update(measurement); }
  std::vector<std::string> signal_names() const override { return target_->signal_names(); }
  void write_signals(SignalValues values) const override { target_->write_signals(values); }

 private:
  Controller* target_;
};

std::unique_ptr<Controller> PyController::clone() const {
  return std::make_unique<ForwardToPythonController>(const_cast<PyController&>(*this));
}

py::object copy_of_paper_controller(const py::object& self) {
  const py::handle exact = py::type::of<PaperController>();
  if (!py::type::handle_of(self).is(exact)) {
    throw py::type_error(detail::type_name(self) +
                         " subclasses PaperController: define its own __copy__ and "
                         "__deepcopy__ (the C++ part alone would lose the subclass)");
  }
  return py::cast(PaperController(self.cast<const PaperController&>()));
}

// A measurement is what was sensed: its arrays are copies that refuse writes, rather than
// copies whose writes would silently reach nothing.
py::array_t<double> read_only_copy(const Vector5& values) {
  py::array_t<double> array(5, values.data());
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

void bind_controllers(py::module_& m) {
  py::class_<Measurement>(m, "Measurement", R"doc(
What a controller sees at a sample: ``time`` (s), ``q`` (5,) rad and ``dq`` (5,) rad/s from the
robot's sensors (with the scenario's noise), never the plant's true state.
)doc")
      .def(py::init([](double time, const ArrayLike& q, const ArrayLike& dq) {
             return Measurement{time, to_vector5(q, "q"), to_vector5(dq, "dq")};
           }),
           py::arg("time"), py::arg("q"), py::arg("dq"))
      .def_readonly("time", &Measurement::time, "s.")
      .def_property_readonly(
          "q", [](const Measurement& self) { return read_only_copy(self.q); },
          "(5,) rad, a read-only array.")
      .def_property_readonly(
          "dq", [](const Measurement& self) { return read_only_copy(self.dq); },
          "(5,) rad/s, a read-only array.");

  StructBinder<PaperControllerConfig> config(m, "PaperControllerConfig", R"doc(
Everything the paper's controller is configured by; defaults are Tables 5-7 where the paper
gives a value and the documented choices elsewhere (docs/controller.md).
)doc");
  config.doc("sample_time", "Ts, s.")
      .doc("model", "The controller's nominal RobotParams.")
      .doc("balance", "BalanceGains.")
      .doc("wheel", "WheelGains.")
      .doc("compliance", "ComplianceParams.")
      .doc("arm", "ArmCogGains.")
      .doc("motion", "MotionProfile.")
      .doc("motion_gains", "MotionGains.")
      .doc("dob_gain", "g_ob, rad/s.")
      .doc("rtob_gain", "g_reac, rad/s.")
      .doc("nominal_inertias", "Mn per motor (wheel, arm 1-3), kg·m²; 0: automatic.")
      .doc("nominal_torque_constants", "Ktn per motor, N·m/A.")
      .doc("current_limits", "A per motor.")
      .doc("disturbance_compensation", "Feed the DOB estimates back.")
      .doc("rtob_friction", "The identified wheel friction the RTOB removes.")
      .doc("rtob_interactive_torque", "Remove τ_int (from the model) in the RTOB.")
      .doc("pendulum_interaction", "The θ̈_d term of (15).")
      .doc("arm_cog_control", "The arm's COG task (False: hold the joints).")
      .doc("pseudo_differentiation",
           "Derivatives of measured signals (joint accelerations, θ̇_d and θ̈_d of (15)) through "
           "pseudo-differentiators s·g/(s + g); False: raw backward differences (before issue 15).")
      .doc("differentiator_cutoff", "g of those pseudo-differentiators, rad/s, below π/Ts.")
      .doc("wheel_reaction_lean",
           "The lean for an acceleration with the wheel motor's reaction on the body "
           "(M10·a/R = g·Σm·x_COG); False: the cart model's atan(a·z/(g·l0)) (before issue 15).")
      .doc("obstacle_reference",
           "What the controller publishes as (53)'s x^ref (signals wheel_reference_position, "
           "wheel_reference_velocity): 'acceleration' (ẍ^ref of (25) integrated twice, the "
           "default), 'motion' (the motion profile's reference) or 'compliance' (x_cmd − x_e).")
      .custom(
          "obstacle_reference",
          [](const PaperControllerConfig& self) {
            return py::object(py::str(to_string(self.obstacle_reference)));
          },
          [](PaperControllerConfig& self, py::handle value) {
            if (!py::isinstance<py::str>(value)) {
              throw py::type_error(
                  "obstacle_reference must be a str, 'acceleration', 'motion' or 'compliance', "
                  "got " +
                  std::string(py::str(py::type::handle_of(value).attr("__name__"))));
            }
            self.obstacle_reference =
                obstacle_reference_from_string(value.cast<std::string>(), "obstacle_reference");
          })
      .finish();
  config.cls().def_static("robot_design", &PaperControllerConfig::robot_design, R"doc(
The controller designed on the corrected model for a real robot (issue 15, docs/controller.md),
the defaults since issue 15: ``BalanceGains.robot_default()``, pseudo-differentiation at
100 rad/s, the lean with the wheel's reaction and ``MotionGains.robot_design()`` (the waiting
reference, the load integral). Set ``model`` to the plant's.
)doc");
  config.cls().def_static("robot_design_without_integral",
                          &PaperControllerConfig::robot_design_without_integral, R"doc(
``robot_design()`` with ``MotionGains.robot_design_without_integral()``: the default of issue 15
before the motion loop's load integral.
)doc");
  config.cls().def_static("cart_model_design", &PaperControllerConfig::cart_model_design, R"doc(
The defaults before issue 15, everything designed on the cart model (13), which does not hold
for this robot (docs/errata.md): ``BalanceGains.default_design()`` (Kpd = 108.6, Kvd = 12.2), raw
backward differences, the cart model's lean, ``MotionGains.cart_model_default()`` (no waiting).
)doc");
  config.cls().def_static("paper_printed", &PaperControllerConfig::paper_printed, R"doc(
``cart_model_design()`` with Table 7's printed balance gains (``BalanceGains.paper_printed()``,
Kpd = 10.5, Kvd = 27.2), which cannot balance the corrected model: the paper's values by name.
)doc");
  config.cls().def("validate", &PaperControllerConfig::validate,
                   "Raise ValueError naming the first invalid field.");

  py::classh<Controller, PyController>(m, "Controller", R"doc(
A sampled controller the simulator runs. Subclass it in Python and define
``sample_time()`` (s), ``reset(measurement)`` and ``update(measurement)`` returning the four
motor currents (A: wheel, arm 1-3). Each call into Python costs a GIL round trip per sample.
)doc")
      .def(py::init<>())
      .def("sample_time", &Controller::sample_time, "Ts, s.")
      .def("reset", &Controller::reset, py::arg("measurement"), R"doc(
Called once with the first measurement.

Parameters
----------
measurement : Measurement
)doc")
      .def("update", &Controller::update, py::arg("measurement"), R"doc(
One sample.

Parameters
----------
measurement : Measurement

Returns
-------
numpy.ndarray, shape (4,)
    Current references, A.
)doc")
      .def("signal_names", &Controller::signal_names, R"doc(
The names of the signals the controller logs (none unless overridden), read once per run
before ``reset``: they label the result's outputs after the plant's, so each must be a
non-empty str, unique, and none of the result's own labels.

Returns
-------
list of str
)doc")
      .def(
          "signals",
          [](const Controller& self) {
            const std::size_t count = self.signal_names().size();
            Eigen::VectorXd values = Eigen::VectorXd::Constant(
                static_cast<Eigen::Index>(count), std::numeric_limits<double>::quiet_NaN());
            if (count > 0) self.write_signals(values);
            return values;
          },
          R"doc(
The values of the signals after the last ``update``, one per name of ``signal_names()`` (NaN
for a value not written). A Python subclass that declares signal names overrides this; the
simulator calls it once per sample after ``update``, a second GIL round trip.

Returns
-------
numpy.ndarray, shape (len(signal_names()),)
)doc");

  py::classh<PaperController, Controller>(m, "PaperController", R"doc(
The paper's controller (Fig. 5-6): balance (15), compliant wheel PD (25) with the RTOB,
the arm COG task (32)-(36) with the workspace observer, the motion loop, DOB acceleration
control of every motor.

Parameters
----------
config : PaperControllerConfig, optional
)doc")
      .def(py::init([](const std::optional<PaperControllerConfig>& configuration) {
             return PaperController(configuration.value_or(PaperControllerConfig{}));
           }),
           py::arg("config") = py::none())
      .def_property_readonly(
          "config", [](const PaperController& self) { return frozen_copy(self.config()); },
          "A read-only copy of the configuration (writes raise AttributeError).")
      // A copy carries the whole run state (observers, filters, the motion reference), so a
      // Python controller may hold one and still be copied for each run. A Python subclass has
      // state of its own, which only it knows how to copy.
      .def("__copy__", [](const py::object& self) { return copy_of_paper_controller(self); })
      .def(
          "__deepcopy__",
          [](const py::object& self, const py::dict&) { return copy_of_paper_controller(self); },
          py::arg("memo"))
      .def_property_readonly(
          "nominal_inertias",
          [](const PaperController& self) {
            const auto& n = self.nominal_inertias();
            return py::make_tuple(n[0], n[1], n[2], n[3]);
          },
          "Mn per motor in use after reset, kg·m².")
      .def("__repr__", [](const PaperController& self) {
        // The key parameters only: the whole configuration's repr runs to kilobytes.
        const PaperControllerConfig& c = self.config();
        const auto number = [](double x) { return py::repr(py::float_(x)).cast<std::string>(); };
        const auto flag = [](bool b) { return std::string(b ? "True" : "False"); };
        return "PaperController(sample_time=" + number(c.sample_time) +
               ", kpd=" + number(c.balance.kpd) + ", kvd=" + number(c.balance.kvd) +
               ", kp=" + number(c.wheel.kp) + ", kv=" + number(c.wheel.kv) +
               ", compliance=" + flag(c.compliance.enabled) +
               ", arm_cog_control=" + flag(c.arm_cog_control) +
               ", disturbance_compensation=" + flag(c.disturbance_compensation) + ")";
      });
}

#undef TWOWHEEL_GEOMETRY_DOC

void bind_plant_and_run(py::module_& m) {
  StructBinder<PlantParams> plant(m, "PlantParams", R"doc(
The plant: the robot's rigid-body parameters and one ActuatorParams per motor (wheel, arm 1-3).
``PlantParams.paper()`` is the default of the paper scenario (docs/controller.md).
)doc");
  plant.doc("robot", "RobotParams.")
      .doc("actuators",
           "Tuple of 4 ActuatorParams (wheel, arm 1-3), views of the plant's; assign a whole "
           "sequence to replace them.")
      .finish();
  plant.cls().def_static("paper", &PlantParams::paper, "The paper scenario's plant.");

  StructBinder<SensorNoise> noise(m, "SensorNoise", R"doc(
Gaussian sensor noise per coordinate, from its own seeded generator (the same sequence on every
machine).
)doc");
  noise.doc("angle_std", "(5,) rad.")
      .doc("rate_std", "(5,) rad/s.")
      .doc("seed", "Seed of the generator.")
      .finish();
  noise.cls().def_static("realistic", &SensorNoise::realistic, py::arg("seed") = 0, R"doc(
The noise of the ``realistic`` sensors: on the body (index 1) a BMI088-class MEMS gyro's
0.014 °/s/√Hz over the 500 Hz band of a 1 kHz sample (rate_std 5.5e-3 rad/s) and 1e-3 rad on
the IMU's fused inclination; none on the encoders, whose error is their quantization.

Parameters
----------
seed : int
    Seed of the generator.
)doc");

  StructBinder<SensorModel> sensors(m, "SensorModel", R"doc(
What the sensors are besides their noise, per coordinate of q = (θw, θ0, θ1, θ2, θ3); the
default is ideal (the paper reproduction). Applied in this order: the angle plus ``angle_bias``
and the noise, quantized to ``encoder_counts`` per revolution (the nearest count); the rate
plus ``rate_bias`` and the noise or, with ``rates_from_counts``, the pseudo-derivative of the
quantized angle; everything ``delay`` old; then the SensorFaults. ``SensorModel.realistic()``
is a real robot's (docs/controller.md, "Sensors").
)doc");
  sensors
      .doc("encoder_counts",
           "(5,) counts per revolution, whole numbers > 0, or inf (not quantized).")
      .doc("rates_from_counts",
           "The quantized coordinates' rates from their counts through a pseudo-differentiator.")
      .doc("rate_cutoff", "g of that pseudo-differentiator, rad/s, below π/Ts.")
      .doc("angle_bias", "(5,) rad, constant offsets (index 1: the IMU's inclination).")
      .doc("rate_bias", "(5,) rad/s, constant offsets (index 1: the gyro's).")
      .doc("delay", "s: 0 or a whole number of the controller's samples.")
      .finish();
  sensors.cls()
      .def_static("realistic", &SensorModel::realistic, R"doc(
17-bit encoders (131072 counts/rev) on the four motors with rates from their counts
(300 rad/s pseudo-differentiator); a gyro bias of 0.05 °/s and an inclination bias of 1e-3 rad
on the body; no delay. Its noise: ``SensorNoise.realistic()``.
)doc")
      .def("validate", &SensorModel::validate, py::arg("sample_time"), R"doc(
Raise ValueError naming the first invalid field and its value.

Parameters
----------
sample_time : float
    The controller's Ts, s.
)doc");
  m.def("quantize_angle", &quantize_angle, py::arg("angle"), py::arg("counts"), R"doc(
The angle an encoder of ``counts`` per revolution reports: the nearest multiple of 2π/counts.

Parameters
----------
angle : float
    rad.
counts : float
    Counts per revolution (inf: the angle itself).

Returns
-------
float
    rad.
)doc");

  StructBinder<SensorFault> fault(m, "SensorFault", R"doc(
A sensor fault on one coordinate, its angle and its rate, during ``[start_time, end_time)``:
``mode="freeze"`` holds the last good measurement (taken while no fault was active on that
coordinate), ``mode="nan"`` feeds NaN to the controller. The paper's controller rejects a NaN
measurement and the run ends with a SimulationError naming the step, the time, the signal and
the fault.
)doc");
  fault.doc("coordinate", "Index into q, 0..4 (1: the body's inclination sensor and gyro).")
      .doc("start_time", "s.")
      .doc("end_time", "s (inf: until the end of the run).")
      .doc("mode", "'freeze' or 'nan'.")
      .custom(
          "mode", [](const SensorFault& self) { return py::object(py::str(to_string(self.mode))); },
          [](SensorFault& self, py::handle value) {
            if (!py::isinstance<py::str>(value)) {
              throw py::type_error(
                  "mode must be a str, 'freeze' or 'nan', got " +
                  std::string(py::str(py::type::handle_of(value).attr("__name__"))));
            }
            const std::string mode = value.cast<std::string>();
            if (mode == "freeze") {
              self.mode = SensorFault::Mode::freeze;
            } else if (mode == "nan") {
              self.mode = SensorFault::Mode::nan;
            } else {
              throw py::value_error("mode must be 'freeze' or 'nan', got '" + mode + "'");
            }
          })
      .finish();
  fault.cls().def(
      "validate", [](const SensorFault& self) { self.validate(""); },
      "Raise ValueError naming the first invalid field.");

  StructBinder<SimulationOptions> options(m, "SimulationOptions", R"doc(
Duration, largest RK4 plant step (each sample interval takes ceil(Ts / plant_step) equal steps),
fall limit, initial state, sensor noise and sensor faults of a run.
)doc");
  options.doc("duration", "s.")
      .doc("plant_step",
           "The largest RK4 step, s: each sample interval Ts takes ceil(Ts / plant_step) equal "
           "steps (1e-3: one step per 1 ms sample).")
      .doc("fall_angle", "|θ0| beyond this ends the run, rad.")
      .doc("initial_q", "(5,) rad.")
      .doc("initial_dq", "(5,) rad/s.")
      .doc("noise", "SensorNoise.")
      .doc("sensor_faults",
           "Tuple of SensorFault, read-only copies; assign a whole sequence to change them.")
      .doc("contact", "ContactParams: rigid rolling (default) or the compliant contact.")
      .doc("sensors", "SensorModel: quantization, biases, rates from counts, delay.")
      .finish();
  options.cls().def("validate", &SimulationOptions::validate, py::arg("sample_time"), R"doc(
Raise ValueError naming the first invalid option.

Parameters
----------
sample_time : float
    The controller's sample time, s (at most 1e6 plant steps).
)doc");

  py::class_<SimulationLog> log(m, "SimulationLog", R"doc(
The raw log of a run, sampled at the controller's instants, in python-control's orientation:
one row per channel. Every array property is a view of the log's memory (no copy; it keeps the
log alive). :func:`twowheel.simulate` wraps it in a SimulationResult.
)doc");
  // Views, not copies: a 10 s run's log is 56 channels of 10⁴ samples, and copying them cost
  // as much as a tenth of the run.
  const auto view = [&log](const char* name, auto channels, const char* doc) {
    log.def_property_readonly(
        name,
        [channels](const py::object& self) {
          return log_view(self, channels(self.cast<const SimulationLog&>()));
        },
        doc);
  };
  view("time", [](const SimulationLog& l) { return l.time; }, "(n,) s.");
  view(
      "states", [](const SimulationLog& l) { return l.states(); },
      "(10, n) the true q (rad) then dq (rad/s), labelled by state_labels.");
  view(
      "inputs", [](const SimulationLog& l) { return l.inputs(); },
      "(4, n) the current references, A, labelled by input_labels.");
  view(
      "outputs", [](const SimulationLog& l) { return l.outputs(); },
      "(m, n) the plant's outputs then the controller's signals, labelled by output_labels.");
  log.def_property_readonly_static(
      "state_labels", [](const py::object&) { return SimulationLog::state_labels(); },
      "list of str, one per row of states.");
  log.def_property_readonly_static(
      "input_labels", [](const py::object&) { return SimulationLog::input_labels(); },
      "list of str, one per row of inputs.");
  log.def_property_readonly("output_labels", &SimulationLog::output_labels,
                            "list of str, one per row of outputs.");
  log.def_property_readonly(
      "signal_names", [](const SimulationLog& self) { return self.signal_names(); },
      "list of str, the controller's signals (the last rows of outputs).");
  log.def_readonly("fell", &SimulationLog::fell, "Whether |θ0| passed the fall angle.");
  log.def_readonly("fall_time", &SimulationLog::fall_time, "s, NaN if it did not fall.");
  log.def_readonly("left_floor", &SimulationLog::left_floor,
                   "Whether the wheel left the floor: rigid rolling, the floor's normal force went "
                   "negative; compliant contact, longer in the air than "
                   "contact.air_time_limit (the run ends there).");
  log.def_readonly("left_floor_time", &SimulationLog::left_floor_time, "s, NaN if it did not.");
  log.def_readonly("impact_count", &SimulationLog::impact_count, "Kinks crossed.");
  log.def_property_readonly(
      "hops",
      [](const SimulationLog& self) {
        py::list out;
        for (const Hop& hop : self.hops) {
          py::dict d;
          d["start_time"] = hop.start_time;
          d["air_time"] = hop.air_time;
          d["landing_impulse"] = hop.landing_impulse;
          out.append(d);
        }
        return out;
      },
      "list of dict: the compliant contact's flights of the wheel (start_time s, air_time s, "
      "landing_impulse N·s), in order.");
  log.def_readonly("impact_energy_loss", &SimulationLog::impact_energy_loss,
                   "J, kinetic energy removed by the impacts.");
  log.def_readonly("sample_time", &SimulationLog::sample_time, "s.");
  log.def_readonly("plant_step", &SimulationLog::plant_step, "s, the RK4 step taken.");

  py::class_<CancelToken>(m, "CancelToken", R"doc(
Stops the runs it is given, from any thread: ``token.cancel()`` ends each within about a
millisecond of plant steps, raising :class:`RunCancelled` in the thread that runs it.

Give it to ``twowheel.simulate(scenario, cancel=token)``; ``twowheel.run_sweep`` makes its own to
stop its running runs on Ctrl-C. Copies share the flag. It cannot be pickled: a run in another
process cannot see it.
)doc")
      .def(py::init<>())
      .def("cancel", &CancelToken::cancel, "Ask every run holding this token to stop.")
      .def_property_readonly("cancelled", &CancelToken::cancelled,
                             "bool, whether cancel() was called.")
      .def("__repr__",
           [](const CancelToken& self) {
             return std::string("CancelToken(cancelled=") + (self.cancelled() ? "True" : "False") +
                    ")";
           })
      .def("__getstate__", [](const CancelToken&) -> py::object {
        throw py::type_error(
            "a CancelToken stops runs in its own process only and cannot be pickled");
      });

  m.def(
      "_simulate",
      // The plant, the options and the floor arrive as copies (by value), the environment and
      // the controller are cloned here, under the GIL: the run reads only what it owns, so
      // another thread may change or run the same objects meanwhile.
      [](const PlantParams plant_params, const Controller& controller,
         const Environment& environment, const SimulationOptions run_options,
         const FloorProfile floor, const py::object& progress, std::optional<CancelToken> cancel) {
        ProgressCallback report;
        if (!progress.is_none()) {
          // Called without the GIL (the run releases it); take it for the Python call.
          report = [&progress](long done, long total) {
            py::gil_scoped_acquire gil;
            progress(done, total);
          };
        }
        // Cloned under the GIL, as simulate() clones them again without it: a PaperController
        // is copied here, a Python controller or environment forwarded to (see above).
        const std::unique_ptr<Environment> run_environment = environment.clone();
        const std::unique_ptr<Controller> run_controller = controller.clone();
        // Python runs its signal handlers only in the main thread, and only when asked while the
        // GIL is held: a run there takes the GIL at each interrupt check to ask (about a
        // microsecond per kInterruptInterval plant steps), so Ctrl-C stops it within about a
        // millisecond of plant steps as a KeyboardInterrupt. Elsewhere only the token is read.
        const py::module_ threading = py::module_::import("threading");
        const bool main_thread =
            threading.attr("get_ident")().equal(threading.attr("main_thread")().attr("ident"));
        InterruptCheck interrupt;
        if (main_thread || cancel) {
          interrupt = [main_thread, cancel] {
            if (cancel) cancel->throw_if_cancelled();
            if (main_thread) {
              py::gil_scoped_acquire gil;
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            }
          };
        }
        py::gil_scoped_release release;
        return simulate(plant_params, *run_controller, *run_environment, run_options, floor, report,
                        interrupt);
      },
      py::arg("plant"), py::arg("controller"), py::arg("environment"), py::arg("options"),
      py::arg("floor") = FloorProfile(), py::arg("progress") = py::none(),
      py::arg("cancel") = py::none(), R"doc(
Run a controller against the plant (the GIL is released; Python overrides take it back).

The run copies the plant, the options, the floor, the environment and a PaperController before
it releases the GIL; a Python controller or environment is called in place (``twowheel.simulate``
gives each run a copy of it).

Parameters
----------
plant : PlantParams
controller : Controller
environment : Environment
options : SimulationOptions
floor : FloorProfile, optional
    The floor the wheel rolls on (flat by default).
progress : callable, optional
    Called as ``progress(samples_done, samples_total)`` every 1000 samples and at the end.
cancel : CancelToken, optional
    Setting it stops the run with RunCancelled. In the main thread, SIGINT (Ctrl-C) stops it
    too, with KeyboardInterrupt, whether or not a token is given.

Returns
-------
SimulationLog
)doc");
}

}  // namespace

// The gains the configuration holds are bound beside their controllers (bind_controllers.cpp,
// bind_controller_parts), which module.cpp calls first.
void bind_simulation(py::module_& m) {
  bind_controllers(m);
  bind_plant_and_run(m);
}

}  // namespace twowheel::bindings
