#pragma once
/// \file paper_controller.hpp
/// The paper's controller (Fig. 5–6): balance, compliant wheel, arm COG and motion loops on
/// DOB acceleration control.

#include <array>
#include <optional>

#include "twowheel/control/acceleration_controller.hpp"
#include "twowheel/control/arm_cog_controller.hpp"
#include "twowheel/control/balance_controller.hpp"
#include "twowheel/control/controller.hpp"
#include "twowheel/control/motion_command.hpp"
#include "twowheel/control/wheel_controller.hpp"
#include "twowheel/model/friction.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/observers/reaction_torque_observer.hpp"

namespace twowheel {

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

  /// Every field once, in declaration order, as `visit("name", &PaperControllerConfig::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("sample_time", &PaperControllerConfig::sample_time);
    visit("model", &PaperControllerConfig::model);
    visit("balance", &PaperControllerConfig::balance);
    visit("wheel", &PaperControllerConfig::wheel);
    visit("compliance", &PaperControllerConfig::compliance);
    visit("arm", &PaperControllerConfig::arm);
    visit("motion", &PaperControllerConfig::motion);
    visit("motion_gains", &PaperControllerConfig::motion_gains);
    visit("dob_gain", &PaperControllerConfig::dob_gain);
    visit("rtob_gain", &PaperControllerConfig::rtob_gain);
    visit("nominal_inertias", &PaperControllerConfig::nominal_inertias);
    visit("nominal_torque_constants", &PaperControllerConfig::nominal_torque_constants);
    visit("current_limits", &PaperControllerConfig::current_limits);
    visit("disturbance_compensation", &PaperControllerConfig::disturbance_compensation);
    visit("rtob_friction", &PaperControllerConfig::rtob_friction);
    visit("rtob_interactive_torque", &PaperControllerConfig::rtob_interactive_torque);
    visit("pendulum_interaction", &PaperControllerConfig::pendulum_interaction);
    visit("arm_cog_control", &PaperControllerConfig::arm_cog_control);
  }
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
