#pragma once
/// \file disturbance_observer.hpp
/// Disturbance observer of one motor, paper eq. (46)–(47), Fig. 8.

#include "twowheel/observers/low_pass_filter.hpp"

namespace twowheel {

/// Estimates the disturbance torque τ_dis = Ktn·I − Mn·q̈ of one motor (eq. (46)): everything
/// that the nominal model Mn·q̈ = Ktn·I does not explain (load, coupling, gravity, friction,
/// inertia and torque-constant errors).
///
/// Continuous design (47): τ̂ = g/(s + g) (Ktn·I + g·Mn·q̇) − g·Mn·q̇, i.e. the low-passed
/// τ_dis with the acceleration from pseudo-differentiation. Discretization: over each sample the
/// current is held (ZOH, the ideal current driver of eq. (38)), so
///   τ_raw[k] = Ktn·I[k−1] − Mn·(q̇[k] − q̇[k−1]) / Ts
/// is exactly the mean disturbance over the interval for the nominal plant, and the low-pass
/// g/(s + g) is discretized with its exact pole a = exp(−g·Ts):
///   τ̂[k] = a·τ̂[k−1] + (1 − a)·τ_raw[k].
/// A step load is thus estimated as 1 − e^{−g t} at the sample times, without discretization
/// error. Supported: 0 < g·Ts ≤ kMaxGainTimesSampleTime (0.5).
class DisturbanceObserver {
 public:
  /// \param gain g_ob, rad/s (paper: 30)  \param nominal_inertia Mn, kg·m²
  /// \param nominal_torque_constant Ktn, N·m/A  \param sample_time Ts, s
  DisturbanceObserver(double gain, double nominal_inertia, double nominal_torque_constant,
                      double sample_time);

  /// One sample. \param current A, the current that drove the motor over the interval that
  /// ends now (the reference computed at the previous sample) \param velocity rad/s, measured
  /// now. \return the disturbance estimate τ̂_dis, N·m. The first update after reset() only
  /// records the velocity (no acceleration yet) and returns the current estimate.
  double update(double current, double velocity);

  /// τ̂_dis, N·m.
  double estimate() const { return filter_.output(); }

  /// The unfiltered τ_raw of the last update, N·m (0 before the first difference).
  double raw_estimate() const { return raw_; }

  /// Forgets the history: estimate 0, no previous velocity.
  void reset();
  /// Forgets the history and takes `velocity` (rad/s) as the previous sample, so the next update
  /// already differentiates.
  void reset(double velocity);

  double gain() const { return filter_.gain(); }
  double nominal_inertia() const { return nominal_inertia_; }
  double nominal_torque_constant() const { return nominal_torque_constant_; }
  double sample_time() const { return filter_.sample_time(); }

 protected:
  /// τ_raw for the interval ending now, N·m; NaN-free for finite inputs.
  double raw_disturbance(double current, double velocity) const;
  bool has_previous() const { return has_previous_; }
  double previous_velocity() const { return previous_velocity_; }
  void advance(double raw, double velocity);

 private:
  LowPassFilter filter_;
  double nominal_inertia_;
  double nominal_torque_constant_;
  double previous_velocity_ = 0.0;
  bool has_previous_ = false;
  double raw_ = 0.0;
};

}  // namespace twowheel
