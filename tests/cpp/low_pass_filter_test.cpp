// The observers' discrete first-order low-pass g/(s + g): its exact zero-order-hold
// discretization (step response, pole, DC gain) and its argument checks.

#include "twowheel/observers/low_pass_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>

#include "expect_invalid_argument.hpp"
#include "test_support.hpp"

namespace twowheel {
namespace {

constexpr double kGain = 30.0, kTs = 1e-3;  // the paper's g_ob, Ts
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LowPassFilter, PoleIsTheExponentialOfMinusGainTimesSampleTime) {
  const LowPassFilter filter(kGain, kTs);
  EXPECT_EQ(filter.pole(), std::exp(-kGain * kTs));
  EXPECT_EQ(filter.gain(), kGain);
  EXPECT_EQ(filter.sample_time(), kTs);
}

// The continuous filter's unit step response is 1 − e^{−g t}; for an input held over each
// sample the discretization has no error at the sample instants t = k·Ts.
TEST(LowPassFilter, StepResponseIsOneMinusExpOfMinusGainTimesTimeAtTheSamples) {
  for (const double gain : {1.0, kGain, 60.0, 0.5 / kTs}) {
    LowPassFilter filter(gain, kTs);
    double worst = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      const double output = filter.update(1.0);
      worst = std::max(worst, std::abs(output - (1.0 - std::exp(-gain * k * kTs))));
    }
    EXPECT_LE(worst, 1e-13) << "g = " << gain << " rad/s";
  }
}

// Scaled and offset: y[k] = u + (y0 − u)·a^k from any start, any step height.
TEST(LowPassFilter, ResponseFromAnyStartDecaysByThePoleEachSample) {
  LowPassFilter filter(kGain, kTs);
  const double start = -3.0, input = 2.5;
  filter.reset(start);
  EXPECT_EQ(filter.output(), start);
  for (int k = 1; k <= 200; ++k) {
    filter.update(input);
    EXPECT_NEAR(filter.output(), input + (start - input) * std::pow(filter.pole(), k), 1e-13)
        << "sample " << k;
  }
}

// DC gain 1: a constant input is a fixed point, reached as the step response says.
TEST(LowPassFilter, DcGainIsOne) {
  LowPassFilter filter(kGain, kTs);
  filter.reset(7.0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(filter.update(7.0), 7.0);
  filter.reset();
  EXPECT_EQ(filter.output(), 0.0);
  for (int k = 0; k < 5000; ++k) filter.update(-4.0);  // 150 time constants
  EXPECT_NEAR(filter.output(), -4.0, 1e-12);
}

// The discrete transfer function (1 − a) z / (z − a) at z = e^{jωTs}, against a sinusoid's
// steady-state amplitude through the recursion (cos on the samples). At the corner, g·Ts = 0.03,
// it is 0.70639: 0.1 % below the continuous filter's 1/√2.
TEST(LowPassFilter, SinusoidalGainIsThatOfTheDiscretePole) {
  const double omega = kGain;  // at the corner
  LowPassFilter filter(kGain, kTs);
  const double a = filter.pole();
  const int period = static_cast<int>(std::lround(2.0 * testing::kPi / (omega * kTs)));
  const double w = 2.0 * testing::kPi / (period * kTs);  // a whole number of samples per period
  double amplitude = 0.0;
  for (int k = 0; k < 40 * period; ++k) {
    const double y = filter.update(std::cos(w * k * kTs));
    if (k >= 39 * period) amplitude = std::max(amplitude, std::abs(y));
  }
  const double expected = (1.0 - a) / std::abs(std::polar(1.0, w * kTs) - a);
  // The peak over the samples of the last period misses the true peak by at most the phase
  // step wTs: |cos| ≥ cos(wTs/2) of the amplitude.
  EXPECT_LE(amplitude, expected * (1.0 + 1e-12));
  EXPECT_GE(amplitude, expected * std::cos(0.5 * w * kTs) * (1.0 - 1e-12));
}

TEST(LowPassFilter, RejectsBadTimingNamingTheArgumentAndTheValue) {
  EXPECT_INVALID_ARGUMENT(LowPassFilter(0.0, kTs), "gain must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(LowPassFilter(-1.0, kTs), "gain must be a finite number > 0, got -1");
  EXPECT_INVALID_ARGUMENT(LowPassFilter(kNan, kTs), "gain must be a finite number > 0, got nan");
  EXPECT_INVALID_ARGUMENT(LowPassFilter(kGain, 0.0),
                          "sample_time must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(LowPassFilter(kGain, kInf),
                          "sample_time must be a finite number > 0, got inf");
  EXPECT_INVALID_ARGUMENT(
      LowPassFilter(600.0, kTs),
      "gain * sample_time must be <= 0.5 (gain = 600 rad/s, sample_time = 0.001 s), got 0.6");
  EXPECT_NO_THROW(LowPassFilter(500.0, kTs));  // g·Ts = 0.5 exactly is allowed
}

TEST(LowPassFilter, ResetRejectsANonFiniteOutput) {
  LowPassFilter filter(kGain, kTs);
  filter.reset(1.0);
  EXPECT_INVALID_ARGUMENT(filter.reset(kNan), "output must be finite, got nan");
  EXPECT_EQ(filter.output(), 1.0);  // unchanged by the refused reset
}

}  // namespace
}  // namespace twowheel
