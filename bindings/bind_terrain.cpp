// Floor profiles and the wheel centre's path on them.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "twowheel/terrain/centre_path.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel::bindings {

namespace {

py::dict feature_to_dict(const FloorFeature& f) {
  py::dict d;
  d["kind"] = to_string(f.kind);
  d["start"] = f.start;
  switch (f.kind) {
    case FloorFeature::Kind::kStep: d["height"] = f.height; break;
    case FloorFeature::Kind::kRamp: d["length"] = f.length, d["rise"] = f.height; break;
    case FloorFeature::Kind::kBump: d["width"] = f.length, d["height"] = f.height; break;
    case FloorFeature::Kind::kRoughness:
      d["length"] = f.length, d["amplitude"] = f.height, d["cell"] = f.cell, d["seed"] = f.seed;
      break;
  }
  // The compliant contact's material and a step's rounded edge, only where set.
  if (f.has_material()) d["stiffness"] = f.stiffness, d["damping"] = f.damping;
  if (f.edge_radius != 0.0) d["edge_radius"] = f.edge_radius;
  return d;
}

// The keys each kind takes, in the order add_<kind> takes them.
void add_feature_from_dict(FloorProfile& profile, const py::dict& d) {
  py::dict rest = d.attr("copy")();
  const auto take = [&](const char* key) -> py::object {
    if (!rest.contains(key)) {
      throw py::value_error(std::string("floor feature is missing '") + key + "': " +
                            py::repr(d).cast<std::string>());
    }
    py::object value = rest[key];
    PyDict_DelItemString(rest.ptr(), key);
    return value;
  };
  const std::string kind = py::str(take("kind"));
  const auto number = [&](const char* key) {
    const py::object value = take(key);
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))) {
      throw py::type_error("floor feature '" + kind + "' key '" + key + "' must be a number, got " +
                           py::repr(value).cast<std::string>());
    }
    return value.cast<double>();
  };
  // Optional keys of every kind: the surface's material (both or neither) and a step's edge.
  FloorFeature f;
  const bool has_stiffness = rest.contains("stiffness"), has_damping = rest.contains("damping");
  if (has_stiffness != has_damping) {
    throw py::value_error("floor feature '" + kind + "' must give stiffness and damping together, "
                          "got only " + (has_stiffness ? "stiffness" : "damping"));
  }
  if (has_stiffness) {
    f.stiffness = number("stiffness");
    f.damping = number("damping");
    if (!(std::isfinite(f.stiffness) && f.stiffness > 0.0)) {
      throw py::value_error(kind + " stiffness must be a finite number > 0 N/m² (per metre of contact length), got " +
                            format_value(f.stiffness));
    }
    if (!(std::isfinite(f.damping) && f.damping >= 0.0)) {
      throw py::value_error(kind + " damping must be a finite number >= 0 s/m, got " +
                            format_value(f.damping));
    }
  }
  if (rest.contains("edge_radius")) f.edge_radius = number("edge_radius");
  if (kind == "step") {
    f.kind = FloorFeature::Kind::kStep;
    f.start = number("start");
    f.height = number("height");
    profile.add(f);
  } else if (kind == "ramp") {
    f.kind = FloorFeature::Kind::kRamp;
    f.start = number("start");
    f.length = number("length");
    f.height = number("rise");
    profile.add(f);
  } else if (kind == "bump") {
    f.kind = FloorFeature::Kind::kBump;
    f.start = number("start");
    f.length = number("width");
    f.height = number("height");
    profile.add(f);
  } else if (kind == "roughness") {
    const double start = number("start"), length = number("length");
    const double amplitude = number("amplitude"), cell = number("cell");
    const py::object seed = take("seed");
    const bool in_range = py::isinstance<py::int_>(seed) && !py::isinstance<py::bool_>(seed) &&
                          seed.attr("__ge__")(0).cast<bool>() &&
                          seed.attr("__le__")(py::int_(UINT64_MAX)).cast<bool>();
    if (!in_range) {
      throw py::value_error("roughness seed must be an integer in 0..2**64-1, got " +
                            py::repr(seed).cast<std::string>());
    }
    f.kind = FloorFeature::Kind::kRoughness;
    f.start = start, f.length = length, f.height = amplitude, f.cell = cell;
    f.seed = seed.cast<std::uint64_t>();
    profile.add(f);
  } else {
    throw py::value_error("floor feature kind must be 'step', 'ramp', 'bump' or 'roughness', got '" +
                          kind + "'");
  }
  if (!rest.empty()) {
    throw py::value_error("floor feature '" + kind + "' has unknown keys: " +
                          py::repr(rest.attr("keys")()).cast<std::string>());
  }
}

py::list features(const FloorProfile& profile) {
  py::list out;
  for (const FloorFeature& f : profile.features()) out.append(feature_to_dict(f));
  return out;
}

FloorProfile from_features(const py::iterable& items) {
  FloorProfile profile;
  for (py::handle item : items) {
    if (!py::isinstance<py::dict>(item)) {
      throw py::type_error("each floor feature must be a dict, got " +
                           std::string(py::str(py::type::of(item).attr("__name__"))));
    }
    add_feature_from_dict(profile, py::reinterpret_borrow<py::dict>(item));
  }
  return profile;
}

}  // namespace

