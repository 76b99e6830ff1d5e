#include "twowheel/terrain/centre_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

// One candidate for the centre's height over an interval of x: the disc resting on one piece
// of the floor (a line's offset, an arc's offset) or on one corner point (a circle of radius R
// about it). The centre path is the highest candidate at every x.
struct Candidate {
  enum Type { kLine, kAbove, kBelow } type;
  double x0, x1;        // where it applies, m
  Vector2 origin;       // line: a point on it; arcs: the centre
  double slope = 0.0;   // line: dz/dx
  double radius = 0.0;  // arcs, m

  bool covers(double x) const { return x >= x0 && x <= x1; }
  double height(double x) const {
    if (type == kLine) return origin.y() + slope * (x - origin.x());
    const double dx = x - origin.x();
    const double root = std::sqrt(std::max(0.0, radius * radius - dx * dx));
    return type == kAbove ? origin.y() + root : origin.y() - root;
  }
  double slope_at(double x) const {
    if (type == kLine) return slope;
    const double dx = x - origin.x();
    const double root = std::sqrt(std::max(1e-300, radius * radius - dx * dx));
    return type == kAbove ? -dx / root : dx / root;
  }
};

std::vector<Candidate> candidates_for(const FloorProfile& profile, double r) {
  std::vector<Candidate> out;
  std::vector<Vector2> corners;
  for (const ProfilePiece& p : profile.pieces()) {
    corners.push_back(p.start);
    corners.push_back(p.end);
    if (!p.is_arc) {
      const Vector2 d = (p.end - p.start).normalized();
      if (d.x() < 1e-12) continue;  // a vertical face: its corners' circles cover it
      const Vector2 offset = r * Vector2(-d.y(), d.x());
      const Vector2 a = p.start + offset, b = p.end + offset;
      out.push_back({Candidate::kLine, a.x(), b.x(), a, d.y() / d.x(), 0.0});
      continue;
    }
    const double rho = p.concave ? p.radius - r : p.radius + r;
    if (rho <= 0.0) continue;  // a valley narrower than the wheel: it rests on the sides
    const Vector2 u0 = (p.start - p.centre) / p.radius, u1 = (p.end - p.centre) / p.radius;
    out.push_back({p.concave ? Candidate::kBelow : Candidate::kAbove,
                   p.centre.x() + rho * std::min(u0.x(), u1.x()),
                   p.centre.x() + rho * std::max(u0.x(), u1.x()), p.centre, 0.0, rho});
  }
  std::sort(corners.begin(), corners.end(), [](const Vector2& a, const Vector2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  corners.erase(
      std::unique(corners.begin(), corners.end(),
                  [](const Vector2& a, const Vector2& b) { return (a - b).norm() < 1e-12; }),
      corners.end());
  for (const Vector2& c : corners) {
    out.push_back({Candidate::kAbove, c.x() - r, c.x() + r, c, 0.0, r});
  }
  return out;
}

// The candidates filed by the x-intervals they cover, so that the highest one at an x is found
// among a few instead of all (a rough floor has thousands).
class CandidateIndex {
 public:
  CandidateIndex(const std::vector<Candidate>& candidates, double x_begin, double x_end,
                 double width)
      : candidates_(candidates), x_begin_(x_begin), width_(width) {
    const int count = std::max(1, static_cast<int>(std::ceil((x_end - x_begin) / width)) + 1);
    buckets_.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
      const int first = std::max(0, bucket(candidates[i].x0));
      const int last = std::min(count - 1, bucket(candidates[i].x1));
      for (int b = first; b <= last; ++b) buckets_[static_cast<std::size_t>(b)].push_back(i);
    }
  }

  // The highest candidate at x (−1 if none applies); ties go to the lower index.
  int highest(double x) const {
    const int b = std::clamp(bucket(x), 0, static_cast<int>(buckets_.size()) - 1);
    int best = -1;
    double z = -std::numeric_limits<double>::infinity();
    for (int i : buckets_[static_cast<std::size_t>(b)]) {
      if (!candidates_[i].covers(x)) continue;
      const double h = candidates_[i].height(x);
      if (h > z || (h == z && i < best)) {
        z = h;
        best = i;
      }
    }
    return best;
  }

 private:
  int bucket(double x) const {
    return static_cast<int>(std::floor(std::clamp((x - x_begin_) / width_, -1.0, 1e9)));
  }
  const std::vector<Candidate>& candidates_;
  double x_begin_, width_;
  std::vector<std::vector<int>> buckets_;
};

}  // namespace

