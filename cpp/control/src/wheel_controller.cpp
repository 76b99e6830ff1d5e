#include "twowheel/control/wheel_controller.hpp"

#include <cmath>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void WheelGains::validate() const {
  require_non_negative(kp, "kp");
  require_non_negative(kv, "kv");
}

ComplianceParams ComplianceParams::from_response(double natural_frequency, double damping_ratio,
                                                 double compliance) {
  require_positive(natural_frequency, "natural_frequency");
  require_non_negative(damping_ratio, "damping_ratio");
  require_non_negative(compliance, "compliance");
  ComplianceParams c;
  c.mass = 1.0;
  c.stiffness = natural_frequency * natural_frequency;
  c.damping = 2.0 * damping_ratio * natural_frequency;
  c.force_gain = compliance * c.stiffness;
  return c;
}

ComplianceParams ComplianceParams::off() {
  ComplianceParams c = paper_simulation();
  c.enabled = false;
  return c;
}

double ComplianceParams::natural_frequency() const { return std::sqrt(stiffness / mass); }
double ComplianceParams::damping_ratio() const {
  return damping / (2.0 * mass * natural_frequency());
}
double ComplianceParams::compliance() const { return force_gain / stiffness; }

void ComplianceParams::validate() const {
  require_positive(mass, "compliance.mass");
  require_non_negative(damping, "compliance.damping");
  require_positive(stiffness, "compliance.stiffness");
  require_non_negative(force_gain, "compliance.force_gain");
}

CompliantWheelController::CompliantWheelController(const WheelGains& gains,
                                                   const ComplianceParams& compliance,
                                                   double sample_time)
    : gains_(gains), compliance_(compliance), sample_time_(sample_time) {
  gains_.validate();
  compliance_.validate();
  require_positive(sample_time, "sample_time");
  // Exact ZOH discretization of ẋ = A x + B F by the series of exp(A Ts); |A Ts| is small
  // (ω_env Ts ~ 0.01), so 30 terms are far past convergence.
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -compliance_.stiffness / compliance_.mass, -compliance_.damping / compliance_.mass;
  const Eigen::Vector2d b(0.0, compliance_.force_gain / compliance_.mass);
  Eigen::Matrix2d term = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d integral = Eigen::Matrix2d::Identity() * sample_time;
  transition_ = Eigen::Matrix2d::Identity();
  for (int n = 1; n <= 30; ++n) {
    term = term * a * (sample_time / n);
    transition_ += term;
    integral += term * (sample_time / (n + 1));
  }
  input_gain_ = integral * b;
}

double CompliantWheelController::update(double position_command, double velocity_command,
                                        double acceleration_command, double position,
                                        double velocity, double environment_force) {
  // Checked here, not in the bindings, so C++ callers get the same messages; a non-finite
  // force would otherwise stay in the compliance filter's state for the rest of the run.
  require_finite(position_command, "position_command");
  require_finite(velocity_command, "velocity_command");
  require_finite(acceleration_command, "acceleration_command");
  require_finite(position, "position");
  require_finite(velocity, "velocity");
  require_finite(environment_force, "environment_force");
  now_.setZero();
  acceleration_ = 0.0;
  if (compliance_.enabled) {
    now_ = state_;
    const double xe = now_[0], ve = now_[1];
    acceleration_ = (compliance_.force_gain * environment_force - compliance_.damping * ve -
                     compliance_.stiffness * xe) /
                    compliance_.mass;
    state_ = transition_ * state_ + input_gain_ * environment_force;
  }
  const double feedforward = gains_.acceleration_feedforward ? acceleration_command : 0.0;
  return feedforward + gains_.kp * (position_command - position - now_[0]) +
         gains_.kv * (velocity_command - velocity - now_[1]) - acceleration_;
}

void CompliantWheelController::reset() {
  state_.setZero();
  now_.setZero();
  acceleration_ = 0.0;
}

}  // namespace twowheel
