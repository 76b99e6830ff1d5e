#pragma once
/// \file lqr_controller.hpp
/// A linear-quadratic state-feedback baseline for the wheel, the balance and the arm: what a
/// reader would try today against the paper's controller (issue 16, docs/controller.md, "The
/// LQR baseline"). The gain K is designed in Python (twowheel.lqr_design) on the
/// linearization of model/linearization.hpp; this is the sampled law that runs it.

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "twowheel/control/controller.hpp"
#include "twowheel/control/motion_command.hpp"
#include "twowheel/model/friction.hpp"

namespace twowheel {

/// One motor's row of K: (10,), N·m per unit of the state error (rad, rad/s).
using Vector10 = Eigen::Matrix<double, 10, 1>;

/// Everything LqrController is configured by. The gain rows are zero by default (no design):
/// twowheel.lqr_design(...) fills them.
struct LqrControllerConfig {
  double sample_time = 1e-3;  ///< Ts, s
  double wheel_radius = 0.2;  ///< R of the controller's model, m (the travel is R(θw + θ0))
  /// (5,) rad: the equilibrium the gain was designed about (linearize's q): the body angle and
  /// the arm posture held; its θw is not used (the wheel follows the motion profile).
  Vector5 equilibrium_q = (Vector5() << 0.0, 0.0, 0.8, -1.4, 0.6).finished();
  /// (4,) N·m: the motor torques (wheel, arm 1..3) that hold the equilibrium (u_eq).
  Eigen::Matrix<double, 4, 1> equilibrium_torques = Eigen::Matrix<double, 4, 1>::Zero();
  /// The rows of K, (10,) each, on the error δx = (q − q_ref, q̇ − q̇_ref), q in rad, q̇ in
  /// rad/s: the wheel motor's and the three arm motors' torques, N·m per rad and per rad/s.
  Vector10 gain_wheel = Vector10::Zero();
  Vector10 gain_arm_1 = Vector10::Zero();
  Vector10 gain_arm_2 = Vector10::Zero();
  Vector10 gain_arm_3 = Vector10::Zero();
  /// The travel the wheel follows, as PaperControllerConfig::motion (the same profile).
  MotionProfile motion;
  /// b, m: the reference waits while the robot lags it by more than b (MotionReference) and
  /// the travel error the law sees is clamped to ±b, as the paper controller's motion loop.
  double tracking_error_bound = 0.3;
  std::array<double, 4> nominal_torque_constants{{2.0, 1.0, 1.0, 1.0}};  ///< Ktn, N·m/A
  std::array<double, 4> current_limits{{30.0, 20.0, 20.0, 20.0}};        ///< A, as the driver clips
  /// The wheel joint's identified friction, compensated feed-forward at the reference's rate
  /// (the same identified values as PaperControllerConfig::rtob_friction); zero: none.
  JointFriction wheel_friction = JointFriction::symmetric(0.96, 13.6);

  /// std::invalid_argument naming the field unless every number is finite, sample_time,
  /// wheel_radius, tracking_error_bound (inf allowed), the torque constants and the current
  /// limits > 0, and the motion profile and the friction valid.
  void validate() const;

  /// Every field once, in declaration order (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("sample_time", &LqrControllerConfig::sample_time);
    visit("wheel_radius", &LqrControllerConfig::wheel_radius);
    visit("equilibrium_q", &LqrControllerConfig::equilibrium_q);
    visit("equilibrium_torques", &LqrControllerConfig::equilibrium_torques);
    visit("gain_wheel", &LqrControllerConfig::gain_wheel);
    visit("gain_arm_1", &LqrControllerConfig::gain_arm_1);
    visit("gain_arm_2", &LqrControllerConfig::gain_arm_2);
    visit("gain_arm_3", &LqrControllerConfig::gain_arm_3);
    visit("motion", &LqrControllerConfig::motion);
    visit("tracking_error_bound", &LqrControllerConfig::tracking_error_bound);
    visit("nominal_torque_constants", &LqrControllerConfig::nominal_torque_constants);
    visit("current_limits", &LqrControllerConfig::current_limits);
    visit("wheel_friction", &LqrControllerConfig::wheel_friction);
  }
};

/// State feedback about the equilibrium, following the motion profile:
///   u = u_eq + [F̂(θ̇w_ref), 0, 0, 0] − K (x − x_ref(t)),  I_j = clip(u_j / Ktn_j, ±limit_j),
/// with x = (q, q̇) as measured (encoders, the inclination sensor and gyro: Measurement), and
/// x_ref the equilibrium with the wheel at the travel reference: θ0 and the arm at
/// equilibrium_q, R(θw_ref + θ0_ref) = x_ref, R θ̇w_ref = ẋ_ref. Before the profile's start time
/// x_ref is the travel at reset (it balances in place); from then on the MotionReference of the
/// profile, started from the travel there, waiting while the robot lags by more than b. The
/// travel error enters as sat_b(x − x_ref)/R − δθ0 in the θw entry (so that a robot held back
/// asks for at most K·b/R) and its rate as (ẋ − ẋ_ref)/R − δθ̇0. F̂ is the identified wheel
/// friction: the linear plant the gain is designed on has only its viscous slope.
class LqrController : public Controller {
 public:
  explicit LqrController(const LqrControllerConfig& config = LqrControllerConfig{});

  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<LqrController>(*this);
  }
  double sample_time() const override { return config_.sample_time; }
  void reset(const Measurement& measurement) override;
  Vector4 update(const Measurement& measurement) override;
  /// The signals it logs, in this order (NaN before the first update):
  ///   reference_position        x_ref of the motion profile, m (NaN before it starts)
  ///   wheel_reference_position  the travel the law regulates to, m (the hold point before the
  ///                             profile starts): an obstacle like ReferenceSpringDamperContact
  ///                             measures (53)'s Δx from it
  ///   wheel_reference_velocity  its rate, m/s
  ///   wheel_torque_command      u_wheel before the current limit, N·m
  ///   arm_torque_command_1, _2, _3  u of the arm motors, N·m
  ///   reference_clock_rate      σ of the waiting reference (1: on time), NaN before it starts
  std::vector<std::string> signal_names() const override;
  void write_signals(SignalValues values) const override;

  const LqrControllerConfig& config() const { return config_; }
  /// K, (4,10): the gain rows stacked (wheel, arm 1..3).
  Eigen::Matrix<double, 4, 10> gain() const;

 private:
  LqrControllerConfig config_;
  Eigen::Matrix<double, 4, 10> gain_;
  std::optional<MotionReference> reference_;
  double hold_position_ = 0.0;  // the travel at reset, m
  bool started_ = false, motion_started_ = false;
  struct LoggedSignals {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double reference_position = kNaN, wheel_reference_position = kNaN,
           wheel_reference_velocity = kNaN;
    Vector4 torques = Vector4::Constant(kNaN);
    double reference_clock_rate = kNaN;
  };
  LoggedSignals signals_;
};

}  // namespace twowheel
