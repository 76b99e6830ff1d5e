#pragma once
/// \file workspace_observer.hpp
/// Workspace observer of the arm's COG task, paper Fig. 7.

#include "twowheel/core/types.hpp"
#include "twowheel/observers/low_pass_filter.hpp"

namespace twowheel {

/// Estimates, per workspace axis, the acceleration the task fell short of its reference:
///   ẍ_err = g_w/(s + g_w) (ẍ_ref + g_w·ẋ) − g_w·ẋ = g_w/(s + g_w) (ẍ_ref − ẍ)
/// with ẍ from pseudo-differentiation of the measured workspace velocity ẋ. Adding ẍ_err to the
/// next workspace reference cancels what the joint-space map leaves out (J̇q̇, un-projected
/// null-space motion, the passive body's motion) up to the observer's bandwidth.
/// Discretized as DisturbanceObserver: the reference held over each sample, exact pole.
class WorkspaceObserver {
 public:
  /// \param gain g_w, rad/s (paper: 60)  \param sample_time Ts, s
  WorkspaceObserver(double gain, double sample_time);

  /// One sample. \param acceleration_reference (2,) m/s², the reference applied over the
  /// interval ending now (after any compensation) \param velocity (2,) m/s, the workspace
  /// velocity measured now. \return ẍ_err, (2,) m/s².
  Vector2 update(const Vector2& acceleration_reference, const Vector2& velocity);

  /// ẍ_err, (2,) m/s².
  Vector2 estimate() const { return Vector2(filters_[0].output(), filters_[1].output()); }

  void reset();
  /// Forgets the history and takes `velocity` (2,) m/s as the previous sample.
  void reset(const Vector2& velocity);

  double gain() const { return filters_[0].gain(); }
  double sample_time() const { return filters_[0].sample_time(); }

 private:
  LowPassFilter filters_[2];
  Vector2 previous_velocity_ = Vector2::Zero();
  bool has_previous_ = false;
};

}  // namespace twowheel
