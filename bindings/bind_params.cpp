// RobotParams: keyword constructor, validated properties, repr, equality, pickling.

#include <pybind11/pybind11.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <array>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "twowheel/model/robot_params.hpp"

namespace twowheel::bindings {

namespace {

// Every field, in the order of the constructor, repr and to_dict.
constexpr const char* kFieldNames[] = {
    "wheel_mass",   "body_mass",     "link_masses",   "wheel_radius",  "body_length",
    "link_lengths", "gravity",       "wheel_inertia", "body_inertia",  "link_inertias",
    "rotor_inertias"};

template <std::size_t N>
py::tuple to_tuple(const std::array<double, N>& values) {
  py::tuple t(N);
  for (std::size_t i = 0; i < N; ++i) t[i] = values[i];
  return t;
}

template <std::size_t N>
std::array<double, N> to_array(py::handle obj, const char* name) {
  const Eigen::VectorXd v = to_vector(obj, name, static_cast<Eigen::Index>(N));
  std::array<double, N> out;
  for (std::size_t i = 0; i < N; ++i) out[i] = v[static_cast<Eigen::Index>(i)];
  return out;
}

// Sets one field on a copy, validates the copy, and only then commits it: a rejected value
// leaves the object as it was.
template <class Setter>
void set_validated(RobotParams& params, Setter set) {
  RobotParams candidate = params;
  set(candidate);
  candidate.validate();
  params = candidate;
}

template <class Class>
void def_scalar(Class& cls, const char* name, double RobotParams::*field, const char* doc) {
  cls.def_property(
      name, [field](const RobotParams& p) { return p.*field; },
      [field](RobotParams& p, double value) {
        set_validated(p, [&](RobotParams& c) { c.*field = value; });
      },
      doc);
}

template <class Class, std::size_t N>
void def_array(Class& cls, const char* name, std::array<double, N> RobotParams::*field,
               const char* doc) {
  cls.def_property(
      name, [field](const RobotParams& p) { return to_tuple(p.*field); },
      [field, name](RobotParams& p, const ArrayLike& value) {
        const auto values = to_array<N>(value, name);
        set_validated(p, [&](RobotParams& c) { c.*field = values; });
      },
      doc);
}

py::dict to_dict(const RobotParams& params) {
  py::object self = py::cast(params);
  py::dict d;
  for (const char* name : kFieldNames) d[name] = self.attr(name);
  return d;
}

std::string repr(const RobotParams& params) {
  py::object self = py::cast(params);
  std::string s = "RobotParams(";
  bool first = true;
  for (const char* name : kFieldNames) {
    s += (first ? "" : ", ") + std::string(name) + "=" +
         py::repr(self.attr(name)).cast<std::string>();
    first = false;
  }
  return s + ")";
}

}  // namespace

void bind_params(py::module_& m) {
  py::class_<RobotParams> cls(m, "RobotParams", R"doc(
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

  cls.def(py::init([](double wheel_mass, double body_mass, const ArrayLike& link_masses,
                      double wheel_radius, double body_length, const ArrayLike& link_lengths,
                      double gravity, std::optional<double> wheel_inertia, double body_inertia,
                      const ArrayLike& link_inertias, const ArrayLike& rotor_inertias) {
            RobotParams p;
            p.wheel_mass = wheel_mass;
            p.body_mass = body_mass;
            p.link_masses = to_array<3>(link_masses, "link_masses");
            p.wheel_radius = wheel_radius;
            p.body_length = body_length;
            p.link_lengths = to_array<3>(link_lengths, "link_lengths");
            p.gravity = gravity;
            p.wheel_inertia =
                wheel_inertia ? *wheel_inertia : 0.5 * wheel_mass * wheel_radius * wheel_radius;
            p.body_inertia = body_inertia;
            p.link_inertias = to_array<3>(link_inertias, "link_inertias");
            p.rotor_inertias = to_array<4>(rotor_inertias, "rotor_inertias");
            p.validate();
            return p;
          }),
          py::kw_only(), py::arg("wheel_mass") = 8.5, py::arg("body_mass") = 13.0,
          py::arg("link_masses") = py::make_tuple(1.06, 0.84, 0.5),
          py::arg("wheel_radius") = 0.2, py::arg("body_length") = 0.125,
          py::arg("link_lengths") = py::make_tuple(0.2, 0.2, 0.18), py::arg("gravity") = 9.81,
          py::arg("wheel_inertia") = py::none(), py::arg("body_inertia") = 0.0,
          py::arg("link_inertias") = py::make_tuple(0.0, 0.0, 0.0),
          py::arg("rotor_inertias") = py::make_tuple(0.0, 0.0, 0.0, 0.0));

  def_scalar(cls, "wheel_mass", &RobotParams::wheel_mass, "m_w, kg.");
  def_scalar(cls, "body_mass", &RobotParams::body_mass, "m0, kg.");
  def_array(cls, "link_masses", &RobotParams::link_masses, "(m1, m2, m3), kg.");
  def_scalar(cls, "wheel_radius", &RobotParams::wheel_radius, "R, m.");
  def_scalar(cls, "body_length", &RobotParams::body_length, "l0, m.");
  def_array(cls, "link_lengths", &RobotParams::link_lengths, "(l1, l2, l3), m.");
  def_scalar(cls, "gravity", &RobotParams::gravity, "g, m/s².");
  def_scalar(cls, "wheel_inertia", &RobotParams::wheel_inertia, "I_w about the axle, kg·m².");
  def_scalar(cls, "body_inertia", &RobotParams::body_inertia, "I0, kg·m².");
  def_array(cls, "link_inertias", &RobotParams::link_inertias, "(I1, I2, I3), kg·m².");
  def_array(cls, "rotor_inertias", &RobotParams::rotor_inertias,
            "Reflected rotor inertias of the wheel and arm motors (4,), kg·m².");

  cls.def_property_readonly("total_mass", &RobotParams::total_mass, "Sum of all masses, kg.");
  cls.def_static("paper", &RobotParams::paper, "The paper's Table 6 (the defaults).");
  cls.def("to_dict", &to_dict, "The fields as a dict; ``RobotParams(**d)`` rebuilds it.");
  cls.def(
      "replace",
      [](const RobotParams& p, const py::kwargs& changes) {
        py::object copy = py::cast(RobotParams(p));  // an rvalue: a new object, not an alias
        for (const auto& item : changes) {
          const std::string key = py::str(item.first);
          bool known = false;
          for (const char* name : kFieldNames) known = known || key == name;
          if (!known) {
            throw py::type_error("replace() got an unexpected keyword argument '" + key + "'");
          }
          copy.attr(key.c_str()) = item.second;
        }
        return copy.cast<RobotParams>();
      },
      "A copy with the given fields changed, e.g. ``p.replace(body_mass=10.0)``.");
  cls.def("__repr__", &repr);
  cls.def(py::self == py::self);
  cls.def("__copy__", [](const RobotParams& p) { return p; });
  cls.def("__deepcopy__", [](const RobotParams& p, py::dict) { return p; }, py::arg("memo"));
  cls.def(py::pickle([](const RobotParams& p) { return to_dict(p); },
                     [](const py::dict& d) {
                       return py::cast(RobotParams{})
                           .attr("replace")(**d)
                           .cast<RobotParams>();
                     }));
}

}  // namespace twowheel::bindings
