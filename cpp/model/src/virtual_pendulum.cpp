#include "twowheel/model/virtual_pendulum.hpp"

#include <cmath>

namespace twowheel {

VirtualPendulumState virtual_pendulum(const RobotModel& model, const Vector5& q) {
  return virtual_pendulum(model, model.kinematics(q));
}

VirtualPendulumState virtual_pendulum(const RobotModel& model, const LinkKinematics& kinematics) {
  const RobotParams& p = model.params();
  const MassPositions positions = model.mass_positions(kinematics);
  const double arm_mass = p.link_masses[0] + p.link_masses[1] + p.link_masses[2];
  Vector2 arm_cog = Vector2::Zero();
  for (int k = 0; k < 3; ++k) {
    arm_cog += p.link_masses[k] * (positions.row(2 + k) - positions.row(0)).transpose();
  }
  arm_cog /= arm_mass;
  const Vector2 shoulder(p.body_length * kinematics.sin_alpha[0],
                         p.body_length * kinematics.cos_alpha[0]);
  const Vector2 offset = arm_cog - shoulder;
  VirtualPendulumState s;
  s.arm_mass = arm_mass;
  s.length = offset.norm();
  s.angle = std::atan2(offset.x(), offset.y());
  s.relative_angle = s.angle - kinematics.q[kBody];
  s.arm_cog = arm_cog;
  return s;
}

ReducedPendulumModel reduced_pendulum_model(const RobotParams& p, const Eigen::Vector3d& qd,
                                            const Eigen::Vector3d& dqd, double ld, double m1) {
  const double m0 = p.body_mass, l0 = p.body_length, g = p.gravity;
  const double s0 = std::sin(qd[1]), c0 = std::cos(qd[1]);
  const double sd = std::sin(qd[2]), cd = std::cos(qd[2]);
  const double s0d = std::sin(qd[1] - qd[2]), c0d = std::cos(qd[1] - qd[2]);
  const double translating =
      p.wheel_mass + m0 + m1 + p.wheel_inertia / (p.wheel_radius * p.wheel_radius);
  ReducedPendulumModel r;
  r.mass_matrix << translating, (m0 + m1) * l0 * c0, m1 * ld * cd,   //
      (m0 + m1) * l0 * c0, (m0 + m1) * l0 * l0, m1 * l0 * ld * c0d,  //
      m1 * ld * cd, m1 * l0 * ld * c0d, m1 * ld * ld;
  r.coriolis_centrifugal << -(m0 + m1) * l0 * s0 * dqd[1] * dqd[1] - m1 * ld * sd * dqd[2] * dqd[2],
      m1 * l0 * ld * s0d * dqd[2] * dqd[2], -m1 * l0 * ld * s0d * dqd[1] * dqd[1];
  r.gravity << 0.0, -(m0 + m1) * g * l0 * s0, -m1 * g * ld * sd;
  return r;
}

}  // namespace twowheel
