// RobotModel: the closed-form dynamics, with array-like inputs checked for shape; the
// centre-path point and floor reaction it takes and returns; its overloads on a floor profile.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/linearization.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel::bindings {

namespace {

// A level-floor method's overload on a floor profile: the quantity of the kinematics at q
// (5,) rad with the axle on `path`, a CentrePathPoint (and of the rates dq (5,) rad/s where
// it takes them, converted first, as the level floor's method does).
template <class Result>
void def_on_path(py::class_<RobotModel>& cls, const char* name,
                 Result (RobotModel::*quantity)(const LinkKinematics&) const, const char* doc) {
  cls.def(
      name,
      [quantity](const RobotModel& self, const ArrayLike& q, const CentrePathPoint& path) {
        return (self.*quantity)(self.kinematics(to_vector5(q, "q"), path));
      },
      py::arg("q"), py::arg("path"), doc);
}

template <class Result>
void def_on_path(py::class_<RobotModel>& cls, const char* name,
                 Result (RobotModel::*quantity)(const LinkKinematics&, const Vector5&) const,
                 const char* doc) {
  cls.def(
      name,
      [quantity](const RobotModel& self, const ArrayLike& q, const ArrayLike& dq,
                 const CentrePathPoint& path) {
        const Vector5 rates = to_vector5(dq, "dq");
        return (self.*quantity)(self.kinematics(to_vector5(q, "q"), path), rates);
      },
      py::arg("q"), py::arg("dq"), py::arg("path"), doc);
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<CentrePathPoint>(m, "CentrePathPoint", R"doc(
The wheel centre's path at one wheel angle φ = θw + θ0: ``position`` c (m), ``tangent`` dc/dφ
(m/rad, length R while rolling) and ``curvature`` d²c/dφ² (m/rad²). A new point is all zeros:
a zero tangent holds the axle still (the wheel spins in place, as on a test stand); use
:meth:`flat` or :meth:`CentrePath.at` for a rolling wheel.
)doc")
      .def(py::init<>())
      .def_readwrite("position", &CentrePathPoint::position, "(2,) (x, z), m.")
      .def_readwrite("tangent", &CentrePathPoint::tangent, "(2,) m/rad.")
      .def_readwrite("curvature", &CentrePathPoint::curvature, "(2,) m/rad².")
      .def_static(
          "flat",
          [](double radius, double wheel_angle) {
            require_positive(radius, "radius");
            require_finite(wheel_angle, "wheel_angle");
            return CentrePathPoint::flat(radius, wheel_angle);
          },
          py::arg("radius"), py::arg("wheel_angle"),
          R"doc(
The level floor's point: c = (R φ, R), dc/dφ = (R, 0), d²c/dφ² = 0.

Parameters
----------
radius : float
    R, m.
wheel_angle : float
    φ = θw + θ0, rad.
)doc")
      .def("__repr__", [](const CentrePathPoint& p) {
        return "CentrePathPoint(position=(" + format_value(p.position.x()) + ", " +
               format_value(p.position.y()) + "), tangent=(" + format_value(p.tangent.x()) + ", " +
               format_value(p.tangent.y()) + "))";
      });

  py::class_<FloorReaction>(m, "FloorReaction", R"doc(
The floor's reaction on the wheel: ``force`` (x, z) in N, its ``normal`` and ``tangential``
parts (N, along the path's normal and tangent) and its ``axle_torque`` (N·m, positive as φ).
)doc")
      .def_readonly("force", &FloorReaction::force, "(2,) N.")
      .def_readonly("normal", &FloorReaction::normal, "N.")
      .def_readonly("tangential", &FloorReaction::tangential, "N.")
      .def_readonly("axle_torque", &FloorReaction::axle_torque, "N·m.");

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
      [](const RobotModel& model, const ArrayLike& q) {
        return model.mass_matrix(to_vector5(q, "q"));
      },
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

  cls.def("wheel_jacobian",
          static_cast<Vector5 (RobotModel::*)() const>(&RobotModel::wheel_jacobian), R"doc(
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
      [](const RobotModel& model, const ArrayLike& q) {
        return model.cog_jacobian(to_vector5(q, "q"));
      },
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
  cls.def(
      py::pickle([](const RobotModel& model) { return py::make_tuple(model.params()); },
                 [](const py::tuple& state) { return RobotModel(state[0].cast<RobotParams>()); }));

  // On a floor profile: the level floor's methods with the axle on a CentrePathPoint.
  def_on_path(cls, "mass_matrix", &RobotModel::mass_matrix,
              "M(q) with the axle on `path`, (5, 5).");
  def_on_path(cls, "coriolis_centrifugal", &RobotModel::coriolis_centrifugal,
              "H(q, dq) on `path`, (5,) N·m.");
  def_on_path(cls, "gravity", &RobotModel::gravity, "G(q) on `path`, (5,) N·m; G[0] = g m c'_z.");
  def_on_path(cls, "potential_energy", &RobotModel::potential_energy,
              "J, the axle at path.position.");
  def_on_path(cls, "kinetic_energy", &RobotModel::kinetic_energy, "J.");
  def_on_path(cls, "mass_positions", &RobotModel::mass_positions,
              "(5, 2) m, the axle at path.position.");
  cls.def(
         "forward_dynamics",
         [](const RobotModel& self, const ArrayLike& q, const ArrayLike& dq, const ArrayLike& tau,
            double wheel_force, const CentrePathPoint& path) {
           const Vector5 configuration = to_vector5(q, "q"), rates = to_vector5(dq, "dq"),
                         torques = to_vector5(tau, "tau");
           // The forces are checked before q, as the level floor's shorthand does.
           require_finite(torques, "tau");
           require_finite(wheel_force, "wheel_force");
           return self.forward_dynamics(self.kinematics(configuration, path), rates, torques,
                                        wheel_force);
         },
         py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("wheel_force"), py::arg("path"),
         "ddq on `path`, (5,) rad/s².")
      .def(
          "floor_reaction",
          [](const RobotModel& self, const ArrayLike& q, const ArrayLike& dq, const ArrayLike& ddq,
             double wheel_force, const CentrePathPoint& path) {
            const Vector5 configuration = to_vector5(q, "q"), rates = to_vector5(dq, "dq"),
                          accelerations = to_vector5(ddq, "ddq");
            return self.floor_reaction(self.kinematics(configuration, path), rates, accelerations,
                                       wheel_force);
          },
          py::arg("q"), py::arg("dq"), py::arg("ddq"), py::arg("wheel_force"), py::arg("path"),
          R"doc(
The floor's reaction on the wheel for a motion: a FloorReaction.

Parameters
----------
q : array_like, shape (5,)
    rad.
dq : array_like, shape (5,)
    rad/s.
ddq : array_like, shape (5,)
    rad/s².
wheel_force : float
    The environment's horizontal force on the axle, N (+X).
path : CentrePathPoint
    The centre path at φ = q[0] + q[1].
)doc")
      .def(
          "impact_momentum_map",
          [](const RobotModel& self, const ArrayLike& q, const ArrayLike& before,
             const ArrayLike& after) {
            return self.impact_momentum_map(to_vector5(q, "q"),
                                            to_vector(before, "tangent_before", 2),
                                            to_vector(after, "tangent_after", 2));
          },
          py::arg("q"), py::arg("tangent_before"), py::arg("tangent_after"), R"doc(
The momentum map N (5, 5) of a plastic impact: the velocity after solves
``M(q, after) dq⁺ = N dq⁻``.

Parameters
----------
q : array_like, shape (5,)
    rad.
tangent_before : array_like, shape (2,)
    dc/dφ before the kink, m/rad.
tangent_after : array_like, shape (2,)
    dc/dφ after it, m/rad.
)doc");

  // The linearization for a state-feedback design (model/linearization.hpp).
  py::class_<LinearizedPlant>(m, "LinearizedPlant", R"doc(
The continuous-time linearization ``d(δx)/dt = A δx + B δu`` of the actuated plant about an
equilibrium, from ``RobotModel.linearize``. State x = (q, dq), (10,) rad and rad/s; input u the
four motor torques (wheel, arm 1, arm 2, arm 3), (4,) N·m; the body joint θ0 is passive.
Read-only copies.
)doc")
      .def_property_readonly(
          "a", [](const LinearizedPlant& p) { return Eigen::MatrixXd(p.a); },
          "A, (10, 10): [[0, I], [-M⁻¹ ∂G/∂q, -M⁻¹ (∂H/∂dq + D)]], 1/s² and 1/s.")
      .def_property_readonly(
          "b", [](const LinearizedPlant& p) { return Eigen::MatrixXd(p.b); },
          "B, (10, 4): [[0], [M⁻¹ S]], rad/(s²·N·m).")
      .def_property_readonly(
          "q", [](const LinearizedPlant& p) { return Vector5(p.q); }, "(5,) rad.")
      .def_property_readonly(
          "dq", [](const LinearizedPlant& p) { return Vector5(p.dq); }, "(5,) rad/s.")
      .def_property_readonly(
          "equilibrium_input",
          [](const LinearizedPlant& p) { return Eigen::Vector4d(p.equilibrium_input); },
          "u_eq, (4,) N·m: the motor torques that hold the equilibrium.")
      .def("__repr__", [](const LinearizedPlant& p) {
        std::ostringstream out;
        out << "LinearizedPlant(q=[" << p.q.transpose() << "], equilibrium_input=["
            << p.equilibrium_input.transpose() << "])";
        return out.str();
      });
  cls.def(
      "linearize",
      [](const RobotModel& self, const ArrayLike& q, const std::optional<ArrayLike>& dq,
         const std::optional<ArrayLike>& joint_damping) {
        const Vector5 rates = dq ? to_vector5(dq->object, "dq") : Vector5::Zero();
        const Eigen::Vector4d damping =
            joint_damping ? Eigen::Vector4d(to_vector(joint_damping->object, "joint_damping", 4))
                          : Eigen::Vector4d::Zero();
        return linearize(self, to_vector5(q, "q"), rates, damping);
      },
      py::arg("q"), py::arg("dq") = py::none(), py::arg("joint_damping") = py::none(), R"doc(
The continuous-time (A, B) of the plant with the motor torques as inputs, about the
equilibrium (q, dq) on the level floor, derived analytically (docs/controller.md, "The LQR
baseline"). The plant is this model's rigid bodies with its rotor inertias; friction is not in
the model: ``joint_damping`` adds its viscous part (``twowheel.linearize(scenario)`` takes it
from the scenario's actuators); the Coulomb part is left out (not linear).

Parameters
----------
q : array_like, shape (5,)
    rad: an equilibrium, the carried masses' COG above the axle (``upright_equilibrium``).
dq : array_like, shape (5,), optional
    rad/s; only the wheel's rate may be nonzero (rolling at a constant rate). Default zero.
joint_damping : array_like, shape (4,), optional
    Viscous friction at the wheel's and the arm motors' joints, N·m·s/rad, >= 0. Default zero.

Returns
-------
LinearizedPlant

Raises
------
ValueError
    A q that is not an equilibrium (naming q and the body row's torque residual, N·m, and the
    upright θ0), a nonzero rate other than the wheel's (naming dq), a negative damping.
)doc");
  cls.def(
      "upright_equilibrium",
      [](const RobotModel& self, const ArrayLike& q) {
        return upright_equilibrium(self, to_vector5(q, "q"));
      },
      py::arg("q"), R"doc(
q with θ0 set so that the carried masses' COG is straight above the axle: the upright
equilibrium of q's arm posture, (5,) rad.

Parameters
----------
q : array_like, shape (5,)
    rad; its θ0 is replaced.
)doc");
}

}  // namespace twowheel::bindings
