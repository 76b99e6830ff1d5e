// RobotParams from its field list: keyword constructor, validated properties, replace, repr,
// equality, copy and pickle (bindings/struct_binder.hpp).

#include <pybind11/pybind11.h>

#include <array>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/model/robot_params.hpp"

namespace twowheel::bindings {

void bind_params(py::module_& m) {
  StructBinder<RobotParams> params(m, "RobotParams", R"doc(
Physical parameters of the planar two-wheel mobile manipulator (SI units).

Defaults are the paper's Table 6, a uniform-disk wheel (``wheel_inertia = ½ m_w R²``) and every
other inertia zero: the paper's point masses at the link tips. The body mass sits at
``body_length`` from the wheel axle, where the shoulder joint is; the mass of arm link ``i``
sits at the tip of link ``i``.

Every field is validated when set: masses, lengths and the radius must be finite and > 0,
gravity and the inertias finite and >= 0; otherwise ``ValueError`` names the field and the
value. Array fields are returned as tuples (assign a whole new sequence to change them).

Parameters
----------
wheel_mass : float
    m_w, kg. The lumped wheel(s); translates with the axle.
body_mass : float
    m0, kg. Point mass at ``body_length`` from the axle.
link_masses : array_like, shape (3,)
    m1..m3, kg, at the link tips.
wheel_radius : float
    R, m.
body_length : float
    l0, m, axle to body mass and shoulder joint.
link_lengths : array_like, shape (3,)
    l1..l3, m.
gravity : float
    g, m/s², magnitude of gravity along -Z.
wheel_inertia : float or None
    I_w, kg·m², about the axle. None (default) means a uniform disk, ½ m_w R², computed from
    the ``wheel_mass`` and ``wheel_radius`` given here.
body_inertia : float
    I0, kg·m², of the body about its mass point.
link_inertias : array_like, shape (3,)
    I1..I3, kg·m², about the link tips.
rotor_inertias : array_like, shape (4,)
    Reflected rotor inertia J·N², kg·m², of the wheel motor and the three arm motors, added to
    the diagonal of M at (θw, θ1, θ2, θ3) ("armature" in Pinocchio and MuJoCo).
)doc");
  params.doc("wheel_mass", "m_w, kg.")
      .doc("body_mass", "m0, kg.")
      .doc("link_masses", "(m1, m2, m3), kg.")
      .doc("wheel_radius", "R, m.")
      .doc("body_length", "l0, m.")
      .doc("link_lengths", "(l1, l2, l3), m.")
      .doc("gravity", "g, m/s².")
      .doc("wheel_inertia", "I_w about the axle, kg·m².")
      .doc("body_inertia", "I0, kg·m².")
      .doc("link_inertias", "(I1, I2, I3), kg·m².")
      .doc("rotor_inertias", "Reflected rotor inertias of the wheel and arm motors (4,), kg·m².")
      .validated([](const RobotParams& p) { p.validate(); })
      // None or absent: a uniform disk of the wheel mass and radius given.
      .derived_default("wheel_inertia",
                       [](RobotParams& p) {
                         p.wheel_inertia = 0.5 * p.wheel_mass * p.wheel_radius * p.wheel_radius;
                       })
      .finish();
  params.cls()
      .def_property_readonly("total_mass", &RobotParams::total_mass, "Sum of all masses, kg.")
      .def_static("paper", &RobotParams::paper, "The paper's Table 6 (the defaults).");
}

}  // namespace twowheel::bindings
