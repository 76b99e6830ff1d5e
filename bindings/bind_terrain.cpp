// Floor profiles and the wheel centre's path on them.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/terrain/centre_path.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel::bindings {

namespace {

// The docs of the fields every kind shares (the geometry's are given per kind).
constexpr const char* kStiffnessDoc =
    "N/m: the surface's normal stiffness for the compliant contact from this feature's start to "
    "the next feature's (NaN, the default: the floor's, ContactParams.floor_stiffness); with "
    "damping, both or neither.";
constexpr const char* kDampingDoc =
    "s/m: the surface's Hunt-Crossley damping (NaN: the floor's, ContactParams.floor_damping).";

// One kind of floor feature as a Python class, from its field list (FloorFeatureOf::
// visit_fields): the geometry required, the material (and a step's edge) optional. `example`
// is a feature of the kind that fits on a flat floor at x = 0: the base _invalid_field copies
// the fields over (the required fields are always given, so the constructor never takes its
// values).
template <class F>
void bind_feature(py::module_& m, const char* name, const char* doc, const F& example,
                  const std::vector<std::pair<const char*, const char*>>& geometry_docs) {
  StructBinder<F> binder(m, name, doc, example);
  for (const auto& [field, text] : geometry_docs) binder.doc(field, text);
  binder.doc("stiffness", kStiffnessDoc).doc("damping", kDampingDoc);
  if constexpr (F::kKind == FloorFeature::Kind::kStep) {
    binder.doc("edge_radius",
               "m: the top edge rounded to this radius (0: sharp), at most |height|.");
  }
  std::vector<std::string> required;
  F::visit_fields([&](const char* field, auto) {
    if (required.size() < F::kRequiredFields) required.emplace_back(field);
  });
  binder.required(required);
  binder.cls().attr("kind") = to_string(F::kKind);
  binder.cls().def_static(
      "example",
      [example](double start) {
        F feature = example;
        feature.start = start;
        return feature;
      },
      py::arg("start") = 0.0, R"doc(
A feature of this kind that fits on a level floor: a start for building one key by key, and
what a field's value is tried against to find the key an error is reported under.

Parameters
----------
start : float, optional
    x where it begins, m (0 by default).
)doc");
  binder.cls().def(
      "validate", [](const F& self) { self.validate(); },
      "Raise ValueError if the feature is invalid on its own (FloorProfile.add also checks "
      "where it goes), naming the kind, the field and the value.");
  binder.finish();
}

// The feature as a dict, the form scenario files and pickles use: "kind", the geometry, and the
// optional fields that differ from their defaults (NaN material, a sharp edge).
template <class F>
py::dict dict_of(const FloorFeature& feature) {
  const F f(feature), defaults;
  py::dict d;
  d["kind"] = to_string(F::kKind);
  std::size_t index = 0;
  F::visit_fields([&](const char* field, auto member) {
    const auto value = f.*member, unset = defaults.*member;
    const bool is_default = value == unset || (value != value && unset != unset);
    if (index++ < F::kRequiredFields || !is_default) d[field] = value;
  });
  return d;
}

// The kinds, each a FloorFeatureOf<K>: a new kind is one more here (and its bind_feature()).
template <class... Kinds>
struct FeatureKinds {
  static py::dict to_dict(const FloorFeature& feature) {
    py::dict out;
    static_cast<void>(
        ((feature.kind == Kinds::kKind && (out = dict_of<Kinds>(feature), true)) || ...));
    return out;
  }
  // The classes by kind name, in the order of FloorFeature::Kind.
  static py::dict types() {
    py::dict types;
    ((types[to_string(Kinds::kKind)] = py::type::of<Kinds>()), ...);
    return types;
  }
  // `item` as a feature when it is an object of one of the kinds.
  static std::optional<FloorFeature> cast(py::handle item) {
    std::optional<FloorFeature> out;
    static_cast<void>(
        ((py::isinstance<Kinds>(item) && (out = item.cast<const Kinds&>(), true)) || ...));
    return out;
  }
};
using AllKinds = FeatureKinds<FloorStep, FloorRamp, FloorBump, FloorRoughness>;

py::dict feature_to_dict(const FloorFeature& f) { return AllKinds::to_dict(f); }

py::dict feature_types() { return AllKinds::types(); }

// A feature object (FloorStep, ...) or a dict {"kind": ..., its fields} as the feature it is:
// the dict through its kind's keyword constructor, so unknown, missing and mistyped keys are
// TypeErrors naming the key, as for every struct.
FloorFeature feature_of(py::handle item) {
  if (const std::optional<FloorFeature> feature = AllKinds::cast(item)) return *feature;
  if (!py::isinstance<py::dict>(item)) {
    throw py::type_error(
        "each floor feature must be a dict or a FloorStep, FloorRamp, FloorBump "
        "or FloorRoughness, got " +
        std::string(py::str(py::type::of(item).attr("__name__"))));
  }
  py::dict fields = py::reinterpret_borrow<py::dict>(item).attr("copy")();
  if (!fields.contains("kind")) {
    throw py::value_error("floor feature is missing 'kind': " + py::repr(item).cast<std::string>());
  }
  const py::object kind = fields.attr("pop")("kind");
  const py::dict types = feature_types();
  if (!py::isinstance<py::str>(kind) || !types.contains(kind)) {
    throw py::value_error("floor feature kind must be 'step', 'ramp', 'bump' or 'roughness', got " +
                          py::repr(kind).cast<std::string>());
  }
  return feature_of(types[kind](**fields));
}

py::list features(const FloorProfile& profile) {
  py::list out;
  for (const FloorFeature& f : profile.features()) out.append(feature_to_dict(f));
  return out;
}

FloorProfile from_features(const py::iterable& items) {
  FloorProfile profile;
  for (py::handle item : items) profile.add(feature_of(item));
  return profile;
}

}  // namespace

