#include "twowheel/model/actuator.hpp"

#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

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
