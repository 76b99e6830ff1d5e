// The virtual double pendulum (corrected (8)–(12)) against the full model, the COG kinematics
// against finite differences, and the weighted pseudo-inverse.

#include "twowheel/model/virtual_pendulum.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "test_support.hpp"
#include "twowheel/control/arm_cog_controller.hpp"

namespace twowheel {
namespace {

using testing::kPi;
using testing::RandomStates;

Eigen::Vector3d reduced_coordinates(const RobotModel& model, const Vector5& q) {
  const VirtualPendulumState s = virtual_pendulum(model, q);
  return Eigen::Vector3d(model.params().wheel_radius * (q[kWheel] + q[kBody]), q[kBody], s.angle);
}

TEST(VirtualPendulum, GravityOfTheReducedModelEqualsTheFullModelsOnTheBody) {
  // The body row of the full model carries the gravity torque of everything above the axle:
  // the first pendulum's and the second's (rows 2 and 3 of g_d).
  const RobotModel model;
  RandomStates rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    const VirtualPendulumState s = virtual_pendulum(model, q);
    const ReducedPendulumModel reduced =
        reduced_pendulum_model(model.params(), reduced_coordinates(model, q),
                               Eigen::Vector3d::Zero(), s.length, s.arm_mass);
    ASSERT_NEAR(model.gravity(q)[kBody], reduced.gravity[1] + reduced.gravity[2], 1e-12);
  }
}

TEST(VirtualPendulum, KineticEnergyAgreesWhenTheArmTranslatesRigidly) {
  // With the arm's absolute link angles fixed (θ̇1 = −θ̇0, θ̇2 = θ̇3 = 0) every arm mass moves
  // with the shoulder: the arm is exactly the reduced model's point mass M1, l_d constant.
  const RobotModel model;
  RandomStates rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    Vector5 dq = rng.uniform(3.0);
    dq[kArm1] = -dq[kBody];
    dq[kArm2] = dq[kArm3] = 0.0;
    const VirtualPendulumState s = virtual_pendulum(model, q);
    const double r = model.params().wheel_radius;
    const Eigen::Vector3d dqd(r * (dq[kWheel] + dq[kBody]), dq[kBody], 0.0);
    const ReducedPendulumModel reduced = reduced_pendulum_model(
        model.params(), reduced_coordinates(model, q), dqd, s.length, s.arm_mass);
    const double reduced_energy = 0.5 * dqd.dot(reduced.mass_matrix * dqd);
    ASSERT_NEAR(model.kinetic_energy(q, dq), reduced_energy, 1e-12 * (1.0 + reduced_energy));
  }
}

TEST(VirtualPendulum, ReducedModelIsTheLagrangianOfItsOwnEnergies) {
  // h_d from the Christoffel symbols of M_d, g_d from the potential
  // U = g((m0 + M1) l0 cos θ0 + M1 l_d cos θ_d): the corrected (11)–(12).
  const RobotParams p;
  const double ld = 0.23, m1 = p.link_masses[0] + p.link_masses[1] + p.link_masses[2];
  const double h = 1e-6;
  RandomStates rng(23);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 a = rng.uniform(kPi), b = rng.uniform(3.0);
    const Eigen::Vector3d qd(a[0], a[1], a[2]), dqd(b[0], b[1], b[2]);
    const auto model_at = [&](const Eigen::Vector3d& x) {
      return reduced_pendulum_model(p, x, dqd, ld, m1);
    };
    Eigen::Matrix3d dm[3];
    Eigen::Vector3d gradient;
    const auto potential = [&](const Eigen::Vector3d& x) {
      return p.gravity *
             ((p.body_mass + m1) * p.body_length * std::cos(x[1]) + m1 * ld * std::cos(x[2]));
    };
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d step = h * Eigen::Vector3d::Unit(k);
      dm[k] = (model_at(qd + step).mass_matrix - model_at(qd - step).mass_matrix) / (2 * h);
      gradient[k] = (potential(qd + step) - potential(qd - step)) / (2 * h);
    }
    Eigen::Vector3d christoffel = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          christoffel[i] += (dm[k](i, j) - 0.5 * dm[i](j, k)) * dqd[j] * dqd[k];
    const ReducedPendulumModel r = model_at(qd);
    ASSERT_LE((r.coriolis_centrifugal - christoffel).norm(), 1e-6 * (1 + christoffel.norm()));
    ASSERT_LE((r.gravity - gradient).norm(), 1e-6 * (1 + gradient.norm()));
  }
}

