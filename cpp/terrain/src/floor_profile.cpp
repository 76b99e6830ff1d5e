#include "twowheel/terrain/floor_profile.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

const char* to_string(FloorFeature::Kind kind) {
  switch (kind) {
    case FloorFeature::Kind::kStep:
      return "step";
    case FloorFeature::Kind::kRamp:
      return "ramp";
    case FloorFeature::Kind::kBump:
      return "bump";
    case FloorFeature::Kind::kRoughness:
      return "roughness";
  }
  return "feature";
}

double FloorProfile::bump_radius(double width, double height) {
  require_positive(width, "width");
  require_finite(height, "height");
  if (height == 0.0) throw std::invalid_argument("bump height must be nonzero, got 0");
  if (!(std::abs(height) < 0.5 * width)) {
    throw std::invalid_argument("bump height must be below half its width (|height| < width/2 = " +
                                format_value(0.5 * width) + " m), got " + format_value(height));
  }
  // Each half is an S of two arcs of one radius ρ, each turning by θ: 2ρ sin θ = w/2 and
  // 2ρ (1 − cos θ) = |h|, so tan(θ/2) = 2|h|/w.
  const double half = 0.5 * width;
  const double turn = 2.0 * std::atan(std::abs(height) / half);
  return half / (2.0 * std::sin(turn));
}

FloorProfile& FloorProfile::add_step(double position, double height) {
  return add(FloorFeature{FloorFeature::Kind::kStep, position, 0.0, height, 0.0, 0});
}

FloorProfile& FloorProfile::add_ramp(double start, double length, double rise) {
  return add(FloorFeature{FloorFeature::Kind::kRamp, start, length, rise, 0.0, 0});
}

FloorProfile& FloorProfile::add_bump(double start, double width, double height) {
  return add(FloorFeature{FloorFeature::Kind::kBump, start, width, height, 0.0, 0});
}

FloorProfile& FloorProfile::add_roughness(double start, double length, double amplitude,
                                          double cell, std::uint64_t seed) {
  return add(FloorFeature{FloorFeature::Kind::kRoughness, start, length, amplitude, cell, seed});
}

void FloorFeature::validate() const {
  const FloorFeature& f = *this;
  const std::string name = std::string(to_string(f.kind)) + " ";
  require_finite(f.start, (name + "start").c_str());
  require_finite(f.height, (name + "height").c_str());
  require_finite(f.length, (name + "length").c_str());
  // A centre path is built over the whole profile at <= 1 mm: bound its extent and detail.
  const double extent = FloorProfile::kMaxExtent;
  if (std::abs(f.start) > extent || std::abs(f.start + f.length) > extent ||
      std::abs(f.height) > 1e3) {
    throw std::invalid_argument(name + "must lie within |x| <= " + format_value(extent) +
                                " m and |height| <= 1e3 m, got start = " + format_value(f.start) +
                                " m, length = " + format_value(f.length) +
                                " m, height = " + format_value(f.height) + " m");
  }
  if (f.has_material() && !(std::isfinite(f.stiffness) && f.stiffness > 0.0)) {
    throw std::invalid_argument(
        name + "stiffness must be a finite number > 0 N/m² (per metre of contact length), got " +
        format_value(f.stiffness));
  }
  if (f.has_material() != (f.damping == f.damping)) {
    throw std::invalid_argument(name +
                                "stiffness and damping go together (both set or neither), got "
                                "stiffness = " +
                                format_value(f.stiffness) +
                                ", damping = " + format_value(f.damping));
  }
  if (f.has_material() && !(std::isfinite(f.damping) && f.damping >= 0.0)) {
    throw std::invalid_argument(name + "damping must be a finite number >= 0 s/m, got " +
                                format_value(f.damping));
  }
  if (!(std::isfinite(f.edge_radius) && f.edge_radius >= 0.0)) {
    throw std::invalid_argument(name + "edge_radius must be a finite number >= 0 m, got " +
                                format_value(f.edge_radius));
  }
  if (f.kind != FloorFeature::Kind::kStep && f.edge_radius != 0.0) {
    throw std::invalid_argument(name + "has no edge to round: edge_radius is for steps, got " +
                                format_value(f.edge_radius));
  }
  switch (f.kind) {
    case FloorFeature::Kind::kStep:
      if (f.height == 0.0) throw std::invalid_argument("step height must be nonzero, got 0");
      if (!(f.edge_radius <= std::abs(f.height))) {
        throw std::invalid_argument(
            "step edge_radius must be <= |height| = " + format_value(std::abs(f.height)) +
            " m (the face it rounds), got " + format_value(f.edge_radius) + " m");
      }
      break;
    case FloorFeature::Kind::kRamp:
      require_positive(f.length, "ramp length");
      break;
    case FloorFeature::Kind::kBump:
      FloorProfile::bump_radius(f.length, f.height);  // checks the width and the height
      break;
    case FloorFeature::Kind::kRoughness:
      require_positive(f.length, "roughness length");
      require_positive(f.cell, "roughness cell");
      require_non_negative(f.height, "roughness amplitude");
      if (std::ceil(f.length / f.cell - 1e-9) > FloorProfile::kMaxRoughnessCells) {
        throw std::invalid_argument(
            "roughness length / cell must be <= " + format_value(FloorProfile::kMaxRoughnessCells) +
            ", got " + format_value(f.length / f.cell));
      }
      break;
  }
}

