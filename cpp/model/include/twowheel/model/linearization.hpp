#pragma once
/// \file linearization.hpp
/// The continuous-time linearization (A, B) of the actuated plant about an equilibrium on the
/// level floor, for a state-feedback design (twowheel.lqr_design, LqrController).
///
/// State x = (q, q̇) (10,): q = (θw, θ0, θ1, θ2, θ3) rad, q̇ rad/s (docs/conventions.md).
/// Input u (4,) N·m: the joint torques of the four motors (wheel, arm 1, arm 2, arm 3), entering
/// the generalized forces as τ = S u = (u0, 0, u1, u2, u3): the body joint θ0 is passive.
///
/// The plant linearized is RobotModel's: the rigid bodies plus the reflected rotor inertias of
/// RobotParams::rotor_inertias (the simulator's plant has them in M too), with the motor torque
/// as the input (the ideal current driver: u = Kt·I, so a design in torques maps to currents
/// by the torque constants). The actuators' friction is not in RobotModel; `joint_damping` adds
/// its viscous part, a torque −D_j q̇_j at each motor's joint. The Coulomb part (tanh-smoothed
/// in the simulator, a slope of coulomb/velocity_band ≈ 96 N·m·s/rad at rest that exists only
/// inside the 0.01 rad/s smoothing band) is left out: it is not a linear effect, and a
/// controller meets it as a bounded disturbance (LqrController compensates it feed-forward).

#include "twowheel/model/robot_model.hpp"

namespace twowheel {

/// (A, B) of ẋ = A δx + B δu about (q, q̇, u_eq), and the point.
struct LinearizedPlant {
  Vector5 q = Vector5::Zero();   ///< (5,) rad, the equilibrium configuration
  Vector5 dq = Vector5::Zero();  ///< (5,) rad/s, zero but for a constant wheel rate
  /// (4,) N·m, the motor torques that hold it: (G + H + D q̇) at the actuated joints.
  Eigen::Matrix<double, 4, 1> equilibrium_input = Eigen::Matrix<double, 4, 1>::Zero();
  /// (10,10): [[0, I], [−M⁻¹ ∂G/∂q, −M⁻¹ (∂H/∂q̇ + S D Sᵀ)]], 1/s² and 1/s.
  Eigen::Matrix<double, 10, 10> a = Eigen::Matrix<double, 10, 10>::Zero();
  /// (10,4): [[0], [M⁻¹ S]], rad/(s²·N·m).
  Eigen::Matrix<double, 10, 4> b = Eigen::Matrix<double, 10, 4>::Zero();
};

/// The linearization of `model`'s level-floor dynamics with motor torques u (4,) N·m about the
/// equilibrium (q, dq). Derived analytically: with q̈ = M⁻¹ (S u − H − G − S D Sᵀ q̇),
///   ∂q̈/∂q = −M⁻¹ ∂G/∂q, since ∂(M⁻¹)/∂q multiplies S u_eq − H − G − D q̇ = M q̈ = 0 and H
///   vanishes for every q when only the wheel turns (M_ww does not depend on q on the level
///   floor); ∂G/∂q = Tᵀ diag(0, −g μ_j l_j cos α_j) T with T the map from q to the absolute
///   angles (φ, α0..α3) and μ_j l_j the moment of the masses at or beyond link j;
///   ∂q̈/∂q̇ = −M⁻¹ (∂H/∂q̇ + S D Sᵀ), ∂H/∂q̇ exact by polarization (H is quadratic in q̇:
///   (H(q̇ + e_i) − H(q̇ − e_i)) / 2 is its derivative along e_i, with no truncation error);
///   ∂q̈/∂u = M⁻¹ S.
/// \param q (5,) rad, finite
/// \param dq (5,) rad/s, finite; only its wheel entry may be nonzero (rolling at a constant
///        rate is an equilibrium; any other rate is not)
/// \param joint_damping (4,) N·m·s/rad, >= 0: viscous friction D at the wheel's and the arm
///        motors' joints (zero: the rigid bodies alone)
/// Throws std::invalid_argument when (q, dq) is not an equilibrium: a nonzero rate other than
/// the wheel's (naming dq), or a passive body row whose torque |G_θ0(q)| exceeds
/// kEquilibriumTolerance·g·Σ μ_j l_j (naming q and the residual in N·m; upright_equilibrium
/// gives the θ0 that balances a posture). About a point that is not an equilibrium the
/// linearization has a drift term f(x0, u0) ≠ 0 that (A, B) alone would hide, so a design on
/// it would regulate to a state the robot cannot stay in; no trajectory linearization is offered.
LinearizedPlant linearize(const RobotModel& model, const Vector5& q, const Vector5& dq,
                          const Eigen::Matrix<double, 4, 1>& joint_damping);
/// The rigid bodies alone (no damping).
LinearizedPlant linearize(const RobotModel& model, const Vector5& q,
                          const Vector5& dq = Vector5::Zero());

/// The relative tolerance of linearize's equilibrium check (of g·Σ μ_j l_j, N·m).
inline constexpr double kEquilibriumTolerance = 1e-9;

/// q with θ0 set so that the carried masses' COG is straight above the axle (G_θ0 = 0), the
/// other joints as given: the upright equilibrium of that arm posture, θ0 = −atan2(x, z) of
/// the COG at θ0 = 0. (5,) rad. std::invalid_argument for a non-finite q.
Vector5 upright_equilibrium(const RobotModel& model, const Vector5& q);

}  // namespace twowheel
