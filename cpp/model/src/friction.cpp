#include "twowheel/model/friction.hpp"

#include <cmath>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

JointFriction JointFriction::symmetric(double coulomb, double viscous, double velocity_band) {
  JointFriction f{coulomb, coulomb, viscous, viscous, velocity_band};
  f.validate();
  return f;
}

void JointFriction::validate(const char* name) const {
  const std::string prefix = std::string(name) + ".";
  require_non_negative(coulomb_pos, (prefix + "coulomb_pos").c_str());
  require_non_negative(coulomb_neg, (prefix + "coulomb_neg").c_str());
  require_non_negative(viscous_pos, (prefix + "viscous_pos").c_str());
  require_non_negative(viscous_neg, (prefix + "viscous_neg").c_str());
  require_positive(velocity_band, (prefix + "velocity_band").c_str());
}

bool JointFriction::operator==(const JointFriction& o) const {
  return coulomb_pos == o.coulomb_pos && coulomb_neg == o.coulomb_neg &&
         viscous_pos == o.viscous_pos && viscous_neg == o.viscous_neg &&
         velocity_band == o.velocity_band;
}

}  // namespace twowheel
