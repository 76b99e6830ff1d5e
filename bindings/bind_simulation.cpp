// The controller's configuration, the controller and environment interfaces (subclassable from
// Python), the plant, and simulate().

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/control/paper_controller.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel::bindings {

namespace {

// A numpy view of a column of the log `owner` holds: (n,) for a vector, (n, k) for a row-major
// matrix, with `owner` as the array's base so the log lives as long as the view.
py::array_t<double> log_view(const py::object& owner, const SimulationLog::Vector& column) {
  if (column.size() == 0) return py::array_t<double>(0);
  return py::array_t<double>({column.size()}, {static_cast<py::ssize_t>(sizeof(double))},
                             column.data(), owner);
}

py::array_t<double> log_view(const py::object& owner, const SimulationLog::Table& matrix) {
  const py::ssize_t rows = matrix.rows(), cols = matrix.cols();
  if (matrix.size() == 0) return py::array_t<double>({rows, cols});
  return py::array_t<double>({rows, cols},
                             {cols * static_cast<py::ssize_t>(sizeof(double)),
                              static_cast<py::ssize_t>(sizeof(double))},
                             matrix.data(), owner);
}

// Python subclasses of Controller. Each call into Python takes the GIL (simulate() runs
// without it), so a Python controller costs a GIL round trip per sample.
class PyController : public Controller, public py::trampoline_self_life_support {
 public:
  double sample_time() const override {
    PYBIND11_OVERRIDE_PURE(double, Controller, sample_time, );
  }
  void reset(const Measurement& measurement) override {
    PYBIND11_OVERRIDE_PURE(void, Controller, reset, measurement);
  }
  Vector4 update(const Measurement& measurement) override {
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(static_cast<const Controller*>(this), "update");
    if (!override) throw py::type_error("Controller subclasses must define update(measurement)");
    py::object currents = override(measurement);
    return to_vector(currents, "the currents returned by update", 4);
  }
};

class PyEnvironment : public Environment, public py::trampoline_self_life_support {
 public:
  void reset() override { PYBIND11_OVERRIDE(void, Environment, reset, ); }
  void sample(double time, const Vector5& q, const Vector5& dq) override {
    PYBIND11_OVERRIDE(void, Environment, sample, time, q, dq);
  }
  double wheel_force(double time, const Vector5& q, const Vector5& dq) const override {
    PYBIND11_OVERRIDE_PURE(double, Environment, wheel_force, time, q, dq);
  }
};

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
          "q", [](const Measurement& self) { return Vector5(self.q); }, "(5,) rad.")
      .def_property_readonly(
          "dq", [](const Measurement& self) { return Vector5(self.dq); }, "(5,) rad/s.");

  StructBinder<PaperControllerConfig> config(m, "PaperControllerConfig", R"doc(
Everything the paper's controller is configured by; defaults are Tables 5-7 where the paper
gives a value and the documented choices elsewhere (docs/controller.md).
)doc");
  config.field("sample_time", &PaperControllerConfig::sample_time, "Ts, s.")
      .field("model", &PaperControllerConfig::model, "The controller's nominal RobotParams.")
      .field("balance", &PaperControllerConfig::balance, "BalanceGains.")
      .field("wheel", &PaperControllerConfig::wheel, "WheelGains.")
      .field("compliance", &PaperControllerConfig::compliance, "ComplianceParams.")
      .field("arm", &PaperControllerConfig::arm, "ArmCogGains.")
      .field("motion", &PaperControllerConfig::motion, "MotionProfile.")
      .field("motion_gains", &PaperControllerConfig::motion_gains, "MotionGains.")
      .field("dob_gain", &PaperControllerConfig::dob_gain, "g_ob, rad/s.")
      .field("rtob_gain", &PaperControllerConfig::rtob_gain, "g_reac, rad/s.")
      .array("nominal_inertias", &PaperControllerConfig::nominal_inertias,
             "Mn per motor (wheel, arm 1-3), kg·m²; 0: automatic.")
      .array("nominal_torque_constants", &PaperControllerConfig::nominal_torque_constants,
             "Ktn per motor, N·m/A.")
      .array("current_limits", &PaperControllerConfig::current_limits, "A per motor.")
      .field("disturbance_compensation", &PaperControllerConfig::disturbance_compensation,
             "Feed the DOB estimates back.")
      .field("rtob_friction", &PaperControllerConfig::rtob_friction,
             "The identified wheel friction the RTOB removes.")
      .field("rtob_interactive_torque", &PaperControllerConfig::rtob_interactive_torque,
             "Remove τ_int (from the model) in the RTOB.")
      .field("pendulum_interaction", &PaperControllerConfig::pendulum_interaction,
             "The θ̈_d term of (15).")
      .field("arm_cog_control", &PaperControllerConfig::arm_cog_control,
             "The arm's COG task (False: hold the joints).")
      .finish();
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
          "config", [](const PaperController& self) { return self.config(); },
          "A copy of the configuration.")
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

