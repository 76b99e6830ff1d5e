#pragma once
/// \file types.hpp
/// Fixed-size Eigen types for the robot's five generalized coordinates.

#include <Eigen/Core>

namespace twowheel {

/// Number of generalized coordinates q = (θw, θ0, θ1, θ2, θ3).
inline constexpr int kNumCoordinates = 5;

/// Index of each generalized coordinate in q.
enum Coordinate : int {
  kWheel = 0,  ///< θw: wheel angle relative to the body (the wheel encoder), rad
  kBody = 1,   ///< θ0: passive body angle from the vertical (inclination sensor), rad
  kArm1 = 2,   ///< θ1: arm joint 1, relative to the body, rad
  kArm2 = 3,   ///< θ2: arm joint 2, relative to link 1, rad
  kArm3 = 4,   ///< θ3: arm joint 3, relative to link 2, rad
};

using Vector2 = Eigen::Matrix<double, 2, 1>;
using Vector5 = Eigen::Matrix<double, kNumCoordinates, 1>;
using Matrix5 = Eigen::Matrix<double, kNumCoordinates, kNumCoordinates>;
/// Rows: wheel centre, body mass, link 1..3 tip masses; columns: (x, z).
using MassPositions = Eigen::Matrix<double, kNumCoordinates, 2, Eigen::RowMajor>;

}  // namespace twowheel
