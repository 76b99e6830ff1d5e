#include "twowheel/observers/workspace_observer.hpp"

#include "twowheel/core/errors.hpp"

namespace twowheel {

WorkspaceObserver::WorkspaceObserver(double gain, double sample_time)
    : filters_{LowPassFilter(gain, sample_time), LowPassFilter(gain, sample_time)} {}

Vector2 WorkspaceObserver::update(const Vector2& acceleration_reference, const Vector2& velocity) {
  require_finite(acceleration_reference, "acceleration_reference");
  require_finite(velocity, "velocity");
  if (has_previous_) {
    const Vector2 acceleration = (velocity - previous_velocity_) / sample_time();
    for (int axis = 0; axis < 2; ++axis) {
      filters_[axis].update(acceleration_reference[axis] - acceleration[axis]);
    }
  }
  previous_velocity_ = velocity;
  has_previous_ = true;
  return estimate();
}

void WorkspaceObserver::reset() {
  for (LowPassFilter& f : filters_) f.reset();
  previous_velocity_.setZero();
  has_previous_ = false;
}

void WorkspaceObserver::reset(const Vector2& velocity) {
  require_finite(velocity, "velocity");
  reset();
  previous_velocity_ = velocity;
  has_previous_ = true;
}

}  // namespace twowheel