void bind_terrain(py::module_& m) {
  bind_feature<FloorStep>(
      m, "FloorStep", R"doc(
A vertical step of a FloorProfile, ``[[floor]]`` ``kind = "step"`` in a scenario file.

Keyword arguments: ``start`` and ``height`` (required), ``stiffness`` and ``damping`` (both or
neither), ``edge_radius``.
)doc",
      FloorStep(FloorFeature{FloorFeature::Kind::kStep, 0.0, 0.0, 0.01, 0.0, 0}),
      {{"start", "m: x of the edge."}, {"height", "m: the rise (negative: a step down)."}});
  bind_feature<FloorRamp>(
      m, "FloorRamp", R"doc(
A straight ramp of a FloorProfile with sharp corners, ``kind = "ramp"`` in a scenario file.

Keyword arguments: ``start``, ``length`` and ``rise`` (required), ``stiffness`` and ``damping``.
)doc",
      FloorRamp(FloorFeature{FloorFeature::Kind::kRamp, 0.0, 1.0, 0.05, 0.0, 0}),
      {{"start", "m: x of its foot."},
       {"length", "m: its extent along x (> 0)."},
       {"rise", "m (negative: down)."}});
  bind_feature<FloorBump>(
      m, "FloorBump", R"doc(
A smooth bump of a FloorProfile (four tangent arcs), ``kind = "bump"`` in a scenario file.

Keyword arguments: ``start``, ``width`` and ``height`` (required), ``stiffness`` and ``damping``.
)doc",
      FloorBump(FloorFeature{FloorFeature::Kind::kBump, 0.0, 0.6, 0.02, 0.0, 0}),
      {{"start", "m: x where it begins."},
       {"width", "m: its extent along x (> 0)."},
       {"height", "m: its peak (negative: a dip), |height| < width/2."}});
  bind_feature<FloorRoughness>(
      m, "FloorRoughness", R"doc(
Seeded random roughness of a FloorProfile, ``kind = "roughness"`` in a scenario file.

Keyword arguments: ``start``, ``length``, ``amplitude``, ``cell`` and ``seed`` (required),
``stiffness`` and ``damping``.
)doc",
      FloorRoughness(FloorFeature{FloorFeature::Kind::kRoughness, 0.0, 1.0, 0.003, 0.05, 1}),
      {{"start", "m: x where it begins."},
       {"length", "m: its extent along x (> 0)."},
       {"amplitude", "m: heights uniform in [-amplitude, amplitude] (>= 0)."},
       {"cell", "m: the spacing of the random heights (> 0)."},
       {"seed", "The generator's seed, 0..2**64-1."}});

  py::class_<FloorProfile> floor(m, "FloorProfile", R"doc(
The floor under the wheel, z(x) in m: flat (z = 0) by default, or a chain of features laid out
left to right: steps, ramps, smooth bumps and seeded random roughness. Each ``add_*`` returns the
profile, so calls chain::

    floor = FloorProfile().add_step(1.0, 0.02).add_step(1.6, -0.02)

A profile pickles, compares by its features and round-trips through :attr:`features` (a list of
dicts, the form scenario files use). A feature is also an object of its kind's class
(:class:`FloorStep`, :class:`FloorRamp`, :class:`FloorBump`, :class:`FloorRoughness`, by kind
in :attr:`feature_types`), built from the same field list.
)doc");
  floor.attr("feature_types") = feature_types();
  floor.def(py::init<>())
      .def(py::init(&from_features), py::arg("features"),
           "A profile from a list of features: dicts (see :attr:`features`) or feature objects.")
      .def(
          "add",
          [](FloorProfile& self, const py::handle& feature) -> FloorProfile& {
            return self.add(feature_of(feature));
          },
          py::arg("feature"), py::return_value_policy::reference_internal, R"doc(
Add a feature after the last one.

Parameters
----------
feature : FloorStep, FloorRamp, FloorBump, FloorRoughness or dict
)doc")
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
      .def("__eq__", [](const FloorProfile& a,
                        const FloorProfile& b) { return features(a).equal(features(b)); })
      .def("__repr__",
           [](const FloorProfile& self) {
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
