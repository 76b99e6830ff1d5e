// Physics tests of the closed-form dynamics: each compares the model with an independent
// computation (geometry, finite differences, a conservation law) rather than with itself.

#include "twowheel/model/robot_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/integrators.hpp"

namespace twowheel {
namespace {

using testing::kPi;
using testing::params_with_inertias;
using testing::RandomStates;

class RobotModelTest : public ::testing::TestWithParam<bool> {
 protected:
  RobotModel model{GetParam() ? params_with_inertias() : RobotParams{}};
};

INSTANTIATE_TEST_SUITE_P(PointMassesAndInertias, RobotModelTest, ::testing::Bool(),
                         [](const auto& param_info) {
                           return param_info.param ? std::string("WithInertias")
                                                   : std::string("PaperPointMasses");
                         });

double relative_error(const Vector5& a, const Vector5& b) {
  return (a - b).norm() / (1.0 + b.norm());
}

TEST_P(RobotModelTest, MassMatrixIsSymmetricPositiveDefinite) {
  RandomStates rng(1);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    const Matrix5 m = model.mass_matrix(q);
    ASSERT_TRUE((m.array() == m.transpose().array()).all()) << "M is not exactly symmetric";
    const Eigen::SelfAdjointEigenSolver<Matrix5> eig(m);
    ASSERT_GT(eig.eigenvalues().minCoeff(), 1e-8) << "q = " << q.transpose();
  }
}

TEST_P(RobotModelTest, InverseDynamicsUndoesForwardDynamics) {
  RandomStates rng(2);
  for (int trial = 0; trial < 1000; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(5.0), tau = rng.uniform(20.0);
    const double force = 30.0 * rng.uniform(1.0)[0];
    const Vector5 ddq = model.forward_dynamics(q, dq, tau, force);
    const Vector5 expected = tau + force * model.wheel_jacobian();
    ASSERT_LE(relative_error(model.inverse_dynamics(q, dq, ddq), expected), 1e-10);
  }
}

TEST_P(RobotModelTest, GravityIsInverseDynamicsAtRest) {
  RandomStates rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    const Vector5 zero = Vector5::Zero();
    ASSERT_LE(relative_error(model.inverse_dynamics(q, zero, zero), model.gravity(q)), 1e-15);
  }
}

TEST_P(RobotModelTest, GravityIsTheGradientOfThePotentialEnergy) {
  RandomStates rng(4);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    Vector5 gradient;
    for (int i = 0; i < kNumCoordinates; ++i) {
      const Vector5 step = h * Vector5::Unit(i);
      gradient[i] = (model.potential_energy(q + step) - model.potential_energy(q - step)) / (2 * h);
    }
    ASSERT_LE(relative_error(gradient, model.gravity(q)), 1e-7);
  }
}

TEST_P(RobotModelTest, CoriolisIsQuadraticInVelocity) {
  RandomStates rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector5 q = rng.uniform(kPi), a = rng.uniform(5.0), b = rng.uniform(5.0);
    const Vector5 ha = model.coriolis_centrifugal(q, a);
    const Vector5 hb = model.coriolis_centrifugal(q, b);
    ASSERT_LE(relative_error(model.coriolis_centrifugal(q, -2.5 * a), 6.25 * ha), 1e-13);
    // Parallelogram law: holds for every quadratic form and for nothing else.
    const Vector5 sum = model.coriolis_centrifugal(q, a + b) + model.coriolis_centrifugal(q, a - b);
    ASSERT_LE(relative_error(sum, 2.0 * ha + 2.0 * hb), 1e-13);
  }
}

