#pragma once
/// \file controller.hpp
/// The controller interface the simulator runs, and the paper's controller (Fig. 5–6).

#include <array>
#include <limits>
#include <optional>

#include "twowheel/acceleration_controller.hpp"
#include "twowheel/arm_cog_controller.hpp"
#include "twowheel/balance_controller.hpp"
#include "twowheel/friction.hpp"
#include "twowheel/motion_command.hpp"
#include "twowheel/reaction_torque_observer.hpp"
#include "twowheel/robot_model.hpp"
#include "twowheel/wheel_controller.hpp"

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

/// Everything the paper's controller is configured by. Defaults: the paper's Tables 5–7 where
/// it gives a value, otherwise the choices documented in docs/controller.md.
struct PaperControllerConfig {
  double sample_time = 1e-3;  ///< Ts, s
  /// The controller's nominal model (the plant may differ).
  RobotParams model;
  BalanceGains balance = BalanceGains::default_design(0.2, 0.125, 9.81);
  WheelGains wheel;
  ComplianceParams compliance = ComplianceParams::paper_simulation();
  ArmCogGains arm;
  MotionProfile motion;
  MotionGains motion_gains;
  double dob_gain = 30.0;   ///< g_ob, rad/s (Table 7)
  double rtob_gain = 30.0;  ///< g_reac, rad/s (Table 7)
  /// Mn per motor, kg·m²; 0 = automatic: the inertia the motor feels with every other joint
  /// free, 1/(M⁻¹)_jj of the nominal model at the initial posture.
  std::array<double, 4> nominal_inertias{{0.0, 0.0, 0.0, 0.0}};
  std::array<double, 4> nominal_torque_constants{{2.0, 1.0, 1.0, 1.0}};  ///< Ktn, N·m/A
  std::array<double, 4> current_limits{{30.0, 20.0, 20.0, 20.0}};  ///< A, as the driver clips
  bool disturbance_compensation = true;  ///< feed the DOB estimates back
  JointFriction rtob_friction = JointFriction::symmetric(0.96, 13.6);  ///< identified, wheel
  bool rtob_interactive_torque = true;   ///< remove τ_int from the model in the RTOB
  bool pendulum_interaction = true;      ///< the θ̈_d term of (15)
  bool arm_cog_control = true;           ///< false: the arm holds its joints (PD, Khp/Khv)

  void validate() const;
};

/// The paper's controller: balance (15) through the wheel, the compliant wheel PD (25) with the
/// RTOB's force, the arm's COG task (32)–(36) with the workspace observer, the motion outer
/// loop, and DOB acceleration control (Fig. 8) on every motor.
class PaperController : public Controller {
 public:
  explicit PaperController(const PaperControllerConfig& config = PaperControllerConfig{});

  double sample_time() const override { return config_.sample_time; }
  void reset(const Measurement& measurement) override;
  Vector4 update(const Measurement& measurement) override;
  ControllerSignals signals() const override { return signals_; }

  const PaperControllerConfig& config() const { return config_; }
  /// Mn per motor in use (after the automatic choice), kg·m².
  const std::array<double, 4>& nominal_inertias() const { return nominal_inertias_; }

 private:
  PaperControllerConfig config_;
  RobotModel model_;
  std::array<double, 4> nominal_inertias_{};
  std::optional<BalanceController> balance_;
  std::optional<CompliantWheelController> wheel_;
  std::optional<ArmCogController> arm_;
  std::optional<ReactionTorqueObserver> rtob_;
  std::array<std::optional<AccelerationController>, 4> motors_;
  Measurement previous_;
  LinkKinematics anchor_;  // the last kinematics from sin and cos (RobotModel::kinematics)
  Vector4 currents_ = Vector4::Zero();
  double start_position_ = 0.0;
  double cog_height_ = 0.0;
  double cog_lean_offset_ = 0.0;  // β0: COG angle in the body frame at the nominal posture
  Vector2 arm_cog_command_ = Vector2::Zero();  // the second pendulum upright, at its length
  Vector3 posture_ = Vector3::Zero();
  double pendulum_angle_ = 0.0, pendulum_rate_ = 0.0;
  bool started_ = false;
  bool motion_started_ = false;
  ControllerSignals signals_;
};

}  // namespace twowheel
