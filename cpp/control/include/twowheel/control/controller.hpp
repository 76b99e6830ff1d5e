#pragma once
/// \file controller.hpp
/// The controller interface the simulator runs: what a controller sees, what it returns and
/// what it reports.

#include <limits>

#include "twowheel/core/types.hpp"

namespace twowheel {

/// Motor currents, A: (wheel, arm 1, arm 2, arm 3).
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// What a controller sees at a sample: the sensors of the real robot (encoders for θw and the
/// arm joints, the inclination sensor and gyro for θ0), never the plant's true state or force.
struct Measurement {
  double time = 0.0;             ///< s
  Vector5 q = Vector5::Zero();   ///< (5,) rad
  Vector5 dq = Vector5::Zero();  ///< (5,) rad/s
};

/// Internal signals of a controller at one sample, for logging (NaN where not applicable).
struct ControllerSignals {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double reference_position = kNaN;          ///< x_ref of the motion profile, m
  double reference_velocity = kNaN;          ///< ẋ_ref, m/s
  double body_angle_command = kNaN;          ///< θ0_cmd, rad
  double wheel_acceleration_command = kNaN;  ///< θ̈w_cmd of (15) (absolute), rad/s²
  double wheel_position_command = kNaN;      ///< x_cmd = R θw_cmd, m
  double wheel_velocity_command = kNaN;      ///< ẋ_cmd, m/s
  double wheel_acceleration_reference = kNaN;  ///< ẍ_ref of (25), m/s²
  double reaction_torque_estimate = kNaN;    ///< τ̂_reac of the wheel motor, N·m
  double environment_force_estimate = kNaN;  ///< F_env = τ̂_reac / R, N (force on the environment)
  double compliance_position = kNaN;         ///< x_e, m
  Vector4 disturbance_estimates = Vector4::Constant(kNaN);  ///< τ̂_dis per motor, N·m
  Vector2 cog = Vector2::Constant(kNaN);          ///< arm COG rel. shoulder (measured), m
  Vector2 cog_command = Vector2::Constant(kNaN);  ///< its command, m
  double pendulum_length = kNaN;  ///< l_d, m
  double pendulum_angle = kNaN;   ///< θ_d (absolute), rad
};

/// A sampled controller: reset once with the first measurement, then update once per sample.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Sample time Ts, s: the simulator holds each output for this long.
  virtual double sample_time() const = 0;
  virtual void reset(const Measurement& measurement) = 0;
  /// Current references (A) to hold until the next sample.
  virtual Vector4 update(const Measurement& measurement) = 0;
  virtual ControllerSignals signals() const { return ControllerSignals{}; }
};

}  // namespace twowheel
