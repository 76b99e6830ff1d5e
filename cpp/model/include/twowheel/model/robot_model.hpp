#pragma once
/// \file robot_model.hpp
/// Closed-form Lagrangian dynamics τ = M(q) q̈ + H(q, q̇) + G(q) of the planar two-wheel mobile
/// manipulator (paper eq. (1)–(4)), rolling without slip on a flat floor or, through a
/// CentrePathPoint, on any floor profile (docs/terrain.md).
///
/// One function per quantity, of a LinkKinematics (RobotModel::kinematics): the kinematics
/// carry the floor, so the same mass_matrix serves the level floor and a profile, as
/// Pinocchio's algorithms take (model, data). The level floor also has shorthands taking q.
///
/// Conventions (see docs/conventions.md):
/// - planar X–Z model, X forward along the floor, Z up; every angle positive clockwise as the
///   paper draws it, so a positive angle tilts a link from +Z towards +X;
/// - q = (θw, θ0, θ1, θ2, θ3): θw the wheel angle relative to the body (the motor's encoder),
///   θ0 the passive body angle from the vertical, θ1..θ3 the arm joints each relative to the
///   previous link; the wheel's absolute angle is θw + θ0 and the axle travels
///   x = R (θw + θ0), starting from x = 0 at q = 0;
/// - generalized forces τ = (τw, 0, τ1, τ2, τ3): the body joint is passive.
///
/// Every method is const, allocates nothing and is safe to call from many threads at once.
/// Inputs must be finite (std::invalid_argument naming the argument otherwise); finite inputs
/// so large that a result overflows (say |q̇| ~ 1e160 rad/s) throw SimulationError, so no
/// method ever returns NaN or infinity.

#include "twowheel/core/types.hpp"
#include "twowheel/model/centre_path_point.hpp"
#include "twowheel/model/robot_params.hpp"

namespace twowheel {

/// The floor's reaction on the wheel at one state (what the floor must supply for the motion).
struct FloorReaction {
  Vector2 force = Vector2::Zero();  ///< (x, z) in the world, N
  double normal = 0.0;              ///< component along the path's normal (away from the floor), N
  double tangential = 0.0;          ///< component along the path's tangent (direction of travel), N
  double axle_torque = 0.0;         ///< its torque on the wheel about the axle, N·m, positive as φ
};

/// What the dynamics need from q, computed once (RobotModel::kinematics): the sines and cosines
/// of the absolute link angles α_j = θ0 + … + θj (j = 0 the body, 1..3 the arm links) and the
/// centre path at φ = θw + θ0. The trigonometry is most of the cost of M, H, G or a COG, so
/// code that wants several of them at one q (a controller step, a logged sample) builds one
/// LinkKinematics and passes it to the overloads that take it.
struct LinkKinematics {
  Vector5 q = Vector5::Zero();                 ///< (5,) rad, finite
  double sin_alpha[4] = {0.0, 0.0, 0.0, 0.0};  ///< sin α_j
  double cos_alpha[4] = {1.0, 1.0, 1.0, 1.0};  ///< cos α_j
  CentrePathPoint path;  ///< the centre path at φ (CentrePathPoint::flat on a level floor)
  /// Whether the sines and cosines came by angle addition from a nearby configuration's
  /// (RobotModel::kinematics with `nearby`) rather than from sin and cos. Code that keeps an
  /// anchor for later nearby configurations keeps one with false: one series step from sin and
  /// cos, never a chain of them.
  bool by_angle_addition = false;
};

/// M, H and G evaluated together at one state (one set of sines and cosines).
struct DynamicsTerms {
  Matrix5 mass_matrix;           ///< M(q), (5,5), kg·m²
  Vector5 coriolis_centrifugal;  ///< H(q, q̇), (5,), N·m
  Vector5 gravity;               ///< G(q), (5,), N·m
};

class RobotModel {
 public:
  /// Validates `params` (std::invalid_argument naming the field) and keeps a copy.
  explicit RobotModel(const RobotParams& params = RobotParams{});

  const RobotParams& params() const { return params_; }

