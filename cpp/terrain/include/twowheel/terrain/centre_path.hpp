#pragma once
/// \file centre_path.hpp
/// The path of the wheel's centre rolling without slip on a floor profile.
///
/// A wheel of radius R resting on the floor has its centre at the highest point that keeps the
/// whole disc above the floor (the floor's dilation by the disc): over a straight piece the path
/// is the piece offset by R, over a convex corner (a step's edge) an arc of radius R about the
/// corner, over a rounded piece of radius ρ an arc of radius ρ ± R. Where the disc touches the
/// floor at two points at once (the foot of a step, a sharp valley) the path has a kink, and a
/// rigid wheel crossing it is struck: the simulator treats that as a plastic impact
/// (docs/terrain.md). Between kinks the path is smooth (a continuous tangent): a "stretch".
///
/// Rolling without slip, the arc length σ along the centre path is R φ, φ = θw + θ0 the wheel's
/// absolute angle; on the level floor left of the first feature σ equals x, so a flat profile
/// gives the flat-floor model exactly.

#include <string>
#include <vector>

#include "twowheel/core/types.hpp"
#include "twowheel/model/centre_path_point.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

class CentrePath {
 public:
  /// \param profile the floor \param wheel_radius R, m, finite, > 0, and <= 2 on a floor with
  ///        features (any radius on a level floor)
  CentrePath(const FloorProfile& profile, double wheel_radius);

  double radius() const { return radius_; }
  bool is_flat() const { return flat_; }

  /// Arc lengths σ (m) of the kinks, increasing. Stretch k runs from kink k−1 to kink k
  /// (stretch 0 from −∞, the last one to +∞): there are kinks().size() + 1 stretches.
  const std::vector<double>& kinks() const { return kinks_; }
  int stretch_count() const { return static_cast<int>(kinks_.size()) + 1; }
  /// The stretch containing arc length σ (m); at a kink, the one after it.
  int stretch_at(double arc_length) const;

  /// The path at wheel angle φ (rad) on `stretch`, whose end pieces are extended beyond its
  /// kinks (the simulator integrates a step slightly past a kink before it locates the crossing).
  CentrePathPoint at(double wheel_angle, int stretch) const;
  /// The path at wheel angle φ (rad) on the stretch that contains it.
  CentrePathPoint at(double wheel_angle) const {
    return at(wheel_angle, stretch_at(radius_ * wheel_angle));
  }

  /// The path is a chain of pieces (lines and arcs) whose curvature jumps where they meet.
  /// The piece of `stretch` that at() uses for arc length σ (m).
  int piece_index(double arc_length, int stretch) const;
  /// Its arc-length range [start, end), m (±inf at the path's ends; a stretch's ends are kinks).
  Vector2 piece_range(int piece) const;
  /// The path at wheel angle φ (rad) on `piece`, extended beyond its ends: an integrator
  /// keeps one piece over a whole step so that its stages see one smooth curve.
  CentrePathPoint at_piece(double wheel_angle, int piece) const;

  /// The angle between the tangents on either side of kink k (rad, > 0: the path turns up).
  double kink_angle(int kink) const;

 private:
  struct Segment {
    bool is_arc = false;
    double start = 0.0, end = 0.0;        // σ range, m
    Vector2 origin = Vector2::Zero();     // a line's start point, an arc's centre, m
    Vector2 direction = Vector2::Zero();  // a line's unit direction
    double radius = 0.0;                  // an arc's radius, m
    double side = 1.0;                    // +1: the path runs above the arc's centre, −1: below
    double start_angle = 0.0;             // β at `start`, rad (c = o + r (sin β, side·cos β))
  };
  // Position, dc/dσ and d²c/dσ² of `segment` at arc length σ (m).
  void evaluate(const Segment& segment, double arc_length, Vector2& c, Vector2& dc,
                Vector2& ddc) const;

  double radius_;
  bool flat_ = true;
  std::vector<Segment> segments_;
  std::vector<double> kinks_;
  std::vector<int> stretch_first_;  // index of each stretch's first segment
};

}  // namespace twowheel
