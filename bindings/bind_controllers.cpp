// The controller's parts, one sample at a time: balance, compliant wheel PD, arm COG task, and
// the virtual double pendulum.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "conversions.hpp"
#include "twowheel/control/paper_controller.hpp"
#include "twowheel/control/arm_cog_controller.hpp"
#include "twowheel/control/balance_controller.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/virtual_pendulum.hpp"
#include "twowheel/control/wheel_controller.hpp"

namespace twowheel::bindings {

void bind_controllers_parts(py::module_& m) {
  py::class_<BalanceController>(m, "BalanceController", R"doc(
The balance law (15) and the command integration (18)-(19), one sample per update.

Parameters
----------
gains : BalanceGains
sample_time : float
    Ts, s.
)doc")
      .def(py::init<const BalanceGains&, double>(), py::arg("gains"), py::arg("sample_time"))
      .def(
          "update",
          [](BalanceController& self, double body_angle, double body_rate, double angle_command,
             double rate_command, double interaction) {
            require_finite(body_angle, "body_angle");
            require_finite(body_rate, "body_rate");
            require_finite(angle_command, "angle_command");
            require_finite(rate_command, "rate_command");
            require_finite(interaction, "interaction");
            return self.update(body_angle, body_rate, angle_command, rate_command, interaction);
          },
          py::arg("body_angle"), py::arg("body_rate"),
           py::arg("angle_command"), py::arg("rate_command"), py::arg("interaction") = 0.0,
           R"doc(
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
      .def(
          "reset",
          [](BalanceController& self, double wheel_angle, double wheel_rate) {
            require_finite(wheel_angle, "wheel_angle");
            require_finite(wheel_rate, "wheel_rate");
            self.reset(wheel_angle, wheel_rate);
          },
          py::arg("wheel_angle"), py::arg("wheel_rate"),
           R"doc(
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
      .def_property_readonly("gains", &BalanceController::gains, "BalanceGains.");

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
      .def(
          "update",
          [](CompliantWheelController& self, double position_command, double velocity_command,
             double acceleration_command, double position, double velocity,
             double environment_force) {
            require_finite(position_command, "position_command");
            require_finite(velocity_command, "velocity_command");
            require_finite(acceleration_command, "acceleration_command");
            require_finite(position, "position");
            require_finite(velocity, "velocity");
            require_finite(environment_force, "environment_force");
            return self.update(position_command, velocity_command, acceleration_command, position,
                               velocity, environment_force);
          },
          py::arg("position_command"),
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
      .def_property_readonly("compliance_position",
                             &CompliantWheelController::compliance_position, "x_e, m.")
      .def_property_readonly("compliance_velocity",
                             &CompliantWheelController::compliance_velocity, "ẋ_e, m/s.")
      .def_property_readonly("compliance_acceleration",
                             &CompliantWheelController::compliance_acceleration, "ẍ_e, m/s².");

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
           py::arg("gains"), py::arg("weights"), py::arg("sample_time"),
           py::arg("posture_command"))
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
      .def_property_readonly("workspace_reference", &ArmCogController::workspace_reference,
                             "ẍ' applied, (2,) m/s².");

  m.def(
      "weighted_pseudo_inverse",
      [](const ArrayLike& jacobian, const ArrayLike& weights) {
        py::array_t<double, py::array::c_style | py::array::forcecast> j =
            py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(jacobian.object);
        if (!j) {
          throw py::type_error("jacobian must be an array-like of numbers of shape (2, 3), got " +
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
        require_finite(jm, "jacobian");
        const Eigen::Matrix<double, 3, 2> result =
            weighted_pseudo_inverse(jm, to_vector(weights, "weights", 3));
        if (!result.allFinite()) {
          throw py::value_error("jacobian must have rank 2 (J W^-1 J^T invertible), got a "
                                "singular one: J W^-1 J^T has no finite inverse");
        }
        return result;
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
)doc");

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
        return py::make_tuple(Eigen::Matrix3d(r.mass_matrix), Eigen::Vector3d(r.coriolis_centrifugal),
                              Eigen::Vector3d(r.gravity));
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

}  // namespace twowheel::bindings
