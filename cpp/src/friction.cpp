#include "twowheel/friction.hpp"

#include <cmath>
#include <string>

#include "twowheel/errors.hpp"

namespace twowheel {

JointFriction JointFriction::symmetric(double coulomb, double viscous, double velocity_band) {
  JointFriction f{coulomb, coulomb, viscous, viscous, velocity_band};
  f.validate();
  return f;
}

// glibc's tanh evaluates this same expm1 and then more; it is the plant's most frequent call
// after sin and cos.
double smoothed_sign(double x) {
  const double magnitude = std::abs(x);
  // 1 − tanh(20) ≈ 8e-18 is below half an ulp of 1: the formula gives ±1 there too.
  if (magnitude > 20.0) return std::copysign(1.0, x);
  const double e = std::expm1(-2.0 * magnitude);  // in (−1, 0]
  return std::copysign(-e / (e + 2.0), x);
}

double JointFriction::torque(double velocity) const {
  const double sign = smoothed_sign(velocity / velocity_band);
  return velocity >= 0.0 ? coulomb_pos * sign + viscous_pos * velocity
                         : coulomb_neg * sign + viscous_neg * velocity;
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
