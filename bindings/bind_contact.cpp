// The compliant contact: its parameters (the [contact] table), the contact law, and the
// free-plane dynamics it acts on.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/free_plane_dynamics.hpp"
#include "twowheel/terrain/compliant_contact.hpp"

namespace twowheel::bindings {

namespace {

Vector7 to_vector7(py::handle obj, const char* name) {
  return to_vector(obj, name, kFreeCoordinates);
}

Vector2 to_vector2(py::handle obj, const char* name) {
  const Eigen::VectorXd v = to_vector(obj, name, 2);
  require_finite(v, name);
  return Vector2(v[0], v[1]);
}

}  // namespace

void bind_contact(py::module_& m) {
  StructBinder<ContactParams>(m, "ContactParams", R"doc(
The wheel's contact with the floor (the ``[contact]`` table of a scenario file). With
``compliant=None`` (the default) a floor with features uses the compliant contact: the axle free
in the plane, pressed into a tyre that envelops the floor under it and a compliant floor
(docs/terrain.md, "The compliant contact"); the level floor keeps rigid rolling, with which it
agrees. ``compliant=True`` uses the compliant contact on every floor, ``compliant=False`` rigid
rolling without slip on the floor's centre path (the stiff limit) on every floor. The defaults
are a solid rubber tyre on carpet. Every field is validated when set (``ValueError`` names it and
the value).
)doc")
      .doc("compliant",
           "None (the default: compliant on a floor with features, rigid on the level floor), "
           "True (compliant everywhere) or False (rigid rolling everywhere).")
      .custom(
          "compliant",
          [](const ContactParams& self) {
            return self.compliant ? py::object(py::bool_(*self.compliant)) : py::object(py::none());
          },
          [](ContactParams& self, py::handle value) {
            if (value.is_none()) {
              self.compliant.reset();
            } else if (py::isinstance<py::bool_>(value)) {
              self.compliant = value.cast<bool>();
            } else {
              throw py::type_error(
                  "ContactParams.compliant must be None, True or False, got " +
                  std::string(py::str(py::type::handle_of(value).attr("__name__"))));
            }
          })
      .doc("friction_coefficient", "μ, Coulomb's (>= 0).")
      .doc("tyre_stiffness", "N/m², the tyre's radial stiffness per metre of contact length (> 0).")
      .doc("tyre_damping", "s/m, the tyre's Hunt–Crossley damping α (>= 0; 0 is elastic).")
      .doc("floor_stiffness",
           "N/m² per metre of contact length, the floor's (where no [[floor]] feature sets its "
           "own).")
      .doc("floor_damping", "s/m, the floor's Hunt–Crossley damping α (>= 0).")
      .doc("slip_velocity",
           "m/s, the friction's regularization: F_t = -μ F_n v / sqrt(v² + slip_velocity²).")
      .doc("air_time_limit", "s: longer in the air ends the run with left_floor.")
      .validated([](const ContactParams& p) { p.validate(); })
      .finish();

  py::class_<ContactForces>(m, "ContactForces", "The compliant contact's action on the wheel.")
      .def_readonly("force", &ContactForces::force, "(2,) N, (x, z) on the wheel.")
      .def_readonly("axle_torque", &ContactForces::axle_torque, "N·m, positive as φ.")
      .def_readonly("normal_force", &ContactForces::normal_force, "N, summed over the points.")
      .def_readonly("tangential_force", &ContactForces::tangential_force, "N, summed.")
      .def_readonly("contacts", &ContactForces::contacts,
                    "Stretches of floor in contact (0: in the air).")
      .def_readonly("point", &ContactForces::point, "(2,) m, the deepest point.")
      .def_readonly("normal", &ContactForces::normal,
                    "(2,) unit, radial at the deepest point, towards the axle.")
      .def_readonly("penetration", &ContactForces::penetration,
                    "m, the deepest local deflection (floor above the undeformed rim).")
      .def_readonly("penetration_rate", &ContactForces::penetration_rate, "m/s.")
      .def_readonly("slip_velocity", &ContactForces::slip_velocity, "m/s.")
      .def_readonly("elastic_energy", &ContactForces::elastic_energy,
                    "J, ∫ ½ k δ² dξ over the contact length.");

  py::class_<CompliantContact>(m, "CompliantContact", R"doc(
A wheel of radius R against a floor profile: a tyre that envelops the floor, springs over
the contact length (per metre, the tyre and the surface in series) with Hunt–Crossley damping
on each one's deflection rate (never pulling) and regularized Coulomb friction
(docs/terrain.md).

Parameters
----------
floor : FloorProfile
params : ContactParams
wheel_radius : float
    R, m.
)doc")
      .def(py::init<const FloorProfile&, const ContactParams&, double>(), py::arg("floor"),
           py::arg("params"), py::arg("wheel_radius"))
      .def(
          "forces",
          [](const CompliantContact& self, const ArrayLike& centre, const ArrayLike& velocity,
             double wheel_rate) {
            require_finite(wheel_rate, "wheel_rate");
            return self.forces(to_vector2(centre, "centre"), to_vector2(velocity, "velocity"),
                               wheel_rate);
          },
          py::arg("centre"), py::arg("velocity"), py::arg("wheel_rate"), R"doc(
The contact forces on the wheel.

Parameters
----------
centre : array_like, shape (2,)
    The axle's (x, z), m.
velocity : array_like, shape (2,)
    Its velocity, m/s.
wheel_rate : float
    φ̇, rad/s (positive rolling towards +X).
)doc")
      .def_property_readonly(
          "max_stiffness", &CompliantContact::max_stiffness,
          "N/m, a bound on the normal stiffness: the stiffest tyre-and-surface pair "
          "per metre over the disc's width 2R.")
      .def("stiffness", &CompliantContact::stiffness, py::arg("piece"), R"doc(
The tyre in series with a piece of the floor, N/m² (per metre of contact length).

Parameters
----------
piece : int
    Index into the floor's pieces (-1: the level floor of a flat profile).
)doc")
      .def("damping", &CompliantContact::damping, py::arg("piece"), R"doc(
The combined Hunt–Crossley damping on a piece of the floor, s/m.

Parameters
----------
piece : int
    Index into the floor's pieces (-1: the level floor of a flat profile).
)doc")
      .def("resting_height", &CompliantContact::resting_height, py::arg("x"), py::arg("load"),
           R"doc(
The axle's height at which a wheel at rest at ``x`` carries ``load`` vertically, m.

Parameters
----------
x : float
    m.
load : float
    N, > 0.
)doc");

  m.def(
      "free_plane_terms",
      [](const RobotModel& model, const ArrayLike& s, const ArrayLike& ds) {
        const FreePlaneTerms t = free_plane_terms(model, to_vector7(s, "s"), to_vector7(ds, "ds"));
        return py::make_tuple(t.mass_matrix, t.bias, t.gravity);
      },
      py::arg("model"), py::arg("s"), py::arg("ds"), R"doc(
The free-plane robot's (M, bias, gravity) at s = (x, z, θw, θ0, θ1, θ2, θ3).

Parameters
----------
model : RobotModel
s : array_like, shape (7,)
    m, m, rad × 5.
ds : array_like, shape (7,)
    m/s, m/s, rad/s × 5.

Returns
-------
tuple
    M (7, 7) kg / kg·m², bias (7,) and gravity (7,) N / N·m.
)doc");
  m.def("rolling_constraint_jacobian", &rolling_constraint_jacobian, py::arg("wheel_radius"), R"doc(
Jc = ∂s/∂q (7, 5) of rolling on the level floor: x = R (θw + θ0), z = R.

Parameters
----------
wheel_radius : float
    R, m.
)doc");
}

}  // namespace twowheel::bindings
