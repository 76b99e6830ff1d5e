#pragma once
/// \file paper_controller.hpp
/// The paper's controller (Fig. 5–6): balance, compliant wheel, arm COG and motion loops on
/// DOB acceleration control.

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "twowheel/control/acceleration_controller.hpp"
#include "twowheel/control/arm_cog_controller.hpp"
#include "twowheel/control/balance_controller.hpp"
#include "twowheel/control/controller.hpp"
#include "twowheel/control/motion_command.hpp"
#include "twowheel/control/wheel_controller.hpp"
#include "twowheel/model/friction.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/observers/pseudo_differentiator.hpp"
#include "twowheel/observers/reaction_torque_observer.hpp"

namespace twowheel {

/// Which of the controller's references PaperController publishes as (53)'s x^ref (its signals
/// wheel_reference_position, m, and wheel_reference_velocity, m/s), the position an obstacle
/// like ReferenceSpringDamperContact measures Δx from (docs/reproduce.md, "Which x^ref"):
enum class ObstacleReference {
  /// (53) as printed: ẍ^ref of (25) integrated twice (zero-order hold, exact) from the travel
  /// at reset, the default. Nothing closes a loop on it: it integrates the acceleration
  /// control's residual error.
  acceleration,
  /// The motion profile's reference x_ref, ẋ_ref (the waiting one); before the profile starts,
  /// the travel R(θw + θ0) and its rate. It keeps moving into an object whatever the wheel does.
  motion,
  /// The position the compliant PD (25) tracks, x_cmd − x_e, and its rate ẋ_cmd − ẋ_e: the
  /// command the compliance has moved back.
  compliance,
};
/// "acceleration", "motion" or "compliance".
const char* to_string(ObstacleReference reference);
/// The inverse of to_string; std::invalid_argument naming `field` and the text otherwise.
ObstacleReference obstacle_reference_from_string(const std::string& text, const char* field);

/// Everything the paper's controller is configured by. Defaults: the paper's Tables 5–7 where
/// it gives a value, otherwise the choices documented in docs/controller.md; since issue 15 the
/// design on the corrected model (robot_design(): the balance gains on the corrected (17), the
/// lean with the wheel's reaction, pseudo-differentiation, the waiting reference). The design
/// before it is cart_model_design(), the printed balance gains paper_printed().
struct PaperControllerConfig {
  double sample_time = 1e-3;  ///< Ts, s
  /// The controller's nominal model (the plant may differ).
  RobotParams model;
  /// Designed on the corrected (17), with the wheel's reaction (BalanceGains::robot_default());
  /// cart_model_design() has those designed on the cart model (13) (default_design()).
  BalanceGains balance = BalanceGains::robot_default();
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
  std::array<double, 4> current_limits{{30.0, 20.0, 20.0, 20.0}};        ///< A, as the driver clips
  bool disturbance_compensation = true;  ///< feed the DOB estimates back
  JointFriction rtob_friction = JointFriction::symmetric(0.96, 13.6);  ///< identified, wheel
  bool rtob_interactive_torque = true;  ///< remove τ_int from the model in the RTOB
  bool pendulum_interaction = true;     ///< the θ̈_d term of (15)
  bool arm_cog_control = true;          ///< false: the arm holds its joints (PD, Khp/Khv)
  /// Derivatives of measured signals (the joints' accelerations, θ̇_d and θ̈_d of (15)) through
  /// pseudo-differentiators s·g/(s + g) (PseudoDifferentiator), the default; false: raw
  /// backward differences (θ̈_d a double difference, a gain of 1/Ts²; cart_model_design()).
  bool pseudo_differentiation = true;
  double differentiator_cutoff = 100.0;  ///< g of those differentiators, rad/s, < π/Ts
  /// The lean for an acceleration a with the wheel motor's reaction on the body (the steady θ0
  /// row of the full model, M10·a/R = g·Σm·x_COG: docs/controller.md), less the lag the balance
  /// law needs to ask for a, a/(R·Kpd), the default; false: the cart model's
  /// atan(a·z_cog/(g·l0)) (cart_model_design()).
  bool wheel_reaction_lean = true;
  /// What the controller publishes as (53)'s x^ref (ObstacleReference).
  ObstacleReference obstacle_reference = ObstacleReference::acceleration;

