#include "twowheel/actuator.hpp"

#include <algorithm>
#include <string>

#include "twowheel/errors.hpp"

namespace twowheel {

double ActuatorParams::motor_torque(double current_reference) const {
  return torque_constant * std::clamp(current_reference, -current_limit, current_limit);
}

double ActuatorParams::joint_torque(double current_reference, double velocity) const {
  return motor_torque(current_reference) - friction.torque(velocity);
}

void ActuatorParams::validate(const char* name) const {
  const std::string prefix = std::string(name) + ".";
  require_positive(torque_constant, (prefix + "torque_constant").c_str());
  if (!(current_limit > 0.0)) {  // inf is allowed (no limit); nan and <= 0 are not
    throw std::invalid_argument(prefix + "current_limit must be > 0 (inf for no limit), got " +
                                format_value(current_limit));
  }
  friction.validate((prefix + "friction").c_str());
}

}  // namespace twowheel
