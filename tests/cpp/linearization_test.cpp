// The linearization against the nonlinear model it linearizes: central finite differences of
// forward_dynamics, the state-space structure and the equilibrium checks.

#include "twowheel/model/linearization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "test_support.hpp"

namespace twowheel {
namespace {

using testing::params_with_inertias;

// q̈(x, u) with the motor torques u (4,) and a viscous damping D at the motors' joints.
Vector5 acceleration(const RobotModel& model, const Vector5& q, const Vector5& dq,
                     const Eigen::Vector4d& u, const Eigen::Vector4d& damping) {
  const int joint[4] = {kWheel, kArm1, kArm2, kArm3};
  Vector5 tau = Vector5::Zero();
  for (int j = 0; j < 4; ++j) tau[joint[j]] = u[j] - damping[j] * dq[joint[j]];
  return model.forward_dynamics(q, dq, tau);
}

TEST(Linearization, MatchesCentralDifferencesOfForwardDynamicsAboutARollingEquilibrium) {
  const RobotModel model(params_with_inertias());
  const Vector5 q = upright_equilibrium(model, (Vector5() << 0.3, 0.0, 0.8, -1.4, 0.6).finished());
  const Vector5 dq = (Vector5() << 0.7, 0.0, 0.0, 0.0, 0.0).finished();
  const Eigen::Vector4d damping(13.6, 0.1, 0.2, 0.3);
  const LinearizedPlant plant = linearize(model, q, dq, damping);
  // At the equilibrium input the accelerations vanish: it is an equilibrium.
  EXPECT_LT(acceleration(model, q, dq, plant.equilibrium_input, damping).norm(), 1e-12);
  // Central differences, step h: truncation h²/6·|f'''| ~ 1e-12, rounding ~ 1e-16·|f|/h ~ 1e-10.
  const double h = 1e-6;
  for (int i = 0; i < 10; ++i) {
    Vector5 qp = q, qm = q, dqp = dq, dqm = dq;
    (i < 5 ? qp[i] : dqp[i - 5]) += h;
    (i < 5 ? qm[i] : dqm[i - 5]) -= h;
    const Vector5 column = (acceleration(model, qp, dqp, plant.equilibrium_input, damping) -
                            acceleration(model, qm, dqm, plant.equilibrium_input, damping)) /
                           (2 * h);
    for (int r = 0; r < 5; ++r) {
      EXPECT_NEAR(plant.a(5 + r, i), column[r], 1e-7 * (1.0 + std::abs(column[r])))
          << "row " << r << " column " << i;
    }
  }
  for (int j = 0; j < 4; ++j) {
    const Vector5 column =
        (acceleration(model, q, dq, plant.equilibrium_input + h * Eigen::Vector4d::Unit(j),
                      damping) -
         acceleration(model, q, dq, plant.equilibrium_input - h * Eigen::Vector4d::Unit(j),
                      damping)) /
        (2 * h);
    for (int r = 0; r < 5; ++r) EXPECT_NEAR(plant.b(5 + r, j), column[r], 1e-7) << r << ", " << j;
  }
  // ẋ = (q̇, q̈): the top rows are [0, I] and B's top is zero.
  EXPECT_TRUE((plant.a.topLeftCorner<5, 5>().array() == 0.0).all());
  EXPECT_TRUE((plant.a.topRightCorner<5, 5>().array() == Matrix5::Identity().array()).all());
  EXPECT_TRUE((plant.b.topRows<5>().array() == 0.0).all());
}

TEST(Linearization, UprightEquilibriumPutsTheCogAboveTheAxle) {
  const RobotModel model;
  const Vector5 q = upright_equilibrium(model, (Vector5() << 0.0, 0.3, 0.8, -1.4, 0.6).finished());
  EXPECT_NEAR(model.cog(q).x(), 0.0, 1e-15);
  EXPECT_GT(model.cog(q).y(), 0.0);
  EXPECT_NEAR(model.gravity(q)[kBody], 0.0, 1e-12);
}

TEST(Linearization, RefusesAPointThatIsNotAnEquilibrium) {
  const RobotModel model;
  const Vector5 q = (Vector5() << 0.0, 0.05, 0.8, -1.4, 0.6).finished();
  try {
    linearize(model, q);
    ADD_FAILURE() << "no std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_EQ(
        message.rfind("q is not an equilibrium: the passive body row's gravity torque is ", 0), 0u)
        << message;
    EXPECT_NE(message.find("upright_equilibrium"), std::string::npos) << message;
  }
  const Vector5 upright = upright_equilibrium(model, q);
  const Vector5 moving_arm = (Vector5() << 0.0, 0.0, 0.1, 0.0, 0.0).finished();
  EXPECT_THROW(linearize(model, upright, moving_arm), std::invalid_argument);
  EXPECT_THROW(linearize(model, upright, Vector5::Zero(), Eigen::Vector4d(-1.0, 0.0, 0.0, 0.0)),
               std::invalid_argument);
  EXPECT_NO_THROW(linearize(model, upright));
}

}  // namespace
}  // namespace twowheel
