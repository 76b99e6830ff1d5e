#pragma once
/// \file wheel_controller.hpp
/// Wheel position control with compliance, paper eq. (20)–(27), Fig. 5.

#include <Eigen/Core>

namespace twowheel {

/// PD gains of the wheel's linear position loop (22): Table 7, Kp = ωp² = 900 s⁻²,
/// Kv = 2 ζp ωp = 60 s⁻¹ (ωp = 30 rad/s, ζp = 1).
struct WheelGains {
  double kp = 900.0;  ///< Kp, s⁻²
  double kv = 60.0;   ///< Kv, s⁻¹
  /// Add the commanded acceleration ẍ_cmd (the θ̈w_cmd of (19), times R) to (22)/(25). The
  /// printed (22) has no such term; without it the wheel follows the balance command through
  /// the PD's 30 rad/s lag, which leaves the balance loop lightly damped (docs/controller.md).
  bool acceleration_feedforward = true;
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &WheelGains::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("kp", &WheelGains::kp);
    visit("kv", &WheelGains::kv);
    visit("acceleration_feedforward", &WheelGains::acceleration_feedforward);
  }
};

/// The compliance filter (24), M ẍ_e + D ẋ_e + K x_e = A F_env, which turns the estimated
/// environment force F_env (N) into a position offset x_e (m). Per (27):
/// ω_env² = K/M, 2 ζ_env ω_env = D/M, C_env = A/K (m/N, the static compliance).
struct ComplianceParams {
  bool enabled = true;
  double mass = 1.0;         ///< M_env (the scale is free; 1 normalizes it)
  double damping = 20.0;     ///< D_env
  double stiffness = 100.0;  ///< K_env
  double force_gain = 0.01;  ///< A_env

  /// From (ω_env rad/s, ζ_env, C_env m/N) with M_env = 1.
  static ComplianceParams from_response(double natural_frequency, double damping_ratio,
                                        double compliance);
  /// Table 5 (simulation): ω_env = 10, ζ_env = 1, C_env = 1e-4 m/N.
  static ComplianceParams paper_simulation() { return from_response(10.0, 1.0, 1e-4); }
  /// Table 7 (experiment): ω_env = 5, ζ_env = 1, C_env = 5e-5 m/N.
  static ComplianceParams paper_experiment() { return from_response(5.0, 1.0, 5e-5); }
  /// The experiment's "conventional PD": the filter switched off.
  static ComplianceParams off();

  double natural_frequency() const;
  double damping_ratio() const;
  double compliance() const;
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &ComplianceParams::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("enabled", &ComplianceParams::enabled);
    visit("mass", &ComplianceParams::mass);
    visit("damping", &ComplianceParams::damping);
    visit("stiffness", &ComplianceParams::stiffness);
    visit("force_gain", &ComplianceParams::force_gain);
  }
};

/// One sample of (25):
///   ẍ_ref = [ẍ_cmd] + Kp (x_cmd − x − x_e) + Kv (ẋ_cmd − ẋ − ẋ_e) − ẍ_e,
/// with (x_e, ẋ_e, ẍ_e) from the compliance filter driven by F_env (held over the sample; the
/// filter is discretized exactly, zero-order hold). Switched off, x_e = 0: the plain PD (22).
class CompliantWheelController {
 public:
  CompliantWheelController(const WheelGains& gains, const ComplianceParams& compliance,
                           double sample_time);

  /// Every argument must be finite (std::invalid_argument naming it otherwise).
  /// \param position_command x_cmd, m \param velocity_command ẋ_cmd, m/s
  /// \param acceleration_command ẍ_cmd, m/s² (used with acceleration_feedforward)
  /// \param position x, m \param velocity ẋ, m/s \param environment_force F_env, N (the force
  /// the wheel exerts on the environment, τ̂_reac / R) \return ẍ_ref, m/s²
  double update(double position_command, double velocity_command, double acceleration_command,
                double position, double velocity, double environment_force);

  void reset();

  /// x_e, ẋ_e, ẍ_e of the compliance filter at this sample (m, m/s, m/s²).
  double compliance_position() const { return now_[0]; }
  double compliance_velocity() const { return now_[1]; }
  double compliance_acceleration() const { return acceleration_; }
  const WheelGains& gains() const { return gains_; }
  const ComplianceParams& compliance() const { return compliance_; }
  /// Ts, s.
  double sample_time() const { return sample_time_; }

 private:
  WheelGains gains_;
  ComplianceParams compliance_;
  double sample_time_;
  Eigen::Matrix2d transition_;                       // exp(A Ts)
  Eigen::Vector2d input_gain_;                       // ∫₀^Ts exp(A s) ds · B
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();  // filter state at the next sample
  Eigen::Vector2d now_ = Eigen::Vector2d::Zero();    // (x_e, ẋ_e) at this sample
  double acceleration_ = 0.0;
};

}  // namespace twowheel
