// The sensor model of a run (SensorModel, Sensors): encoders quantize to their counts, rates
// from counts are the pseudo-derivative of the quantized angle, biases add, a delay of d
// samples returns the reading taken d samples before; ideal by default (the measurement is the
// true state); and every bad field is refused naming it and its value.

#include "twowheel/simulation/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "test_support.hpp"

namespace twowheel {
namespace {

constexpr double kTs = 1e-3;
using testing::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

Vector5 state(double base) {
  Vector5 v;
  v << base, 0.5 * base + 0.01, -base, 2.0 * base, 0.3;
  return v;
}

TEST(SensorModel, DefaultIsIdealAndMeasuresTheTrueState) {
  const SensorModel model;
  EXPECT_TRUE(model.ideal());
  Sensors sensors(SensorNoise{}, {}, model, kTs);
  for (int k = 0; k < 10; ++k) {
    const Measurement m = sensors.measure(k * kTs, state(0.1 * k), state(-0.2 * k));
    EXPECT_EQ(m.q, state(0.1 * k));
    EXPECT_EQ(m.dq, state(-0.2 * k));
  }
}

// A 17-bit encoder reports the nearest multiple of 2π/131072 = 4.79e-5 rad: within half a
// count of the angle, and each reported value a whole number of counts.
TEST(SensorModel, EncodersQuantizeToTheNearestCount) {
  const double counts = 131072.0, step = 2.0 * kPi / counts;
  EXPECT_NEAR(step, 4.7937e-5, 1e-9);
  for (int i = -2000; i <= 2000; ++i) {
    const double angle = 1.234567e-4 * i + 0.3 * std::sin(i);
    const double reported = quantize_angle(angle, counts);
    EXPECT_LE(std::abs(reported - angle), 0.5 * step * (1.0 + 1e-9));
    EXPECT_NEAR(reported / step, std::round(reported / step), 1e-6);
  }
  EXPECT_EQ(quantize_angle(0.123, kInf), 0.123);
  EXPECT_EQ(quantize_angle(0.4 * step, counts), 0.0);
  EXPECT_EQ(quantize_angle(0.6 * step, counts), step);
}

// Rates from counts: for a joint turning at a constant rate ω the encoder's reported angle is
// the quantized ramp; its pseudo-derivative (g = 300 rad/s) approaches ω within the count's
// kick δ·(1 − a)/Ts, and the rates of the unquantized coordinates stay measured.
TEST(SensorModel, RatesFromCountsArePseudoDerivativesOfTheCounts) {
  SensorModel model;
  model.encoder_counts[0] = 131072.0;
  model.rates_from_counts = true;
  model.rate_cutoff = 300.0;
  Sensors sensors(SensorNoise{}, {}, model, kTs);
  PseudoDifferentiator reference(300.0, kTs);
  const double omega = 0.5;  // rad/s: 10.4 counts per sample
  for (int k = 0; k < 500; ++k) {
    Vector5 q = Vector5::Zero(), dq = Vector5::Constant(0.25);
    q[0] = omega * k * kTs + 0.01;
    dq[0] = omega;
    const Measurement m = sensors.measure(k * kTs, q, dq);
    const double counted = quantize_angle(q[0], 131072.0);
    EXPECT_EQ(m.q[0], counted);
    if (k == 0) reference.reset(counted);
    EXPECT_DOUBLE_EQ(m.dq[0], reference.update(counted)) << k;
    EXPECT_EQ(m.dq[1], 0.25);  // not an encoder: its measured rate
    if (k > 100) {
      const double kick = 2.0 * kPi / 131072.0 * (1.0 - reference.pole()) / kTs;
      EXPECT_NEAR(m.dq[0], omega, kick) << k;
    }
  }
}

TEST(SensorModel, BiasesAddToTheAnglesAndRates) {
  SensorModel model;
  model.angle_bias[1] = 1e-3;
  model.rate_bias[1] = -2e-3;
  EXPECT_FALSE(model.ideal());
  Sensors sensors(SensorNoise{}, {}, model, kTs);
  const Measurement m = sensors.measure(0.0, state(0.1), state(0.2));
  Vector5 q = state(0.1), dq = state(0.2);
  q[1] += 1e-3;
  dq[1] += -2e-3;
  EXPECT_EQ(m.q, q);
  EXPECT_EQ(m.dq, dq);
}

// A delay of d samples: the reading at sample k is the state of sample k − d (the first one
// until then); the time is the sample's own.
TEST(SensorModel, ADelayOfDSamplesReturnsTheReadingDSamplesOld) {
  for (const int d : {1, 3}) {
    SensorModel model;
    model.delay = d * kTs;
    Sensors sensors(SensorNoise{}, {}, model, kTs);
    for (int k = 0; k < 20; ++k) {
      const Measurement m = sensors.measure(k * kTs, state(k), state(-k));
      const int old = std::max(0, k - d);
      EXPECT_EQ(m.q, state(old)) << d << " " << k;
      EXPECT_EQ(m.dq, state(-old)) << d << " " << k;
      EXPECT_EQ(m.time, k * kTs);
    }
  }
}

std::string message_of(const SensorModel& model, double sample_time = kTs) {
  try {
    model.validate(sample_time);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(SensorModel, BadFieldsAreRefusedNamingTheFieldAndTheValue) {
  SensorModel model;
  EXPECT_EQ(message_of(model), "");
  model.encoder_counts[2] = 0.0;
  EXPECT_EQ(message_of(model),
            "sensors.encoder_counts[2] must be a whole number of counts per revolution > 0, or "
            "inf (not quantized), got 0");
  model.encoder_counts[2] = -4096.0;
  EXPECT_NE(message_of(model).find("got -4096"), std::string::npos);
  model.encoder_counts[2] = 1000.5;
  EXPECT_NE(message_of(model).find("got 1000.5"), std::string::npos);
  model = SensorModel{};
  model.rate_cutoff = 3200.0;
  EXPECT_EQ(message_of(model),
            "sensors.rate_cutoff must be below the Nyquist rate pi / sample_time = "
            "3141.592653589793 rad/s (sample_time = 0.001 s), got 3200 rad/s");
  model = SensorModel{};
  model.delay = 1.5e-3;
  EXPECT_EQ(message_of(model),
            "sensors.delay must be a whole number of samples of sample_time = 0.001 s (at most "
            "1e6), got 0.0015 s (1.5 samples)");
  model.delay = -1e-3;
  EXPECT_EQ(message_of(model), "sensors.delay must be a finite number >= 0, got -0.001");
  model = SensorModel{};
  model.angle_bias[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of(model), "sensors.angle_bias[1] must be finite, got nan");
  SensorNoise noise;
  noise.rate_std[1] = -1e-3;
  try {
    noise.validate();
    ADD_FAILURE() << "negative noise accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "noise.rate_std must be >= 0 (rad, rad/s), got -0.001 at index 1");
  }
  EXPECT_THROW(Sensors(SensorNoise{}, {}, model, kTs), std::invalid_argument);
}

TEST(SensorModel, RealisticIsSeventeenBitEncodersOnTheMotorsAndAnImuOnTheBody) {
  const SensorModel model = SensorModel::realistic();
  EXPECT_EQ(message_of(model), "");
  for (const int joint : {0, 2, 3, 4}) EXPECT_EQ(model.encoder_counts[joint], 131072.0);
  EXPECT_TRUE(std::isinf(model.encoder_counts[1]));
  EXPECT_TRUE(model.rates_from_counts);
  EXPECT_NEAR(model.rate_bias[1], 0.05 * kPi / 180.0, 1e-15);
  const SensorNoise noise = SensorNoise::realistic(7);
  EXPECT_NEAR(noise.rate_std[1], 0.014 * kPi / 180.0 * std::sqrt(500.0), 1e-15);
  EXPECT_EQ(noise.seed, 7u);
  EXPECT_EQ(noise.angle_std[0], 0.0);
}

}  // namespace
}  // namespace twowheel
