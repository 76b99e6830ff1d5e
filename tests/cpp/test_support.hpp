#pragma once
// Seeded random states and parameter sets shared by the C++ tests.

#include <random>

#include "twowheel/core/types.hpp"
#include "twowheel/model/robot_params.hpp"

namespace twowheel::testing {

class RandomStates {
 public:
  explicit RandomStates(unsigned seed) : engine_(seed) {}

  /// Each component uniform in [-limit, limit].
  Vector5 uniform(double limit) {
    std::uniform_real_distribution<double> dist(-limit, limit);
    Vector5 v;
    for (int i = 0; i < kNumCoordinates; ++i) v[i] = dist(engine_);
    return v;
  }

 private:
  std::mt19937_64 engine_;
};

inline constexpr double kPi = 3.14159265358979323846;

/// The paper's robot with every optional inertia switched on (body 0.21, links 0.011, 0.007,
/// 0.003 kg·m²; rotors 0.5, 0.05, 0.04, 0.03 kg·m² at the joints), so no term of M, H, G or of
/// their derivatives hides behind a zero.
inline RobotParams params_with_inertias() {
  RobotParams p;
  p.body_inertia = 0.21;
  p.link_inertias = {0.011, 0.007, 0.003};
  p.rotor_inertias = {0.5, 0.05, 0.04, 0.03};
  return p;
}

}  // namespace twowheel::testing
