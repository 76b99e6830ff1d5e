#include "twowheel/control/acceleration_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

AccelerationController::AccelerationController(const DisturbanceObserver& observer,
                                               double current_limit, bool compensate)
    : observer_(observer), current_limit_(current_limit), compensate_(compensate) {
  if (!(current_limit > 0.0)) {  // also rejects NaN; +inf means no limit
    throw std::invalid_argument("current_limit must be > 0 (inf for no limit), got " +
                                format_value(current_limit));
  }
}

double AccelerationController::update(double acceleration_reference, double velocity) {
  require_finite(acceleration_reference, "acceleration_reference");
  const double disturbance = observer_.update(current_, velocity);
  const double torque =
      observer_.nominal_inertia() * acceleration_reference + (compensate_ ? disturbance : 0.0);
  const double wanted = torque / observer_.nominal_torque_constant();
  current_ = std::clamp(wanted, -current_limit_, current_limit_);
  saturated_ = current_ != wanted;
  return current_;
}

void AccelerationController::reset() {
  observer_.reset();
  current_ = 0.0;
  saturated_ = false;
}

void AccelerationController::reset(double velocity) {
  observer_.reset(velocity);
  current_ = 0.0;
  saturated_ = false;
}

}  // namespace twowheel
