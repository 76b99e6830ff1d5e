#pragma once
/// \file reaction_torque_observer.hpp
/// Reaction torque observer of one motor, paper eq. (48)–(49), Fig. 9.

#include "twowheel/model/friction.hpp"
#include "twowheel/observers/disturbance_observer.hpp"

namespace twowheel {

/// Estimates the reaction torque, the part of the disturbance that comes from the environment:
///   τ_reac = τ_dis − τ_int − (F + D·q̇)                                       (48)
/// where τ_int is the known interactive torque on this joint, computed by the caller from the
/// model (coupling M_ji·q̈_i, Coriolis/centrifugal and gravity terms, and the nominal-parameter
/// term (M_jj − Mn)·q̈_j; see RobotModel::interactive_torque) and F + D·q̇ the identified
/// friction. Discretized as DisturbanceObserver, with τ_int and the friction subtracted from
/// τ_raw before the low-pass (49).
///
/// Sign: the observer sees the environment as a load, so for a horizontal force F_wheel on the
/// wheel (generalized force R·F_wheel) it estimates τ̂_reac ≈ −R·F_wheel, and
/// F_env = τ̂_reac / R (eq. (23)) is the force the wheel exerts on the environment.
class ReactionTorqueObserver : private DisturbanceObserver {
 public:
  /// \param gain g_reac, rad/s (paper: 30)  \param nominal_inertia Mn, kg·m²
  /// \param nominal_torque_constant Ktn, N·m/A  \param sample_time Ts, s
  /// \param friction the identified friction to remove (zero: none)
  ReactionTorqueObserver(double gain, double nominal_inertia, double nominal_torque_constant,
                         double sample_time, const JointFriction& friction = JointFriction{});

  /// One sample. \param current A over the interval ending now \param velocity rad/s now
  /// \param interactive_torque N·m, τ_int over the interval (0 to leave it uncompensated)
  /// \return τ̂_reac, N·m. Friction is evaluated at the interval's mean velocity.
  double update(double current, double velocity, double interactive_torque);

  /// τ̂_reac, N·m.
  double estimate() const { return DisturbanceObserver::estimate(); }

  /// F_env = τ̂_reac / lever_arm, N (eq. (23) with lever_arm = R): the force on the environment.
  double environment_force(double lever_arm) const;

  const JointFriction& friction() const { return friction_; }

  using DisturbanceObserver::gain;
  using DisturbanceObserver::nominal_inertia;
  using DisturbanceObserver::nominal_torque_constant;
  using DisturbanceObserver::raw_estimate;
  using DisturbanceObserver::reset;
  using DisturbanceObserver::sample_time;

 private:
  JointFriction friction_;
};

}  // namespace twowheel
