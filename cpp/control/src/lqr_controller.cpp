#include "twowheel/control/lqr_controller.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void LqrControllerConfig::validate() const {
  require_positive(sample_time, "sample_time");
  require_positive(wheel_radius, "wheel_radius");
  require_finite(equilibrium_q, "equilibrium_q");
  require_finite(equilibrium_torques, "equilibrium_torques");
  require_finite(gain_wheel, "gain_wheel");
  require_finite(gain_arm_1, "gain_arm_1");
  require_finite(gain_arm_2, "gain_arm_2");
  require_finite(gain_arm_3, "gain_arm_3");
  motion.validate();
  if (!(tracking_error_bound > 0.0)) {
    throw std::invalid_argument("tracking_error_bound must be > 0 m (inf: never waits), got " +
                                format_value(tracking_error_bound));
  }
  for (int j = 0; j < 4; ++j) {
    const std::string index = "[" + std::to_string(j) + "]";
    require_positive(nominal_torque_constants[j], ("nominal_torque_constants" + index).c_str());
    if (!(current_limits[j] > 0.0)) {
      throw std::invalid_argument("current_limits" + index + " must be > 0, got " +
                                  format_value(current_limits[j]));
    }
  }
  wheel_friction.validate("wheel_friction");
}

LqrController::LqrController(const LqrControllerConfig& config) : config_(config) {
  config_.validate();
  gain_ = gain();
}

Eigen::Matrix<double, 4, 10> LqrController::gain() const {
  Eigen::Matrix<double, 4, 10> k;
  k.row(0) = config_.gain_wheel.transpose();
  k.row(1) = config_.gain_arm_1.transpose();
  k.row(2) = config_.gain_arm_2.transpose();
  k.row(3) = config_.gain_arm_3.transpose();
  return k;
}

namespace {
constexpr const char* kSignalNames[] = {"reference_position",       "wheel_reference_position",
                                        "wheel_reference_velocity", "wheel_torque_command",
                                        "arm_torque_command_1",     "arm_torque_command_2",
                                        "arm_torque_command_3",     "reference_clock_rate"};
constexpr Eigen::Index kSignalCount = sizeof(kSignalNames) / sizeof(kSignalNames[0]);
}  // namespace

std::vector<std::string> LqrController::signal_names() const {
  return std::vector<std::string>(std::begin(kSignalNames), std::end(kSignalNames));
}

void LqrController::write_signals(SignalValues values) const {
  if (values.size() != kSignalCount) {
    throw std::invalid_argument("values must have " + std::to_string(kSignalCount) +
                                " entries (one per signal name), got " +
                                std::to_string(values.size()));
  }
  values.head<3>() << signals_.reference_position, signals_.wheel_reference_position,
      signals_.wheel_reference_velocity;
  values.segment<4>(3) = signals_.torques;
  values[7] = signals_.reference_clock_rate;
}

void LqrController::reset(const Measurement& m) {
  require_finite(m.q, "q");
  require_finite(m.dq, "dq");
  hold_position_ = config_.wheel_radius * (m.q[kWheel] + m.q[kBody]);
  reference_.emplace(config_.motion, config_.tracking_error_bound, config_.sample_time);
  motion_started_ = false;
  signals_ = LoggedSignals{};
  started_ = true;
}

Vector4 LqrController::update(const Measurement& m) {
  if (!started_) reset(m);
  require_finite(m.q, "q");
  require_finite(m.dq, "dq");
  const double r = config_.wheel_radius;
  const double travel = r * (m.q[kWheel] + m.q[kBody]);
  const double travel_rate = r * (m.dq[kWheel] + m.dq[kBody]);

  double x_ref = hold_position_, v_ref = 0.0;
  signals_.reference_position = std::numeric_limits<double>::quiet_NaN();
  if (m.time >= config_.motion.start_time) {
    if (!motion_started_) {
      motion_started_ = true;
      reference_->start(travel);  // the profile starts from where the robot stands
    }
    const MotionSample sample = reference_->update(travel);
    x_ref = sample.position;
    v_ref = sample.velocity;
    signals_.reference_position = x_ref;
    signals_.reference_clock_rate = reference_->clock_rate();
  }

  // The error from the reference state: θ0 and the arm at the equilibrium, the wheel where
  // the travel reference puts it; the travel error clamped to ±b.
  const double b = config_.tracking_error_bound;
  Vector10 error;
  error.head<5>() = m.q - config_.equilibrium_q;
  error.tail<5>() = m.dq;
  error[kWheel] = std::clamp(travel - x_ref, -b, b) / r - error[kBody];
  error[5 + kWheel] = (travel_rate - v_ref) / r - m.dq[kBody];

  Vector4 torques = config_.equilibrium_torques - gain_ * error;
  torques[0] += config_.wheel_friction.torque(v_ref / r);
  Vector4 currents;
  for (int j = 0; j < 4; ++j) {
    const double limit = config_.current_limits[j];
    currents[j] = std::clamp(torques[j] / config_.nominal_torque_constants[j], -limit, limit);
  }
  signals_.wheel_reference_position = x_ref;
  signals_.wheel_reference_velocity = v_ref;
  signals_.torques = torques;
  return currents;
}

}  // namespace twowheel