void bind_environments(py::module_& m) {
  py::classh<Environment, PyEnvironment>(m, "Environment", R"doc(
What the world does to the wheel. Subclass it and define ``wheel_force(time, q, dq)`` (N, +X,
called at every integrator stage, so it must depend only on its arguments and on state set in
``sample``); optionally ``sample(time, q, dq)`` (once per controller sample) and ``reset()``.
Switch a force on or off in ``sample``, not by ``time`` in ``wheel_force``: the last stage of
the interval before a switch at a sample instant lands on it, or just past it, and the force
would leak into that interval (a first-order error in the plant step).
)doc")
      .def(py::init<>())
      .def("reset", &Environment::reset, "Called before a run.")
      .def("sample", &Environment::sample, py::arg("time"), py::arg("q"), py::arg("dq"), R"doc(
Called at each controller sample with the true state.

Parameters
----------
time : float
    s.
q : numpy.ndarray, shape (5,)
    rad.
dq : numpy.ndarray, shape (5,)
    rad/s.
)doc")
      .def("wheel_force", &Environment::wheel_force, py::arg("time"), py::arg("q"), py::arg("dq"),
           R"doc(
Horizontal force on the wheel centre.

Parameters
----------
time : float
    s.
q : numpy.ndarray, shape (5,)
    rad.
dq : numpy.ndarray, shape (5,)
    rad/s.

Returns
-------
float
    N, +X.
)doc");

  py::classh<FreeFloor, Environment>(m, "FreeFloor", "A flat floor with nothing on it.")
      .def(py::init<>())
      .def(py::pickle([](const FreeFloor&) { return py::tuple(); },
                      [](const py::tuple&) { return FreeFloor(); }));

  py::classh<ConstantWheelForce, Environment>(m, "ConstantWheelForce", R"doc(
A known horizontal force on the wheel over the sample intervals that start in
``[start_time, end_time)``: switched in ``sample``, so ``wheel_force`` ignores its ``time`` and
gives what the last ``sample`` switched on (no force before the first; a window holding no
sample instant never acts).

Parameters
----------
force : float
    N, +X.
start_time : float
    s.
end_time : float, optional
    s (inf by default).
)doc")
      .def(py::init<double, double, double>(), py::arg("force"), py::arg("start_time"),
           py::arg("end_time") = py::float_(INFINITY))
      .def_property_readonly("force", &ConstantWheelForce::force, "N.")
      .def_property_readonly("start_time", &ConstantWheelForce::start_time, "s.")
      .def_property_readonly("end_time", &ConstantWheelForce::end_time, "s.")
      .def(py::pickle(
          [](const ConstantWheelForce& e) {
            return py::make_tuple(e.force(), e.start_time(), e.end_time());
          },
          [](const py::tuple& t) {
            return ConstantWheelForce(t[0].cast<double>(), t[1].cast<double>(),
                                      t[2].cast<double>());
          }));

  py::classh<SpringDamperContact, Environment>(m, "SpringDamperContact", R"doc(
Spring-damper obstacle (52) acting on the wheel's actual position (errata 9): while the wheel's
front passes the surface by p > 0, ``F = −(K_e p + D_e ṗ)``, clipped to push only.

Parameters
----------
stiffness : float
    K_e, N/m (Table 5: 6000).
damping : float
    D_e, N·s/m (Table 5: 600).
radius : float
    Wheel radius R, m.
start_time, end_time : float
    The contact exists over the sample intervals that start in ``[start_time, end_time)``, s
    (switched in ``sample``; ``wheel_force`` ignores its ``time``).
surface : float, optional
    Surface position, m; by default where the wheel's front is at the first sample at or after
    ``start_time``.
)doc")
      .def(py::init<double, double, double, double, double, double>(), py::arg("stiffness"),
           py::arg("damping"), py::arg("radius"), py::arg("start_time"), py::arg("end_time"),
           py::arg("surface") = py::float_(NAN))
      .def_static("paper_injection", &SpringDamperContact::paper_injection,
                  py::arg("radius") = 0.2, R"doc(
The paper's force injection: Table 5's obstacle, contact from 4.5 s to 5.0 s.

Parameters
----------
radius : float, optional
    Wheel radius, m.
)doc")
      .def_property_readonly("stiffness", &SpringDamperContact::stiffness, "N/m.")
      .def_property_readonly("damping", &SpringDamperContact::damping, "N·s/m.")
      .def_property_readonly("start_time", &SpringDamperContact::start_time, "s.")
      .def_property_readonly("end_time", &SpringDamperContact::end_time, "s.")
      .def_property_readonly("surface", &SpringDamperContact::surface,
                             "Surface position in use, m (NaN until placed).")
      .def_property_readonly("radius", &SpringDamperContact::radius, "m.")
      .def(py::pickle(
          [](const SpringDamperContact& e) {
            return py::make_tuple(e.stiffness(), e.damping(), e.radius(), e.start_time(),
                                  e.end_time(), e.configured_surface());
          },
          [](const py::tuple& t) {
            return SpringDamperContact(t[0].cast<double>(), t[1].cast<double>(),
                                       t[2].cast<double>(), t[3].cast<double>(),
                                       t[4].cast<double>(), t[5].cast<double>());
          }));
}

