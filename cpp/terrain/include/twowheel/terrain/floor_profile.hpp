#pragma once
/// \file floor_profile.hpp
/// The floor's height profile z(x) under the wheel: flat, or made of steps, ramps, bumps and
/// seeded random roughness, laid out left to right. The profile is a chain of straight pieces
/// and circular arcs (rounded corners); `CentrePath` turns it into the path of a wheel's centre.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "twowheel/core/types.hpp"

namespace twowheel {

/// One feature of a profile, as the user gave it (the profile's pickle form).
struct FloorFeature {
  enum class Kind { kStep, kRamp, kBump, kRoughness };
  Kind kind = Kind::kStep;
  double start = 0.0;      ///< m: the step's edge, the ramp's foot, the bump's or roughness's start
  double length = 0.0;     ///< m along x: 0 for a step; the ramp's, bump's or roughness's extent
  double height = 0.0;     ///< m: the rise (negative: down); a bump's peak; roughness's amplitude
  double cell = 0.0;       ///< m: roughness only, the spacing of its random heights
  std::uint64_t seed = 0;  ///< roughness only
  /// The surface's material for the compliant contact (CompliantContact), from this feature's
  /// start to the next feature's: normal stiffness per metre of contact length N/m² and
  /// Hunt–Crossley damping s/m. NaN (the
  /// default): the floor's, ContactParams::floor_stiffness / floor_damping. A carpet is a step
  /// up with the carpet's material and a step down with none (back to the floor's).
  double stiffness = std::numeric_limits<double>::quiet_NaN();
  double damping = std::numeric_limits<double>::quiet_NaN();
  /// m: a step's top edge rounded to this radius (0: sharp), at most |height|; other kinds 0.
  double edge_radius = 0.0;
  bool has_material() const { return stiffness == stiffness; }  ///< stiffness is set
  /// The checks of this feature on its own: finite values within the profile's bounds, the
  /// kind's geometry (a step's nonzero rise and the edge that fits its face, a ramp's or a
  /// roughness's positive length, a bump's height below half its width, ...), the material.
  /// std::invalid_argument naming the kind, the field and the value. FloorProfile::add()
  /// checks these and then where the feature goes in the profile.
  void validate() const;
};

/// One kind of feature with its field list, as the parameter structs have theirs
/// (`visit_fields`, docs/architecture.md "One field list"): the keys a scenario file's
/// [[floor]] table and the profile's feature dicts use, each mapped onto FloorFeature's member
/// (a ramp's `rise` and a roughness's `amplitude` are its `height`, a bump's `width` its
/// `length`). The first kRequiredFields are the kind's geometry, which a feature must give; the
/// rest (the surface's material, a step's edge) are optional.
template <FloorFeature::Kind K>
struct FloorFeatureOf : FloorFeature {
  static constexpr Kind kKind = K;
  static constexpr std::size_t kRequiredFields = K == Kind::kStep        ? 2
                                                 : K == Kind::kRoughness ? 5
                                                                         : 3;

  FloorFeatureOf() { kind = K; }
  /// `feature`, which must be of kind K, as this type.
  explicit FloorFeatureOf(const FloorFeature& feature) : FloorFeature(feature) {}

  /// Every field once, as `visit("name", &member)`: the geometry in the order add_<kind>()
  /// takes it, then `stiffness`, `damping` (both or neither) and, for a step, `edge_radius`.
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("start", field(&FloorFeature::start));
    if constexpr (K == Kind::kStep) {
      visit("height", field(&FloorFeature::height));
    } else if constexpr (K == Kind::kRamp) {
      visit("length", field(&FloorFeature::length));
      visit("rise", field(&FloorFeature::height));
    } else if constexpr (K == Kind::kBump) {
      visit("width", field(&FloorFeature::length));
      visit("height", field(&FloorFeature::height));
    } else {
      visit("length", field(&FloorFeature::length));
      visit("amplitude", field(&FloorFeature::height));
      visit("cell", field(&FloorFeature::cell));
      visit("seed", field(&FloorFeature::seed));
    }
    visit("stiffness", field(&FloorFeature::stiffness));
    visit("damping", field(&FloorFeature::damping));
    if constexpr (K == Kind::kStep) visit("edge_radius", field(&FloorFeature::edge_radius));
  }

 private:
  // A member of the base as one of this type (what a visitor of this type's fields takes).
  template <class M>
  static constexpr M FloorFeatureOf::* field(M FloorFeature::* member) {
    return member;
  }
};