CentrePath::CentrePath(const FloorProfile& profile, double wheel_radius) : radius_(wheel_radius) {
  require_positive(wheel_radius, "wheel_radius");
  if (wheel_radius > 2.0 && !profile.is_flat()) {  // a level floor takes any wheel
    throw std::invalid_argument("wheel_radius must be <= 2 m on a floor with features, got " +
                                format_value(wheel_radius));
  }
  flat_ = profile.is_flat();
  Segment level;
  level.origin = Vector2(0.0, wheel_radius);
  level.direction = Vector2(1.0, 0.0);
  level.start = -std::numeric_limits<double>::infinity();
  level.end = std::numeric_limits<double>::infinity();
  stretch_first_.push_back(0);
  if (flat_) {
    segments_.push_back(level);
    return;
  }

  const std::vector<Candidate> candidates = candidates_for(profile, wheel_radius);
  const auto& pieces = profile.pieces();
  if (pieces.empty()) throw std::logic_error("centre path: a profile with features but no pieces");
  const double x_begin = pieces.front().end.x() - 2.0 * wheel_radius;
  const double x_end = pieces.back().start.x() + 2.0 * wheel_radius;
  double finest = 1e-3;
  for (const ProfilePiece& p : pieces) {
    const double extent = std::abs(p.end.x() - p.start.x());
    if (extent > 1e-9) finest = std::min(finest, extent / 4.0);
  }
  const double dx = std::max(1e-6, std::min(finest, wheel_radius / 100.0));
  const CandidateIndex index(candidates, x_begin, x_end, wheel_radius);
  const auto highest = [&index](double xx) { return index.highest(xx); };

  // Sweep x, and where the highest candidate changes, bisect to the switch point.
  struct Interval {
    int candidate;
    double x0, x1;
  };
  std::vector<Interval> intervals;
  double x = x_begin;
  int active = highest(x);
  double interval_start = x;
  while (x < x_end) {
    const double next = std::min(x_end, x + dx);
    const int there = highest(next);
    if (there == active) {
      x = next;
      continue;
    }
    double lo = x, hi = next;
    for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() *
                                             std::max(1.0, std::abs(lo));
         ++i) {
      const double mid = 0.5 * (lo + hi);
      (highest(mid) == active ? lo : hi) = mid;
    }
    intervals.push_back({active, interval_start, lo});
    interval_start = lo;
    const int following = highest(hi);
    if (active >= 0 && following >= 0 &&
        std::abs(candidates[active].height(lo) - candidates[following].height(lo)) > 1e-9) {
      // The path jumps: a face at least as high as R, which a rolling wheel cannot climb (or
      // drop from) while touching the floor.
      throw std::invalid_argument(
          "the floor has a vertical face at least as high as the wheel radius R = " +
          format_value(wheel_radius) + " m near x = " + format_value(lo) +
          " m: the wheel cannot roll over it (steps must be lower than R)");
    }
    active = following;
    x = hi;
  }
  intervals.push_back({active, interval_start, x_end});

  // Intervals to segments, with arc length from σ = x on the level floor at x_begin.
  segments_.clear();
  kinks_.clear();
  stretch_first_.assign(1, 0);
  double sigma = x_begin;
  Vector2 previous_tangent(1.0, 0.0);
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const Interval& iv = intervals[i];
    if (iv.candidate < 0) {
      throw std::logic_error("centre path: no floor under x = " + format_value(iv.x0));
    }
    if (iv.x1 - iv.x0 <= 0.0) continue;
    const Candidate& c = candidates[iv.candidate];
    Segment s;
    s.start = sigma;
    if (c.type == Candidate::kLine) {
      s.origin = Vector2(iv.x0, c.height(iv.x0));
      s.direction = Vector2(1.0, c.slope).normalized();
      sigma += (iv.x1 - iv.x0) * std::hypot(1.0, c.slope);
    } else {
      s.is_arc = true;
      s.origin = c.origin;
      s.radius = c.radius;
      s.side = c.type == Candidate::kAbove ? 1.0 : -1.0;
      const auto angle = [&](double xx) {
        return std::asin(std::clamp((xx - c.origin.x()) / c.radius, -1.0, 1.0));
      };
      s.start_angle = angle(iv.x0);
      sigma += c.radius * (angle(iv.x1) - s.start_angle);
    }
    s.end = sigma;
    Vector2 position, tangent, second;
    evaluate(s, s.start, position, tangent, second);
    if (!segments_.empty()) {
      const double turn =
          std::atan2(previous_tangent.x() * tangent.y() - previous_tangent.y() * tangent.x(),
                     previous_tangent.dot(tangent));
      if (turn >= 0.5 * M_PI - 1e-9) {
        // The wheel would have to rise vertically: a face as high as R (the jump check above
        // catches higher ones).
        throw std::invalid_argument(
            "the floor has a vertical face at least as high as the wheel radius R = " +
            format_value(wheel_radius) + " m near x = " + format_value(s.origin.x()) +
            " m: the wheel cannot roll over it (steps must be lower than R)");
      }
      if (std::abs(turn) > 1e-7) {
        kinks_.push_back(s.start);
        stretch_first_.push_back(static_cast<int>(segments_.size()));
      }
    }
    evaluate(s, s.end, position, previous_tangent, second);
    segments_.push_back(s);
  }
  segments_.front().start = -std::numeric_limits<double>::infinity();
  segments_.back().end = std::numeric_limits<double>::infinity();
}