FloorProfile& FloorProfile::add(const FloorFeature& f) {
  f.validate();
  if (f.start < end_) {
    throw std::invalid_argument(
        std::string(to_string(f.kind)) + " at x = " + format_value(f.start) +
        " m overlaps the previous feature, which ends at x = " + format_value(end_) +
        " m (features go left to right)");
  }
  const double z = level_;
  std::vector<Vertex> added;
  double end = f.start, level = z;
  switch (f.kind) {
    case FloorFeature::Kind::kStep:
      // The top edge is the convex corner: up, the face's top; down, the edge it falls from.
      if (f.height > 0.0) {
        added = {{Vector2(f.start, z)}, {Vector2(f.start, z + f.height), f.edge_radius}};
      } else {
        added = {{Vector2(f.start, z), f.edge_radius}, {Vector2(f.start, z + f.height)}};
      }
      level = z + f.height;
      break;
    case FloorFeature::Kind::kRamp:
      added = {{Vector2(f.start, z)}, {Vector2(f.start + f.length, z + f.height)}};
      end = f.start + f.length;
      level = z + f.height;
      break;
    case FloorFeature::Kind::kBump: {
      const double rho = bump_radius(f.length, f.height);
      const double half = 0.5 * f.length;
      const double turn = 2.0 * std::atan(std::abs(f.height) / half);
      // The corners whose rounding gives the S arcs: the feet where the level floor meets the
      // tangent at the inflection, the crest where the two tangents meet.
      const double foot = rho * std::tan(0.5 * turn);
      const double apex =
          std::copysign(0.5 * std::abs(f.height) + 0.5 * half * std::tan(turn), f.height);
      added = {{Vector2(f.start + foot, z), rho},
               {Vector2(f.start + half, z + apex), rho},
               {Vector2(f.start + f.length - foot, z), rho}};
      end = f.start + f.length;
      break;
    }
    case FloorFeature::Kind::kRoughness: {
      const double cells = std::ceil(f.length / f.cell - 1e-9);
      const int n = std::max(1, static_cast<int>(cells));
      std::mt19937_64 engine(f.seed);
      added.push_back({Vector2(f.start, z)});
      for (int k = 1; k < n; ++k) {
        // 53 random bits to [-1, 1): the same sequence with every standard library.
        const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
        added.push_back({Vector2(f.start + k * (f.length / n), z + f.height * (2.0 * u - 1.0))});
      }
      added.push_back({Vector2(f.start + f.length, z)});
      end = f.start + f.length;
      break;
    }
  }
  append(f, added, end, level);
  return *this;
}

void FloorProfile::append(const FloorFeature& feature, const std::vector<Vertex>& vertices,
                          double end, double level) {
  // Chain vertex j's pieces read vertices j−1 .. j+2 of the chain (the arc at j, the line to
  // j+1 shortened by the arcs at both ends), and the chain changes from the last vertex on (its
  // fillet may merge with the first new one's, the level floor after it moves): only the pieces
  // from the vertex before it are rebuilt, so a profile of n features costs O(n) to build.
  const std::size_t old_count = vertices_.size();
  const std::size_t from = old_count == 0 ? 0 : old_count - 1;
  const std::size_t kept_pieces = from < first_piece_.size() ? first_piece_[from] : 0;
  // What a rejected feature must restore: the profile stays as it was.
  const std::vector<ProfilePiece> old_tail(pieces_.begin() + kept_pieces, pieces_.end());
  const std::vector<std::size_t> old_first(
      first_piece_.begin() + std::min(from, first_piece_.size()), first_piece_.end());
  const double old_fillet = old_count == 0 ? 0.0 : vertices_.back().fillet;
  const double old_end = end_, old_level = level_;
  for (const Vertex& v : vertices) {
    if (!vertices_.empty() && (vertices_.back().point - v.point).norm() < 1e-12) {
      vertices_.back().fillet = std::max(vertices_.back().fillet, v.fillet);
      continue;
    }
    vertices_.push_back(v);
  }
  end_ = end;
  level_ = level;
  try {
    rebuild_pieces(from);
  } catch (...) {
    vertices_.resize(old_count);
    if (old_count > 0) vertices_.back().fillet = old_fillet;
    end_ = old_end;
    level_ = old_level;
    pieces_.resize(kept_pieces);
    pieces_.insert(pieces_.end(), old_tail.begin(), old_tail.end());
    first_piece_.resize(std::min(from, first_piece_.size()));
    first_piece_.insert(first_piece_.end(), old_first.begin(), old_first.end());
    throw;
  }
  features_.push_back(feature);
}