using FloorStep = FloorFeatureOf<FloorFeature::Kind::kStep>;
using FloorRamp = FloorFeatureOf<FloorFeature::Kind::kRamp>;
using FloorBump = FloorFeatureOf<FloorFeature::Kind::kBump>;
using FloorRoughness = FloorFeatureOf<FloorFeature::Kind::kRoughness>;

/// "step", "ramp", "bump" or "roughness": the kind's name in messages and scenario files.
const char* to_string(FloorFeature::Kind kind);

/// A piece of the profile: a straight segment from `start` to `end`, or a circular arc of
/// `radius` about `centre` from `start` to `end` (concave: the floor bends up, a valley).
struct ProfilePiece {
  bool is_arc = false;
  bool concave = false;
  Vector2 start = Vector2::Zero(), end = Vector2::Zero();  ///< (x, z), m
  Vector2 centre = Vector2::Zero();                        ///< (x, z), m, arcs only
  double radius = 0.0;                                     ///< m, arcs only
};

/// The floor under the wheel, z(x) in m, flat z = 0 left of the first feature and level after
/// the last one at the height the features left it. Features are added in increasing x and must
/// not overlap (std::invalid_argument names the feature and the positions otherwise).
class FloorProfile {
 public:
  /// Bounds on a profile, so that its centre path (built at <= 1 mm) stays cheap: every
  /// feature within |x| <= kMaxExtent m, a roughness of at most kMaxRoughnessCells heights.
  static constexpr double kMaxExtent = 1e3;
  static constexpr double kMaxRoughnessCells = 1e4;

  /// A flat floor at z = 0.
  FloorProfile() = default;

  /// A vertical step at x = `position` (m) of `height` (m; negative: a step down).
  FloorProfile& add_step(double position, double height);
  /// A straight ramp from x = `start` over `length` (m) rising by `rise` (m; negative: down),
  /// with sharp corners at both ends.
  FloorProfile& add_ramp(double start, double length, double rise);
  /// A smooth bump (negative `height`: a dip) from x = `start` over `width` (m), peaking at
  /// `height` in its middle: four tangent circular arcs of one radius (bump_radius), concave at
  /// the feet and convex at the crest, so the profile's slope is continuous. A wheel whose
  /// radius is below that radius rolls over it on a smooth path; a larger one meets kinks.
  FloorProfile& add_bump(double start, double width, double height);
  /// Random roughness from x = `start` over `length` (m): heights drawn uniformly in
  /// [−amplitude, amplitude] (m) about every `cell` (m; the spacing is length/⌈length/cell⌉,
  /// so that a whole number fits) from a seeded generator (bitwise the same
  /// profile for the same seed everywhere), joined by straight pieces, back to the base height
  /// at the end.
  FloorProfile& add_roughness(double start, double length, double amplitude, double cell,
                              std::uint64_t seed);
  /// Adds a feature given as data (used by the scenario files and unpickling). Adding a feature
  /// costs O(its own pieces): a profile of n features builds in O(n).
  FloorProfile& add(const FloorFeature& feature);

  /// The radius of the arcs of add_bump(·, width, height), m: (w² + 4h²)/(16|h|).
  static double bump_radius(double width, double height);

  bool is_flat() const { return features_.empty(); }
  const std::vector<FloorFeature>& features() const { return features_; }
  /// The profile as pieces, left to right, starting and ending on the level floor.
  const std::vector<ProfilePiece>& pieces() const { return pieces_; }
  /// z(x), m (the highest point where a step is vertical); O(log n) in the pieces.
  double height(double x) const;
  /// The height after the last feature, m.
  double final_height() const { return level_; }
  /// x where the last feature ends, m (−inf when flat).
  double end() const { return end_; }

 private:
  struct Vertex {
    Vector2 point;
    double fillet = 0.0;  // radius of the arc rounding this corner, m; 0 = sharp
  };
  void append(const FloorFeature& feature, const std::vector<Vertex>& vertices, double end,
              double level);
  // Vertex i of the chain the pieces are built on: 5 m of level floor, the vertices, 5 m of
  // level floor (i = 0 .. vertices_.size() + 1).
  Vertex chain_vertex(std::size_t i) const;
  // Rebuilds the pieces of chain vertices `from` and after, keeping the earlier ones.
  void rebuild_pieces(std::size_t from);

  std::vector<FloorFeature> features_;
  std::vector<Vertex> vertices_;
  std::vector<ProfilePiece> pieces_;
  std::vector<std::size_t> first_piece_;  // per chain vertex: the index of its first piece
  double level_ = 0.0;
  double end_ = -std::numeric_limits<double>::infinity();
};

}  // namespace twowheel
