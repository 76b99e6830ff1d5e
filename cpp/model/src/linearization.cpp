#include "twowheel/model/linearization.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

// T: P = T q, P = (φ, α0, α1, α2, α3) the absolute angles (φ = θw + θ0, α_j = θ0 + … + θj).
Matrix5 absolute_angle_map() {
  Matrix5 t = Matrix5::Zero();
  t(0, kWheel) = 1.0;
  t(0, kBody) = 1.0;
  for (int j = 0; j < 4; ++j) {
    for (int i = kBody; i <= kBody + j; ++i) t(1 + j, i) = 1.0;
  }
  return t;
}

// Σ_j μ_j l_j, kg·m: the scale of the gravity torques (their sum at right angles).
double gravity_moment(const RobotParams& p) {
  const double masses[4] = {p.body_mass, p.link_masses[0], p.link_masses[1], p.link_masses[2]};
  const double lengths[4] = {p.body_length, p.link_lengths[0], p.link_lengths[1],
                             p.link_lengths[2]};
  double moment = 0.0;
  for (int j = 0; j < 4; ++j) {
    double outboard = 0.0;
    for (int k = j; k < 4; ++k) outboard += masses[k];
    moment += outboard * lengths[j];
  }
  return moment;
}

}  // namespace

LinearizedPlant linearize(const RobotModel& model, const Vector5& q, const Vector5& dq,
                          const Eigen::Matrix<double, 4, 1>& joint_damping) {
  require_finite(q, "q");
  require_finite(dq, "dq");
  require_finite(joint_damping, "joint_damping");
  for (int j = 0; j < 4; ++j) {
    if (!(joint_damping[j] >= 0.0)) {
      throw std::invalid_argument("joint_damping must be >= 0 N·m·s/rad, got " +
                                  format_value(joint_damping[j]) + " at index " +
                                  std::to_string(j));
    }
  }
  for (int i = kBody; i < kNumCoordinates; ++i) {
    if (dq[i] != 0.0) {
      throw std::invalid_argument(
          "dq is not an equilibrium's: only the wheel's rate (index 0) may be nonzero, got " +
          format_value(dq[i]) + " rad/s at index " + std::to_string(i));
    }
  }
  const RobotParams& p = model.params();
  const LinkKinematics k = model.kinematics(q);
  const Vector5 gravity = model.gravity(k);
  const double tolerance = kEquilibriumTolerance * p.gravity * gravity_moment(p);
  if (!(std::abs(gravity[kBody]) <= tolerance)) {
    throw std::invalid_argument(
        "q is not an equilibrium: the passive body row's gravity torque is " +
        format_value(gravity[kBody]) + " N·m (tolerance " + format_value(tolerance) +
        " N·m); the upright equilibrium of this arm posture has theta0 = " +
        format_value(upright_equilibrium(model, q)[kBody]) + " rad (upright_equilibrium)");
  }

  // S: the motors' torques (wheel, arm 1..3) as generalized forces; the body row is passive.
  Eigen::Matrix<double, 5, 4> s = Eigen::Matrix<double, 5, 4>::Zero();
  s(kWheel, 0) = 1.0;
  for (int j = 1; j < 4; ++j) s(kBody + j, j) = 1.0;

  // ∂G/∂q = Tᵀ diag(∂g_P/∂P) T; g_α_j = −g μ_j l_j sin α_j, g_φ constant on the level floor.
  Vector5 gravity_slope = Vector5::Zero();
  {
    const double masses[4] = {p.body_mass, p.link_masses[0], p.link_masses[1], p.link_masses[2]};
    const double lengths[4] = {p.body_length, p.link_lengths[0], p.link_lengths[1],
                               p.link_lengths[2]};
    for (int j = 0; j < 4; ++j) {
      double outboard = 0.0;
      for (int i = j; i < 4; ++i) outboard += masses[i];
      gravity_slope[1 + j] = -p.gravity * outboard * lengths[j] * k.cos_alpha[j];
    }
  }
  const Matrix5 t = absolute_angle_map();
  const Matrix5 stiffness = t.transpose() * gravity_slope.asDiagonal() * t;

  // ∂H/∂q̇ by polarization: H is a quadratic form in q̇, so the central difference with a unit
  // step is its derivative exactly (up to rounding).
  Matrix5 gyroscopic = Matrix5::Zero();
  if (dq[kWheel] != 0.0) {
    for (int i = 0; i < kNumCoordinates; ++i) {
      const Vector5 e = Vector5::Unit(i);
      gyroscopic.col(i) =
          0.5 * (model.coriolis_centrifugal(k, dq + e) - model.coriolis_centrifugal(k, dq - e));
    }
  }
  const Matrix5 damping = s * joint_damping.asDiagonal() * s.transpose();

  const Eigen::PartialPivLU<Matrix5> mass(model.mass_matrix(k));
  LinearizedPlant plant;
  plant.q = q;
  plant.dq = dq;
  plant.equilibrium_input =
      s.transpose() * (gravity + model.coriolis_centrifugal(k, dq) + damping * dq);
  plant.a.topRightCorner<5, 5>().setIdentity();
  plant.a.bottomLeftCorner<5, 5>() = -mass.solve(stiffness);
  plant.a.bottomRightCorner<5, 5>() = -mass.solve(gyroscopic + damping);
  plant.b.bottomRows<5>() = mass.solve(s);
  require_finite_result(plant.a, "linearize: A");
  require_finite_result(plant.b, "linearize: B");
  return plant;
}

LinearizedPlant linearize(const RobotModel& model, const Vector5& q, const Vector5& dq) {
  return linearize(model, q, dq, Eigen::Matrix<double, 4, 1>::Zero());
}

Vector5 upright_equilibrium(const RobotModel& model, const Vector5& q) {
  require_finite(q, "q");
  Vector5 upright = q;
  upright[kBody] = 0.0;
  const Vector2 cog = model.cog(upright);
  // Every carried mass turns with θ0 about the axle, so the COG's angle from the vertical is
  // θ0 + atan2(x, z) of the COG at θ0 = 0.
  upright[kBody] = -std::atan2(cog.x(), cog.y());
  return upright;
}

}  // namespace twowheel