  /// The controller designed on the corrected model for a real robot (issue 15,
  /// docs/controller.md), the defaults since issue 15: BalanceGains::robot_default(),
  /// pseudo-differentiation at 100 rad/s, the lean with the wheel's reaction,
  /// MotionGains::robot_design() (the waiting reference, the load integral). `model` is the
  /// default RobotParams
  /// (set it to the plant's).
  static PaperControllerConfig robot_design();
  /// robot_design() with MotionGains::robot_design_without_integral(): the default of issue 15
  /// before the motion loop's load integral.
  static PaperControllerConfig robot_design_without_integral();
  /// The defaults before issue 15, everything designed on the cart model (13), which does not
  /// hold for this robot (docs/errata.md): BalanceGains::default_design() (Kpd = 108.6,
  /// Kvd = 12.2), raw backward differences, the cart model's lean, MotionGains::
  /// cart_model_default() (no waiting).
  static PaperControllerConfig cart_model_design();
  /// cart_model_design() with Table 7's printed balance gains (BalanceGains::paper_printed(),
  /// Kpd = 10.5, Kvd = 27.2), which cannot balance the corrected model: the paper's values by
  /// name.
  static PaperControllerConfig paper_printed();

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
    visit("pseudo_differentiation", &PaperControllerConfig::pseudo_differentiation);
    visit("differentiator_cutoff", &PaperControllerConfig::differentiator_cutoff);
    visit("wheel_reaction_lean", &PaperControllerConfig::wheel_reaction_lean);
    visit("obstacle_reference", &PaperControllerConfig::obstacle_reference);
  }
};

