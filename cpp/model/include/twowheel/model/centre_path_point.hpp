#pragma once
/// \file centre_path_point.hpp
/// Where the wheel's centre is and how it moves with the wheel angle: what the dynamics need
/// from the floor. The floor itself (its profile and the path a disc's centre takes over it) is
/// in the terrain layer, which builds these points; the model only reads them.

#include "twowheel/core/types.hpp"

namespace twowheel {

/// The centre path at one wheel angle φ: c(φ) and its first two derivatives.
struct CentrePathPoint {
  Vector2 position = Vector2::Zero();   ///< c, (x, z) of the axle, m
  Vector2 tangent = Vector2::Zero();    ///< dc/dφ, m/rad; |dc/dφ| = R while rolling
  Vector2 curvature = Vector2::Zero();  ///< d²c/dφ², m/rad²

  /// The level floor: c = (R φ, R), dc/dφ = (R, 0), d²c/dφ² = 0.
  static CentrePathPoint flat(double radius, double wheel_angle) {
    CentrePathPoint p;
    p.position = Vector2(radius * wheel_angle, radius);
    p.tangent = Vector2(radius, 0.0);
    return p;
  }
};

}  // namespace twowheel
