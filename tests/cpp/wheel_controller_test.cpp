// The compliant wheel PD (25) and its compliance filter (24), against their closed forms: the
// PD's terms, the filter's exact response to a held force (at the samples), the static
// compliance C_env of (27); and the argument checks.

#include "twowheel/control/wheel_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "expect_invalid_argument.hpp"

namespace twowheel {
namespace {

constexpr double kTs = 1e-3;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Switched off, (25) is the plain PD (22) plus the fed-forward command, whatever the force.
TEST(CompliantWheelController, WithoutComplianceIsThePdOf22WithTheFeedforward) {
  const WheelGains gains{900.0, 60.0, true};
  CompliantWheelController wheel(gains, ComplianceParams::off(), kTs);
  const double x_cmd = 0.05, v_cmd = 0.1, a_cmd = 0.3, x = 0.02, v = 0.15;
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(wheel.update(x_cmd, v_cmd, a_cmd, x, v, 50.0),
                     a_cmd + 900.0 * (x_cmd - x) + 60.0 * (v_cmd - v));
    EXPECT_EQ(wheel.compliance_position(), 0.0);
    EXPECT_EQ(wheel.compliance_velocity(), 0.0);
    EXPECT_EQ(wheel.compliance_acceleration(), 0.0);
  }
  WheelGains printed = gains;
  printed.acceleration_feedforward = false;  // the printed (22): no ẍ_cmd term
  CompliantWheelController pd(printed, ComplianceParams::off(), kTs);
  EXPECT_DOUBLE_EQ(pd.update(x_cmd, v_cmd, a_cmd, x, v, 0.0),
                   900.0 * (x_cmd - x) + 60.0 * (v_cmd - v));
}

// Table 7's Kp = 900, Kv = 60 are (27)'s ω_p² and 2 ζ_p ω_p for ω_p = 30 rad/s, ζ_p = 1: with
// an ideal acceleration loop (ẍ = ẍ_ref held over each sample) a position step is followed as
// the critically damped x(t) = X (1 − (1 + ω_p t) e^{−ω_p t}), without overshoot. The sampled
// loop departs from the continuous one by 0.57 % of the step; ζ_p = 0.75 (Kv = 45) would
// overshoot by 2.8 %.
TEST(CompliantWheelController, TheDefaultPdIsCriticallyDampedAtThirtyRadiansPerSecond) {
  const WheelGains gains;  // the defaults: Table 7's
  EXPECT_EQ(gains.kp, 900.0);
  EXPECT_EQ(gains.kv, 60.0);
  const double omega = std::sqrt(gains.kp), step = 0.01;  // rad/s, m
  EXPECT_EQ(gains.kv / (2.0 * omega), 1.0);
  const auto follow = [&](const WheelGains& pd, double* overshoot) {
    CompliantWheelController wheel(pd, ComplianceParams::off(), kTs);
    double x = 0.0, v = 0.0, worst = 0.0, highest = 0.0;
    for (int k = 0; k < 1000; ++k) {
      const double t = k * kTs;
      const double closed_form = step * (1.0 - (1.0 + omega * t) * std::exp(-omega * t));
      worst = std::max(worst, std::abs(x - closed_form));
      highest = std::max(highest, x);
      const double a = wheel.update(step, 0.0, 0.0, x, v, 0.0);
      x += v * kTs + 0.5 * a * kTs * kTs;  // the double integrator, exact over a held ẍ
      v += a * kTs;
    }
    *overshoot = highest / step - 1.0;
    return worst / step;
  };
  double overshoot = 0.0;
  EXPECT_LT(follow(gains, &overshoot), 0.01);
  EXPECT_LT(overshoot, 1e-3);
  WheelGains underdamped = gains;
  underdamped.kv = 45.0;  // ζ_p = 0.75
  follow(underdamped, &overshoot);
  EXPECT_GT(overshoot, 0.02);
}

// The exact solution of ẍ_e + 2ζω ẋ_e + ω² x_e = ω² C F from rest, F held from t = 0.
struct FilterResponse {
  double position, velocity;
};

FilterResponse step_response(double omega, double zeta, double compliance, double force, double t) {
  const double final_value = compliance * force;
  if (zeta == 1.0) {
    const double e = std::exp(-omega * t);
    return {final_value * (1.0 - (1.0 + omega * t) * e), final_value * omega * omega * t * e};
  }
  // Under-damped: ω_d = ω√(1 − ζ²).
  const double wd = omega * std::sqrt(1.0 - zeta * zeta), e = std::exp(-zeta * omega * t);
  return {final_value * (1.0 - e * (std::cos(wd * t) + zeta * omega / wd * std::sin(wd * t))),
          final_value * e * omega * omega / wd * std::sin(wd * t)};
}

// The filter is discretized exactly for a held force: at update k (the force applied from update
// 0 on) x_e and ẋ_e are the continuous solution at t = k·Ts, and ẍ_e is (24) solved for it.
TEST(CompliantWheelController, ComplianceFilterIsExactAtTheSamplesForAHeldForce) {
  for (const double zeta : {1.0, 0.3}) {
    const double omega = 10.0, compliance = 1e-3, force = 20.0;
    const ComplianceParams params = ComplianceParams::from_response(omega, zeta, compliance);
    CompliantWheelController wheel(WheelGains{}, params, kTs);
    double worst_position = 0.0, worst_velocity = 0.0;
    for (int k = 0; k < 2000; ++k) {
      wheel.update(0.0, 0.0, 0.0, 0.0, 0.0, force);
      const FilterResponse expected = step_response(omega, zeta, compliance, force, k * kTs);
      worst_position =
          std::max(worst_position, std::abs(wheel.compliance_position() - expected.position));
      worst_velocity =
          std::max(worst_velocity, std::abs(wheel.compliance_velocity() - expected.velocity));
      const double acceleration = params.force_gain * force -
                                  params.damping * wheel.compliance_velocity() -
                                  params.stiffness * wheel.compliance_position();
      ASSERT_NEAR(wheel.compliance_acceleration(), acceleration / params.mass, 1e-12);
    }
    const double scale = compliance * force;  // 2 cm
    EXPECT_LE(worst_position, 1e-12 * scale) << "ζ = " << zeta;
    EXPECT_LE(worst_velocity, 1e-11 * scale * omega) << "ζ = " << zeta;
  }
}

// With the filter on, (25) subtracts its state: ẍ_ref = ẍ_cmd + Kp (x_cmd − x − x_e)
// + Kv (ẋ_cmd − ẋ − ẋ_e) − ẍ_e.
TEST(CompliantWheelController, UpdateIsEq25WithTheFiltersState) {
  const WheelGains gains{400.0, 40.0, true};
  CompliantWheelController wheel(gains, ComplianceParams::from_response(10.0, 1.0, 1e-3), kTs);
  for (int k = 0; k < 50; ++k) wheel.update(0.0, 0.0, 0.0, 0.0, 0.0, -30.0);
  const double x_cmd = 0.01, v_cmd = 0.02, a_cmd = -0.5, x = 0.003, v = 0.04;
  const double result = wheel.update(x_cmd, v_cmd, a_cmd, x, v, -30.0);
  const double xe = wheel.compliance_position(), ve = wheel.compliance_velocity();
  EXPECT_LT(xe, -1e-3);  // the filter has moved: the terms below are not zero
  EXPECT_DOUBLE_EQ(result, a_cmd + 400.0 * (x_cmd - x - xe) + 40.0 * (v_cmd - v - ve) -
                               wheel.compliance_acceleration());
}

// (27): the static deflection is C_env·F, here Table 5's C_env = 1e-4 m/N.
TEST(CompliantWheelController, SteadyStateDeflectionIsTheCompliance) {
  const ComplianceParams params = ComplianceParams::paper_simulation();
  CompliantWheelController wheel(WheelGains{}, params, kTs);
  for (int k = 0; k < 3000; ++k) wheel.update(0.0, 0.0, 0.0, 0.0, 0.0, 50.0);  // 30/ω_env
  EXPECT_NEAR(wheel.compliance_position(), 1e-4 * 50.0, 1e-9 * 1e-4 * 50.0);
  EXPECT_NEAR(wheel.compliance_velocity(), 0.0, 1e-10 * 1e-4 * 50.0 * 10.0);  // of C·F·ω_env
  wheel.reset();
  EXPECT_EQ(wheel.compliance_position(), 0.0);
  wheel.update(0.0, 0.0, 0.0, 0.0, 0.0, 50.0);
  EXPECT_EQ(wheel.compliance_position(), 0.0);  // the force acts from this sample on
}

TEST(ComplianceParams, FromResponseIsEq27AndItsInverse) {
  const ComplianceParams c = ComplianceParams::from_response(5.0, 0.7, 5e-5);
  EXPECT_EQ(c.mass, 1.0);
  EXPECT_DOUBLE_EQ(c.stiffness, 25.0);
  EXPECT_DOUBLE_EQ(c.damping, 2.0 * 0.7 * 5.0);
  EXPECT_DOUBLE_EQ(c.force_gain, 5e-5 * 25.0);
  EXPECT_DOUBLE_EQ(c.natural_frequency(), 5.0);
  EXPECT_DOUBLE_EQ(c.damping_ratio(), 0.7);
  EXPECT_DOUBLE_EQ(c.compliance(), 5e-5);
  const ComplianceParams table5 = ComplianceParams::paper_simulation();
  EXPECT_DOUBLE_EQ(table5.natural_frequency(), 10.0);
  EXPECT_DOUBLE_EQ(table5.compliance(), 1e-4);
  EXPECT_TRUE(table5.enabled);
  EXPECT_FALSE(ComplianceParams::off().enabled);
}

TEST(CompliantWheelController, RejectsBadArgumentsNamingThemAndTheirValues) {
  const ComplianceParams table5 = ComplianceParams::paper_simulation();
  EXPECT_INVALID_ARGUMENT(CompliantWheelController(WheelGains{}, table5, 0.0),
                          "sample_time must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(CompliantWheelController(WheelGains{-1.0, 60.0, true}, table5, kTs),
                          "kp must be a finite number >= 0, got -1");
  EXPECT_INVALID_ARGUMENT(CompliantWheelController(WheelGains{900.0, kNan, true}, table5, kTs),
                          "kv must be a finite number >= 0, got nan");
  ComplianceParams massless = table5;
  massless.mass = 0.0;
  EXPECT_INVALID_ARGUMENT(CompliantWheelController(WheelGains{}, massless, kTs),
                          "compliance.mass must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(ComplianceParams::from_response(10.0, -1.0, 1e-4),
                          "damping_ratio must be a finite number >= 0, got -1");

  CompliantWheelController wheel(WheelGains{}, table5, kTs);
  EXPECT_INVALID_ARGUMENT(wheel.update(kNan, 0, 0, 0, 0, 0),
                          "position_command must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(wheel.update(0, kInf, 0, 0, 0, 0),
                          "velocity_command must be finite, got inf");
  EXPECT_INVALID_ARGUMENT(wheel.update(0, 0, kNan, 0, 0, 0),
                          "acceleration_command must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(wheel.update(0, 0, 0, -kInf, 0, 0), "position must be finite, got -inf");
  EXPECT_INVALID_ARGUMENT(wheel.update(0, 0, 0, 0, kNan, 0), "velocity must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(wheel.update(0, 0, 0, 0, 0, -kInf),
                          "environment_force must be finite, got -inf");
  // A refused update leaves the filter where it was.
  wheel.update(0, 0, 0, 0, 0, 10.0);
  wheel.update(0, 0, 0, 0, 0, 10.0);
  const double before = wheel.compliance_position();
  EXPECT_INVALID_ARGUMENT(wheel.update(0, 0, 0, 0, 0, kNan),
                          "environment_force must be finite, got nan");
  EXPECT_EQ(wheel.compliance_position(), before);
}

}  // namespace
}  // namespace twowheel
