#pragma once
/// \file arm_cog_controller.hpp
/// Posture control of the arm through the COG, paper eq. (28)–(36), Fig. 6–7.

#include <Eigen/Core>

#include "twowheel/model/robot_model.hpp"
#include "twowheel/observers/pseudo_differentiator.hpp"
#include "twowheel/observers/workspace_observer.hpp"

namespace twowheel {

using Vector3 = Eigen::Matrix<double, 3, 1>;

struct ArmCogGains {
  double khp = 900.0;              ///< K_hp, s⁻² (Table 7)
  double khv = 60.0;               ///< K_hv, s⁻¹ (Table 7)
  double null_damping = 10.0;      ///< k_v of (36), s⁻¹ (the paper gives no value)
  double null_stiffness = 0.0;     ///< posture stiffness towards q_cmd in the null space, s⁻²
                                   ///< (not in the paper, which has (36) only)
  bool project_null_space = true;  ///< apply (I − J⁺J) to the null-space term (errata 7)
  bool use_workspace_observer = true;
  double workspace_gain = 60.0;  ///< g_w, rad/s (Table 7)
  /// g of the pseudo-differentiator s·g/(s + g) that gives θ̈0 from the measured θ̇0 when the
  /// workspace observer is off, rad/s, 0 < g < π/Ts (the paper's "pseudo-differentiator"; 100,
  /// PaperControllerConfig's differentiator_cutoff: docs/controller.md, "Pseudo-differentiation").
  double body_acceleration_cutoff = 100.0;
  /// Checks the gains; body_acceleration_cutoff only for > 0 (its Nyquist bound needs Ts: the
  /// controller checks it).
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &ArmCogGains::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("khp", &ArmCogGains::khp);
    visit("khv", &ArmCogGains::khv);
    visit("null_damping", &ArmCogGains::null_damping);
    visit("null_stiffness", &ArmCogGains::null_stiffness);
    visit("project_null_space", &ArmCogGains::project_null_space);
    visit("use_workspace_observer", &ArmCogGains::use_workspace_observer);
    visit("workspace_gain", &ArmCogGains::workspace_gain);
    visit("body_acceleration_cutoff", &ArmCogGains::body_acceleration_cutoff);
  }
};

/// Weighted right pseudo-inverse J⁺ = W⁻¹ Jᵀ (J W⁻¹ Jᵀ)⁻¹ (the paper's (33) is misprinted).
/// \param jacobian (2,3), finite, rank 2 \param weights (3,) the diagonal of W, finite and > 0
/// \return (3,2). Throws std::invalid_argument naming the argument otherwise.
Eigen::Matrix<double, 3, 2> weighted_pseudo_inverse(const Eigen::Matrix<double, 2, 3>& jacobian,
                                                    const Vector3& weights);

/// The COG task over the three arm joints: the position of the virtual second pendulum, the
/// arm's COG relative to the shoulder in world axes (RobotModel::arm_cog). It depends on θ0
/// too, but the body joint has no actuator (errata 8): its motion enters as a measured term.
/// (Holding the COG of the whole robot instead asks the 2.4 kg arm to move the COG of the
/// 13 kg body: its Jacobian is ~6 times smaller than the body's leverage, and the arm runs away;
/// see docs/controller.md.) Each sample:
///   ẍ_ref = K_hp (x_cmd − x) + K_hv (ẋ_cmd − ẋ)                                        (35)
///   ẍ'    = ẍ_ref + ẍ_err   (workspace observer on)  or  ẍ_ref − J̇q̇ − J_θ0 θ̈0 (off; θ̈0
///           the measured θ̇0 pseudo-differentiated at body_acceleration_cutoff)
///   q̈_ref = J_a⁺ ẍ' + P (k_v (q̇_cmd − q̇) + k_p (q_cmd − q)),  P = I − J_a⁺ J_a or I  (32)–(36)
/// with J_a the COG Jacobian over (θ1, θ2, θ3) and W the arm's nominal inertias.
class ArmCogController {
 public:
  /// \param gains validated (ArmCogGains::validate), workspace_gain·sample_time within
  /// kMaxGainTimesSampleTime, body_acceleration_cutoff below π/sample_time \param weights (3,) the
  /// diagonal of W, kg·m², finite and > 0
  /// \param sample_time Ts, s, > 0 \param posture_command q_cmd of the null-space term, (3,) rad,
  /// finite. Bad values throw std::invalid_argument naming the argument.
  ArmCogController(const ArmCogGains& gains, const Vector3& weights, double sample_time,
                   const Vector3& posture_command);

  /// \param model the controller's (nominal) model \param q (5,) rad, dq (5,) rad/s measured
  /// \param cog_command (2,) m, arm COG rel. shoulder \param cog_velocity_command (2,) m/s
  /// \return q̈_ref of the arm joints, (3,) rad/s². Every vector must be finite
  /// (std::invalid_argument naming it).
  Vector3 update(const RobotModel& model, const Vector5& q, const Vector5& dq,
                 const Vector2& cog_command, const Vector2& cog_velocity_command);
  /// The same with the model's kinematics at q (RobotModel::kinematics).
  Vector3 update(const RobotModel& model, const LinkKinematics& kinematics, const Vector5& dq,
                 const Vector2& cog_command, const Vector2& cog_velocity_command);

  void reset(const RobotModel& model, const Vector5& q, const Vector5& dq);

  const Vector2& workspace_reference() const { return reference_; }
  const Vector2& cog() const { return cog_; }
  const Vector2& cog_velocity() const { return cog_velocity_; }
  /// θ̈0 of the last update, rad/s²: the measured θ̇0 pseudo-differentiated (used only with the
  /// workspace observer off; 0 after reset).
  double body_acceleration() const { return body_acceleration_filter_.output(); }
  const ArmCogGains& gains() const { return gains_; }
  const WorkspaceObserver& observer() const { return observer_; }
  /// The diagonal of W, (3,) kg·m².
  const Vector3& weights() const { return weights_; }
  /// Ts, s.
  double sample_time() const { return sample_time_; }
  /// q_cmd of the null-space term, (3,) rad.
  const Vector3& posture_command() const { return posture_command_; }

 private:
  static WorkspaceObserver checked_observer(const ArmCogGains& gains, double sample_time);
  static PseudoDifferentiator checked_differentiator(const ArmCogGains& gains, double sample_time);

  ArmCogGains gains_;
  Vector3 weights_;
  double sample_time_;
  Vector3 posture_command_;
  WorkspaceObserver observer_;
  Vector2 reference_ = Vector2::Zero();  // ẍ' applied over the last interval
  Vector2 cog_ = Vector2::Zero(), cog_velocity_ = Vector2::Zero();
  PseudoDifferentiator body_acceleration_filter_;
};

}  // namespace twowheel