void bind_terrain(py::module_& m) {
  py::class_<FloorProfile> floor(m, "FloorProfile", R"doc(
The floor under the wheel, z(x) in m: flat (z = 0) by default, or a chain of features laid out
left to right: steps, ramps, smooth bumps and seeded random roughness. Each ``add_*`` returns the
profile, so calls chain::

    floor = FloorProfile().add_step(1.0, 0.02).add_step(1.6, -0.02)

A profile pickles, compares by its features and round-trips through :attr:`features` (a list of
dicts, the form scenario files use).
)doc");
  floor.def(py::init<>())
      .def(py::init(&from_features), py::arg("features"),
           "A profile from a list of feature dicts (see :attr:`features`).")
      .def("add_step", &FloorProfile::add_step, py::arg("position"), py::arg("height"),
           py::return_value_policy::reference_internal, R"doc(
A vertical step.

Parameters
----------
position : float
    x of the edge, m.
height : float
    Rise, m (negative: a step down).
)doc")
      .def("add_ramp", &FloorProfile::add_ramp, py::arg("start"), py::arg("length"),
           py::arg("rise"), py::return_value_policy::reference_internal, R"doc(
A straight ramp with sharp corners.

Parameters
----------
start : float
    x of its foot, m.
length : float
    Its extent along x, m (> 0).
rise : float
    m (negative: down).
)doc")
      .def("add_bump", &FloorProfile::add_bump, py::arg("start"), py::arg("width"),
           py::arg("height"), py::return_value_policy::reference_internal, R"doc(
A smooth bump: four tangent arcs of radius ``bump_radius(width, height) = (w² + 4h²)/(16|h|)``.

Parameters
----------
start : float
    x where it begins, m.
width : float
    Its extent along x, m (> 0).
height : float
    Its peak, m (negative: a dip).
)doc")
      .def("add_roughness", &FloorProfile::add_roughness, py::arg("start"), py::arg("length"),
           py::arg("amplitude"), py::arg("cell"), py::arg("seed"),
           py::return_value_policy::reference_internal, R"doc(
Seeded random roughness: heights uniform in [-amplitude, amplitude] joined by straight pieces
(the same profile on every machine for the same seed).

Parameters
----------
start : float
    x where it begins, m.
length : float
    Its extent along x, m (> 0).
amplitude : float
    m (>= 0).
cell : float
    Spacing of the random heights, m (> 0).
seed : int
    Seed of the generator.
)doc")
      .def_static("bump_radius", &FloorProfile::bump_radius, py::arg("width"), py::arg("height"),
                  R"doc(
The radius of add_bump's arcs, m.

Parameters
----------
width : float
    m.
height : float
    m.
)doc")
      .def(
          "height",
          [](const FloorProfile& self,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
            py::array_t<double> out(x.request().shape);
            const double* in = x.data();
            double* o = out.mutable_data();
            for (py::ssize_t i = 0; i < x.size(); ++i) {
              if (!std::isfinite(in[i])) {
                throw py::value_error("x must be finite, got " + format_value(in[i]) +
                                      " at index " + std::to_string(i));
              }
              o[i] = self.height(in[i]);
            }
            return out;
          },
          py::arg("x"), R"doc(
The floor's height, m (the top where a step is vertical).

Parameters
----------
x : float or array_like
    m.
)doc")
      .def_property_readonly("features", &features, "The features, a list of dicts.")
      .def_property_readonly("is_flat", &FloorProfile::is_flat, "No features.")
      .def_property_readonly("final_height", &FloorProfile::final_height,
                             "z after the last feature, m.")
      .def_property_readonly("end", &FloorProfile::end,
                             "x where the last feature ends, m (-inf when flat).")
      .def("__eq__", [](const FloorProfile& a, const FloorProfile& b) {
        return features(a).equal(features(b));
      })
      .def("__repr__", [](const FloorProfile& self) {
        return "FloorProfile(" + py::repr(features(self)).cast<std::string>() + ")";
      })
      .def(py::pickle([](const FloorProfile& self) { return py::make_tuple(features(self)); },
                      [](const py::tuple& state) { return from_features(state[0]); }));

  py::class_<CentrePath>(m, "CentrePath", R"doc(
The path of the centre of a wheel of radius R rolling on a floor profile: the floor offset by R,
arcs of radius R about convex corners, kinks where the wheel touches two points at once (the
foot of a step). The arc length along it is R·φ, and equals x on the level floor before the
first feature.

Parameters
----------
profile : FloorProfile
wheel_radius : float
    R, m (0 < R <= 2).
)doc")
      .def(py::init<const FloorProfile&, double>(), py::arg("profile"), py::arg("wheel_radius"))
      .def_property_readonly("radius", &CentrePath::radius, "R, m.")
      .def_property_readonly("kinks", &CentrePath::kinks, "Arc lengths of the kinks, m.")
      .def("kink_angle", &CentrePath::kink_angle, py::arg("kink"),
           R"doc(
The turn of the path's tangent at a kink, rad (> 0: the path turns up).

Parameters
----------
kink : int
    Index into :attr:`kinks`.
)doc")
      .def(
          "at",
          [](const CentrePath& self, double wheel_angle) {
            require_finite(wheel_angle, "wheel_angle");
            return self.at(wheel_angle);
          },
          py::arg("wheel_angle"), R"doc(
The CentrePathPoint at a wheel angle.

Parameters
----------
wheel_angle : float
    φ = θw + θ0, rad.
)doc")
      .def(
          "centre",
          [](const CentrePath& self,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& arc_length) {
            const py::ssize_t n = arc_length.size();
            Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> out(n, 2);
            for (py::ssize_t i = 0; i < n; ++i) {
              const double s = arc_length.data()[i];
              if (!std::isfinite(s)) {
                throw py::value_error("arc_length must be finite, got " + format_value(s) +
                                      " at index " + std::to_string(i));
              }
              out.row(i) = self.at(s / self.radius()).position.transpose();
            }
            return out;
          },
          py::arg("arc_length"), R"doc(
Axle positions along the path, for drawing: an (n, 2) array of (x, z), m.

Parameters
----------
arc_length : array_like
    σ = R φ, m.
)doc");

}

}  // namespace twowheel::bindings
