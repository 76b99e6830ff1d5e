#pragma once
/// \file friction.hpp
/// Coulomb + viscous joint friction with separate values per direction.

#include <cmath>

namespace twowheel {

/// s(x) = tanh(x), the friction model's smoothed sign, from one expm1: within 2 ulp of
/// std::tanh at half its cost, exactly ±1 beyond |x| = 20, NaN for NaN. (glibc's tanh
/// evaluates this same expm1 and then more; friction is the plant's most frequent call after
/// sin and cos, so it is inline.)
inline double smoothed_sign(double x) {
  const double magnitude = std::abs(x);
  // 1 − tanh(20) ≈ 8e-18 is below half an ulp of 1: the formula gives ±1 there too.
  if (magnitude > 20.0) return std::copysign(1.0, x);
  const double e = std::expm1(-2.0 * magnitude);  // in (−1, 0]
  return std::copysign(-e / (e + 2.0), x);
}

/// Friction torque of a joint, N·m, as a load (positive for positive velocity, opposing it):
///   v > 0:  coulomb_pos · s(v) + viscous_pos · v
///   v < 0:  coulomb_neg · s(v) + viscous_neg · v
/// with the sign smoothed, s(v) = tanh(v / velocity_band): the torque is continuous through
/// v = 0, so a fixed-step RK4 keeps its order, and below |v| ≈ velocity_band the Coulomb part
/// fades (a regularized, not a sticking, model). All magnitudes are >= 0.
struct JointFriction {
  double coulomb_pos = 0.0;     ///< F⁺, N·m
  double coulomb_neg = 0.0;     ///< F⁻, N·m (magnitude)
  double viscous_pos = 0.0;     ///< D⁺, N·m·s/rad
  double viscous_neg = 0.0;     ///< D⁻, N·m·s/rad
  double velocity_band = 0.01;  ///< v_s, rad/s: width of the smoothed sign

  /// Same Coulomb and viscous values in both directions.
  static JointFriction symmetric(double coulomb, double viscous, double velocity_band = 0.01);

  /// Friction torque at `velocity` (rad/s), N·m.
  double torque(double velocity) const {
    // 1/v_s does not depend on the velocity, so it is computed off the path from the state to
    // the acceleration, where v/v_s would put a division.
    const double sign = smoothed_sign(velocity * (1.0 / velocity_band));
    return velocity >= 0.0 ? coulomb_pos * sign + viscous_pos * velocity
                           : coulomb_neg * sign + viscous_neg * velocity;
  }

  /// Throws std::invalid_argument naming the field (`name`.field) unless all are finite, the
  /// magnitudes >= 0 and velocity_band > 0.
  void validate(const char* name = "friction") const;

  bool operator==(const JointFriction& other) const;

  /// Every field once, in declaration order, as `visit("name", &JointFriction::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("coulomb_pos", &JointFriction::coulomb_pos);
    visit("coulomb_neg", &JointFriction::coulomb_neg);
    visit("viscous_pos", &JointFriction::viscous_pos);
    visit("viscous_neg", &JointFriction::viscous_neg);
    visit("velocity_band", &JointFriction::velocity_band);
  }
};

}  // namespace twowheel