#undef TWOWHEEL_GEOMETRY_DOC

void bind_plant_and_run(py::module_& m) {
  StructBinder<PlantParams> plant(m, "PlantParams", R"doc(
The plant: the robot's rigid-body parameters and one ActuatorParams per motor (wheel, arm 1-3).
``PlantParams.paper()`` is the default of the paper scenario (docs/controller.md).
)doc");
  plant.field("robot", &PlantParams::robot, "RobotParams.")
      .property(
          "actuators",
          [](const PlantParams& self) {
            return py::make_tuple(self.actuators[0], self.actuators[1], self.actuators[2],
                                  self.actuators[3]);
          },
          [](PlantParams& self, const py::sequence& value) {
            if (value.size() != 4) {
              throw py::value_error("actuators must have 4 elements, got " +
                                    std::to_string(value.size()));
            }
            for (int j = 0; j < 4; ++j) {
              const py::object item = value[j];
              if (!py::isinstance<ActuatorParams>(item)) {
                throw py::type_error("actuators[" + std::to_string(j) +
                                     "] must be an ActuatorParams, got " +
                                     std::string(py::str(py::type::of(item).attr("__name__"))));
              }
            }
            for (int j = 0; j < 4; ++j) self.actuators[j] = value[j].cast<ActuatorParams>();
          },
          "Tuple of 4 ActuatorParams (wheel, arm 1-3); assign a whole sequence.")
      .finish();
  plant.cls()
      .def_static("paper", &PlantParams::paper, "The paper scenario's plant.");

  StructBinder<SensorNoise>(m, "SensorNoise", R"doc(
Gaussian sensor noise per coordinate, from its own seeded generator (the same sequence on every
machine).
)doc")
      .vector("angle_std", &SensorNoise::angle_std, "(5,) rad.")
      .vector("rate_std", &SensorNoise::rate_std, "(5,) rad/s.")
      .field("seed", &SensorNoise::seed, "Seed of the generator.")
      .finish();

  StructBinder<SensorFault> fault(m, "SensorFault", R"doc(
A sensor fault on one coordinate, its angle and its rate, during ``[start_time, end_time)``:
``mode="freeze"`` holds the last good measurement (taken while no fault was active on that
coordinate), ``mode="nan"`` feeds NaN to the controller. The paper's controller rejects a NaN
measurement and the run ends with a SimulationError naming the step, the time, the signal and
the fault.
)doc");
  fault.field("coordinate", &SensorFault::coordinate,
              "Index into q, 0..4 (1: the body's inclination sensor and gyro).")
      .field("start_time", &SensorFault::start_time, "s.")
      .field("end_time", &SensorFault::end_time, "s (inf: until the end of the run).")
      .property(
          "mode", [](const SensorFault& self) { return std::string(to_string(self.mode)); },
          [](SensorFault& self, const py::object& value) {
            if (!py::isinstance<py::str>(value)) {
              throw py::type_error("mode must be a str, 'freeze' or 'nan', got " +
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
          },
          "'freeze' or 'nan'.")
      .finish();
  fault.cls().def(
      "validate", [](const SensorFault& self) { self.validate(""); },
      "Raise ValueError naming the first invalid field.");

  StructBinder<SimulationOptions> options(m, "SimulationOptions", R"doc(
Duration, RK4 plant step (the sample time must be a whole multiple of it), fall limit, initial
state, sensor noise and sensor faults of a run.
)doc");
  options
      .field("duration", &SimulationOptions::duration, "s.")
      .field("plant_step", &SimulationOptions::plant_step,
             "The largest RK4 step, s: each sample interval Ts takes ceil(Ts / plant_step) equal "
             "steps (1e-3: one step per 1 ms sample).")
      .field("fall_angle", &SimulationOptions::fall_angle, "|θ0| beyond this ends the run, rad.")
      .vector("initial_q", &SimulationOptions::initial_q, "(5,) rad.")
      .vector("initial_dq", &SimulationOptions::initial_dq, "(5,) rad/s.")
      .field("noise", &SimulationOptions::noise, "SensorNoise.")
      .property(
          "sensor_faults",
          [](const SimulationOptions& self) {
            py::list faults;
            for (const SensorFault& f : self.sensor_faults) faults.append(f);
            return faults;
          },
          [](SimulationOptions& self, const py::object& value) {
            if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) {
              throw py::type_error("sensor_faults must be a sequence of SensorFault, got " +
                                   std::string(py::str(py::type::handle_of(value).attr("__name__"))));
            }
            const auto items = value.cast<py::sequence>();
            std::vector<SensorFault> faults;
            for (std::size_t i = 0; i < items.size(); ++i) {
              py::object item = items[i];
              if (!py::isinstance<SensorFault>(item)) {
                throw py::type_error("sensor_faults[" + std::to_string(i) +
                                     "] must be a SensorFault, got " +
                                     std::string(py::str(py::type::handle_of(item).attr("__name__"))));
              }
              faults.push_back(item.cast<SensorFault>());
            }
            self.sensor_faults = std::move(faults);
          },
          "List of SensorFault (a copy; assign a whole sequence).")
      .finish();
  options.cls().def("validate", &SimulationOptions::validate, py::arg("sample_time"), R"doc(
Raise ValueError naming the first invalid option.

Parameters
----------
sample_time : float
    The controller's sample time, s (at most 1e6 plant steps).
)doc");

  py::class_<SimulationLog> log(m, "SimulationLog", R"doc(
The raw log of a run, sampled at the controller's instants; every array property is a view of
the log's memory (no copy; it keeps the log alive). :func:`twowheel.simulate` wraps it in a
SimulationResult.
)doc");
  // Views, not copies: a 10 s run's log is 60 columns of 10⁴ samples, and copying them cost as
  // much as a tenth of the run.
#define TWOWHEEL_LOG_FIELD(name, doc)                                                      \
  log.def_property_readonly(                                                               \
      #name, [](const py::object& self) { return log_view(self, self.cast<const SimulationLog&>().name); }, doc)
#define TWOWHEEL_LOG_VECTOR(name, doc) TWOWHEEL_LOG_FIELD(name, doc)
  TWOWHEEL_LOG_VECTOR(time, "(n,) s.");
  TWOWHEEL_LOG_FIELD(q, "(n,5) rad, true.");
  TWOWHEEL_LOG_FIELD(dq, "(n,5) rad/s, true.");
  TWOWHEEL_LOG_FIELD(measured_q, "(n,5) rad, as the controller saw it.");
  TWOWHEEL_LOG_FIELD(measured_dq, "(n,5) rad/s, as the controller saw it.");
  TWOWHEEL_LOG_FIELD(currents, "(n,4) A.");
  TWOWHEEL_LOG_FIELD(motor_torques, "(n,4) N·m.");
  TWOWHEEL_LOG_VECTOR(wheel_force, "(n,) N, the true force on the wheel.");
  TWOWHEEL_LOG_FIELD(wheel_centre, "(n,2) m, the axle's (x, z).");
  TWOWHEEL_LOG_FIELD(floor_force, "(n,2) N, the floor's reaction on the wheel, (x, z).");
  TWOWHEEL_LOG_VECTOR(floor_normal_force, "(n,) N.");
  TWOWHEEL_LOG_VECTOR(floor_tangential_force, "(n,) N.");
  TWOWHEEL_LOG_VECTOR(floor_axle_torque, "(n,) N·m, the floor's torque on the wheel about the axle.");
  TWOWHEEL_LOG_VECTOR(wedged, "(n,) 1 where the wheel sits in a kink (against a step), else 0.");
  TWOWHEEL_LOG_FIELD(cog, "(n,2) m, true COG relative to the axle.");
  TWOWHEEL_LOG_FIELD(arm_cog, "(n,2) m, true arm COG relative to the shoulder.");
  TWOWHEEL_LOG_VECTOR(reference_position, "(n,) m.");
  TWOWHEEL_LOG_VECTOR(reference_velocity, "(n,) m/s.");
  TWOWHEEL_LOG_VECTOR(body_angle_command, "(n,) rad.");
  TWOWHEEL_LOG_VECTOR(wheel_acceleration_command, "(n,) rad/s².");
  TWOWHEEL_LOG_VECTOR(wheel_position_command, "(n,) m.");
  TWOWHEEL_LOG_VECTOR(wheel_velocity_command, "(n,) m/s.");
  TWOWHEEL_LOG_VECTOR(wheel_acceleration_reference, "(n,) m/s².");
  TWOWHEEL_LOG_VECTOR(reaction_torque_estimate, "(n,) N·m.");
  TWOWHEEL_LOG_VECTOR(environment_force_estimate, "(n,) N, F_env (force on the environment).");
  TWOWHEEL_LOG_VECTOR(compliance_position, "(n,) m.");
  TWOWHEEL_LOG_VECTOR(pendulum_length, "(n,) m.");
  TWOWHEEL_LOG_VECTOR(pendulum_angle, "(n,) rad.");
  TWOWHEEL_LOG_FIELD(disturbance_estimates, "(n,4) N·m.");
  TWOWHEEL_LOG_FIELD(cog_command, "(n,2) m (arm COG rel. shoulder).");
#undef TWOWHEEL_LOG_FIELD
#undef TWOWHEEL_LOG_VECTOR
  log.def_readonly("fell", &SimulationLog::fell, "Whether |θ0| passed the fall angle.");
  log.def_readonly("fall_time", &SimulationLog::fall_time, "s, NaN if it did not fall.");
  log.def_readonly("left_floor", &SimulationLog::left_floor,
                   "Whether the floor's normal force went negative (the run ends there).");
  log.def_readonly("left_floor_time", &SimulationLog::left_floor_time, "s, NaN if it did not.");
  log.def_readonly("impact_count", &SimulationLog::impact_count, "Kinks crossed.");
  log.def_readonly("impact_energy_loss", &SimulationLog::impact_energy_loss,
                   "J, kinetic energy removed by the impacts.");
  log.def_readonly("sample_time", &SimulationLog::sample_time, "s.");
  log.def_readonly("plant_step", &SimulationLog::plant_step, "s, the RK4 step taken.");

  m.def(
      "_simulate",
      [](const PlantParams& plant_params, Controller& controller, Environment& environment,
         const SimulationOptions& run_options, const FloorProfile& floor, const py::object& progress) {
        ProgressCallback report;
        if (!progress.is_none()) {
          // Called without the GIL (the run releases it); take it for the Python call.
          report = [&progress](long done, long total) {
            py::gil_scoped_acquire gil;
            progress(done, total);
          };
        }
        py::gil_scoped_release release;
        return simulate(plant_params, controller, environment, run_options, floor, report);
      },
      py::arg("plant"), py::arg("controller"), py::arg("environment"), py::arg("options"),
      py::arg("floor") = FloorProfile(), py::arg("progress") = py::none(), R"doc(
Run a controller against the plant (the GIL is released; Python overrides take it back).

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
  bind_environments(m);
  bind_plant_and_run(m);
}

}  // namespace twowheel::bindings