// Kinetic energy from geometry alone: finite-difference Jacobians of the mass positions, the
// wheel's spin about its axle, each link's spin and the rotors' spin.
double kinetic_energy_from_geometry(const RobotModel& model, const Vector5& q, const Vector5& dq) {
  const RobotParams& p = model.params();
  const double h = 1e-6;
  Eigen::Matrix<double, 10, 5> jacobian;  // d(x, z of each of the 5 points)/dq
  for (int i = 0; i < kNumCoordinates; ++i) {
    const Vector5 step = h * Vector5::Unit(i);
    const MassPositions diff =
        (model.mass_positions(q + step) - model.mass_positions(q - step)) / (2 * h);
    jacobian.col(i) = Eigen::Map<const Eigen::Matrix<double, 10, 1>>(diff.data());
  }
  const Eigen::Matrix<double, 10, 1> v = jacobian * dq;  // row-major: (x0, z0, x1, z1, …)
  const double masses[5] = {p.wheel_mass, p.body_mass, p.link_masses[0], p.link_masses[1],
                            p.link_masses[2]};
  double energy = 0.0;
  for (int k = 0; k < 5; ++k)
    energy += 0.5 * masses[k] * (v[2 * k] * v[2 * k] + v[2 * k + 1] * v[2 * k + 1]);
  const double wheel_spin = dq[kWheel] + dq[kBody];
  energy += 0.5 * p.wheel_inertia * wheel_spin * wheel_spin;
  const double link_inertia[4] = {p.body_inertia, p.link_inertias[0], p.link_inertias[1],
                                  p.link_inertias[2]};
  double link_spin = 0.0;
  for (int k = 0; k < 4; ++k) {
    link_spin += dq[kBody + k];
    energy += 0.5 * link_inertia[k] * link_spin * link_spin;
  }
  energy += 0.5 * p.rotor_inertias[0] * dq[kWheel] * dq[kWheel];
  for (int k = 0; k < 3; ++k)
    energy += 0.5 * p.rotor_inertias[1 + k] * dq[kArm1 + k] * dq[kArm1 + k];
  return energy;
}

TEST_P(RobotModelTest, MassMatrixIsTheHessianOfTheKineticEnergy) {
  RandomStates rng(6);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    const auto energy = [&](const Vector5& dq) {
      return kinetic_energy_from_geometry(model, q, dq);
    };
    Matrix5 hessian;
    const double h = 1.0;  // the energy is exactly quadratic in dq: any step is exact
    for (int i = 0; i < kNumCoordinates; ++i) {
      for (int j = 0; j < kNumCoordinates; ++j) {
        const Vector5 ei = h * Vector5::Unit(i), ej = h * Vector5::Unit(j);
        hessian(i, j) =
            (energy(ei + ej) - energy(ei - ej) - energy(-ei + ej) + energy(-ei - ej)) / (4 * h * h);
      }
    }
    const Matrix5 m = model.mass_matrix(q);
    ASSERT_LE((hessian - m).cwiseAbs().maxCoeff(), 1e-6 * m.cwiseAbs().maxCoeff())
        << "q = " << q.transpose();
  }
}

TEST_P(RobotModelTest, CoriolisMatchesChristoffelSymbolsOfTheMassMatrix) {
  RandomStates rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(5.0);
    Matrix5 dm[kNumCoordinates];  // ∂M/∂q_k by central differences
    for (int k = 0; k < kNumCoordinates; ++k) {
      const Vector5 step = h * Vector5::Unit(k);
      dm[k] = (model.mass_matrix(q + step) - model.mass_matrix(q - step)) / (2 * h);
    }
    // H_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k
    Vector5 expected = Vector5::Zero();
    for (int i = 0; i < kNumCoordinates; ++i)
      for (int j = 0; j < kNumCoordinates; ++j)
        for (int k = 0; k < kNumCoordinates; ++k)
          expected[i] += (dm[k](i, j) - 0.5 * dm[i](j, k)) * dq[j] * dq[k];
    ASSERT_LE(relative_error(model.coriolis_centrifugal(q, dq), expected), 1e-6);
  }
}

TEST_P(RobotModelTest, WheelForceDoesTheWorkOfAHorizontalForceOnTheAxle) {
  RandomStates rng(8);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(5.0);
    const double axle_speed =
        (model.mass_positions(q + h * dq)(0, 0) - model.mass_positions(q - h * dq)(0, 0)) / (2 * h);
    ASSERT_NEAR(model.wheel_jacobian().dot(dq), axle_speed, 1e-8);
  }
}

TEST_P(RobotModelTest, GravityOnThePassiveJointIsTheWeightTimesTheCogOffset) {
  // The COG of eq. (5)–(6), corrected: the gravity torque about the axle of everything the wheel
  // carries is −g Σm · G_x. The paper's printed, index-shifted numerators fail this identity.
  RandomStates rng(9);
  const RobotParams& p = model.params();
  const double carried = p.total_mass() - p.wheel_mass;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = rng.uniform(kPi);
    ASSERT_NEAR(model.gravity(q)[kBody], -p.gravity * carried * model.cog(q)[0], 1e-12);
  }
  const Vector5 upright = Vector5::Zero();
  const double height =
      (p.body_mass * p.body_length + p.link_masses[0] * (p.body_length + p.link_lengths[0]) +
       p.link_masses[1] * (p.body_length + p.link_lengths[0] + p.link_lengths[1]) +
       p.link_masses[2] *
           (p.body_length + p.link_lengths[0] + p.link_lengths[1] + p.link_lengths[2])) /
      carried;
  EXPECT_NEAR(model.cog(upright)[1], height, 1e-15);
  EXPECT_NEAR(model.cog(upright, true)[1], height * carried / p.total_mass(), 1e-15);
}

