#include "twowheel/observers/disturbance_observer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "motor_plant.hpp"
#include "twowheel/control/acceleration_controller.hpp"

namespace twowheel {
namespace {

using testing::MotorPlant;

constexpr double kGain = 30.0, kTs = 1e-3, kInertia = 0.69, kKt = 2.0;

TEST(DisturbanceObserver, StepLoadIsEstimatedWithTimeConstantOneOverGain) {
  DisturbanceObserver dob(kGain, kInertia, kKt, kTs);
  MotorPlant motor{kInertia, kKt, kTs};
  dob.reset(motor.velocity);
  const double load = 2.0;
  const int step_at = 100;
  double worst_unloaded = 0.0, drive_amplitude = 0.0;
  double at_tau = 0.0, at_five_tau = 0.0;
  const int tau_samples = static_cast<int>(std::lround(1.0 / (kGain * kTs)));  // 33 (33.3 ms)
  for (int k = 0; k < 400; ++k) {
    const double current = 0.3 * std::sin(2.0 * M_PI * 2.0 * k * kTs);  // an arbitrary drive
    drive_amplitude = std::max(drive_amplitude, std::abs(kKt * current));
    motor.step(current, k >= step_at ? load : 0.0);
    const double estimate = dob.update(current, motor.velocity);
    const int since = k + 1 - step_at;  // samples of load seen by this update
    if (since <= 0) worst_unloaded = std::max(worst_unloaded, std::abs(estimate));
    if (since == tau_samples) at_tau = estimate / load;
    if (since == 5 * tau_samples) at_five_tau = estimate / load;
  }
  const double expected_at_tau = 1.0 - std::exp(-kGain * kTs * tau_samples);
  std::printf(
      "unloaded |estimate| <= %.3g N·m; at 1/g: %.4f of the load (continuous 0.6321), "
      "at 5/g: %.4f\n",
      worst_unloaded, at_tau, at_five_tau);
  EXPECT_LE(worst_unloaded, 1e-9 * drive_amplitude);
  EXPECT_NEAR(at_tau, 1.0 - std::exp(-1.0), 0.02);
  EXPECT_NEAR(at_tau, expected_at_tau, 1e-12);  // exact at the samples
  EXPECT_GE(at_five_tau, 0.99);
}

struct LoopResult {
  double error_at_step;  // acceleration error over the first loaded sample, rad/s²
  double error_at_tau;   // … after 1/g
  double error_at_five_tau;
};

LoopResult run_acceleration_loop(bool compensate, double plant_inertia, double gain, int samples,
                                 double* final_velocity = nullptr) {
  const double ts = kTs;
  AccelerationController control(DisturbanceObserver(gain, kInertia, kKt, ts),
                                 AccelerationController::kNoLimit, compensate);
  MotorPlant motor{plant_inertia, kKt, ts};
  control.reset(motor.velocity);
  const double load = 2.0;
  const int tau = static_cast<int>(std::lround(1.0 / (gain * ts)));
  LoopResult r{0, 0, 0};
  for (int k = 0; k < samples; ++k) {
    const double reference = 1.5 * std::cos(2.0 * M_PI * k * ts);  // rad/s²
    const double current = control.update(reference, motor.velocity);
    const double achieved = motor.step(current, k >= 10 ? load : 0.0);
    const double error = reference - achieved;
    if (k == 10) r.error_at_step = error;
    if (k == 10 + tau) r.error_at_tau = error;
    if (k == 10 + 5 * tau) r.error_at_five_tau = error;
    if (!std::isfinite(motor.velocity) || std::abs(motor.velocity) > 1e12) break;
  }
  if (final_velocity) *final_velocity = motor.velocity;
  return r;
}

TEST(AccelerationController, StepLoadErrorDecaysAtTheObserverRateAndPersistsWithoutIt) {
  const LoopResult with = run_acceleration_loop(true, kInertia, kGain, 400);
  const LoopResult without = run_acceleration_loop(false, kInertia, kGain, 400);
  const double load_acceleration = 2.0 / kInertia;
  std::printf(
      "acceleration error after the step: with DOB %.4f → %.4f (1/g) → %.5f (5/g) rad/s²;"
      " without %.4f → %.4f → %.4f\n",
      with.error_at_step, with.error_at_tau, with.error_at_five_tau, without.error_at_step,
      without.error_at_tau, without.error_at_five_tau);
  EXPECT_NEAR(with.error_at_step, load_acceleration, 1e-9);
  EXPECT_NEAR(with.error_at_tau / with.error_at_step, std::exp(-1.0), 0.02);
  EXPECT_LE(std::abs(with.error_at_five_tau), 0.01 * load_acceleration);
  EXPECT_NEAR(without.error_at_step, load_acceleration, 1e-9);
  EXPECT_NEAR(without.error_at_five_tau, load_acceleration, 1e-9);  // nothing removes it
}

TEST(AccelerationController, StaysStableUpToTheStatedInertiaMismatch) {
  // At g·Ts = 0.5 the documented bound is Mn/M < 2 / (1 − e^{−0.5}) = 5.08.
  const double gain = 0.5 / kTs;
  double velocity = 0.0;
  run_acceleration_loop(true, kInertia / 4.5, gain, 300, &velocity);
  EXPECT_LT(std::abs(velocity), 1e3);
  run_acceleration_loop(true, kInertia / 5.5, gain, 300, &velocity);
  EXPECT_FALSE(std::abs(velocity) < 1e6) << "expected divergence past the bound";
}

// A motor whose torque constant is Kt = Ktn + ΔKt, with no load and J = Mn, under the constant
// acceleration reference kConstantReference; returns the last sample's acceleration, and the
// current and the observer's estimate at it.
constexpr double kConstantReference = 1.5;  // rad/s²

struct TorqueConstantRun {
  double acceleration, current, estimate;
};

TorqueConstantRun run_torque_constant_mismatch(double torque_constant, double gain, bool compensate,
                                               int samples) {
  AccelerationController control(DisturbanceObserver(gain, kInertia, kKt, kTs),
                                 AccelerationController::kNoLimit, compensate);
  MotorPlant motor{kInertia, torque_constant, kTs};
  control.reset(motor.velocity);
  TorqueConstantRun r{0.0, 0.0, 0.0};
  for (int k = 0; k < samples; ++k) {
    r.current = control.update(kConstantReference, motor.velocity);
    r.acceleration = motor.step(r.current, 0.0);
    r.estimate = control.observer().estimate();
    if (!std::isfinite(motor.velocity) || std::abs(motor.velocity) > 1e12) break;
  }
  return r;
}

TEST(AccelerationController, ATorqueConstantMismatchIsTheDisturbanceMinusDeltaKtI) {
  // (41)-(45): τ_dis = τ_l + ΔM q̈ − ΔKt I. With no load and J = Mn, what the observer sees is
  // −ΔKt·I, and feeding it back makes the motor follow q̈_ref as if Kt were Ktn; without it the
  // plain feed-forward I = Mn q̈_ref / Ktn gives q̈ = (Kt/Ktn) q̈_ref.
  const double reference = kConstantReference;
  for (const double ratio : {0.7, 1.4}) {
    const double kt = ratio * kKt, delta_kt = kt - kKt;
    const TorqueConstantRun with = run_torque_constant_mismatch(kt, kGain, true, 400);
    EXPECT_NEAR(with.acceleration, reference, 1e-3 * reference) << "Kt/Ktn = " << ratio;
    // The estimate lags the current by the observer's filter; the current is constant by now.
    EXPECT_NEAR(with.estimate, -delta_kt * with.current, 1e-3 * std::abs(delta_kt * with.current))
        << "Kt/Ktn = " << ratio;
    EXPECT_NEAR(with.current, kInertia * reference / kt, 1e-3 * with.current);
    const TorqueConstantRun without = run_torque_constant_mismatch(kt, kGain, false, 5);
    EXPECT_NEAR(without.acceleration, ratio * reference, 1e-12) << "Kt/Ktn = " << ratio;
  }
  // Kt/Ktn scales the loop as Mn/M does (the inertia test above): the same bound at g·Ts = 0.5.
  const double gain = 0.5 / kTs;
  EXPECT_TRUE(std::abs(run_torque_constant_mismatch(4.5 * kKt, gain, true, 300).acceleration -
                       reference) < 1e-3);
  EXPECT_FALSE(std::abs(run_torque_constant_mismatch(5.5 * kKt, gain, true, 300).acceleration) <
               1e6)
      << "expected divergence past the bound";
}

TEST(AccelerationController, SaturatesAndTellsTheObserverTheAppliedCurrent) {
  AccelerationController control(DisturbanceObserver(kGain, kInertia, kKt, kTs), 1.0);
  control.reset(0.0);
  EXPECT_EQ(control.update(100.0, 0.0), 1.0);
  EXPECT_TRUE(control.saturated());
  EXPECT_EQ(control.update(-100.0, 0.0), -1.0);
  EXPECT_FALSE(control.update(0.1, 0.0) != control.current());
}

TEST(DisturbanceObserver, RejectsBadParametersNamingThem) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  struct Case {
    double gain, inertia, kt, ts;
    const char* expected;
  } cases[] = {
      {0.0, 1, 1, 1e-3, "gain must be a finite number > 0, got 0"},
      {-30, 1, 1, 1e-3, "gain must be a finite number > 0, got -30"},
      {nan, 1, 1, 1e-3, "gain must be a finite number > 0, got nan"},
      {30, 1, 1, 0.0, "sample_time must be a finite number > 0, got 0"},
      {30, 1, 1, inf, "sample_time must be a finite number > 0, got inf"},
      {600, 1, 1, 1e-3, "gain * sample_time must be <= 0.5"},
      {30, 0.0, 1, 1e-3, "nominal_inertia must be a finite number > 0, got 0"},
      {30, 1, -inf, 1e-3, "nominal_torque_constant must be a finite number > 0, got -inf"},
  };
  for (const Case& c : cases) {
    try {
      DisturbanceObserver(c.gain, c.inertia, c.kt, c.ts);
      ADD_FAILURE() << "accepted: " << c.expected;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.expected, 0), 0u) << e.what();
    }
  }
  DisturbanceObserver dob(kGain, kInertia, kKt, kTs);
  EXPECT_THROW(dob.update(nan, 0.0), std::invalid_argument);
  EXPECT_THROW(dob.update(0.0, inf), std::invalid_argument);
  EXPECT_THROW(AccelerationController(dob, 0.0), std::invalid_argument);
  EXPECT_THROW(AccelerationController(dob, nan), std::invalid_argument);
}

}  // namespace
}  // namespace twowheel
