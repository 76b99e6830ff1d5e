// The controller's parts and their gains, one area each: balance, compliant wheel, arm COG
// task, motion profile; and the virtual double pendulum they are designed on. The gains are
// bound here, beside the controllers they configure; bind_simulation's PaperControllerConfig
// holds them, so module.cpp calls bind_controller_parts before bind_simulation (bindings.hpp).
// Argument checks live in the C++ classes: the bindings only convert.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/control/arm_cog_controller.hpp"
#include "twowheel/control/balance_controller.hpp"
#include "twowheel/control/lqr_controller.hpp"
#include "twowheel/control/motion_command.hpp"
#include "twowheel/control/wheel_controller.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/virtual_pendulum.hpp"

namespace twowheel::bindings {

namespace {

std::string repr_of(const py::object& value) { return py::repr(value).cast<std::string>(); }
std::string repr_of(double value) { return repr_of(py::float_(value)); }
std::string repr_of(const Vector3& v) {
  return "[" + repr_of(v[0]) + ", " + repr_of(v[1]) + ", " + repr_of(v[2]) + "]";
}
template <class T>
std::string repr_of(const T& bound) {
  return repr_of(py::cast(bound));
}

// The parameters shared by the BalanceGains design functions, appended to their docstrings.
#define TWOWHEEL_GEOMETRY_DOC                                                              \
  "wheel_radius : float, optional\n    R, m.\nbody_length : float, optional\n    l0, m.\n" \
  "gravity : float, optional\n    g, m/s².\n"

void bind_balance(py::module_& m) {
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
  balance.doc("kpd", "Kpd, (rad/s²)/rad.").doc("kvd", "Kvd, (rad/s²)/(rad/s).").finish();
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
      .def_static("robot_default", &BalanceGains::robot_default, R"doc(
The default gains (``PaperControllerConfig()``, ``robot_design()``): ``for_robot`` on Table 6's robot at the paper scenario's arm
posture (0.8, -1.4, 0.6) rad with ωn = 9.76 rad/s, ζ = 1, the body equation with the wheel
motor's reaction (docs/errata.md).
)doc")
      .def_static("default_design", &BalanceGains::default_design, py::arg("wheel_radius") = 0.2,
                  py::arg("body_length") = 0.125, py::arg("gravity") = 9.81, R"doc(
The default, on the cart model (13): the paper's ωn with ζ = 1 through the
corrected (17) with l0 (Kpd ≈ 108.6, Kvd ≈ 12.2).

Parameters
----------
)doc" TWOWHEEL_GEOMETRY_DOC)
      .def_static(
          "for_robot",
          [](const RobotModel& model, const ArrayLike& posture, double natural_frequency,
             double damping_ratio) {
            return BalanceGains::for_robot(model, to_vector5(posture, "posture"), natural_frequency,
                                           damping_ratio);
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
           py::arg("wheel_radius") = 0.2, py::arg("body_length") = 0.125, py::arg("gravity") = 9.81,
           R"doc(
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

  py::class_<BalanceController>(m, "BalanceController", R"doc(
The balance law (15) and the command integration (18)-(19), one sample per update.

Parameters
----------
gains : BalanceGains
sample_time : float
    Ts, s.
)doc")
      .def(py::init<const BalanceGains&, double>(), py::arg("gains"), py::arg("sample_time"))
      .def("update", &BalanceController::update, py::arg("body_angle"), py::arg("body_rate"),
           py::arg("angle_command"), py::arg("rate_command"), py::arg("interaction") = 0.0, R"doc(
One sample of (15).

Parameters
----------
body_angle : float
    θ0, rad.
body_rate : float
    θ̇0, rad/s.
angle_command : float
    θ0_cmd, rad.
rate_command : float
    θ̇0_cmd, rad/s.
interaction : float, optional
    M1 l_d θ̈_d / ((m0 + M1) R), rad/s².

Returns
-------
float
    θ̈w_cmd (absolute wheel angle), rad/s².
)doc")
      .def("reset", &BalanceController::reset, py::arg("wheel_angle"), py::arg("wheel_rate"), R"doc(
Start the integrated command at the wheel's measured angle and rate.

Parameters
----------
wheel_angle : float
    rad (absolute).
wheel_rate : float
    rad/s.
)doc")
      .def_property_readonly("acceleration_command", &BalanceController::acceleration_command,
                             "rad/s².")
      .def_property_readonly("rate_command", &BalanceController::rate_command, "rad/s.")
      .def_property_readonly("angle_command", &BalanceController::angle_command, "rad.")
      .def_property_readonly(
          "gains", [](const BalanceController& self) { return frozen_copy(self.gains()); },
          "BalanceGains, read-only (the controller was designed on them: build a new one to "
          "change them).")
      .def_property_readonly("sample_time", &BalanceController::sample_time, "Ts, s.")
      .def("__repr__", [](const BalanceController& self) {
        return "BalanceController(gains=" + repr_of(self.gains()) +
               ", sample_time=" + repr_of(self.sample_time()) + ")";
      });
}

void bind_wheel(py::module_& m) {
  StructBinder<WheelGains>(m, "WheelGains", R"doc(
Wheel position PD (22): Kp = 900 s⁻², Kv = 60 s⁻¹ (Table 7); with the acceleration command fed
forward unless ``acceleration_feedforward`` is False (the printed (22)).
)doc")
      .doc("kp", "Kp, s⁻².")
      .doc("kv", "Kv, s⁻¹.")
      .doc("acceleration_feedforward", "Add ẍ_cmd to (22).")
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
      .def_static("from_response", &ComplianceParams::from_response, py::arg("natural_frequency"),
                  py::arg("damping_ratio"), py::arg("compliance"),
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

  py::class_<CompliantWheelController>(m, "CompliantWheelController", R"doc(
The wheel's position PD (22) with the compliance filter (24), i.e. (25), one sample per update.

Parameters
----------
gains : WheelGains
compliance : ComplianceParams
sample_time : float
    Ts, s.
)doc")
      .def(py::init<const WheelGains&, const ComplianceParams&, double>(), py::arg("gains"),
           py::arg("compliance"), py::arg("sample_time"))
      .def("update", &CompliantWheelController::update, py::arg("position_command"),
           py::arg("velocity_command"), py::arg("acceleration_command"), py::arg("position"),
           py::arg("velocity"), py::arg("environment_force"), R"doc(
One sample of (25).

Parameters
----------
position_command : float
    x_cmd, m.
velocity_command : float
    ẋ_cmd, m/s.
acceleration_command : float
    ẍ_cmd, m/s² (fed forward if the gains say so).
position : float
    x, m.
velocity : float
    ẋ, m/s.
environment_force : float
    F_env, N (the force on the environment).

Returns
-------
float
    ẍ_ref, m/s².
)doc")
      .def("reset", &CompliantWheelController::reset, "Zero the compliance filter.")
      .def_property_readonly("compliance_position", &CompliantWheelController::compliance_position,
                             "x_e, m.")
      .def_property_readonly("compliance_velocity", &CompliantWheelController::compliance_velocity,
                             "ẋ_e, m/s.")
      .def_property_readonly("compliance_acceleration",
                             &CompliantWheelController::compliance_acceleration, "ẍ_e, m/s².")
      .def_property_readonly("sample_time", &CompliantWheelController::sample_time, "Ts, s.")
      .def("__repr__", [](const CompliantWheelController& self) {
        return "CompliantWheelController(gains=" + repr_of(self.gains()) +
               ", compliance=" + repr_of(self.compliance()) +
               ", sample_time=" + repr_of(self.sample_time()) + ")";
      });
}

void bind_arm_cog(py::module_& m) {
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
      .doc("use_workspace_observer", "Compensate with the workspace observer.")
      .doc("workspace_gain", "g_w, rad/s.")
      .doc("body_acceleration_cutoff",
           "g of the pseudo-differentiator giving θ̈0 from the measured θ̇0 with the workspace "
           "observer off, rad/s, below the Nyquist rate π/Ts.")
      .finish();

  py::class_<ArmCogController>(m, "ArmCogController", R"doc(
The arm's COG task (28)-(36) on the virtual second pendulum, with the workspace observer.

Parameters
----------
gains : ArmCogGains
weights : array_like, shape (3,)
    The diagonal of W (the arm's nominal inertias), kg·m².
sample_time : float
    Ts, s.
posture_command : array_like, shape (3,)
    q_cmd of the null-space term, rad.
)doc")
      .def(py::init([](const ArmCogGains& gains, const ArrayLike& weights, double sample_time,
                       const ArrayLike& posture) {
             return ArmCogController(gains, to_vector(weights, "weights", 3), sample_time,
                                     to_vector(posture, "posture_command", 3));
           }),
           py::arg("gains"), py::arg("weights"), py::arg("sample_time"), py::arg("posture_command"))
      .def(
          "update",
          [](ArmCogController& self, const RobotModel& model, const ArrayLike& q,
             const ArrayLike& dq, const ArrayLike& cog_command,
             const ArrayLike& cog_velocity_command) {
            return self.update(model, to_vector5(q, "q"), to_vector5(dq, "dq"),
                               to_vector(cog_command, "cog_command", 2),
                               to_vector(cog_velocity_command, "cog_velocity_command", 2));
          },
          py::arg("model"), py::arg("q"), py::arg("dq"), py::arg("cog_command"),
          py::arg("cog_velocity_command"), R"doc(
One sample.

Parameters
----------
model : RobotModel
    The controller's model.
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
cog_command : array_like, shape (2,)
    Arm COG relative to the shoulder, m.
cog_velocity_command : array_like, shape (2,)
    m/s.

Returns
-------
numpy.ndarray, shape (3,)
    Arm joint acceleration references, rad/s².
)doc")
      .def(
          "reset",
          [](ArmCogController& self, const RobotModel& model, const ArrayLike& q,
             const ArrayLike& dq) { self.reset(model, to_vector5(q, "q"), to_vector5(dq, "dq")); },
          py::arg("model"), py::arg("q"), py::arg("dq"), R"doc(
Start from a measured state.

Parameters
----------
model : RobotModel
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
)doc")
      .def_property_readonly("cog", &ArmCogController::cog, "Arm COG rel. shoulder, (2,) m.")
      .def_property_readonly("body_acceleration", &ArmCogController::body_acceleration,
                             "θ̈0 of the last update (the measured θ̇0 pseudo-differentiated), "
                             "rad/s².")
      .def_property_readonly("workspace_reference", &ArmCogController::workspace_reference,
                             "ẍ' applied, (2,) m/s².")
      .def_property_readonly("sample_time", &ArmCogController::sample_time, "Ts, s.")
      .def("__repr__", [](const ArmCogController& self) {
        return "ArmCogController(gains=" + repr_of(self.gains()) +
               ", weights=" + repr_of(self.weights()) +
               ", sample_time=" + repr_of(self.sample_time()) +
               ", posture_command=" + repr_of(self.posture_command()) + ")";
      });

  m.def(
      "weighted_pseudo_inverse",
      [](const ArrayLike& jacobian, const ArrayLike& weights) {
        py::array_t<double, py::array::c_style | py::array::forcecast> j =
            py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(jacobian.object);
        if (!j) {
          throw py::type_error(
              "jacobian must be an array-like of numbers of shape (2, 3), got " +
              std::string(py::str(py::type::handle_of(jacobian.object).attr("__name__"))));
        }
        if (j.ndim() != 2 || j.shape(0) != 2 || j.shape(1) != 3) {
          std::string shape = "(";
          for (py::ssize_t d = 0; d < j.ndim(); ++d) {
            shape += (d ? ", " : "") + std::to_string(j.shape(d));
          }
          throw py::value_error("jacobian must have shape (2, 3), got shape " + shape +
                                (j.ndim() == 1 ? ",)" : ")"));
        }
        Eigen::Matrix<double, 2, 3> jm;
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 3; ++c) jm(r, c) = j.at(r, c);
        return weighted_pseudo_inverse(jm, to_vector(weights, "weights", 3));
      },
      py::arg("jacobian"), py::arg("weights"), R"doc(
``J⁺ = W⁻¹ Jᵀ (J W⁻¹ Jᵀ)⁻¹`` (the paper's (33), corrected).

Parameters
----------
jacobian : array_like, shape (2, 3)
weights : array_like, shape (3,)
    The diagonal of W, > 0.

Returns
-------
numpy.ndarray, shape (3, 2)

Raises
------
ValueError
    If ``jacobian`` or ``weights`` is not finite, a weight is not > 0, or ``jacobian`` has
    rank < 2.
)doc");
}

void bind_motion(py::module_& m) {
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

  StructBinder<MotionGains> motion_gains(m, "MotionGains", R"doc(
The outer loop from the trajectory error to the COG lean.
)doc");
  motion_gains.doc("position_gain", "k_x, s⁻².")
      .doc("velocity_gain", "k_v, s⁻¹.")
      .doc("hold_velocity_gain", "Drift damping while balancing in place, s⁻¹.")
      .doc("max_acceleration", "m/s².")
      .doc("tracking_error_bound",
           "b, m: the reference waits while the robot lags it by more than b/2 (stopped at b) "
           "and the error is clamped to ±b; inf: neither (before issue 15).")
      .doc("integral_gain",
           "k_i, s⁻³: the load integral grows at k_i·sat_b(x_ref − x); 0: no integral.")
      .doc("integral_release_gain",
           "k_u, s⁻²: the load integral also falls by k_u·(|ẋ − ẋ_c| − m) per s while the robot "
           "runs faster than the commanded speed ẋ_c in the integral's direction by more than "
           "the margin m.")
      .doc("integral_release_margin", "m, m/s: the speed excess the release ignores.")
      .doc("max_push", "m/s²: the load integral's limit, |I| ≤ max_push.")
      .finish();
  motion_gains.cls()
      .def_static("cart_model_default", &MotionGains::cart_model_default, R"doc(
The defaults before issue 15 (``PaperControllerConfig.cart_model_design()``), tuned with
``BalanceGains.default_design()`` and the cart model's lean: k_x = 3, k_v = 4, k_hold = 0.1,
1 m/s², no error bound.
)doc")
      .def_static("robot_design", &MotionGains::robot_design, R"doc(
The defaults (``MotionGains()``, ``PaperControllerConfig.robot_design()``): k_x = 1, k_v = 2,
k_hold = 0.03, 0.3 m/s² (with the true lean, 1 m/s² asks for 0.39 rad), error bound 0.3 m; the
load integral k_i = 0.3, k_u = 20, margin 0.05 m/s, max_push = 0.5 m/s².
)doc")
      .def_static("robot_design_without_integral", &MotionGains::robot_design_without_integral,
                  R"doc(
``robot_design()`` without the load integral (``integral_gain = 0``): the defaults of issue 15
before it.
)doc");

  py::class_<MotionReference>(m, "MotionReference", R"doc(
The motion profile's reference with a clock that waits: the profile time advances by σ·Ts per
sample, σ = clamp(2 (1 − L/b), 0, 1) with L the robot's lag behind the reference in the
direction of travel and b the error bound; velocity and acceleration are σ times the profile's.

Parameters
----------
profile : MotionProfile
error_bound : float
    b, m, > 0 (inf: never waits).
sample_time : float
    Ts, s.
)doc")
      .def(py::init<const MotionProfile&, double, double>(), py::arg("profile"),
           py::arg("error_bound"), py::arg("sample_time"))
      .def("start", &MotionReference::start, py::arg("position"), R"doc(
Start the profile at the robot's travel (τ = 0).

Parameters
----------
position : float
    m.
)doc")
      .def(
          "update",
          [](MotionReference& self, double position) {
            const MotionSample s = self.update(position);
            return py::make_tuple(s.position, s.velocity, s.acceleration);
          },
          py::arg("position"), R"doc(
The reference at this sample for the robot at ``position`` (m).

Parameters
----------
position : float
    m.

Returns
-------
tuple of float
    (x_ref m, absolute; velocity m/s; acceleration m/s²).
)doc")
      .def_property_readonly("profile_time", &MotionReference::profile_time, "τ, s.")
      .def_property_readonly("waiting", &MotionReference::waiting,
                             "Whether the last update slowed the clock.")
      .def_property_readonly("clock_rate", &MotionReference::clock_rate, "σ of the last update.");
}

void bind_virtual_pendulum(py::module_& m) {
  m.def(
      "virtual_pendulum",
      [](const RobotModel& model, const ArrayLike& q) {
        const Vector5 angles = to_vector5(q, "q");
        require_finite(angles, "q");
        const VirtualPendulumState s = virtual_pendulum(model, angles);
        py::dict d;
        d["arm_mass"] = s.arm_mass;
        d["length"] = s.length;
        d["angle"] = s.angle;
        d["relative_angle"] = s.relative_angle;
        d["arm_cog"] = Vector2(s.arm_cog);
        return d;
      },
      py::arg("model"), py::arg("q"), R"doc(
The virtual second pendulum (corrected (8)-(9)).

Parameters
----------
model : RobotModel
q : array_like, shape (5,)
    rad.

Returns
-------
dict
    ``arm_mass`` M1 (kg), ``length`` l_d (m), ``angle`` θ_d absolute (rad),
    ``relative_angle`` θ_d − θ0 (rad), ``arm_cog`` relative to the axle ((2,), m).
)doc");

  m.def(
      "reduced_pendulum_model",
      [](const RobotParams& params, const ArrayLike& qd, const ArrayLike& dqd, double length,
         double arm_mass) {
        const Eigen::Vector3d a = to_vector(qd, "qd", 3), b = to_vector(dqd, "dqd", 3);
        const ReducedPendulumModel r = reduced_pendulum_model(params, a, b, length, arm_mass);
        return py::make_tuple(Eigen::Matrix3d(r.mass_matrix),
                              Eigen::Vector3d(r.coriolis_centrifugal), Eigen::Vector3d(r.gravity));
      },
      py::arg("params"), py::arg("qd"), py::arg("dqd"), py::arg("length"), py::arg("arm_mass"),
      R"doc(
The reduced model (10) with Table 3, (11), (12) corrected.

Parameters
----------
params : RobotParams
qd : array_like, shape (3,)
    (x m, θ0 rad, θ_d rad).
dqd : array_like, shape (3,)
    m/s, rad/s, rad/s.
length : float
    l_d, m.
arm_mass : float
    M1, kg.

Returns
-------
tuple
    ``(M_d (3, 3), h_d (3,), g_d (3,))``.
)doc");
}

}  // namespace

void bind_controller_parts(py::module_& m) {
  // Each area's gains before its controller, whose constructor takes them.
  bind_balance(m);
  bind_wheel(m);
  bind_arm_cog(m);
  bind_motion(m);
  bind_virtual_pendulum(m);
}

}  // namespace twowheel::bindings

// ---- The LQR baseline (issue 16 item 5): its configuration and the controller. Bound after
// bind_simulation, which binds the Controller base it derives from. ----
namespace twowheel::bindings {

namespace {
py::object copy_of_lqr_controller(const py::object& self) {
  if (!py::type::handle_of(self).is(py::type::of<LqrController>())) {
    throw py::type_error(py::str(py::type::handle_of(self).attr("__name__")).cast<std::string>() +
                         " subclasses LqrController: define its own __copy__ and __deepcopy__ "
                         "(the C++ part alone would lose the subclass)");
  }
  return py::cast(LqrController(self.cast<const LqrController&>()));
}
}  // namespace

void bind_lqr_controller(py::module_& m) {
  StructBinder<LqrControllerConfig> config(m, "LqrControllerConfig", R"doc(
Everything LqrController is configured by (docs/controller.md, "The LQR baseline"). The gain
rows are zero by default: ``twowheel.lqr_design(...)`` returns a designed configuration.
)doc");
  config.doc("sample_time", "Ts, s.")
      .doc("wheel_radius", "R of the controller's model, m.")
      .doc("equilibrium_q",
           "(5,) rad, the equilibrium the gain was designed about; its θw is not used.")
      .doc("equilibrium_torques", "u_eq, (4,) N·m (wheel, arm 1-3).")
      .doc("gain_wheel", "The wheel motor's row of K, (10,), N·m/rad and N·m·s/rad.")
      .doc("gain_arm_1", "Arm motor 1's row of K, (10,).")
      .doc("gain_arm_2", "Arm motor 2's row of K, (10,).")
      .doc("gain_arm_3", "Arm motor 3's row of K, (10,).")
      .doc("motion", "MotionProfile: the travel the wheel follows.")
      .doc("tracking_error_bound",
           "b, m: the reference waits beyond a lag of b and the travel error is clamped to ±b.")
      .doc("nominal_torque_constants", "Ktn per motor, N·m/A.")
      .doc("current_limits", "A per motor.")
      .doc("wheel_friction",
           "The identified wheel friction, compensated at the reference's rate (zero: none).")
      .finish();
  config.cls().def("validate", &LqrControllerConfig::validate,
                   "Raise ValueError naming the first invalid field.");

  py::classh<LqrController, Controller>(m, "LqrController", R"doc(
State feedback u = u_eq + F̂(θ̇w_ref) − K (x − x_ref(t)) about an equilibrium, following the motion
profile, the currents u / Ktn clipped at the limits (docs/controller.md, "The LQR baseline").
Design it with ``twowheel.lqr_design``.

Parameters
----------
config : LqrControllerConfig, optional
)doc")
      .def(py::init([](const std::optional<LqrControllerConfig>& configuration) {
             return LqrController(configuration.value_or(LqrControllerConfig{}));
           }),
           py::arg("config") = py::none())
      .def_property_readonly(
          "config", [](const LqrController& self) { return frozen_copy(self.config()); },
          "A read-only copy of the configuration (writes raise AttributeError).")
      .def_property_readonly(
          "gain", [](const LqrController& self) { return Eigen::MatrixXd(self.gain()); },
          "K, (4, 10): the gain rows stacked (wheel, arm 1-3), a copy.")
      .def("__copy__", [](const py::object& self) { return copy_of_lqr_controller(self); })
      .def(
          "__deepcopy__",
          [](const py::object& self, const py::dict&) { return copy_of_lqr_controller(self); },
          py::arg("memo"))
      .def(py::pickle(
          [](const LqrController& self) { return py::make_tuple(py::cast(self.config())); },
          [](const py::tuple& state) {
            if (state.size() != 1) throw std::runtime_error("invalid LqrController state");
            return LqrController(state[0].cast<LqrControllerConfig>());
          }))
      .def("__repr__", [](const LqrController& self) {
        const auto number = [](double x) { return py::repr(py::float_(x)).cast<std::string>(); };
        return "LqrController(sample_time=" + number(self.config().sample_time) +
               ", gain_norm=" + number(self.gain().norm()) + ")";
      });
}

}  // namespace twowheel::bindings