TEST_P(RobotModelTest, UprightIsUnstableAndHangingIsStable) {
  // The sign error of the paper's (12)–(13) would make the upright robot a hanging pendulum.
  Vector5 q = Vector5::Zero();
  q[kBody] = 0.01;
  EXPECT_GT(model.forward_dynamics(q, Vector5::Zero(), Vector5::Zero())[kBody], 0.0);
  q[kBody] = kPi + 0.01;
  EXPECT_LT(model.forward_dynamics(q, Vector5::Zero(), Vector5::Zero())[kBody], 0.0);
}

// On the level floor (CentrePathPoint::flat: c' = (R, 0), c'' = 0) M, H and the wheel's row of
// the inverse dynamics leave out their terms in c'_z and c''. Checked against the general
// formulas on a path point whose c'_z and c'' are 1e-200 instead of 0: their terms are then
// far below the rounding of every sum, so the two agree to the bit exactly when the shortcut
// drops nothing but those terms (a dropped term of the level floor's own would show).
TEST_P(RobotModelTest, TheLevelFloorsShortcutsLeaveOutOnlyZeros) {
  RandomStates rng(14);
  constexpr double kTiny = 1e-200;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(3.0), ddq = rng.uniform(10.0);
    const Vector5 tau = rng.uniform(5.0);
    const double force = rng.uniform(20.0)[0];
    const CentrePathPoint level = CentrePathPoint::flat(model.params().wheel_radius, q[0] + q[1]);
    CentrePathPoint general = level;
    general.tangent.y() = kTiny;
    general.curvature = Vector2(kTiny, -kTiny);
    const LinkKinematics on_level = model.kinematics(q, level);
    const LinkKinematics on_general = model.kinematics(q, general);
    ASSERT_EQ(model.mass_matrix(on_level), model.mass_matrix(on_general)) << "trial " << trial;
    ASSERT_EQ(model.coriolis_centrifugal(on_level, dq), model.coriolis_centrifugal(on_general, dq))
        << "trial " << trial;
    ASSERT_EQ(model.forward_dynamics(on_level, dq, tau, force),
              model.forward_dynamics(on_general, dq, tau, force))
        << "trial " << trial;
    ASSERT_EQ(model.interactive_torque(on_level, dq, ddq, kWheel, 0.0),
              model.interactive_torque(on_general, dq, ddq, kWheel, 0.0))
        << "trial " << trial;
  }
}

TEST(RobotModel, RotorInertiaAddsToTheActuatedDiagonalOnly) {
  RobotParams with_rotors;
  with_rotors.rotor_inertias = {0.5, 0.05, 0.04, 0.03};
  const RobotModel plain, geared(with_rotors);
  RandomStates rng(10);
  const Vector5 q = rng.uniform(kPi);
  Matrix5 expected = plain.mass_matrix(q);
  expected.diagonal() += Vector5(0.5, 0.0, 0.05, 0.04, 0.03);
  EXPECT_LE((geared.mass_matrix(q) - expected).cwiseAbs().maxCoeff(), 1e-15);
}

