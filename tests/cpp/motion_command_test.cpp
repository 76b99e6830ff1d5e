// The motion profile (trapezoidal and triangular) against its formulas in every phase, and the
// outer loop's acceleration with its clip; and the argument checks.

#include "twowheel/control/motion_command.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "expect_invalid_argument.hpp"

namespace twowheel {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

MotionProfile profile(double start, double speed, double acceleration, double distance) {
  MotionProfile p;
  p.start_time = start;
  p.speed = speed;
  p.acceleration = acceleration;
  p.distance = distance;
  return p;
}

void expect_sample(const MotionSample& s, double position, double velocity, double acceleration,
                   double t) {
  EXPECT_NEAR(s.position, position, 1e-12) << "t = " << t;
  EXPECT_NEAR(s.velocity, velocity, 1e-12) << "t = " << t;
  EXPECT_EQ(s.acceleration, acceleration) << "t = " << t;
}

// v = 0.1 m/s at a = 0.2 m/s²: ramps of v/a = 0.5 s and v²/(2a) = 0.025 m; 0.5 m in all, so
// (0.5 − 2·0.025)/0.1 = 4.5 s of cruise; it stops 5.5 s after the start.
TEST(MotionProfile, TrapezoidFollowsItsFormulasInEachPhase) {
  const double start = 2.0, v = 0.1, a = 0.2, d = 0.5;
  const MotionProfile p = profile(start, v, a, d);
  const double ramp = v / a, ramp_distance = 0.5 * v * v / a,
               cruise = (d - 2.0 * ramp_distance) / v;
  EXPECT_NEAR(cruise, 4.5, 1e-12);
  for (const double t : {0.0, 1.0, 2.0}) expect_sample(p.evaluate(t), 0.0, 0.0, 0.0, t);
  for (const double tau : {0.1, 0.25, 0.49}) {
    expect_sample(p.evaluate(start + tau), 0.5 * a * tau * tau, a * tau, a, start + tau);
  }
  for (const double tau : {0.51, 2.0, 4.99}) {
    expect_sample(p.evaluate(start + tau), ramp_distance + v * (tau - ramp), v, 0.0, start + tau);
  }
  const double stop = 2.0 * ramp + cruise;
  for (const double tau : {5.01, 5.25, 5.49}) {
    const double r = stop - tau;
    expect_sample(p.evaluate(start + tau), d - 0.5 * a * r * r, a * r, -a, start + tau);
  }
  for (const double tau : {5.51, 10.0, 1e6})
    expect_sample(p.evaluate(start + tau), d, 0.0, 0.0, start + tau);
  expect_sample(p.evaluate(kInf), d, 0.0, 0.0, kInf);
}

// Continuous in position and velocity at every phase boundary.
TEST(MotionProfile, PositionAndVelocityAreContinuousAtThePhaseBoundaries) {
  const MotionProfile p = profile(1.0, 0.3, 0.5, 2.0);
  const double ramp = 0.3 / 0.5, cruise = (2.0 - 0.3 * 0.3 / 0.5) / 0.3;
  for (const double boundary : {1.0, 1.0 + ramp, 1.0 + ramp + cruise, 1.0 + 2 * ramp + cruise}) {
    const MotionSample before = p.evaluate(boundary - 1e-9), after = p.evaluate(boundary + 1e-9);
    EXPECT_NEAR(before.position, after.position, 1e-9) << "at " << boundary << " s";
    EXPECT_NEAR(before.velocity, after.velocity, 2e-9) << "at " << boundary << " s";
  }
}

// d < v²/a: the speed is never reached. Up for √(d/a), peaking at √(a d), down as long.
TEST(MotionProfile, ShortDistanceGivesATriangleThatPeaksAtTheSquareRootOfADistance) {
  const double a = 0.2, d = 0.02;  // v²/a = 0.05 > d for v = 0.1
  const MotionProfile p = profile(0.0, 0.1, a, d);
  const double half = std::sqrt(d / a), peak = std::sqrt(a * d);
  EXPECT_LT(peak, 0.1);
  expect_sample(p.evaluate(0.5 * half), 0.5 * a * 0.25 * half * half, 0.5 * a * half, a,
                0.5 * half);
  const MotionSample top = p.evaluate(half * (1.0 - 1e-12));
  EXPECT_NEAR(top.velocity, peak, 1e-12);
  EXPECT_NEAR(top.position, 0.5 * d, 1e-12);
  const double tau = 1.5 * half, r = 2.0 * half - tau;
  expect_sample(p.evaluate(tau), d - 0.5 * a * r * r, a * r, -a, tau);
  expect_sample(p.evaluate(2.0 * half + 1e-9), d, 0.0, 0.0, 2.0 * half);
}

// A negative speed mirrors the profile; an infinite distance never stops; an infinite start
// never moves; zero speed or distance stays at rest.
TEST(MotionProfile, SignAndTheLimitingCases) {
  const MotionProfile forward = profile(0.0, 0.1, 0.2, 0.5),
                      backward = profile(0.0, -0.1, 0.2, 0.5);
  for (const double t : {0.2, 1.0, 5.3, 9.0}) {
    const MotionSample f = forward.evaluate(t), b = backward.evaluate(t);
    EXPECT_EQ(b.position, -f.position);
    EXPECT_EQ(b.velocity, -f.velocity);
    EXPECT_EQ(b.acceleration, -f.acceleration);
  }
  const MotionProfile endless = profile(0.0, 0.1, 0.2, kInf);
  expect_sample(endless.evaluate(1000.0), 0.025 + 0.1 * (1000.0 - 0.5), 0.1, 0.0, 1000.0);
  const MotionProfile never = profile(kInf, 0.1, 0.2, kInf);
  expect_sample(never.evaluate(1e9), 0.0, 0.0, 0.0, 1e9);
  expect_sample(profile(0.0, 0.0, 0.2, 1.0).evaluate(3.0), 0.0, 0.0, 0.0, 3.0);
  expect_sample(profile(0.0, 0.1, 0.2, 0.0).evaluate(3.0), 0.0, 0.0, 0.0, 3.0);
}

// The outer loop: a = a_ref + k_x (x_ref − x) + k_v (ẋ_ref − ẋ) while following, a = −k_hold ẋ
// before, each clipped to ±max_acceleration.
TEST(MotionGains, OuterLoopAccelerationAndItsClip) {
  // The loop before issue 15 (no error bound): k_x 3, k_v 4, k_hold 0.1, 1 m/s².
  MotionGains gains = MotionGains::cart_model_default();
  const MotionSample reference{1.0, 0.1, 0.2};
  EXPECT_DOUBLE_EQ(gains.tracking_acceleration(reference, 0.98, 0.05),
                   0.2 + 3.0 * (1.0 - 0.98) + 4.0 * (0.1 - 0.05));
  EXPECT_EQ(gains.tracking_acceleration(reference, 0.5, 0.0), 1.0);   // 0.2 + 1.5 + 0.4: clipped
  EXPECT_EQ(gains.tracking_acceleration(reference, 1.5, 0.3), -1.0);  // 0.2 − 1.5 − 0.8: clipped
  EXPECT_DOUBLE_EQ(gains.hold_acceleration(0.2), -0.1 * 0.2);
  EXPECT_EQ(gains.hold_acceleration(-50.0), 1.0);  // 5 m/s²: clipped
  gains.max_acceleration = 0.01;
  EXPECT_EQ(gains.hold_acceleration(0.2), -0.01);
  EXPECT_DOUBLE_EQ(gains.hold_acceleration(0.05), -0.005);  // within the clip
}

TEST(MotionProfile, RejectsBadArgumentsNamingThemAndTheirValues) {
  const MotionProfile p = profile(0.0, 0.1, 0.2, 1.0);
  EXPECT_INVALID_ARGUMENT(p.evaluate(kNan), "t must be a time in s, got nan");
  EXPECT_INVALID_ARGUMENT(profile(0.0, 0.1, 0.0, 1.0).evaluate(1.0),
                          "motion.acceleration must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(profile(0.0, kNan, 0.2, 1.0).evaluate(1.0),
                          "motion.speed must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(profile(0.0, 0.1, 0.2, -1.0).evaluate(1.0),
                          "motion.distance must be >= 0 (inf: never stops), got -1");
  EXPECT_INVALID_ARGUMENT(profile(-kInf, 0.1, 0.2, 1.0).validate(),
                          "motion.start_time must be a time in s (inf: never moves), got -inf");

  const MotionGains gains;
  EXPECT_INVALID_ARGUMENT(gains.hold_acceleration(kNan), "velocity must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(gains.tracking_acceleration(MotionSample{kInf, 0, 0}, 0, 0),
                          "reference.position must be finite, got inf");
  EXPECT_INVALID_ARGUMENT(gains.tracking_acceleration(MotionSample{}, kNan, 0),
                          "position must be finite, got nan");
  MotionGains bad;
  bad.max_acceleration = 0.0;
  EXPECT_INVALID_ARGUMENT(bad.hold_acceleration(0.0),
                          "motion_gains.max_acceleration must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(bad.tracking_acceleration(MotionSample{}, 0.0, 0.0),
                          "motion_gains.max_acceleration must be a finite number > 0, got 0");
}

// The error the loop acts on is clamped to ±b: a robot 0.5 m behind asks for what one b behind
// asks for.
TEST(MotionGains, TheTrackingErrorIsClampedToTheBound) {
  MotionGains gains = MotionGains::cart_model_default();
  gains.tracking_error_bound = 0.05;
  const MotionSample reference{1.0, 0.1, 0.0};
  EXPECT_DOUBLE_EQ(gains.tracking_acceleration(reference, 0.5, 0.1), 3.0 * 0.05);
  EXPECT_DOUBLE_EQ(gains.tracking_acceleration(reference, 1.5, 0.1), -3.0 * 0.05);
  EXPECT_NEAR(gains.tracking_acceleration(reference, 0.98, 0.1), 3.0 * 0.02, 1e-15);
  gains.tracking_error_bound = 0.0;
  EXPECT_INVALID_ARGUMENT(gains.validate(),
                          "motion_gains.tracking_error_bound must be > 0 m (inf: no bound), got 0");
  EXPECT_NO_THROW(MotionGains::cart_model_default().validate());  // inf: no bound
}

// The waiting reference against its closed forms. A robot held at x = 0 in the cruise (v) from
// lag L = b/2 on: L[k+1] = L[k] + Ts·v·2(1 − L[k]/b), so b − L[k] = (b/2)(1 − 2vTs/b)^k, never
// above b; with the robot on time (L ≤ b/2) the reference is the profile's own.
TEST(MotionReference, AHeldRobotSeesTheLagApproachTheBoundGeometrically) {
  const double ts = 1e-3, b = 0.05, v = 0.1;
  MotionProfile p = profile(0.0, v, 1e6, kInf);  // cruising from the start (a ramp of 0.1 ms)
  MotionReference reference(p, b, ts);
  reference.start(0.0);
  // Robot on time: the profile's own samples.
  double x_ref = reference.update(0.0).position;
  EXPECT_EQ(x_ref, 0.0);
  for (int k = 1; k <= 5; ++k) {
    const MotionSample s = reference.update(p.evaluate(k * ts).position);
    EXPECT_EQ(s.position, p.evaluate(k * ts).position);
    EXPECT_EQ(reference.clock_rate(), 1.0);
  }
  // Now held at x = 0.
  MotionReference held(p, b, ts);
  held.start(0.0);
  held.update(0.0);
  double lag = 0.0;
  int k = 0;
  while (lag < 0.5 * b) {  // full rate: v·Ts per sample
    lag = held.update(0.0).position;
    ++k;
    ASSERT_LT(k, 1000);
  }
  const double ratio = 1.0 - 2.0 * v * ts / b;
  // From the first sample past b/2: one Euler step of the rate law per sample.
  double expected = lag;
  double worst = 0.0;
  for (int n = 0; n < 3000; ++n) {
    const MotionSample s = held.update(0.0);
    expected = expected + ts * v * std::clamp(2.0 * (1.0 - expected / b), 0.0, 1.0);
    worst = std::max(worst, std::abs(s.position - expected));
    EXPECT_LE(s.position, b);
    EXPECT_NEAR(s.velocity, v * held.clock_rate(), 1e-15);
  }
  EXPECT_LT(worst, 1e-12);
  // b − L decays by (1 − 2vTs/b) per sample: after 3000 samples from below b/2 + v·Ts ...
  EXPECT_NEAR(b - expected, (b - lag) * std::pow(ratio, 3000), 1e-12);
  EXPECT_GT(held.clock_rate(), 0.0);
  EXPECT_LT(held.clock_rate(), 1e-4);
}

// MotionReference evaluates its own profile, validated once at construction, without
// MotionProfile::evaluate's per-call checks: on a robot that follows it exactly (rate 1) each
// sample is the checked evaluate() at the same profile time plus the start, to the bit; over
// every phase of a trapezoid, a triangle and a backward profile.
TEST(MotionReference, OnTimeItIsTheCheckedProfileEvaluationToTheBit) {
  const double ts = 1e-3;
  for (const MotionProfile& p :
       {profile(0.3, 0.1, 0.2, 0.5), profile(0.0, 0.4, 0.5, 0.05), profile(0.2, -0.2, 0.3, 0.4)}) {
    MotionReference reference(p, 0.1, ts);
    const double start_position = 0.37;
    reference.start(start_position);
    // The profile's time is the rate-1 clock's sum of Ts's, as the reference advances it.
    double profile_time = 0.0;
    MotionSample expected = p.evaluate(p.start_time);
    MotionSample got = reference.update(start_position);
    for (int k = 0; k < 7000; ++k) {
      ASSERT_EQ(got.position, start_position + expected.position) << "sample " << k;
      ASSERT_EQ(got.velocity, expected.velocity) << "sample " << k;
      ASSERT_EQ(got.acceleration, expected.acceleration) << "sample " << k;
      ASSERT_EQ(reference.clock_rate(), 1.0);
      profile_time += ts;
      expected = p.evaluate(p.start_time + profile_time);
      got = reference.update(got.position);
    }
    EXPECT_EQ(expected.position, std::copysign(p.distance, p.speed)) << "not past the end";
  }
}

// Released after being held, the reference is at most b ahead: the robot catches up a bounded
// lag, not the distance the profile covered while it was held.
TEST(MotionReference, AfterAHoldTheReferenceIsAtMostTheBoundAhead) {
  const double ts = 1e-3, b = 0.05;
  const MotionProfile p = profile(1.0, 0.1, 0.2, kInf);
  MotionReference reference(p, b, ts);
  reference.start(0.3);
  for (int k = 0; k < 10000; ++k) {  // 10 s held at 0.3 m
    const MotionSample s = reference.update(0.3);
    EXPECT_LE(s.position - 0.3, b);
  }
  EXPECT_LT(reference.profile_time(), 2.0);  // the profile alone would be at 10 s
  EXPECT_TRUE(reference.waiting());
  // Backwards profiles wait the same way, mirrored.
  MotionReference backwards(profile(0.0, -0.1, 0.2, kInf), b, ts);
  backwards.start(0.0);
  for (int k = 0; k < 10000; ++k) EXPECT_GE(backwards.update(0.0).position, -b);
  EXPECT_INVALID_ARGUMENT(MotionReference(p, 0.0, ts),
                          "error_bound must be > 0 m (inf: never waits), got 0");
  MotionReference unbounded(p, kInf, ts);
  unbounded.start(0.0);
  for (int k = 0; k <= 3000; ++k) unbounded.update(0.0);
  EXPECT_NEAR(unbounded.update(0.0).position, p.evaluate(1.0 + 3.001).position, 1e-12);
}

MotionGains integral_gains() {
  MotionGains gains;
  gains.integral_gain = 0.5;  // s⁻³
  gains.integral_release_gain = 20.0;
  gains.integral_release_margin = 0.05;
  gains.max_push = 0.95;
  return gains;
}

// The load integral grows at k_i·e, linearly, up to max_push and stays there (held against an
// edge at the waiting reference's bound, e = b); it is off (stays 0) with k_i = 0.
TEST(LoadIntegrator, HeldAtTheBoundItGrowsAtKiTimesBThenStaysAtItsLimit) {
  const double ts = 1e-3, b = 0.3;
  LoadIntegrator integral(integral_gains(), ts);
  EXPECT_EQ(integral.value(), 0.0);
  for (int k = 1; k <= 10000; ++k) {
    integral.update(b, 0.0);
    ASSERT_NEAR(integral.value(), std::min(0.5 * b * k * ts, 0.95), 1e-12) << k;
  }
  EXPECT_EQ(integral.value(), 0.95);                       // reached at 0.95 / (0.5 · 0.3) = 6.33 s
  for (int k = 0; k < 100; ++k) integral.update(-b, 0.0);  // and back, symmetric
  EXPECT_NEAR(integral.value(), 0.95 - 0.5 * b * 0.1, 1e-12);
  MotionGains off = integral_gains();
  off.integral_gain = 0.0;
  LoadIntegrator none(off, ts);
  for (int k = 0; k < 1000; ++k) none.update(b, 0.3);
  EXPECT_EQ(none.value(), 0.0);
  LoadIntegrator negative(integral_gains(), ts);
  for (int k = 0; k < 10000; ++k) negative.update(-b, 0.0);
  EXPECT_EQ(negative.value(), -0.95);
}

// Released, it unwinds at k_u·(|ẋ − ẋ_ref| − m) while the robot runs ahead of the reference in
// the direction it pushes, to zero and not past it; an excess within the margin, or against its
// direction, does not release it.
TEST(LoadIntegrator, AReleasedRobotFasterThanItsReferenceUnwindsItToZero) {
  const double ts = 1e-3;
  LoadIntegrator integral(integral_gains(), ts);
  for (int k = 0; k < 10000; ++k) integral.update(0.3, 0.0);
  ASSERT_EQ(integral.value(), 0.95);
  for (int k = 0; k < 1000; ++k) integral.update(0.0, 0.05);  // at the margin: held
  EXPECT_EQ(integral.value(), 0.95);
  for (int k = 0; k < 1000; ++k) integral.update(0.0, -0.2);  // slower than asked: held
  EXPECT_EQ(integral.value(), 0.95);
  // 0.15 m/s ahead: 20 · (0.15 − 0.05) = 2 m/s² per s, to zero after 0.475 s, then zero.
  for (int k = 1; k <= 1000; ++k) {
    integral.update(0.0, 0.15);
    ASSERT_NEAR(integral.value(), std::max(0.0, 0.95 - 2.0 * k * ts), 1e-12) << k;
  }
  EXPECT_EQ(integral.value(), 0.0);
  // Pushing backwards, the release is a robot faster backwards than its reference.
  LoadIntegrator backwards(integral_gains(), ts);
  for (int k = 0; k < 1000; ++k) backwards.update(-0.3, 0.0);
  const double held = backwards.value();
  EXPECT_NEAR(held, -0.15, 1e-12);
  for (int k = 0; k < 10; ++k) backwards.update(0.0, 0.15);
  EXPECT_EQ(backwards.value(), held);
  for (int k = 0; k < 10; ++k) backwards.update(0.0, -0.15);
  EXPECT_NEAR(backwards.value(), held + 2.0 * 10 * ts, 1e-12);
}

TEST(LoadIntegrator, RejectsBadArgumentsNamingThemAndTheirValues) {
  MotionGains gains = integral_gains();
  gains.integral_gain = -1.0;
  EXPECT_INVALID_ARGUMENT(LoadIntegrator(gains, 1e-3),
                          "motion_gains.integral_gain must be a finite number >= 0, got -1");
  gains = integral_gains();
  gains.max_push = std::numeric_limits<double>::infinity();
  EXPECT_INVALID_ARGUMENT(LoadIntegrator(gains, 1e-3),
                          "motion_gains.max_push must be a finite number >= 0, got inf");
  gains = integral_gains();
  gains.integral_release_margin = -0.01;
  EXPECT_INVALID_ARGUMENT(
      LoadIntegrator(gains, 1e-3),
      "motion_gains.integral_release_margin must be a finite number >= 0, got -0.01");
  EXPECT_INVALID_ARGUMENT(LoadIntegrator(integral_gains(), 0.0),
                          "sample_time must be a finite number > 0, got 0");
  LoadIntegrator integral(integral_gains(), 1e-3);
  EXPECT_INVALID_ARGUMENT(integral.update(std::nan(""), 0.0), "error must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(integral.update(0.0, std::numeric_limits<double>::infinity()),
                          "velocity_excess must be finite, got inf");
}

}  // namespace
}  // namespace twowheel