void CentrePath::evaluate(const Segment& s, double sigma, Vector2& c, Vector2& dc,
                          Vector2& ddc) const {
  if (!s.is_arc) {
    const double along = std::isfinite(s.start) ? sigma - s.start : sigma - s.origin.x();
    c = s.origin + along * s.direction;
    dc = s.direction;
    ddc.setZero();
    return;
  }
  const double beta = s.start_angle + (sigma - s.start) / s.radius;
  const double sb = std::sin(beta), cb = std::cos(beta);
  c = s.origin + s.radius * Vector2(sb, s.side * cb);
  dc = Vector2(cb, -s.side * sb);
  ddc = Vector2(-sb, -s.side * cb) / s.radius;
}

int CentrePath::stretch_at(double arc_length) const {
  return static_cast<int>(std::upper_bound(kinks_.begin(), kinks_.end(), arc_length) -
                          kinks_.begin());
}

int CentrePath::piece_index(double sigma, int stretch) const {
  if (stretch < 0 || stretch >= stretch_count()) {
    throw std::invalid_argument("stretch must be in 0.." + std::to_string(stretch_count() - 1) +
                                ", got " + std::to_string(stretch));
  }
  const int first = stretch_first_[stretch];
  const int last = stretch + 1 < stretch_count() ? stretch_first_[stretch + 1] - 1
                                                 : static_cast<int>(segments_.size()) - 1;
  // The first piece whose end lies beyond σ (the stretch's last one past its end).
  const auto begin = segments_.begin() + first, end = segments_.begin() + last;
  const auto it = std::upper_bound(begin, end, sigma,
                                   [](double value, const Segment& s) { return value < s.end; });
  return static_cast<int>(it - segments_.begin());
}

Vector2 CentrePath::piece_range(int piece) const {
  if (piece < 0 || piece >= static_cast<int>(segments_.size())) {
    throw std::invalid_argument("piece must be in 0.." + std::to_string(segments_.size() - 1) +
                                ", got " + std::to_string(piece));
  }
  return Vector2(segments_[piece].start, segments_[piece].end);
}

CentrePathPoint CentrePath::at_piece(double wheel_angle, int piece) const {
  if (flat_) return CentrePathPoint::flat(radius_, wheel_angle);
  if (piece < 0 || piece >= static_cast<int>(segments_.size())) {
    throw std::invalid_argument("piece must be in 0.." + std::to_string(segments_.size() - 1) +
                                ", got " + std::to_string(piece));
  }
  const double sigma = radius_ * wheel_angle;
  Vector2 c, dc, ddc;
  evaluate(segments_[piece], sigma, c, dc, ddc);
  CentrePathPoint p;
  p.position = c;
  p.tangent = radius_ * dc;
  p.curvature = (radius_ * radius_) * ddc;
  return p;
}

CentrePathPoint CentrePath::at(double wheel_angle, int stretch) const {
  if (flat_) return CentrePathPoint::flat(radius_, wheel_angle);
  return at_piece(wheel_angle, piece_index(radius_ * wheel_angle, stretch));
}

double CentrePath::kink_angle(int kink) const {
  if (kink < 0 || kink >= static_cast<int>(kinks_.size())) {
    throw std::invalid_argument("kink must be in 0.." +
                                std::to_string(static_cast<int>(kinks_.size()) - 1) + ", got " +
                                std::to_string(kink));
  }
  const double phi = kinks_[kink] / radius_;
  const Vector2 before = at(phi, kink).tangent, after = at(phi, kink + 1).tangent;
  return std::atan2(before.x() * after.y() - before.y() * after.x(), before.dot(after));
}

}  // namespace twowheel
