#include "twowheel/observers/disturbance_observer.hpp"

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {
double checked_positive(double value, const char* name) {
  require_positive(value, name);
  return value;
}
}  // namespace

DisturbanceObserver::DisturbanceObserver(double gain, double nominal_inertia,
                                         double nominal_torque_constant, double sample_time)
    : filter_(gain, sample_time),
      nominal_inertia_(checked_positive(nominal_inertia, "nominal_inertia")),
      nominal_torque_constant_(
          checked_positive(nominal_torque_constant, "nominal_torque_constant")) {}

double DisturbanceObserver::raw_disturbance(double current, double velocity) const {
  const double acceleration = (velocity - previous_velocity_) / filter_.sample_time();
  return nominal_torque_constant_ * current - nominal_inertia_ * acceleration;
}

void DisturbanceObserver::advance(double raw, double velocity) {
  raw_ = raw;
  filter_.update(raw);
  previous_velocity_ = velocity;
  has_previous_ = true;
}

double DisturbanceObserver::update(double current, double velocity) {
  require_finite(current, "current");
  require_finite(velocity, "velocity");
  if (!has_previous_) {
    previous_velocity_ = velocity;
    has_previous_ = true;
    return estimate();
  }
  advance(raw_disturbance(current, velocity), velocity);
  return estimate();
}

void DisturbanceObserver::reset() {
  filter_.reset();
  raw_ = 0.0;
  previous_velocity_ = 0.0;
  has_previous_ = false;
}

void DisturbanceObserver::reset(double velocity) {
  require_finite(velocity, "velocity");
  reset();
  previous_velocity_ = velocity;
  has_previous_ = true;
}

}  // namespace twowheel
