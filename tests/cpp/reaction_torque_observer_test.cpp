#include "twowheel/observers/reaction_torque_observer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "motor_plant.hpp"
#include "twowheel/observers/workspace_observer.hpp"

namespace twowheel {
namespace {

using testing::MotorPlant;

// One motor whose load is a known interactive torque, friction and an unknown external torque.
TEST(ReactionTorqueObserver, SeparatesTheExternalTorqueFromKnownLoads) {
  const double ts = 1e-3, inertia = 0.69, kt = 2.0;
  const JointFriction friction = JointFriction::symmetric(0.96, 13.6);
  ReactionTorqueObserver rtob(30.0, inertia, kt, ts, friction);
  ReactionTorqueObserver blind(30.0, inertia, kt, ts);  // compensates nothing
  MotorPlant motor{inertia, kt, ts};
  motor.velocity = 0.8;  // constant-ish speed: friction matters
  rtob.reset(motor.velocity);
  blind.reset(motor.velocity);
  const double external = -3.0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * ts;
    const double interactive = 1.5 * std::sin(3.0 * t);  // known from the model
    const double current = (interactive + friction.torque(motor.velocity) + 2.0) / kt;
    // The plant integrates friction finely within the sample (the observer assumes it at the
    // interval's mean velocity, an O(Ts²) approximation).
    const int substeps = 100;
    for (int i = 0; i < substeps; ++i) {
      const double load =
          interactive + friction.torque(motor.velocity) + (t >= 0.2 ? external : 0.0);
      motor.velocity += (ts / substeps) * (kt * current - load) / inertia;
    }
    rtob.update(current, motor.velocity, interactive);
    blind.update(current, motor.velocity, 0.0);
  }
  EXPECT_NEAR(rtob.estimate(), external, 0.02 * std::abs(external)) << rtob.estimate();
  EXPECT_GT(std::abs(blind.estimate() - external), 1.0) << "without compensation it is biased";
  EXPECT_DOUBLE_EQ(rtob.environment_force(0.2), rtob.estimate() / 0.2);
  EXPECT_THROW(rtob.environment_force(0.0), std::invalid_argument);
  EXPECT_THROW(ReactionTorqueObserver(30.0, inertia, kt, ts, JointFriction{-1, 0, 0, 0, 0.01}),
               std::invalid_argument);
}

TEST(WorkspaceObserver, CompensatedTaskReachesItsReferenceDespiteAConstantDisturbance) {
  const double ts = 1e-3;
  WorkspaceObserver observer(60.0, ts);
  Vector2 velocity = Vector2::Zero();
  observer.reset(velocity);
  const Vector2 disturbance(0.7, -1.2);  // m/s² the joint-space map fails to deliver
  Vector2 applied = Vector2::Zero(), achieved = Vector2::Zero();
  for (int k = 0; k < 300; ++k) {
    const Vector2 wanted(std::sin(k * ts), 0.5);
    applied = wanted + observer.estimate();
    achieved = applied - disturbance;
    velocity += ts * achieved;
    observer.update(applied, velocity);
    if (k == 299) {
      EXPECT_LE((achieved - wanted).norm(), 1e-6 * disturbance.norm());
      EXPECT_LE((observer.estimate() - disturbance).norm(), 1e-6 * disturbance.norm());
    }
  }
  EXPECT_THROW(WorkspaceObserver(0.0, ts), std::invalid_argument);
  EXPECT_THROW(WorkspaceObserver(60.0, 0.01), std::invalid_argument);  // g·Ts = 0.6
}

TEST(JointFriction, IsCoulombPlusViscousPerDirectionAndContinuousAtZero) {
  const JointFriction f{0.96, 0.5, 13.6, 10.0, 0.01};
  EXPECT_NEAR(f.torque(1.0), 0.96 + 13.6, 1e-12);
  EXPECT_NEAR(f.torque(-1.0), -0.5 - 10.0, 1e-12);
  EXPECT_EQ(f.torque(0.0), 0.0);
  EXPECT_LT(std::abs(f.torque(1e-6)), 1e-3);
  EXPECT_THROW(JointFriction::symmetric(0.1, 0.1, 0.0), std::invalid_argument);
}

// The fast tanh against the library's, in units in the last place, over the range friction
// sees (|v / v_s| from 1e-300 to 1e3, both signs, densely over 0.3..21) and at special values.
TEST(JointFriction, SmoothedSignIsTanhToTwoUlp) {
  double worst_ulps = 0.0;
  const auto check = [&](double x) {
    const double expected = std::tanh(x), got = smoothed_sign(x);
    const double ulp = std::nextafter(std::abs(expected), 2.0) - std::abs(expected);
    worst_ulps = std::max(worst_ulps, std::abs(got - expected) / ulp);
  };
  for (double magnitude = 1e-300; magnitude < 1e3; magnitude *= 1.0137) {
    check(magnitude);
    check(-magnitude);
  }
  for (double x = 0.3; x < 21.0; x += 1e-4) check(x);  // densely up to the cut-off at 20
  std::printf("smoothed_sign vs std::tanh: worst %.2f ulp\n", worst_ulps);
  EXPECT_LE(worst_ulps, 2.0);
  EXPECT_EQ(smoothed_sign(0.0), 0.0);
  EXPECT_EQ(smoothed_sign(40.0), 1.0);
  EXPECT_EQ(smoothed_sign(-1e308), -1.0);
  EXPECT_EQ(smoothed_sign(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_TRUE(std::isnan(smoothed_sign(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace twowheel
