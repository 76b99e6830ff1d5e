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

// The parameters shared by the BalanceGains design functions, appended to their docstrings.
#define TWOWHEEL_GEOMETRY_DOC \
  "wheel_radius : float, optional\n    R, m.\nbody_length : float, optional\n    l0, m.\n" \
  "gravity : float, optional\n    g, m/s².\n"

void bind_gains(py::module_& m) {
  StructBinder<BalanceGains> balance(m, "BalanceGains", R"doc(
Gains of the balance law (15): ``θ̈w = Kpd (θ0 − θ0_cmd) + Kvd θ̇0 − …``.

With the sign of gravity corrected, the closed loop is
``s² + (R Kvd / l0) s + (R Kpd − g) / l0`` (corrected (16)-(17)), so balance needs ``R Kpd > g``.

Parameters
----------
kpd : float
    (rad/s²)/rad.
kvd : float
    (rad/s²)/(rad/s).
)doc");
  balance.doc("kpd", "Kpd, (rad/s²)/rad.")
      .doc("kvd", "Kvd, (rad/s²)/(rad/s).")
      .finish();
  balance.cls()
      .def_static("from_response", &BalanceGains::from_response, py::arg("natural_frequency"),
                  py::arg("damping_ratio"), py::arg("wheel_radius") = 0.2,
                  py::arg("body_length") = 0.125, py::arg("gravity") = 9.81, R"doc(
Gains for a natural frequency and damping ratio through the corrected (17).

Parameters
----------
natural_frequency : float
    ωn, rad/s.
damping_ratio : float
    ζ.
)doc" TWOWHEEL_GEOMETRY_DOC)
      .def_static("paper_printed", &BalanceGains::paper_printed,
                  "Table 7 as printed (Kpd = 10.5, Kvd = 27.2): they cannot balance the "
                  "corrected model.")
      .def_static("paper_response", &BalanceGains::paper_response, py::arg("wheel_radius") = 0.2,
                  py::arg("body_length") = 0.125, py::arg("gravity") = 9.81, R"doc(
The (ωn ≈ 9.76 rad/s, ζ ≈ 2.23) the paper's own (17) gives its printed gains, realized on the
corrected model: Kpd = 108.6, Kvd = 27.2.

Parameters
----------
)doc" TWOWHEEL_GEOMETRY_DOC)
      .def_static("default_design", &BalanceGains::default_design, py::arg("wheel_radius") = 0.2,
                  py::arg("body_length") = 0.125, py::arg("gravity") = 9.81, R"doc(
The default: the paper's ωn with ζ = 1 (Kpd ≈ 108.6, Kvd ≈ 12.2).

Parameters
----------
)doc" TWOWHEEL_GEOMETRY_DOC)
      .def_static(
          "for_robot",
          [](const RobotModel& model, const ArrayLike& posture, double natural_frequency,
             double damping_ratio) {
            return BalanceGains::for_robot(model, to_vector5(posture, "posture"),
                                           natural_frequency, damping_ratio);
          },
          py::arg("model"), py::arg("posture"), py::arg("natural_frequency"),
          py::arg("damping_ratio"), R"doc(
Gains for (ωn, ζ) on the actual robot's body equation, with the wheel motor's reaction torque
that the paper's (13) leaves out (docs/errata.md): from the θ0 row of the full model, the arm
joints held, ``(M11 − M10) θ̈0 = k θ0 − (M10/R) ẍ``.

Parameters
----------
model : RobotModel
posture : array_like, shape (5,)
    rad; θ0 is taken as 0.
natural_frequency : float
    ωn, rad/s.
damping_ratio : float
    ζ.
)doc")
      .def("natural_frequency_squared", &BalanceGains::natural_frequency_squared,
           py::arg("wheel_radius") = 0.2, py::arg("body_length") = 0.125,
           py::arg("gravity") = 9.81, R"doc(
ωn² of the corrected closed loop, rad²/s² (negative: unstable).

Parameters
----------
)doc" TWOWHEEL_GEOMETRY_DOC)
      .def("damping_ratio", &BalanceGains::damping_ratio, py::arg("wheel_radius") = 0.2,
           py::arg("body_length") = 0.125, py::arg("gravity") = 9.81, R"doc(
ζ of the corrected closed loop (NaN when unstable).

Parameters
----------
)doc" TWOWHEEL_GEOMETRY_DOC);

  StructBinder<WheelGains>(m, "WheelGains", R"doc(
Wheel position PD (22): Kp = 900 s⁻², Kv = 60 s⁻¹ (Table 7); with the acceleration command fed
forward unless ``acceleration_feedforward`` is False (the printed (22)).
)doc")
      .doc("kp", "Kp, s⁻².")
      .doc("kv", "Kv, s⁻¹.")
      .doc("acceleration_feedforward",
             "Add ẍ_cmd to (22).")
      .finish();

  StructBinder<ComplianceParams> compliance(m, "ComplianceParams", R"doc(
The compliance filter (24), ``M ẍ_e + D ẋ_e + K x_e = A F_env``; ``enabled=False`` gives the
experiment's conventional PD. Build it from (27) with :meth:`from_response`.
)doc");
  compliance.doc("enabled", "Whether the filter acts.")
      .doc("mass", "M_env.")
      .doc("damping", "D_env.")
      .doc("stiffness", "K_env.")
      .doc("force_gain", "A_env.")
      .finish();
  compliance.cls()
      .def_static("from_response", &ComplianceParams::from_response,
                  py::arg("natural_frequency"), py::arg("damping_ratio"), py::arg("compliance"),
                  R"doc(
From (27): ω_env² = K/M, 2 ζ_env ω_env = D/M, C_env = A/K, with M = 1.

Parameters
----------
natural_frequency : float
    ω_env, rad/s.
damping_ratio : float
    ζ_env.
compliance : float
    C_env, m/N.
)doc")
      .def_static("paper_simulation", &ComplianceParams::paper_simulation,
                  "Table 5: ω_env = 10 rad/s, ζ_env = 1, C_env = 1e-4 m/N.")
      .def_static("paper_experiment", &ComplianceParams::paper_experiment,
                  "Table 7: ω_env = 5 rad/s, ζ_env = 1, C_env = 5e-5 m/N.")
      .def_static("off", &ComplianceParams::off, "Switched off: the conventional PD.")
      .def_property_readonly("natural_frequency", &ComplianceParams::natural_frequency, "rad/s.")
      .def_property_readonly("damping_ratio", &ComplianceParams::damping_ratio, "ζ_env.")
      .def_property_readonly("compliance", &ComplianceParams::compliance, "C_env, m/N.");

  StructBinder<ArmCogGains>(m, "ArmCogGains", R"doc(
The arm's COG task (28)-(36) over the virtual second pendulum (arm COG relative to the
shoulder): K_hp = 900, K_hv = 60 (Table 7), the null-space terms, the projector and the
workspace observer (g_w = 60 rad/s).
)doc")
      .doc("khp", "K_hp, s⁻².")
      .doc("khv", "K_hv, s⁻¹.")
      .doc("null_damping", "k_v of (36), s⁻¹.")
      .doc("null_stiffness", "Posture stiffness, s⁻².")
      .doc("project_null_space", "Apply (I − J⁺J).")
      .doc("use_workspace_observer",
             "Compensate with the workspace observer.")
      .doc("workspace_gain", "g_w, rad/s.")
      .finish();

  StructBinder<MotionProfile> motion(m, "MotionProfile", R"doc(
Trapezoidal straight-line motion of the wheel's travel: at rest (balancing) until
``start_time``, then ``speed`` reached at ``acceleration``, stopping after ``distance``.
)doc");
  motion.doc("start_time", "s (inf: never moves).")
      .doc("speed", "m/s.")
      .doc("acceleration", "m/s².")
      .doc("distance", "m (inf: never stops).")
      .finish();
  motion.cls().def(
      "evaluate",
      [](const MotionProfile& self, double t) {
        const MotionSample s = self.evaluate(t);
        return py::make_tuple(s.position, s.velocity, s.acceleration);
      },
      py::arg("t"), R"doc(
The reference at time ``t``.

Parameters
----------
t : float
    s.

Returns
-------
tuple of float
    (travel m from the start, velocity m/s, acceleration m/s²).
)doc");

  StructBinder<MotionGains>(m, "MotionGains", R"doc(
The outer loop from the trajectory error to the COG lean.
)doc")
      .doc("position_gain", "k_x, s⁻².")
      .doc("velocity_gain", "k_v, s⁻¹.")
      .doc("hold_velocity_gain",
             "Drift damping while balancing in place, s⁻¹.")
      .doc("max_acceleration", "m/s².")
      .finish();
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
          "q", [](const Measurement& self) { return Vector5(self.q); }, "(5,) rad.")
      .def_property_readonly(
          "dq", [](const Measurement& self) { return Vector5(self.dq); }, "(5,) rad/s.");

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
      .doc("nominal_inertias",
             "Mn per motor (wheel, arm 1-3), kg·m²; 0: automatic.")
      .doc("nominal_torque_constants",
             "Ktn per motor, N·m/A.")
      .doc("current_limits", "A per motor.")
      .doc("disturbance_compensation",
             "Feed the DOB estimates back.")
      .doc("rtob_friction",
             "The identified wheel friction the RTOB removes.")
      .doc("rtob_interactive_torque",
             "Remove τ_int (from the model) in the RTOB.")
      .doc("pendulum_interaction",
             "The θ̈_d term of (15).")
      .doc("arm_cog_control",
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
          "config", [](const PaperController& self) { return frozen_copy(self.config()); },
          "A read-only copy of the configuration (writes raise AttributeError).")
      .def_property_readonly(
          "nominal_inertias",
          [](const PaperController& self) {
            const auto& n = self.nominal_inertias();
            return py::make_tuple(n[0], n[1], n[2], n[3]);
          },
          "Mn per motor in use after reset, kg·m².");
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
  plant.doc("robot", "RobotParams.")
      .doc("actuators",
           "Tuple of 4 ActuatorParams (wheel, arm 1-3), views of the plant's; assign a whole "
           "sequence to replace them.")
      .finish();
  plant.cls()
      .def_static("paper", &PlantParams::paper, "The paper scenario's plant.");

  StructBinder<SensorNoise>(m, "SensorNoise", R"doc(
Gaussian sensor noise per coordinate, from its own seeded generator (the same sequence on every
machine).
)doc")
      .doc("angle_std", "(5,) rad.")
      .doc("rate_std", "(5,) rad/s.")
      .doc("seed", "Seed of the generator.")
      .finish();

  StructBinder<SensorFault> fault(m, "SensorFault", R"doc(
A sensor fault on one coordinate, its angle and its rate, during ``[start_time, end_time)``:
``mode="freeze"`` holds the last good measurement (taken while no fault was active on that
coordinate), ``mode="nan"`` feeds NaN to the controller. The paper's controller rejects a NaN
measurement and the run ends with a SimulationError naming the step, the time, the signal and
the fault.
)doc");
  fault.doc("coordinate",
              "Index into q, 0..4 (1: the body's inclination sensor and gyro).")
      .doc("start_time", "s.")
      .doc("end_time", "s (inf: until the end of the run).")
      .doc("mode", "'freeze' or 'nan'.")
      .custom(
          "mode", [](const SensorFault& self) { return py::object(py::str(to_string(self.mode))); },
          [](SensorFault& self, py::handle value) {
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
          })
      .finish();
  fault.cls().def(
      "validate", [](const SensorFault& self) { self.validate(""); },
      "Raise ValueError naming the first invalid field.");

  StructBinder<SimulationOptions> options(m, "SimulationOptions", R"doc(
Duration, RK4 plant step (the sample time must be a whole multiple of it), fall limit, initial
state, sensor noise and sensor faults of a run.
)doc");
  options
      .doc("duration", "s.")
      .doc("plant_step",
             "The largest RK4 step, s: each sample interval Ts takes ceil(Ts / plant_step) equal "
             "steps (1e-3: one step per 1 ms sample).")
      .doc("fall_angle", "|θ0| beyond this ends the run, rad.")
      .doc("initial_q", "(5,) rad.")
      .doc("initial_dq", "(5,) rad/s.")
      .doc("noise", "SensorNoise.")
      .doc("sensor_faults",
           "Tuple of SensorFault, read-only copies; assign a whole sequence to change them.")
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

void bind_simulation(py::module_& m) {
  bind_gains(m);
  bind_controllers(m);
  bind_environments(m);
  bind_plant_and_run(m);
}

}  // namespace twowheel::bindings