  // Kinematics: the sines and cosines of the link angles and the centre path, from which every
  // quantity below is computed. Build one LinkKinematics per configuration and pass it to as
  // many of them as needed (the trigonometry is most of the cost of M, H, G or a COG).

  /// The kinematics at q (5,) rad on the level floor, or with the wheel centre on `path` (the
  /// centre path at φ = q[0] + q[1], from terrain's CentrePath::at). std::invalid_argument for a
  /// non-finite q.
  LinkKinematics kinematics(const Vector5& q) const;
  LinkKinematics kinematics(const Vector5& q, const CentrePathPoint& path) const;
  /// The same from the kinematics at a nearby configuration (an integrator's stage near the
  /// step's start): sin(α + δ) and cos(α + δ) by the angle-addition formulas, with the sine and
  /// cosine of δ from their Taylor series, about half the cost of sin and cos and as accurate:
  /// both err by the rounding of the summed angles (RobotModel.NearbyKinematicsEqualTheDirectOnes).
  /// Where some |δ| exceeds kNearbyAngle it is the overload without `nearby`.
  LinkKinematics kinematics(const Vector5& q, const CentrePathPoint& path,
                            const LinkKinematics& nearby) const;
  /// The same on the level floor.
  LinkKinematics kinematics(const Vector5& q, const LinkKinematics& nearby) const;
  /// |δ| (rad) up to which kinematics(q, path, nearby) uses the series: their truncation error
  /// there, δ⁷/7! for the sine, is below 2e-18. An RK4 stage of 1 ms stays within it for
  /// link rates up to 10 rad/s.
  static constexpr double kNearbyAngle = 0.01;

  // The dynamics, one function per quantity, each of the kinematics k at q (on the level floor
  // or on a floor profile, whichever k was built for). Velocities, accelerations and forces
  // must be finite (std::invalid_argument naming the argument); a result that overflows throws
  // SimulationError. On a profile the path enters, in absolute coordinates, only as
  // Ma(φ,φ) = m|c'|² + I_w, Ma(φ,α_j) = μ_j L_j (c'_x cos α_j − c'_z sin α_j),
  // h_φ += m (c'·c'') φ̇², h_αj += μ_j L_j (c''_x cos α_j − c''_z sin α_j) φ̇², g_φ = g m c'_z
  // (docs/terrain.md derives them).

