#include "twowheel/model/integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace twowheel {
namespace {

using State = Eigen::Vector2d;

// x'' = −ω² x with x(0) = 1, x'(0) = 0: x(t) = cos ωt.
constexpr double kOmega = 2.0;
State oscillator(double, const State& x) { return State(x[1], -kOmega * kOmega * x[0]); }

template <class Step>
double final_error(Step step, double dt, double duration) {
  State x(1.0, 0.0);
  const long n = std::lround(duration / dt);
  for (long k = 0; k < n; ++k) x = step(oscillator, k * dt, x, dt);
  const double t = n * dt;
  return (x - State(std::cos(kOmega * t), -kOmega * std::sin(kOmega * t))).norm();
}

TEST(Integrators, Rk4MatchesTheHarmonicOscillatorAtFourthOrder) {
  const auto rk4 = [](auto&&... a) { return rk4_step(a...); };
  const double coarse = final_error(rk4, 1e-2, 10.0);
  const double fine = final_error(rk4, 0.5e-2, 10.0);
  EXPECT_LE(coarse, 1e-6);
  EXPECT_NEAR(coarse / fine, 16.0, 1.0);
}

TEST(Integrators, EulerIsFirstOrder) {
  const auto euler = [](auto&&... a) { return euler_step(a...); };
  const double coarse = final_error(euler, 1e-4, 1.0);
  const double fine = final_error(euler, 0.5e-4, 1.0);
  EXPECT_NEAR(coarse / fine, 2.0, 0.05);
}

TEST(Integrators, TypeErasedIntegrateEqualsTheTemplateStepsBitwise) {
  const DerivativeFunction f = [](double t, const Eigen::VectorXd& x) {
    Eigen::VectorXd dx(2);
    dx << x[1], -kOmega * kOmega * x[0] + std::sin(t);
    return dx;
  };
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.5;
  const double dt = 1e-3, t0 = 0.25;
  for (IntegrationMethod method : {IntegrationMethod::kRk4, IntegrationMethod::kEuler}) {
    const Trajectory trajectory = integrate(f, x0, dt, 100, t0, method);
    ASSERT_EQ(trajectory.states.rows(), 101);
    Eigen::VectorXd x = x0;
    for (long k = 0; k < 100; ++k) {
      const double t = t0 + k * dt;
      x = method == IntegrationMethod::kRk4 ? rk4_step(f, t, x, dt) : euler_step(f, t, x, dt);
      ASSERT_EQ(trajectory.time[k + 1], t0 + (k + 1) * dt);
      ASSERT_TRUE((trajectory.states.row(k + 1).transpose().array() == x.array()).all());
    }
  }
}

TEST(Integrators, RejectsBadArguments) {
  const DerivativeFunction f = [](double, const Eigen::VectorXd& x) { return Eigen::VectorXd(-x); };
  const Eigen::VectorXd x0 = Eigen::VectorXd::Ones(3);
  EXPECT_THROW(integrate(f, x0, 0.0, 10), std::invalid_argument);
  EXPECT_THROW(integrate(f, x0, -1e-3, 10), std::invalid_argument);
  EXPECT_THROW(integrate(f, x0, NAN, 10), std::invalid_argument);
  EXPECT_THROW(integrate(f, x0, 1e-3, -1), std::invalid_argument);
  EXPECT_THROW(integrate(f, Eigen::VectorXd(), 1e-3, 10), std::invalid_argument);
  EXPECT_THROW(parse_integration_method("rk45"), std::invalid_argument);
  const DerivativeFunction wrong_size = [](double, const Eigen::VectorXd&) {
    return Eigen::VectorXd::Zero(2).eval();
  };
  try {
    integrate(wrong_size, x0, 1e-3, 10);
    FAIL() << "accepted a derivative of the wrong size";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "f must return 3 values (the size of x0), got 2");
  }
}

TEST(Integrators, ReportsTheStepAtWhichTheStateBlewUp) {
  // ẋ = x² from x = 1 blows up at t = 1.
  const DerivativeFunction f = [](double, const Eigen::VectorXd& x) {
    return Eigen::VectorXd(x.array().square());
  };
  try {
    integrate(f, Eigen::VectorXd::Ones(1), 0.1, 100);
    FAIL() << "no error for a blow-up";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("became"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at step"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace twowheel
