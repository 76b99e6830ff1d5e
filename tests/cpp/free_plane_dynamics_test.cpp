// The free-plane dynamics (the axle free in x and z) against RobotModel and against geometry.

#include "twowheel/model/free_plane_dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "test_support.hpp"

namespace twowheel {
namespace {

RobotParams params_with_inertias() {
  RobotParams p;
  p.body_inertia = 0.12;
  p.link_inertias = {0.01, 0.02, 0.005};
  p.rotor_inertias = {0.5, 0.05, 0.04, 0.03};
  return p;
}

Vector7 random7(std::mt19937_64& engine, double limit) {
  std::uniform_real_distribution<double> dist(-limit, limit);
  Vector7 v;
  for (int i = 0; i < kFreeCoordinates; ++i) v[i] = dist(engine);
  return v;
}

// Under the rolling constraint s = Jc q + (0, R, 0…), ṡ = Jc q̇, and Jc is constant: the
// rigid model's M, H, G are the free model's projected, Jcᵀ M Jc, Jcᵀ h, Jcᵀ g.
TEST(FreePlaneDynamics, ProjectedOnRollingEqualsTheRigidModel) {
  for (const RobotParams& p : {RobotParams{}, params_with_inertias()}) {
    const RobotModel model(p);
    const RollingJacobian jc = rolling_constraint_jacobian(p.wheel_radius);
    testing::RandomStates random(7);
    for (int trial = 0; trial < 200; ++trial) {
      const Vector5 q = random.uniform(3.0), dq = random.uniform(4.0);
      const Vector7 s = free_plane_coordinates(model, q);
      const Vector7 ds = jc * dq;
      const FreePlaneTerms free = free_plane_terms(model, s, ds);
      const DynamicsTerms rigid = model.dynamics_terms(q, dq);
      const Matrix5 projected = jc.transpose() * free.mass_matrix * jc;
      EXPECT_LT((projected - rigid.mass_matrix).cwiseAbs().maxCoeff(),
                1e-12 * rigid.mass_matrix.norm());
      EXPECT_LT((jc.transpose() * free.bias - rigid.coriolis_centrifugal).norm(),
                1e-12 * (1.0 + rigid.coriolis_centrifugal.norm()));
      EXPECT_LT((jc.transpose() * free.gravity - rigid.gravity).norm(),
                1e-12 * (1.0 + rigid.gravity.norm()));
      EXPECT_NEAR(free_plane_kinetic_energy(model, s, ds), model.kinetic_energy(q, dq),
                  1e-12 * (1.0 + model.kinetic_energy(q, dq)));
      EXPECT_NEAR(free_plane_potential_energy(model, s), model.potential_energy(q), 1e-9);
      const MassPositions a = free_plane_mass_positions(model, s), b = model.mass_positions(q);
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

// M is the kinetic energy of the point masses moving as the positions say (finite differences),
// the wheel's spin and the link and rotor inertias: ½ ṡᵀ M ṡ over random states.
TEST(FreePlaneDynamics, MassMatrixIsTheKineticEnergyOfTheMovingMasses) {
  const RobotParams p = params_with_inertias();
  const RobotModel model(p);
  std::mt19937_64 engine(11);
  const double masses[5] = {p.wheel_mass, p.body_mass, p.link_masses[0], p.link_masses[1],
                            p.link_masses[2]};
  for (int trial = 0; trial < 100; ++trial) {
    const Vector7 s = random7(engine, 2.0), ds = random7(engine, 3.0);
    const double e = 1e-6;
    const MassPositions velocity = (free_plane_mass_positions(model, s + e * ds) -
                                    free_plane_mass_positions(model, s - e * ds)) /
                                   (2.0 * e);
    double kinetic = 0.0;
    for (int i = 0; i < 5; ++i) kinetic += 0.5 * masses[i] * velocity.row(i).squaredNorm();
    const double phi = ds[kFreeWheel] + ds[kFreeBody];
    kinetic += 0.5 * p.wheel_inertia * phi * phi +
               0.5 * p.rotor_inertias[0] * ds[kFreeWheel] * ds[kFreeWheel];
    double alpha = 0.0;
    const double link_inertia[4] = {p.body_inertia, p.link_inertias[0], p.link_inertias[1],
                                    p.link_inertias[2]};
    for (int j = 0; j < 4; ++j) {
      alpha += ds[kFreeBody + j];
      kinetic += 0.5 * link_inertia[j] * alpha * alpha;
      if (j > 0) kinetic += 0.5 * p.rotor_inertias[j] * ds[kFreeBody + j] * ds[kFreeBody + j];
    }
    EXPECT_NEAR(free_plane_kinetic_energy(model, s, ds), kinetic, 1e-7 * kinetic);
  }
}

// G is ∂U/∂s and the bias is the Christoffel construction from M (finite differences).
TEST(FreePlaneDynamics, GravityAndBiasFollowFromTheEnergies) {
  const RobotModel model(params_with_inertias());
  std::mt19937_64 engine(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector7 s = random7(engine, 2.0), ds = random7(engine, 3.0);
    const FreePlaneTerms terms = free_plane_terms(model, s, ds);
    const double e = 1e-6;
    Vector7 gradient;
    Matrix7 dm[kFreeCoordinates];
    for (int i = 0; i < kFreeCoordinates; ++i) {
      Vector7 d = Vector7::Zero();
      d[i] = e;
      gradient[i] =
          (free_plane_potential_energy(model, s + d) - free_plane_potential_energy(model, s - d)) /
          (2 * e);
      dm[i] = (free_plane_terms(model, s + d, ds).mass_matrix -
               free_plane_terms(model, s - d, ds).mass_matrix) /
              (2 * e);
    }
    EXPECT_LT((gradient - terms.gravity).norm(), 1e-6 * (1.0 + terms.gravity.norm()));
    // h_i = Σ_jk (∂M_ij/∂s_k − ½ ∂M_jk/∂s_i) ṡ_j ṡ_k
    Vector7 christoffel = Vector7::Zero();
    for (int i = 0; i < kFreeCoordinates; ++i) {
      for (int j = 0; j < kFreeCoordinates; ++j) {
        for (int k = 0; k < kFreeCoordinates; ++k) {
          christoffel[i] += (dm[k](i, j) - 0.5 * dm[i](j, k)) * ds[j] * ds[k];
        }
      }
    }
    EXPECT_LT((christoffel - terms.bias).norm(), 1e-6 * (1.0 + terms.bias.norm()));
  }
}

// free_plane_acceleration eliminates x, z and θw and factors a 4×4 Schur complement; the
// reference here is the plain 7×7 Cholesky solve of free_plane_terms' M. Over random states,
// rates and forces (also with the rotor inertias zero and the sines by angle addition from a
// nearby configuration) the two agree to round-off: the measured worst is printed.
TEST(FreePlaneDynamics, TheSchurSolveEqualsTheFullCholeskySolve) {
  RobotParams no_rotors = params_with_inertias();
  no_rotors.rotor_inertias = {0.0, 0.0, 0.0, 0.0};
  double worst = 0.0;
  for (const RobotParams& p : {RobotParams{}, params_with_inertias(), no_rotors}) {
    const RobotModel model(p);
    std::mt19937_64 engine(21);
    for (int trial = 0; trial < 1000; ++trial) {
      const Vector7 s = random7(engine, 3.0), ds = random7(engine, 4.0);
      const Vector7 q_force = 50.0 * random7(engine, 1.0);
      const FreePlaneTerms terms = free_plane_terms(model, s, ds);
      const Vector7 reference = terms.mass_matrix.llt().solve(q_force - terms.bias - terms.gravity);
      const Vector5 q = s.tail<kNumCoordinates>();
      const Vector7 direct = free_plane_acceleration(model, s, ds, q_force);
      Vector5 offset = 0.0025 * random7(engine, 1.0).head<kNumCoordinates>();
      const LinkKinematics nearby = model.kinematics(q, model.kinematics(q - offset));
      ASSERT_TRUE(nearby.by_angle_addition);
      const Vector7 stage = free_plane_acceleration(model, nearby, ds, q_force);
      const double scale = 1.0 + reference.norm();
      worst = std::max(
          {worst, (direct - reference).norm() / scale, (stage - reference).norm() / scale});
      ASSERT_LT((direct - reference).norm(), 1e-13 * scale) << "trial " << trial;
      ASSERT_LT((stage - reference).norm(), 1e-13 * scale) << "trial " << trial;
    }
  }
  std::printf("worst |Schur - Cholesky| / (1 + |s''|): %.3g\n", worst);
}

// In the air (no contact, no input) the total energy is conserved and the centre of mass
// falls at g: RK4 over 1 s of a tumbling robot.
TEST(FreePlaneDynamics, InTheAirEnergyIsConservedAndTheCentreOfMassFallsFreely) {
  const RobotParams p = params_with_inertias();
  const RobotModel model(p);
  std::mt19937_64 engine(5);
  Vector7 s = random7(engine, 1.0), ds = random7(engine, 2.0);
  const auto energy = [&] {
    return free_plane_kinetic_energy(model, s, ds) + free_plane_potential_energy(model, s);
  };
  const double masses[5] = {p.wheel_mass, p.body_mass, p.link_masses[0], p.link_masses[1],
                            p.link_masses[2]};
  const auto com_z = [&](const Vector7& at) {
    const MassPositions positions = free_plane_mass_positions(model, at);
    double z = 0.0;
    for (int i = 0; i < 5; ++i) z += masses[i] * positions(i, 1);
    return z / model.total_mass();
  };
  const double e0 = energy(), z0 = com_z(s);
  const double e = 1e-6;
  const double vz0 = (com_z(s + e * ds) - com_z(s - e * ds)) / (2 * e);
  const double h = 1e-4;
  const Vector7 zero = Vector7::Zero();
  for (int step = 0; step < 10000; ++step) {
    const Vector7 a1 = free_plane_acceleration(model, s, ds, zero);
    const Vector7 v2 = ds + 0.5 * h * a1, s2 = s + 0.5 * h * ds;
    const Vector7 a2 = free_plane_acceleration(model, s2, v2, zero);
    const Vector7 v3 = ds + 0.5 * h * a2, s3 = s + 0.5 * h * v2;
    const Vector7 a3 = free_plane_acceleration(model, s3, v3, zero);
    const Vector7 v4 = ds + h * a3, s4 = s + h * v3;
    const Vector7 a4 = free_plane_acceleration(model, s4, v4, zero);
    s += h / 6 * (ds + 2 * v2 + 2 * v3 + v4);
    ds += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  EXPECT_NEAR(energy(), e0, 1e-9 * std::abs(e0));
  EXPECT_NEAR(com_z(s), z0 + vz0 * 1.0 - 0.5 * p.gravity, 1e-9);
}

TEST(FreePlaneDynamics, RejectsNonFiniteStates) {
  const RobotModel model;
  Vector7 s = Vector7::Zero();
  s[3] = std::nan("");
  EXPECT_THROW(free_plane_terms(model, s, Vector7::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace twowheel
