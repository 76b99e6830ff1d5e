#pragma once
/// \file balance_controller.hpp
/// Balance of the passive body through the wheel's acceleration, paper eq. (13)–(19).

#include "twowheel/model/robot_model.hpp"

namespace twowheel {

/// Gains of the balance law (15), rad/s² per rad and per rad/s.
///
/// The paper's (13) has the sign of gravity of a hanging pendulum. For the inverted body,
/// θ̈0 = (g θ0 − ẍ − …)/l0 with ẍ = R θ̈w, and (15) gives the closed loop
///   s² + (R Kvd / l0) s + (R Kpd − g)/l0,
/// so (17) becomes ωn² = (R Kpd − g)/l0, ζ = R Kvd / (2 l0 ωn), and balance needs R Kpd > g.
struct BalanceGains {
  double kpd = 0.0;  ///< Kpd, (rad/s²)/rad
  double kvd = 0.0;  ///< Kvd, (rad/s²)/(rad/s)

  /// Gains for a natural frequency (rad/s) and damping ratio through the corrected (17):
  /// Kpd = (l0 ωn² + g)/R, Kvd = 2 ζ ωn l0 / R.
  static BalanceGains from_response(double natural_frequency, double damping_ratio,
                                    double wheel_radius, double body_length, double gravity);
  /// Table 7's printed gains, Kpd = 10.5, Kvd = 27.2 (R·Kpd < g: they cannot balance the
  /// corrected model; kept for comparison).
  static BalanceGains paper_printed() { return BalanceGains{10.5, 27.2}; }
  /// The response the paper's own (17) assigns to the printed gains (ωn ≈ 9.76 rad/s,
  /// ζ ≈ 2.23), realized on the corrected model: Kpd ≈ 108.6, Kvd = 27.2.
  static BalanceGains paper_response(double wheel_radius, double body_length, double gravity);

  /// The default, designed on the cart model (13) with l0: the paper's ωn
  /// (≈ 9.76 rad/s, from its own (17)) with ζ = 1 through the corrected (17), Kpd ≈ 108.6,
  /// Kvd ≈ 12.2. On the robot, whose body equation has the wheel motor's reaction (for_robot),
  /// this loop is faster and less damped than designed (docs/errata.md).
  static BalanceGains default_design(double wheel_radius, double body_length, double gravity);

  /// The gains of PaperControllerConfig::robot_design(): for_robot() on Table 6's robot
  /// (RobotParams::paper()) at the paper scenario's posture (θ1, θ2, θ3) = (0.8, −1.4, 0.6) rad,
  /// with ωn and ζ below (docs/controller.md). Computed once.
  static constexpr double kRobotDefaultNaturalFrequency = 9.76;  ///< rad/s
  static constexpr double kRobotDefaultDampingRatio = 1.0;
  static BalanceGains robot_default();

  /// Gains for (ωn, ζ) on the body's equation of the actual robot, with the wheel motor's
  /// reaction torque on the body that (13) leaves out. From the θ0 row of the full model (the
  /// angular momentum about the contact point), the arm joints held and the wheel's travel
  /// acceleration ẍ imposed: (M11 − M10) θ̈0 = k θ0 − (M10/R) ẍ, with M the mass matrix and
  /// k = −∂G1/∂θ0 at `posture` (θ0 = 0 there). With ẍ = R θ̈w_cmd from (15):
  /// Kpd = ((M11 − M10) ωn² + k) / M10, Kvd = 2 ζ ωn (M11 − M10) / M10.
  /// \param posture (5,) rad; its θ0 is ignored (upright)
  static BalanceGains for_robot(const RobotModel& model, const Vector5& posture,
                                double natural_frequency, double damping_ratio);

  /// ωn², rad²/s², of the corrected closed loop (negative: unstable).
  double natural_frequency_squared(double wheel_radius, double body_length, double gravity) const;
  /// ζ of the corrected closed loop (NaN when ωn² <= 0).
  double damping_ratio(double wheel_radius, double body_length, double gravity) const;

  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &BalanceGains::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("kpd", &BalanceGains::kpd);
    visit("kvd", &BalanceGains::kvd);
  }
};

/// One sample of (15) and the command integration (18)–(19).
/// θ̈w_cmd = Kpd (θ0 − θ0_cmd) + Kvd (θ̇0 − θ̇0_cmd) − M1 l_d θ̈_d / ((m0 + M1) R);
/// θ̇w_cmd, θw_cmd: the integral of the held θ̈w_cmd, brought up to the current sample at each
/// update before the new acceleration is computed (exact for a held acceleration).
/// θw here is the wheel's absolute angle (the travel is R θw, as (14) assumes).
class BalanceController {
 public:
  /// \param gains finite \param sample_time Ts, s, finite and > 0 (std::invalid_argument naming
  /// the argument otherwise)
  BalanceController(const BalanceGains& gains, double sample_time);

  /// \param body_angle θ0, rad \param body_rate θ̇0, rad/s \param angle_command θ0_cmd, rad
  /// \param rate_command θ̇0_cmd, rad/s \param interaction M1 l_d θ̈_d / ((m0+M1) R), rad/s²
  /// \return θ̈w_cmd, rad/s². Every argument must be finite (std::invalid_argument naming it).
  double update(double body_angle, double body_rate, double angle_command, double rate_command,
                double interaction);

  /// Starts the integrated command at the wheel's measured angle (rad) and rate (rad/s), both
  /// finite.
  void reset(double wheel_angle, double wheel_rate);

  double acceleration_command() const { return acceleration_; }
  double rate_command() const { return rate_; }
  double angle_command() const { return angle_; }
  const BalanceGains& gains() const { return gains_; }
  /// Ts, s.
  double sample_time() const { return sample_time_; }

 private:
  BalanceGains gains_;
  double sample_time_;
  double acceleration_ = 0.0, rate_ = 0.0, angle_ = 0.0;
};

}  // namespace twowheel
