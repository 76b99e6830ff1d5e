#pragma once
// A single rigid motor joint simulated exactly at the sample rate: J·ω̇ = Kt·I − d with the
// current held over each sample (ZOH) and the load d constant over each sample.

namespace twowheel::testing {

struct MotorPlant {
  double inertia;          // J, kg·m²
  double torque_constant;  // Kt, N·m/A
  double sample_time;      // Ts, s
  double velocity = 0.0;   // rad/s

  /// Advances one sample under `current` (A) and load `load` (N·m); returns the mean
  /// acceleration over the sample, rad/s².
  double step(double current, double load) {
    const double acceleration = (torque_constant * current - load) / inertia;
    velocity += sample_time * acceleration;
    return acceleration;
  }
};

}  // namespace twowheel::testing
