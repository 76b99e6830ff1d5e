// The pseudo-differentiator s·g/(s + g) against its closed forms: a ramp's derivative
// c (1 − e^{−g t}) at the samples, the sampled frequency response, a quantization step's kick,
// and its argument checks (the cut-off below the Nyquist rate).

#include "twowheel/observers/pseudo_differentiator.hpp"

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

constexpr double kTs = 1e-3;
using testing::kPi;

// For u = c·t from rest the backward difference is exactly c every sample, so the output is
// the low-pass's step response to c: c (1 − a^k) = c (1 − e^{−g k Ts}), without error.
TEST(PseudoDifferentiator, RampGivesItsSlopeThroughTheFirstOrderLag) {
  for (const double cutoff : {30.0, 100.0, 300.0, 3000.0}) {
    PseudoDifferentiator d(cutoff, kTs);
    const double slope = 0.7;
    d.reset(0.0);
    double worst = 0.0;
    for (int k = 1; k <= 1000; ++k) {
      const double y = d.update(slope * k * kTs);
      worst = std::max(worst, std::abs(y - slope * (1.0 - std::exp(-cutoff * k * kTs))));
    }
    EXPECT_LT(worst, 1e-12) << cutoff;
  }
}

// The discrete transfer function is (1 − a)(1 − z⁻¹) / (Ts (1 − a z⁻¹)); at a sinusoid of
// ω the steady output's amplitude and phase are its value at z = e^{jωTs}; for ω ≪ 1/Ts it
// approaches the continuous jω g/(jω + g).
TEST(PseudoDifferentiator, SinusoidResponseIsItsTransferFunction) {
  const double cutoff = 100.0;
  for (const double omega : {5.0, 50.0, 100.0, 400.0}) {
    PseudoDifferentiator d(cutoff, kTs);
    d.reset(0.0);
    const double a = std::exp(-cutoff * kTs);
    const std::complex<double> z = std::polar(1.0, omega * kTs);
    const std::complex<double> h = (1.0 - a) * (1.0 - 1.0 / z) / (kTs * (1.0 - a / z));
    double worst = 0.0;
    for (int k = 1; k <= 4000; ++k) {
      const double y = d.update(std::sin(omega * k * kTs));
      if (k > 2000) {  // the transient a^k is below 1e-80 by then
        const double expected = std::abs(h) * std::sin(omega * k * kTs + std::arg(h));
        worst = std::max(worst, std::abs(y - expected));
      }
    }
    EXPECT_LT(worst, 1e-9 * std::abs(h) + 1e-12) << omega;
    const std::complex<double> continuous =
        std::complex<double>(0.0, omega) * cutoff / (std::complex<double>(0.0, omega) + cutoff);
    EXPECT_NEAR(std::abs(h), std::abs(continuous), 0.03 * std::abs(continuous)) << omega;
  }
}

// One encoder count δ appearing in the input kicks the output by δ (1 − a)/Ts (≈ δ g), where
// the raw difference would give δ/Ts; the kick then decays as a^k.
TEST(PseudoDifferentiator, AQuantizationStepKicksByStepTimesOneMinusPoleOverTs) {
  const double cutoff = 300.0, count = 2.0 * kPi / 131072.0;
  PseudoDifferentiator d(cutoff, kTs);
  d.reset(0.0);
  const double a = d.pole();
  EXPECT_DOUBLE_EQ(d.update(count), count * (1.0 - a) / kTs);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(d.update(count), count * (1.0 - a) / kTs * std::pow(a, k), 1e-15);
  }
}

// The message names the argument, the bound and the value.
std::string message_of(double cutoff, double sample_time) {
  try {
    PseudoDifferentiator d(cutoff, sample_time);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(PseudoDifferentiator, CutoffMustBePositiveAndBelowTheNyquistRate) {
  EXPECT_EQ(message_of(0.0, kTs), "cutoff must be a finite number > 0, got 0");
  EXPECT_EQ(message_of(3141.6, kTs),
            "cutoff must be below the Nyquist rate pi / sample_time = 3141.592653589793 rad/s "
            "(sample_time = 0.001 s), got 3141.6 rad/s");
  EXPECT_EQ(message_of(100.0, 0.0), "sample_time must be a finite number > 0, got 0");
  EXPECT_EQ(message_of(3141.0, kTs), "");
  PseudoDifferentiator d(100.0, kTs);
  EXPECT_INVALID_ARGUMENT(d.reset(std::numeric_limits<double>::quiet_NaN()),
                          "input must be finite, got nan");
}

}  // namespace
}  // namespace twowheel
