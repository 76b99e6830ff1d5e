// The LQR controller's sampled law against the formula it states, its limits and its signals.

#include "twowheel/control/lqr_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace twowheel {
namespace {

LqrControllerConfig example_config() {
  LqrControllerConfig config;
  config.equilibrium_q << 0.0, -0.07, 0.8, -1.4, 0.6;
  config.equilibrium_torques << 0.0, -1.4, 1.7, 0.07;
  for (int i = 0; i < 10; ++i) {
    config.gain_wheel[i] = -1.0 - i;
    config.gain_arm_1[i] = 0.5 * i;
    config.gain_arm_2[i] = 0.25 * i;
    config.gain_arm_3[i] = 0.125 * i;
  }
  config.wheel_friction = JointFriction{};  // none: the law alone
  config.motion.start_time = 1.0;
  return config;
}

TEST(LqrController, IsTheStatedStateFeedbackAboutTheHoldPoint) {
  const LqrControllerConfig config = example_config();
  LqrController controller(config);
  Measurement m;
  m.q = config.equilibrium_q;
  m.q[kWheel] = 0.3;  // the travel at reset: R (0.3 − 0.07)
  controller.reset(m);
  m.time = 0.5;  // before the profile: regulate to the travel at reset
  m.q[kWheel] = 0.32;
  m.q[kArm2] += 0.01;
  m.dq << 0.1, 0.02, 0.0, -0.03, 0.0;
  const Vector4 currents = controller.update(m);
  Eigen::Matrix<double, 10, 1> error;
  error << 0.02, 0.0, 0.0, 0.01, 0.0, 0.1, 0.02, 0.0, -0.03, 0.0;  // δθw = δx/R − δθ0
  const Vector4 torques = config.equilibrium_torques - controller.gain() * error;
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(currents[j], torques[j] / config.nominal_torque_constants[j], 1e-12) << j;
  }
  // Before the profile's start the reference is the hold point; the profile's signal is NaN.
  Eigen::VectorXd signals(controller.signal_names().size());
  controller.write_signals(signals);
  EXPECT_TRUE(std::isnan(signals[0]));
  EXPECT_DOUBLE_EQ(signals[1], 0.2 * (0.3 - 0.07));
  EXPECT_DOUBLE_EQ(signals[3], torques[0]);
}

TEST(LqrController, ClampsTheTravelErrorAndTheCurrents) {
  LqrControllerConfig config = example_config();
  config.tracking_error_bound = 0.1;
  LqrController controller(config);
  Measurement m;
  m.q = config.equilibrium_q;
  controller.reset(m);
  m.q[kWheel] += 50.0;  // 10 m ahead of the hold point: the error seen is b = 0.1 m
  const Vector4 currents = controller.update(m);
  const double wheel_torque = -config.gain_wheel[0] * (0.1 / config.wheel_radius);
  EXPECT_NEAR(currents[0], wheel_torque / 2.0, 1e-12);
  config.current_limits[0] = 0.1;  // below the 0.25 A the clamped error asks for
  LqrController limited(config);
  limited.reset(m);
  m.q[kWheel] -= 100.0;
  EXPECT_DOUBLE_EQ(limited.update(m)[0], -0.1);
}

TEST(LqrController, RefusesABadConfiguration) {
  LqrControllerConfig config = example_config();
  config.gain_arm_2[3] = std::nan("");
  EXPECT_THROW(LqrController{config}, std::invalid_argument);
  config = example_config();
  config.tracking_error_bound = 0.0;
  EXPECT_THROW(LqrController{config}, std::invalid_argument);
}

}  // namespace
}  // namespace twowheel
