#pragma once
/// \file virtual_pendulum.hpp
/// The virtual double inverted pendulum (paper §2B, eq. (5)–(12), corrected).

#include <Eigen/Core>

#include "twowheel/model/robot_model.hpp"

namespace twowheel {

/// The robot seen as a cart (wheel), a first pendulum (the body, carrying m0 and the shoulder at
/// l0) and a second pendulum: the COG of the three arm masses, M1 = m1 + m2 + m3, at distance
/// l_d from the shoulder and at the **absolute** angle θ_d from the vertical (the paper's (9)
/// prints a body-relative angle, but its Table 3 and (11) use the absolute one; see
/// docs/errata.md).
struct VirtualPendulumState {
  double arm_mass;        ///< M1, kg
  double length;          ///< l_d, m: shoulder to arm COG
  double angle;           ///< θ_d, rad: absolute, clockwise from the vertical
  double relative_angle;  ///< θ_d − θ0, rad: the paper's (9)
  Vector2 arm_cog;        ///< arm COG relative to the axle, (x, z), m
};

/// Computes the second pendulum from the joint angles. \param q (5,) rad
VirtualPendulumState virtual_pendulum(const RobotModel& model, const Vector5& q);
/// The same from the model's kinematics at q (RobotModel::kinematics).
VirtualPendulumState virtual_pendulum(const RobotModel& model, const LinkKinematics& kinematics);

/// Reduced model (10) in q_d = (x, θ0, θ_d): M_d q̈_d + h_d + g_d = (F, 0, 0), corrected:
/// m_d11 = m_w + m0 + M1 + I_w/R² (the undefined "M2" of Table 3 is the translating mass),
/// m_d23 = M1 l0 l_d cos(θ0 − θ_d);
/// h_d = (−(m0+M1) l0 sin θ0 θ̇0² − M1 l_d sin θ_d θ̇_d², M1 l0 l_d sin(θ0 − θ_d) θ̇_d²,
///        −M1 l0 l_d sin(θ0 − θ_d) θ̇0²);
/// g_d = (0, −(m0+M1) g l0 sin θ0, −M1 g l_d sin θ_d).
/// l_d is held constant (the model's assumption).
struct ReducedPendulumModel {
  Eigen::Matrix3d mass_matrix;
  Eigen::Vector3d coriolis_centrifugal;
  Eigen::Vector3d gravity;
};

/// \param qd (3,) = (x m, θ0 rad, θ_d rad)  \param dqd (3,) m/s, rad/s
/// \param length l_d, m  \param arm_mass M1, kg
ReducedPendulumModel reduced_pendulum_model(const RobotParams& params, const Eigen::Vector3d& qd,
                                            const Eigen::Vector3d& dqd, double length,
                                            double arm_mass);

}  // namespace twowheel
