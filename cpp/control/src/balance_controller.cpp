#include "twowheel/control/balance_controller.hpp"

#include <cmath>
#include <limits>

#include "twowheel/core/errors.hpp"

namespace twowheel {

BalanceGains BalanceGains::from_response(double natural_frequency, double damping_ratio,
                                         double wheel_radius, double body_length, double gravity) {
  require_positive(natural_frequency, "natural_frequency");
  require_positive(damping_ratio, "damping_ratio");
  require_positive(wheel_radius, "wheel_radius");
  require_positive(body_length, "body_length");
  require_non_negative(gravity, "gravity");
  return BalanceGains{
      (body_length * natural_frequency * natural_frequency + gravity) / wheel_radius,
      2.0 * damping_ratio * natural_frequency * body_length / wheel_radius};
}

BalanceGains BalanceGains::paper_response(double wheel_radius, double body_length, double gravity) {
  // The paper's (17), as printed, for Table 7's gains.
  const BalanceGains printed = paper_printed();
  const double omega = std::sqrt((wheel_radius * printed.kpd + gravity) / body_length);
  const double zeta = printed.kvd * wheel_radius / (2.0 * body_length * omega);
  return from_response(omega, zeta, wheel_radius, body_length, gravity);
}

BalanceGains BalanceGains::default_design(double wheel_radius, double body_length, double gravity) {
  const BalanceGains printed = paper_printed();
  const double omega = std::sqrt((wheel_radius * printed.kpd + gravity) / body_length);
  return from_response(omega, 1.0, wheel_radius, body_length, gravity);
}

BalanceGains BalanceGains::robot_default() {
  static const BalanceGains gains = [] {
    const RobotModel model{RobotParams{}};
    Vector5 posture;
    posture << 0.0, 0.0, 0.8, -1.4, 0.6;
    return for_robot(model, posture, kRobotDefaultNaturalFrequency, kRobotDefaultDampingRatio);
  }();
  return gains;
}

BalanceGains BalanceGains::for_robot(const RobotModel& model, const Vector5& posture,
                                     double natural_frequency, double damping_ratio) {
  require_positive(natural_frequency, "natural_frequency");
  require_positive(damping_ratio, "damping_ratio");
  Vector5 q = posture;
  q[kBody] = 0.0;
  const Matrix5 m = model.mass_matrix(q);
  const double h = 1e-7;
  Vector5 tilted = q;
  tilted[kBody] = h;
  const double stiffness = -(model.gravity(tilted)[kBody] - model.gravity(q)[kBody]) / h;
  const double inertia = m(kBody, kBody) - m(kBody, kWheel);
  const double coupling = m(kBody, kWheel);  // M10 = (M10/R)·R
  return BalanceGains{(inertia * natural_frequency * natural_frequency + stiffness) / coupling,
                      2.0 * damping_ratio * natural_frequency * inertia / coupling};
}

double BalanceGains::natural_frequency_squared(double r, double l0, double g) const {
  return (r * kpd - g) / l0;
}

double BalanceGains::damping_ratio(double r, double l0, double g) const {
  const double w2 = natural_frequency_squared(r, l0, g);
  if (w2 <= 0.0) return std::numeric_limits<double>::quiet_NaN();
  return r * kvd / (2.0 * l0 * std::sqrt(w2));
}

void BalanceGains::validate() const {
  require_finite(kpd, "kpd");
  require_finite(kvd, "kvd");
}

BalanceController::BalanceController(const BalanceGains& gains, double sample_time)
    : gains_(gains), sample_time_(sample_time) {
  gains_.validate();
  require_positive(sample_time, "sample_time");
}

double BalanceController::update(double body_angle, double body_rate, double angle_command,
                                 double rate_command, double interaction) {
  // Checked here, not in the bindings, so C++ callers get the same messages; a non-finite
  // input would otherwise poison the integrated command for the rest of the run.
  require_finite(body_angle, "body_angle");
  require_finite(body_rate, "body_rate");
  require_finite(angle_command, "angle_command");
  require_finite(rate_command, "rate_command");
  require_finite(interaction, "interaction");
  // Bring the integrated command to this sample under the previous, held acceleration; the
  // new acceleration is held until the next sample.
  angle_ += sample_time_ * rate_ + 0.5 * sample_time_ * sample_time_ * acceleration_;
  rate_ += sample_time_ * acceleration_;
  acceleration_ = gains_.kpd * (body_angle - angle_command) +
                  gains_.kvd * (body_rate - rate_command) - interaction;
  return acceleration_;
}

void BalanceController::reset(double wheel_angle, double wheel_rate) {
  require_finite(wheel_angle, "wheel_angle");
  require_finite(wheel_rate, "wheel_rate");
  angle_ = wheel_angle;
  rate_ = wheel_rate;
  acceleration_ = 0.0;
}

}  // namespace twowheel