/// The paper's controller: balance (15) through the wheel, the compliant wheel PD (25) with the
/// RTOB's force, the arm's COG task (32)–(36) with the workspace observer, the motion outer
/// loop, and DOB acceleration control (Fig. 8) on every motor.
class PaperController : public Controller {
 public:
  explicit PaperController(const PaperControllerConfig& config = PaperControllerConfig{});

  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<PaperController>(*this);
  }
  double sample_time() const override { return config_.sample_time; }
  void reset(const Measurement& measurement) override;
  Vector4 update(const Measurement& measurement) override;
  /// The signals it logs, in this order (NaN before the first update):
  ///   reference_position          x_ref of the motion profile, m (NaN before it starts)
  ///   body_angle_command          θ0_cmd, rad
  ///   wheel_position_command      x_cmd = R θw_cmd, m
  ///   reaction_torque_estimate    τ̂_reac of the wheel motor, N·m
  ///   environment_force_estimate  F_env = τ̂_reac / R, N (the force on the environment)
  ///   compliance_position         x_e of the compliance filter, m
  ///   disturbance_estimate_wheel, _arm_1, _arm_2, _arm_3   τ̂_dis per motor, N·m
  ///   cog_command_x, cog_command_z  the arm COG's command rel. the shoulder, m
  ///   pendulum_length             l_d of the virtual double pendulum, m
  ///   pendulum_angle              θ_d (absolute), rad
  ///   wheel_reference_position    x^ref of (53), m, as config.obstacle_reference chooses (by
  ///                               default the wheel's acceleration reference ẍ_ref of (25)
  ///                               integrated twice, zero-order hold, from the travel
  ///                               R(θw + θ0) at reset); the position reference an environment
  ///                               like ReferenceSpringDamperContact acts on
  ///   wheel_reference_velocity    ẋ^ref, m/s
  ///   pendulum_acceleration       θ̈_d as the controller estimates it, rad/s²
  ///   reference_clock_rate        σ of the waiting reference (1: on time), NaN before it starts
  ///   load_integral               I of the motion loop (LoadIntegrator) used at this sample,
  ///                               m/s² (0 with integral_gain = 0), NaN before the motion starts
  std::vector<std::string> signal_names() const override;
  void write_signals(SignalValues values) const override;

  const PaperControllerConfig& config() const { return config_; }
  /// Mn per motor in use (after the automatic choice), kg·m².
  const std::array<double, 4>& nominal_inertias() const { return nominal_inertias_; }

 private:
  /// The axle's travel R(θw + θ0), m, and its rate, m/s: the motion and wheel loops close on it.
  struct Travel {
    double position;
    double velocity;
  };
  // update()'s three steps, in the order it runs them; each writes its signals into signals_.
  /// The motion outer loop at `time` (s): the body-angle command θ0_cmd, rad, that leans the
  /// COG for the acceleration the motion profile wants.
  double motion_step(double time, const Travel& travel);
  /// The wheel: the RTOB's force (23), the virtual pendulum's term and balance (15) towards
  /// `body_command` (rad), the compliant PD (25), the wheel motor's current.
  /// `raw_acceleration`: (5,) rad/s² by backward difference (for the RTOB, inside its own
  /// low-pass); `acceleration`: (5,) rad/s² pseudo-differentiated; `kinematics` at m.q.
  void wheel_step(const Measurement& m, const Vector5& raw_acceleration,
                  const Vector5& acceleration, const LinkKinematics& kinematics,
                  const Travel& travel, double body_command);
  /// The arm: the COG task (32)-(36) (or a joint hold), then the three arm motors' currents.
  void arm_step(const Measurement& m, const LinkKinematics& kinematics);

  PaperControllerConfig config_;
  RobotModel model_;
  std::array<double, 4> nominal_inertias_{};
  std::optional<BalanceController> balance_;
  std::optional<CompliantWheelController> wheel_;
  std::optional<ArmCogController> arm_;
  std::optional<ReactionTorqueObserver> rtob_;
  std::array<std::optional<AccelerationController>, 4> motors_;
  std::array<std::optional<PseudoDifferentiator>, 5> acceleration_filters_;
  std::optional<PseudoDifferentiator> pendulum_rate_filter_, pendulum_acceleration_filter_;
  std::optional<MotionReference> reference_;
  std::optional<LoadIntegrator> load_integral_;
  double lean_gain_ = 0.0;  // sin θ_lean per m/s²: M10 / (R·g·Σm·lever), s²/m
  Measurement previous_;
  LinkKinematics anchor_;  // the last kinematics from sin and cos (RobotModel::kinematics)
  Vector4 currents_ = Vector4::Zero();
  double start_position_ = 0.0;
  double cog_height_ = 0.0;
  double cog_lean_offset_ = 0.0;  // β0: COG angle in the body frame at the nominal posture
  Vector2 arm_cog_command_ = Vector2::Zero();  // the second pendulum upright, at its length
  Vector3 posture_ = Vector3::Zero();
  double pendulum_angle_ = 0.0, pendulum_rate_ = 0.0;
  Vector2 wheel_reference_ = Vector2::Zero();   // ∫∫ẍ_ref and ∫ẍ_ref at the next sample, m, m/s
  Vector2 motion_reference_ = Vector2::Zero();  // the motion loop's (x_ref, ẋ_ref) at this sample
  bool started_ = false;
  bool motion_started_ = false;
  // The values signal_names() lists, from the last update (NaN before the first).
  struct LoggedSignals {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double reference_position = kNaN, body_angle_command = kNaN, wheel_position_command = kNaN;
    double reaction_torque_estimate = kNaN, environment_force_estimate = kNaN;
    double compliance_position = kNaN;
    Vector4 disturbance_estimates = Vector4::Constant(kNaN);
    Vector2 cog_command = Vector2::Constant(kNaN);
    double pendulum_length = kNaN, pendulum_angle = kNaN;
    double wheel_reference_position = kNaN, wheel_reference_velocity = kNaN;
    double pendulum_acceleration = kNaN, reference_clock_rate = kNaN, load_integral = kNaN;
  };
  LoggedSignals signals_;
};

}  // namespace twowheel