// Angle addition from a nearby configuration against sin and cos in extended precision of the
// exact angle sums, over offsets up to the series' limit in every link angle. Like sin and cos
// of the summed angle, it errs by the rounding of the partial sums α_0..α_j (at q and at the
// nearby q it starts from, at most half an ulp of each) plus that of the result; the bound
// allows twice the former and 4.4e-16 for the latter.
TEST(RobotModel, NearbyKinematicsEqualTheDirectOnes) {
  const RobotModel model;
  RandomStates rng(11);
  const auto ulp = [](double x) { return std::nextafter(std::abs(x), 1e300) - std::abs(x); };
  double worst_added = 0.0, worst_direct = 0.0, worst_excess = -1.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vector5 q = rng.uniform(trial % 4 == 0 ? 4.0 * kPi : kPi);
    // Offsets of the absolute angles up to the limit: each joint's share is a quarter of it.
    const double scale = trial % 2 == 0 ? 1e-3 : 1.0;
    const Vector5 nearby_q = q + rng.uniform(0.25 * RobotModel::kNearbyAngle * scale);
    const LinkKinematics direct = model.kinematics(q);
    const LinkKinematics added = model.kinematics(q, model.kinematics(nearby_q));
    long double alpha = 0.0L;
    double sum = 0.0, nearby_sum = 0.0, rounding = 0.0;
    for (int j = 0; j < 4; ++j) {
      alpha += static_cast<long double>(q[kBody + j]);
      sum += q[kBody + j];
      nearby_sum += nearby_q[kBody + j];
      rounding += ulp(sum) + ulp(nearby_sum);
      const double errors[4] = {
          static_cast<double>(std::abs(added.sin_alpha[j] - std::sin(alpha))),
          static_cast<double>(std::abs(added.cos_alpha[j] - std::cos(alpha))),
          static_cast<double>(std::abs(direct.sin_alpha[j] - std::sin(alpha))),
          static_cast<double>(std::abs(direct.cos_alpha[j] - std::cos(alpha)))};
      worst_added = std::max({worst_added, errors[0], errors[1]});
      worst_direct = std::max({worst_direct, errors[2], errors[3]});
      worst_excess = std::max(worst_excess, std::max(errors[0], errors[1]) - rounding - 4.4e-16);
    }
    ASSERT_TRUE((added.q.array() == q.array()).all());
    ASSERT_EQ(added.path.position, direct.path.position);
  }
  std::printf(
      "worst error against long double: angle addition %.2g, sin/cos %.2g; "
      "worst excess over the bound %.2g\n",
      worst_added, worst_direct, worst_excess);
  EXPECT_LE(worst_excess, 0.0);
  // Far away: the direct evaluation, to the bit.
  const Vector5 q = rng.uniform(kPi);
  const LinkKinematics far = model.kinematics(q, model.kinematics(Vector5(q.array() + 0.3)));
  const LinkKinematics direct = model.kinematics(q);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(far.sin_alpha[j], direct.sin_alpha[j]);
    EXPECT_EQ(far.cos_alpha[j], direct.cos_alpha[j]);
  }
}

// Every quantity from precomputed kinematics equals its q version to the bit (the q versions
// build one LinkKinematics each, so this checks the plumbing of the path and the checks).
TEST(RobotModel, KinematicsOverloadsEqualTheConfigurationOnes) {
  const RobotModel model(params_with_inertias());
  RandomStates rng(12);
  const Vector5 q = rng.uniform(kPi), dq = rng.uniform(3.0), ddq = rng.uniform(3.0);
  const Vector5 tau = rng.uniform(10.0);
  const LinkKinematics k = model.kinematics(q);
  EXPECT_EQ(model.mass_matrix(k), model.mass_matrix(q));
  EXPECT_EQ(model.coriolis_centrifugal(k, dq), model.coriolis_centrifugal(q, dq));
  EXPECT_EQ(model.gravity(k), model.gravity(q));
  EXPECT_EQ(model.forward_dynamics(k, dq, tau, 2.0), model.forward_dynamics(q, dq, tau, 2.0));
  EXPECT_EQ(model.inverse_dynamics(k, dq, ddq), model.inverse_dynamics(q, dq, ddq));
  EXPECT_EQ(model.cog(k, true), model.cog(q, true));
  EXPECT_EQ(model.arm_cog_jacobian(k), model.arm_cog_jacobian(q));
  EXPECT_EQ(model.mass_positions(k), model.mass_positions(q));
  EXPECT_THROW(model.forward_dynamics(k, Vector5::Constant(NAN), tau), std::invalid_argument);
}

// The interactive torque of each joint is its row of the inverse dynamics less Mn q̈_j; the
// wheel's, computed from the φ row alone, checked on the level floor and on a curved path.
TEST_P(RobotModelTest, InteractiveTorqueIsTheJointsRowOfTheInverseDynamics) {
  RandomStates rng(13);
  CentrePathPoint curved;
  curved.position = Vector2(0.3, 0.25);
  curved.tangent = Vector2(0.17, 0.105);  // |c'| = R = 0.2 m/rad
  curved.curvature = Vector2(-0.4, 0.65);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const Vector5 q = rng.uniform(kPi), dq = rng.uniform(5.0), ddq = rng.uniform(20.0);
    const double nominal = 0.7;
    for (const LinkKinematics& k : {model.kinematics(q), model.kinematics(q, curved)}) {
      const Vector5 full = model.inverse_dynamics(k, dq, ddq);
      for (int joint = 0; joint < kNumCoordinates; ++joint) {
        const double expected = full[joint] - nominal * ddq[joint];
        const double got = model.interactive_torque(k, dq, ddq, joint, nominal);
        worst = std::max(worst, std::abs(got - expected) / (1.0 + full.norm()));
      }
    }
  }
  std::printf("interactive torque vs the inverse dynamics' row: worst relative %.2g\n", worst);
  EXPECT_LE(worst, 1e-14);
}

