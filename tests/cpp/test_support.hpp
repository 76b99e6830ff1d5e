#pragma once
// Seeded random states shared by the C++ tests.

#include <random>

#include "twowheel/core/types.hpp"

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

}  // namespace twowheel::testing
