#pragma once
/// \file free_plane_dynamics.hpp
/// The robot with its axle free in the plane: the dynamics a compliant contact acts on
/// (docs/terrain.md, "The compliant contact"). The same parameters and point-mass kinematics as
/// RobotModel; only the wheel's centre is no longer tied to the wheel angle.
///
/// Generalized coordinates s = (x, z, θw, θ0, θ1, θ2, θ3) (kFreeX .. kFreeArm3):
/// - x, z: the axle's position in the world, m (the planar base joints `x`, `z` of the MJCF
///   export);
/// - θw: the wheel angle relative to the body, rad, as in RobotModel (the hinge `wheel`), not
///   the wheel's absolute angle φ = θw + θ0. Kept relative because it is what the wheel encoder
///   reads and what the motor drives: the motor torque enters the θw row alone and the passive
///   body row carries no motor reaction (docs/conventions.md), so the controller's q is s[2..6]
///   unchanged and the rigid model's coordinates are a subset of these;
/// - θ0..θ3 as in RobotModel.
/// Rolling without slip on the level floor is x = R (θw + θ0), z = R: s = Jc q + (0, R, 0..0)
/// with Jc = rolling_constraint_jacobian(R), and then Jcᵀ M_free Jc = RobotModel's M
/// (tests/cpp/free_plane_dynamics_test.cpp).
///
/// Free functions of (model, s, ṡ), allocation-free, thread-safe.

#include "twowheel/core/types.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel {

inline constexpr int kFreeCoordinates = 7;
inline constexpr int kFreeX = 0, kFreeZ = 1, kFreeWheel = 2, kFreeBody = 3;
using Vector7 = Eigen::Matrix<double, kFreeCoordinates, 1>;
using Matrix7 = Eigen::Matrix<double, kFreeCoordinates, kFreeCoordinates>;
/// ∂s/∂q of rolling on the level floor, (7,5) m/rad for the x row, else 1.
using RollingJacobian = Eigen::Matrix<double, kFreeCoordinates, kNumCoordinates>;

/// M, the velocity-product terms and gravity of the free-plane robot at one state.
struct FreePlaneTerms {
  Matrix7 mass_matrix;  ///< (7,7) symmetric positive definite, kg (x, z), kg·m² (angles)
  Vector7 bias;         ///< (7,) Coriolis and centrifugal generalized forces, N (x, z), N·m
  Vector7 gravity;      ///< (7,) ∂U/∂s, N (x, z), N·m
};

/// s (7,) from the rigid model's q (5,) rad rolling on the level floor: x = R (θw + θ0), z = R.
Vector7 free_plane_coordinates(const RobotModel& model, const Vector5& q);
/// Jc = ∂s/∂q (7,5) of rolling on the level floor: row x = R (1, 1, 0, 0, 0), row z = 0, the
/// angle rows the identity.
RollingJacobian rolling_constraint_jacobian(double wheel_radius);

/// M, bias and gravity at s (7,) with rates ds (7,) (m, m/s, rad, rad/s). In absolute
/// coordinates P = (x, z, φ, α0..α3), with m the total mass, μ_j the mass at or beyond link j:
///   Ma(x,x) = Ma(z,z) = m,  Ma(x,α_j) = μ_j L_j cos α_j,  Ma(z,α_j) = −μ_j L_j sin α_j,
///   Ma(φ,φ) = I_w,  the α–α block as in RobotModel;
///   h_x = −Σ μ_j L_j sin α_j α̇_j²,  h_z = −Σ μ_j L_j cos α_j α̇_j²,  h_α as in RobotModel;
///   g_z = m g,  g_αj = −g μ_j L_j sin α_j;
/// then M = Tᵀ Ma T (T = blockdiag(I₂, RobotModel's T)) plus the rotor inertias on the
/// θw, θ1..θ3 diagonal (docs/terrain.md derives them). std::invalid_argument for non-finite
/// arguments.
FreePlaneTerms free_plane_terms(const RobotModel& model, const Vector7& s, const Vector7& ds);

/// s̈ = M⁻¹ (Q − bias − gravity), (7,). \param generalized_force Q (7,) N (x, z), N·m (angles).
/// SimulationError if the result is not finite. The overload below at RobotModel::kinematics
/// of s's angles.
Vector7 free_plane_acceleration(const RobotModel& model, const Vector7& s, const Vector7& ds,
                                const Vector7& generalized_force);
/// The same from the kinematics `angles` of the angles q = s[2..6] (5,) rad (RobotModel::
/// kinematics(q), or kinematics(q, nearby) for an integrator's stage near its step's start):
/// M, bias and gravity depend on the angles alone (x and z are translations). M is never formed
/// as a 7×7: its x and z rows are the total mass m on the diagonal and the tail sums
/// C_x = (0, Σ_{j>=k} μ_j L_j cos α_j), C_z = (0, −Σ_{j>=k} μ_j L_j sin α_j) (k = 0..3 the
/// θ0..θ3 columns), and the θw row couples with θ0 alone (I_w + I_r0 on the diagonal, I_w
/// beside it). Eliminating x, z and θw leaves a 4×4 Schur complement of the θ0..θ3 block,
/// A − (C_x C_xᵀ + C_z C_zᵀ)/m − e₀ e₀ᵀ I_w²/(I_w + I_r0), factored by LDLᵀ; the three
/// eliminated accelerations follow by back-substitution. Equal to the 7×7 Cholesky solve of
/// free_plane_terms to round-off (tests/cpp/free_plane_dynamics_test.cpp); allocation-free.
/// \param ds (7,) m/s, rad/s  \param generalized_force Q (7,) N (x, z), N·m (angles)
Vector7 free_plane_acceleration(const RobotModel& model, const LinkKinematics& angles,
                                const Vector7& ds, const Vector7& generalized_force);

/// ½ ṡᵀ M ṡ, J.
double free_plane_kinetic_energy(const RobotModel& model, const Vector7& s, const Vector7& ds);
/// g (m z + Σ μ_j L_j cos α_j), J: heights from z = 0.
double free_plane_potential_energy(const RobotModel& model, const Vector7& s);

/// World positions of the wheel centre and the four point masses at s (7,): (5,2) rows (x, z), m.
MassPositions free_plane_mass_positions(const RobotModel& model, const Vector7& s);

}  // namespace twowheel
