#pragma once
/// \file acceleration_controller.hpp
/// Observer-based acceleration control of one motor, paper Fig. 5 and 8.

#include <limits>

#include "twowheel/observers/disturbance_observer.hpp"

namespace twowheel {

/// Turns an acceleration reference into a current reference,
///   I_ref = (Mn·q̈_ref + τ̂_dis) / Ktn,
/// saturated to ±current_limit, with the disturbance observer's estimate τ̂_dis fed back so
/// that the motor behaves as the nominal inertia Mn whatever its load. Mn and Ktn are the
/// observer's. The observer is always updated (its estimate can be logged); with
/// `compensate = false` it is not fed back (plain feed-forward I_ref = Mn·q̈_ref / Ktn).
/// The observer is told the saturated current, the one the ideal current driver applies.
class AccelerationController {
 public:
  /// \param observer the motor's DisturbanceObserver (copied; its history is kept)
  /// \param current_limit A, > 0 (infinity: no limit)
  /// \param compensate feed the disturbance estimate back
  explicit AccelerationController(const DisturbanceObserver& observer,
                                  double current_limit = kNoLimit, bool compensate = true);

  /// One sample. \param acceleration_reference q̈_ref, rad/s² \param velocity q̇ now, rad/s
  /// \return I_ref, A, to hold until the next sample.
  double update(double acceleration_reference, double velocity);

  /// The current returned by the last update, A (0 after reset).
  double current() const { return current_; }
  /// Whether the last update hit the current limit.
  bool saturated() const { return saturated_; }

  const DisturbanceObserver& observer() const { return observer_; }
  double current_limit() const { return current_limit_; }
  bool compensate() const { return compensate_; }
  void set_compensate(bool compensate) { compensate_ = compensate; }

  void reset();
  void reset(double velocity);

  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

 private:
  DisturbanceObserver observer_;
  double current_limit_;
  bool compensate_;
  double current_ = 0.0;
  bool saturated_ = false;
};

}  // namespace twowheel