  /// M(q): (5,5) symmetric positive definite inertia matrix, kg·m² (kg·m for rows mixing).
  Matrix5 mass_matrix(const LinkKinematics& k) const;
  /// H(q, q̇): (5,) Coriolis and centrifugal generalized forces, N·m. \param dq (5,) rad/s
  Vector5 coriolis_centrifugal(const LinkKinematics& k, const Vector5& dq) const;
  /// G(q): (5,) gravity generalized forces, N·m (the derivative of the potential energy).
  Vector5 gravity(const LinkKinematics& k) const;
  /// M, H and G at once. \param dq (5,) rad/s
  DynamicsTerms dynamics_terms(const LinkKinematics& k, const Vector5& dq) const;
  /// q̈ = M⁻¹ (τ + Jᵀ F − H − G): (5,) rad/s².
  /// \param dq (5,) rad/s
  /// \param tau (5,) generalized forces, N·m; tau[1] is an external torque on the passive body
  ///        joint, zero on the real robot
  /// \param wheel_force horizontal external force on the wheel centre, N, positive along +X,
  ///        mapped through wheel_jacobian(k)
  Vector5 forward_dynamics(const LinkKinematics& k, const Vector5& dq, const Vector5& tau,
                           double wheel_force = 0.0) const;
  /// τ = M q̈ + H + G: (5,) N·m, the generalized forces that produce q̈ with no external force.
  /// \param dq (5,) rad/s  \param ddq (5,) rad/s²
  Vector5 inverse_dynamics(const LinkKinematics& k, const Vector5& dq, const Vector5& ddq) const;
  /// Interactive torque on one joint for a reaction torque observer, N·m: what the joint's row
  /// of the dynamics adds to the nominal motor model Mn·q̈_j,
  ///   τ_int = [M(q) q̈ + H(q, q̇) + G(q)]_j − Mn·q̈_j,
  /// i.e. coupling, Coriolis/centrifugal and gravity torques plus (M_jj − Mn)·q̈_j.
  /// \param dq (5,) rad/s \param ddq (5,) rad/s² (estimated accelerations)
  /// \param joint index into q (0..4) \param nominal_inertia Mn, kg·m²
  /// The wheel's row (joint 0) is computed alone, from the φ row of the model in absolute
  /// coordinates; it throws SimulationError only when that row overflows.
  double interactive_torque(const LinkKinematics& k, const Vector5& dq, const Vector5& ddq,
                            int joint, double nominal_inertia) const;
  /// The floor's reaction on the wheel for the motion (q, q̇, q̈) with `wheel_force` (N, +X)
  /// from the environment on the axle: the rate of the total momentum plus the weight, minus
  /// the environment's force; its normal and tangential parts and its torque about the axle
  /// (single contact at the point R below the centre, along the path's normal).
  /// \param dq (5,) rad/s \param ddq (5,) rad/s²
  FloorReaction floor_reaction(const LinkKinematics& k, const Vector5& dq, const Vector5& ddq,
                               double wheel_force) const;
  /// ∂x_axle/∂q: (5,) m, c'_x (1, 1, 0, 0, 0) (R (1, 1, 0, 0, 0) on the level floor). A
  /// horizontal force F on the wheel contributes the generalized force F·wheel_jacobian(k).
  Vector5 wheel_jacobian(const LinkKinematics& k) const;
  /// ½ q̇ᵀ M(q) q̇, J. \param dq (5,) rad/s
  double kinetic_energy(const LinkKinematics& k, const Vector5& dq) const;
  /// g Σ m_i z_i with heights measured from the floor's datum z = 0 (the axle at
  /// k.path.position), J.
  double potential_energy(const LinkKinematics& k) const;
  /// Centre of gravity relative to the wheel axle, (2,) = (x, z), m: paper eq. (5)–(6)
  /// corrected, Σ m_i p_i / Σ m_i over the body and the three arm masses (the masses the wheel
  /// carries, as the paper divides). With include_wheel, the wheel's mass (at the axle) joins
  /// the average.
  Vector2 cog(const LinkKinematics& k, bool include_wheel = false) const;
  /// ∂cog/∂q of cog(k) (include_wheel = false): (2,5) m/rad. Column kWheel is zero.
  Eigen::Matrix<double, 2, kNumCoordinates> cog_jacobian(const LinkKinematics& k) const;
  /// J̇(q, q̇)·q̇ of the COG, (2,) m/s²: the COG acceleration when q̈ = 0.
  Vector2 cog_acceleration_bias(const LinkKinematics& k, const Vector5& dq) const;
  /// COG of the three arm masses relative to the shoulder (the top of the body, at l0 from the
  /// axle), in world axes: (2,) = (x, z), m. The virtual second pendulum of §2B is this vector:
  /// l_d is its length and θ_d its absolute angle from the vertical.
  Vector2 arm_cog(const LinkKinematics& k) const;
  /// ∂arm_cog/∂q, (2,5) m/rad. Column kWheel is zero; column kBody equals column kArm1 (the
  /// whole arm turns with the body).
  Eigen::Matrix<double, 2, kNumCoordinates> arm_cog_jacobian(const LinkKinematics& k) const;
  /// J̇q̇ of arm_cog, (2,) m/s².
  Vector2 arm_cog_acceleration_bias(const LinkKinematics& k, const Vector5& dq) const;
  /// World positions of the wheel centre and the four point masses (body, link 1..3 tips):
  /// (5,2) rows of (x, z), m.
  MassPositions mass_positions(const LinkKinematics& k) const;

  /// The generalized-momentum map of an impact that turns the centre path's tangent from
  /// `tangent_before` to `tangent_after` (m/rad) at q (5,) rad: the post-impact velocity solves
  /// M(q, after) q̇⁺ = N q̇⁻, with N = Tᵀ Na T and Na built like Ma from both tangents
  /// (Na(φ,φ) = m c'⁺·c'⁻ + I_w, the φ row with c'⁺, the φ column with c'⁻). (5,5) kg·m².
  /// With equal tangents N = M. `tangent_before` must be nonzero (std::invalid_argument);
  /// a zero `tangent_after` stops the centre (a wheel wedged in a corner).
  Matrix5 impact_momentum_map(const Vector5& q, const Vector2& tangent_before,
                              const Vector2& tangent_after) const;