TEST(CogKinematics, JacobiansAndBiasMatchFiniteDifferences) {
  const RobotModel model;
  RandomStates rng(24);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(3.0);
    Eigen::Matrix<double, 2, 5> cog_fd, arm_fd;
    for (int i = 0; i < 5; ++i) {
      const Vector5 step = h * Vector5::Unit(i);
      cog_fd.col(i) = (model.cog(q + step) - model.cog(q - step)) / (2 * h);
      arm_fd.col(i) = (model.arm_cog(q + step) - model.arm_cog(q - step)) / (2 * h);
    }
    ASSERT_LE((model.cog_jacobian(q) - cog_fd).norm(), 1e-8);
    ASSERT_LE((model.arm_cog_jacobian(q) - arm_fd).norm(), 1e-8);
    // J̇q̇ = d/dt (J q̇) along q̇ with q̈ = 0.
    const Vector2 cog_bias =
        (model.cog_jacobian(q + h * dq) * dq - model.cog_jacobian(q - h * dq) * dq) / (2 * h);
    const Vector2 arm_bias =
        (model.arm_cog_jacobian(q + h * dq) * dq - model.arm_cog_jacobian(q - h * dq) * dq) /
        (2 * h);
    ASSERT_LE((model.cog_acceleration_bias(q, dq) - cog_bias).norm(), 1e-6);
    ASSERT_LE((model.arm_cog_acceleration_bias(q, dq) - arm_bias).norm(), 1e-6);
    // The second pendulum is the arm COG seen from the shoulder.
    const VirtualPendulumState s = virtual_pendulum(model, q);
    const Vector2 shoulder =
        model.params().body_length * Vector2(std::sin(q[kBody]), std::cos(q[kBody]));
    ASSERT_LE((s.arm_cog - shoulder - model.arm_cog(q)).norm(), 1e-14);
    ASSERT_NEAR(s.length, model.arm_cog(q).norm(), 1e-14);
  }
}

TEST(WeightedPseudoInverse, IsARightInverseWithTheWeightedMinimumNorm) {
  RandomStates rng(25);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector5 a = rng.uniform(1.0), b = rng.uniform(1.0);
    Eigen::Matrix<double, 2, 3> j;
    j << a[0], a[1], a[2], b[0], b[1], b[2];
    const Vector3 w(0.5 + std::abs(a[3]), 0.5 + std::abs(a[4]), 0.5 + std::abs(b[3]));
    const Eigen::Matrix<double, 3, 2> pinv = weighted_pseudo_inverse(j, w);
    ASSERT_LE((j * pinv - Eigen::Matrix2d::Identity()).norm(), 1e-10);
    // Any other solution of J x = y has a larger W-norm: adding a null-space vector.
    const Vector2 y(b[4], a[3]);
    const Vector3 x = pinv * y;
    const Eigen::FullPivLU<Eigen::Matrix<double, 2, 3>> lu(j);
    const Vector3 null = lu.kernel().col(0);
    const Vector3 other = x + 0.1 * null;
    ASSERT_LT(x.dot(w.asDiagonal() * x), other.dot(w.asDiagonal() * other));
  }
  EXPECT_THROW(weighted_pseudo_inverse(Eigen::Matrix<double, 2, 3>::Ones(), Vector3(1, 0, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace twowheel