TEST(RobotModel, RejectsNonFiniteInputsNamingTheArgument) {
  const RobotModel model;
  Vector5 good = Vector5::Zero(), bad = Vector5::Zero();
  bad[2] = std::nan("");
  try {
    model.forward_dynamics(good, bad, good);
    FAIL() << "accepted a nan velocity";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "dq must be finite, got nan at index 2");
  }
  EXPECT_THROW(model.mass_matrix(bad), std::invalid_argument);
  EXPECT_THROW(model.forward_dynamics(good, good, bad), std::invalid_argument);
  EXPECT_THROW(model.forward_dynamics(good, good, good, INFINITY), std::invalid_argument);
  EXPECT_THROW(model.inverse_dynamics(good, good, bad), std::invalid_argument);
}

TEST(RobotModel, OverflowFromFiniteInputsIsReportedNotReturned) {
  const RobotModel model;
  Vector5 q = Vector5::Zero(), huge = Vector5::Constant(1e200);
  q[kBody] = 0.3;
  EXPECT_THROW(model.coriolis_centrifugal(q, huge), SimulationError);
  EXPECT_THROW(model.forward_dynamics(q, huge, Vector5::Zero()), SimulationError);
  EXPECT_THROW(model.inverse_dynamics(q, Vector5::Zero(), Vector5::Constant(1e308)),
               SimulationError);
  EXPECT_THROW(model.kinetic_energy(q, huge), SimulationError);
  // Large but representable inputs still give finite answers.
  EXPECT_TRUE(model.forward_dynamics(q, Vector5::Constant(1e100), Vector5::Zero()).allFinite());
}

// Largest energy error of the unforced robot released at rest from `q0`, integrated by RK4,
// relative to the largest kinetic energy reached (a scale that, unlike the total energy, does
// not depend on where the potential energy's zero is).
double max_relative_energy_drift(const RobotModel& model, const Vector5& q0, double dt,
                                 double duration) {
  using State = Eigen::Matrix<double, 10, 1>;
  const auto f = [&model](double, const State& x) {
    const Vector5 q = x.head<5>(), dq = x.tail<5>();
    State dx;
    dx << dq, model.forward_dynamics(q, dq, Vector5::Zero());
    return dx;
  };
  const auto energy = [&model](const State& s) {
    return model.kinetic_energy(s.head<5>(), s.tail<5>()) + model.potential_energy(s.head<5>());
  };
  State x = State::Zero();
  x.head<5>() = q0;
  const double e0 = energy(x);
  const long steps = std::lround(duration / dt);
  double drift = 0.0, peak_kinetic = 0.0;
  for (long k = 0; k < steps; ++k) {
    x = rk4_step(f, k * dt, x, dt);
    drift = std::max(drift, std::abs(energy(x) - e0));
    peak_kinetic = std::max(peak_kinetic, model.kinetic_energy(x.head<5>(), x.tail<5>()));
  }
  return drift / peak_kinetic;
}

TEST_P(RobotModelTest, EnergyIsConservedWithFourthOrderDrift) {
  // The released robot falls through and tumbles: a chaotic motion, so two step sizes follow
  // different trajectories after a few seconds and the drift of a single run is a noisy
  // statistic (its ratio ranged 10–25 over starts). The order is therefore judged on the median
  // over seven seeded tilted starts; the bound holds for each.
  RandomStates rng(11);
  std::vector<double> ratios;
  for (int trial = 0; trial < 7; ++trial) {
    Vector5 q0 = rng.uniform(0.6);
    q0[kWheel] = 0.0;
    const double coarse = max_relative_energy_drift(model, q0, 1e-4, 5.0);
    const double fine = max_relative_energy_drift(model, q0, 0.5e-4, 5.0);
    std::printf("start %s: relative energy drift over 5 s %.3g at dt = 1e-4, %.3g at 5e-5\n",
                ::testing::PrintToString(q0.transpose()).c_str(), coarse, fine);
    EXPECT_LE(coarse, 1e-8);
    ratios.push_back(coarse / fine);
  }
  if (GetParam()) {
    // With the rotor inertias the motion is slow and the drift at both steps is at round-off
    // (~1e-14), where no order can be read.
    return;
  }
  std::nth_element(ratios.begin(), ratios.begin() + 3, ratios.end());
  const double median = ratios[3];
  std::printf("median drift ratio when dt halves: %.2f (RK4: 16)\n", median);
  EXPECT_GE(median, 12.0);
  EXPECT_LE(median, 20.0);
}

}  // namespace
}  // namespace twowheel
