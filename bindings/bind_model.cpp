// RobotModel: the closed-form dynamics, with array-like inputs checked for shape.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "conversions.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel::bindings {

void bind_model(py::module_& m) {
  py::class_<RobotModel> cls(m, "RobotModel", R"doc(
Closed-form Lagrangian dynamics ``tau = M(q) ddq + H(q, dq) + G(q)`` of the robot rolling without
slip (paper eq. (1)-(4)): on the flat floor by default, on a floor profile through the overloads
that take the axle's ``CentrePathPoint`` (``CentrePath.at``).

Coordinates ``q = (θw, θ0, θ1, θ2, θ3)``, rad: θw the wheel angle relative to the body (the
motor's encoder), θ0 the passive body angle from the vertical, θ1..θ3 the arm joints each
relative to the previous link. Angles are positive clockwise as the paper draws them (a positive
angle tilts a link from +Z towards +X); the axle travels ``x = R (θw + θ0)``. Generalized forces
``tau = (τw, 0, τ1, τ2, τ3)``, N·m: the body joint is passive.

The model is immutable and thread-safe. Every method accepts any array-like of the right
length: a wrong length raises ``ValueError`` ("q must have 5 elements, got 4"), a NaN or
infinity ``ValueError``, a non-numeric object ``TypeError``. Arrays returned are new float64
arrays owned by the caller.

Parameters
----------
params : RobotParams, optional
    Physical parameters; the paper's Table 6 by default.
)doc");

  cls.def(py::init([](const std::optional<RobotParams>& params) {
            return RobotModel(params ? *params : RobotParams{});
          }),
          py::arg("params") = py::none());
  cls.def_property_readonly(
      "params", [](const RobotModel& model) { return model.params(); },
      "A copy of the model's RobotParams.");
  cls.def_property_readonly("total_mass", &RobotModel::total_mass, "Total mass, kg.");

  cls.def(
      "mass_matrix",
      [](const RobotModel& model, const ArrayLike& q) { return model.mass_matrix(to_vector5(q, "q")); },
      py::arg("q"), R"doc(
Inertia matrix M(q).

Parameters
----------
q : array_like, shape (5,)
    Generalized coordinates, rad.

Returns
-------
numpy.ndarray, shape (5, 5)
    Symmetric positive definite, kg·m² (the wheel column mixes in kg·m via R).
)doc");

  cls.def(
      "coriolis_centrifugal",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq) {
        return model.coriolis_centrifugal(to_vector5(q, "q"), to_vector5(dq, "dq"));
      },
      py::arg("q"), py::arg("dq"), R"doc(
Coriolis and centrifugal generalized forces H(q, dq).

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.

Returns
-------
numpy.ndarray, shape (5,)
    N·m. Quadratic in ``dq``.
)doc");

  cls.def(
      "gravity",
      [](const RobotModel& model, const ArrayLike& q) { return model.gravity(to_vector5(q, "q")); },
      py::arg("q"), R"doc(
Gravity generalized forces G(q), the gradient of the potential energy.

Parameters
----------
q : array_like, shape (5,)
    rad.

Returns
-------
numpy.ndarray, shape (5,)
    N·m. ``G[0] = 0`` (gravity does no work on the relative wheel angle on a flat floor);
    ``G[1] = -g Σm x_cog``: gravity tips the upright body further.
)doc");

  cls.def(
      "dynamics_terms",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq) {
        const DynamicsTerms t = model.dynamics_terms(to_vector5(q, "q"), to_vector5(dq, "dq"));
        return py::make_tuple(t.mass_matrix, t.coriolis_centrifugal, t.gravity);
      },
      py::arg("q"), py::arg("dq"), R"doc(
M, H and G evaluated together.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.

Returns
-------
tuple of numpy.ndarray
    ``(M (5, 5) kg·m², H (5,) N·m, G (5,) N·m)``.
)doc");

  cls.def(
      "forward_dynamics",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq, const ArrayLike& tau,
         double wheel_force) {
        return model.forward_dynamics(to_vector5(q, "q"), to_vector5(dq, "dq"),
                                      to_vector5(tau, "tau"), wheel_force);
      },
      py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("wheel_force") = 0.0, R"doc(
Accelerations ``ddq = M⁻¹ (tau + J_wᵀ F - H - G)``.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
tau : array_like, shape (5,)
    Generalized forces, N·m. ``tau[1]`` is an external torque on the passive body joint, zero
    on the real robot.
wheel_force : float, optional
    Horizontal external force on the wheel centre, N, positive along +X; it enters as the
    generalized force ``wheel_force * wheel_jacobian()``.

Returns
-------
numpy.ndarray, shape (5,)
    rad/s².
)doc");

  cls.def(
      "inverse_dynamics",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq, const ArrayLike& ddq) {
        return model.inverse_dynamics(to_vector5(q, "q"), to_vector5(dq, "dq"),
                                      to_vector5(ddq, "ddq"));
      },
      py::arg("q"), py::arg("dq"), py::arg("ddq"), R"doc(
Generalized forces ``tau = M ddq + H + G`` that produce ``ddq`` with no external force.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
ddq : array_like, shape (5,)
    rad/s².

