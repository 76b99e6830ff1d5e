#pragma once
/// \file friction.hpp
/// Coulomb + viscous joint friction with separate values per direction.

namespace twowheel {

/// s(x) = tanh(x), the friction model's smoothed sign, from one expm1: within 2 ulp of
/// std::tanh at half its cost, exactly ±1 beyond |x| = 20, NaN for NaN.
double smoothed_sign(double x);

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
  double torque(double velocity) const;

  /// Throws std::invalid_argument naming the field (`name`.field) unless all are finite, the
  /// magnitudes >= 0 and velocity_band > 0.
  void validate(const char* name = "friction") const;

  bool operator==(const JointFriction& other) const;
};

}  // namespace twowheel