  /// Total mass, kg.
  double total_mass() const { return total_mass_; }

  // Level-floor shorthands: each X(q, ...) is X(kinematics(q), ...), q (5,) rad. The forces
  // and accelerations are checked before q, so that with several bad arguments the message
  // names the same one as it always has.
  Matrix5 mass_matrix(const Vector5& q) const { return mass_matrix(kinematics(q)); }
  Vector5 coriolis_centrifugal(const Vector5& q, const Vector5& dq) const {
    return coriolis_centrifugal(kinematics(q), dq);
  }
  Vector5 gravity(const Vector5& q) const { return gravity(kinematics(q)); }
  DynamicsTerms dynamics_terms(const Vector5& q, const Vector5& dq) const {
    return dynamics_terms(kinematics(q), dq);
  }
  Vector5 forward_dynamics(const Vector5& q, const Vector5& dq, const Vector5& tau,
                           double wheel_force = 0.0) const;
  Vector5 inverse_dynamics(const Vector5& q, const Vector5& dq, const Vector5& ddq) const;
  double interactive_torque(const Vector5& q, const Vector5& dq, const Vector5& ddq, int joint,
                            double nominal_inertia) const;
  /// R·(1, 1, 0, 0, 0), m: the level floor's wheel_jacobian, the same at every q.
  Vector5 wheel_jacobian() const;
  double kinetic_energy(const Vector5& q, const Vector5& dq) const {
    return kinetic_energy(kinematics(q), dq);
  }
  double potential_energy(const Vector5& q) const { return potential_energy(kinematics(q)); }
  Vector2 cog(const Vector5& q, bool include_wheel = false) const {
    return cog(kinematics(q), include_wheel);
  }
  Eigen::Matrix<double, 2, kNumCoordinates> cog_jacobian(const Vector5& q) const {
    return cog_jacobian(kinematics(q));
  }
  Vector2 cog_acceleration_bias(const Vector5& q, const Vector5& dq) const {
    return cog_acceleration_bias(kinematics(q), dq);
  }
  Vector2 arm_cog(const Vector5& q) const { return arm_cog(kinematics(q)); }
  Eigen::Matrix<double, 2, kNumCoordinates> arm_cog_jacobian(const Vector5& q) const {
    return arm_cog_jacobian(kinematics(q));
  }
  Vector2 arm_cog_acceleration_bias(const Vector5& q, const Vector5& dq) const {
    return arm_cog_acceleration_bias(kinematics(q), dq);
  }
  MassPositions mass_positions(const Vector5& q) const { return mass_positions(kinematics(q)); }

 private:
  CentrePathPoint flat_path(const Vector5& q) const;
  // The terms without the checks of their arguments and results.
  Matrix5 assemble_mass_matrix(const LinkKinematics& k) const;
  Vector5 assemble_coriolis_centrifugal(const LinkKinematics& k, const Vector5& dq) const;
  Vector5 assemble_gravity(const LinkKinematics& k) const;
  double wheel_row_inverse_dynamics(const LinkKinematics& k, const Vector5& dq,
                                    const Vector5& ddq) const;

  RobotParams params_;
  // Point masses above the axle, index 0 = body, 1..3 = arm link tips.
  double mass_[4];
  double length_[4];         // l0, l1, l2, l3, m
  double inertia_[4];        // I0, I1, I2, I3, kg·m²
  double outboard_mass_[4];  // μ_j = Σ_{k ≥ j} m_k, kg: mass carried at or beyond link j
  double total_mass_;
  double carried_mass_;         // m0 + m1 + m2 + m3
  double arm_mass_;             // m1 + m2 + m3
  double link_moment_[4];       // μ_j L_j, kg·m
  double link_coupling_[4][4];  // μ_max(a,b) L_a L_b, kg·m²
};

}  // namespace twowheel