Returns
-------
numpy.ndarray, shape (5,)
    N·m (``tau[1]`` is nonzero unless ``ddq`` is one the passive joint allows).
)doc");

  cls.def(
      "interactive_torque",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq, const ArrayLike& ddq,
         int joint, double nominal_inertia) {
        return model.interactive_torque(to_vector5(q, "q"), to_vector5(dq, "dq"),
                                        to_vector5(ddq, "ddq"), joint, nominal_inertia);
      },
      py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("joint"), py::arg("nominal_inertia"),
      R"doc(
Interactive torque on one joint, for a :class:`ReactionTorqueObserver`.

``[M q̈ + H + G]_joint − nominal_inertia · q̈_joint``: coupling, Coriolis/centrifugal and
gravity torques plus the nominal-inertia error term.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
ddq : array_like, shape (5,)
    rad/s², estimated accelerations.
joint : int
    Index into q, 0..4 (0: the wheel).
nominal_inertia : float
    Mn of that joint's observer, kg·m².

Returns
-------
float
    N·m.
)doc");

  cls.def("wheel_jacobian", static_cast<Vector5 (RobotModel::*)() const>(&RobotModel::wheel_jacobian), R"doc(
Jacobian of the wheel centre's horizontal position, ``R * (1, 1, 0, 0, 0)``.

Returns
-------
numpy.ndarray, shape (5,)
    m (per rad).
)doc");

  cls.def(
      "kinetic_energy",
      [](const RobotModel& model, const ArrayLike& q, const ArrayLike& dq) {
        return model.kinetic_energy(to_vector5(q, "q"), to_vector5(dq, "dq"));
      },
      py::arg("q"), py::arg("dq"), R"doc(
Kinetic energy ``½ dqᵀ M(q) dq``, J.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
)doc");

  cls.def(
      "potential_energy",
      [](const RobotModel& model, const ArrayLike& q) {
        return model.potential_energy(to_vector5(q, "q"));
      },
      py::arg("q"), R"doc(
Potential energy ``g Σ m_i z_i``, J, with heights measured from the floor.

Parameters
----------
q : array_like, shape (5,)
    rad.
)doc");

  cls.def(
      "cog",
      [](const RobotModel& model, const ArrayLike& q, bool include_wheel) {
        return model.cog(to_vector5(q, "q"), include_wheel);
      },
      py::arg("q"), py::arg("include_wheel") = false, R"doc(
Centre of gravity relative to the wheel axle (paper eq. (5)-(6), corrected).

``Σ m_i p_i / Σ m_i`` over the body and the three arm masses, the masses the wheel carries
(the paper's denominator); the printed equations shift the mass indices and drop the
cumulative link sums.

Parameters
----------
q : array_like, shape (5,)
    rad.
include_wheel : bool, optional
    Also average in the wheel's mass (at the axle): the whole robot's COG.

Returns
-------
numpy.ndarray, shape (2,)
    (x, z), m.
)doc");

  cls.def(
      "cog_jacobian",
      [](const RobotModel& model, const ArrayLike& q) { return model.cog_jacobian(to_vector5(q, "q")); },
      py::arg("q"), R"doc(
Jacobian of :meth:`cog` (include_wheel=False) with respect to q.

Parameters
----------
q : array_like, shape (5,)
    rad.

Returns
-------
numpy.ndarray, shape (2, 5)
    m/rad.
)doc");

  cls.def(
      "arm_cog",
      [](const RobotModel& model, const ArrayLike& q) { return model.arm_cog(to_vector5(q, "q")); },
      py::arg("q"), R"doc(
COG of the three arm masses relative to the shoulder, in world axes: the virtual second
pendulum (its length is l_d, its angle from the vertical θ_d).

Parameters
----------
q : array_like, shape (5,)
    rad.

Returns
-------
numpy.ndarray, shape (2,)
    (x, z), m.
)doc");

  cls.def(
      "arm_cog_jacobian",
      [](const RobotModel& model, const ArrayLike& q) {
        return model.arm_cog_jacobian(to_vector5(q, "q"));
      },
      py::arg("q"), R"doc(
Jacobian of :meth:`arm_cog` with respect to q.

Parameters
----------
q : array_like, shape (5,)
    rad.

Returns
-------
numpy.ndarray, shape (2, 5)
    m/rad.
)doc");

  cls.def(
      "mass_positions",
      [](const RobotModel& model, const ArrayLike& q) {
        return model.mass_positions(to_vector5(q, "q"));
      },
      py::arg("q"), R"doc(
World positions of the wheel centre and the four point masses.

Parameters
----------
q : array_like, shape (5,)
    rad.

Returns
-------
numpy.ndarray, shape (5, 2)
    Rows: wheel centre, body mass, link 1, 2 and 3 tips; columns (x, z), m. The floor is
    z = 0 and the axle starts at x = 0 when ``θw + θ0 = 0``.
)doc");

  cls.def("__repr__", [](const RobotModel& model) {
    return "RobotModel(params=" + py::repr(py::cast(model.params())).cast<std::string>() + ")";
  });
  cls.def(py::pickle([](const RobotModel& model) { return py::make_tuple(model.params()); },
                     [](const py::tuple& state) {
                       return RobotModel(state[0].cast<RobotParams>());
                     }));
}

}  // namespace twowheel::bindings