FloorProfile::Vertex FloorProfile::chain_vertex(std::size_t i) const {
  // The level floor joins on both sides: 5 m of it (more than two radii of any wheel
  // CentrePath accepts) start and end the chain.
  if (i == 0) return {vertices_.front().point - Vector2(5.0, 0.0)};
  if (i == vertices_.size() + 1) return {Vector2(vertices_.back().point.x() + 5.0, level_)};
  return vertices_[i - 1];
}

void FloorProfile::rebuild_pieces(std::size_t from) {
  pieces_.resize(from < first_piece_.size() ? first_piece_[from] : 0);
  first_piece_.resize(std::min(from, first_piece_.size()));
  if (vertices_.empty()) return;
  const std::size_t n = vertices_.size() + 2;  // chain vertices
  // The arcs rounding chain vertices from .. n−2 and the tangent lengths they take.
  const std::size_t count = n - from;
  std::vector<double> cut(count, 0.0);
  std::vector<ProfilePiece> arcs(count);
  std::vector<bool> has_arc(count, false);
  for (std::size_t i = std::max<std::size_t>(from, 1); i + 1 < n; ++i) {
    const Vertex previous = chain_vertex(i - 1), here = chain_vertex(i), next = chain_vertex(i + 1);
    const Vector2 d1 = (here.point - previous.point).normalized();
    const Vector2 d2 = (next.point - here.point).normalized();
    const double turn = std::atan2(cross(d1, d2), d1.dot(d2));
    if (std::abs(std::abs(turn) - M_PI) < 1e-9) {
      throw std::invalid_argument(
          "the floor folds back on itself at x = " + format_value(here.point.x()) +
          " m (a step up and down at the same place?)");
    }
    const double rho = here.fillet;
    if (rho <= 0.0 || std::abs(turn) < 1e-12) continue;
    const double t = rho * std::tan(0.5 * std::abs(turn));
    ProfilePiece arc;
    arc.is_arc = true;
    arc.concave = turn > 0.0;  // a left (counter-clockwise) turn bends the floor up
    arc.radius = rho;
    arc.start = here.point - t * d1;
    arc.end = here.point + t * d2;
    const Vector2 left_normal(-d1.y(), d1.x());
    arc.centre = arc.start + (arc.concave ? rho : -rho) * left_normal;
    cut[i - from] = t;
    arcs[i - from] = arc;
    has_arc[i - from] = true;
  }
  for (std::size_t i = from; i + 1 < n; ++i) {
    const Vector2 a = chain_vertex(i).point, b = chain_vertex(i + 1).point;
    const double length = (b - a).norm();
    const double cut_out = cut[i - from], cut_in = cut[i + 1 - from];
    if (cut_out + cut_in > length * (1.0 + 1e-9) + 1e-12) {
      throw std::invalid_argument("the rounded corners at x = " + format_value(a.x()) + " and " +
                                  format_value(b.x()) + " m do not fit on the piece between them");
    }
    first_piece_.push_back(pieces_.size());
    const Vector2 d = (b - a) / length;
    if (has_arc[i - from]) pieces_.push_back(arcs[i - from]);
    ProfilePiece line;
    line.start = a + cut_out * d;
    line.end = b - cut_in * d;
    if ((line.end - line.start).norm() > 1e-12) pieces_.push_back(line);
  }
}

double FloorProfile::height(double x) const {
  if (pieces_.empty() || x < pieces_.front().start.x()) return 0.0;
  if (x > pieces_.back().end.x()) return level_;
  // The chain runs left to right (features in increasing x, none folding back), so the pieces'
  // x ranges are sorted: the ones that hold x are a run found by bisection, more than one only
  // where a vertical step stands at x.
  const auto first = std::lower_bound(
      pieces_.begin(), pieces_.end(), x,
      [](const ProfilePiece& p, double value) { return std::max(p.start.x(), p.end.x()) < value; });
  double best = -std::numeric_limits<double>::infinity();
  for (auto it = first; it != pieces_.end(); ++it) {
    const ProfilePiece& p = *it;
    const double x0 = std::min(p.start.x(), p.end.x()), x1 = std::max(p.start.x(), p.end.x());
    if (x0 > x) break;
    if (x > x1) continue;
    double z;
    if (!p.is_arc) {
      z = x1 - x0 < 1e-15 ? std::max(p.start.y(), p.end.y())
                          : p.start.y() + (p.end.y() - p.start.y()) * (x - p.start.x()) /
                                              (p.end.x() - p.start.x());
    } else {
      const double dx = x - p.centre.x();
      const double root = std::sqrt(std::max(0.0, p.radius * p.radius - dx * dx));
      z = p.concave ? p.centre.y() - root : p.centre.y() + root;
    }
    best = std::max(best, z);
  }
  return best;
}

}  // namespace twowheel
