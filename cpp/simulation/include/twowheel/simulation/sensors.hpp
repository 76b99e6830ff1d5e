#pragma once
/// \file sensors.hpp
/// The robot's sensors in a run: the true state seen through the sensors' biases, seeded
/// Gaussian noise, the encoders' quantization (and rates from their counts), a measurement
/// delay, and then through the configured faults (frozen or NaN readings), as the controller
/// receives it.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "twowheel/control/controller.hpp"
#include "twowheel/core/types.hpp"
#include "twowheel/observers/pseudo_differentiator.hpp"

namespace twowheel {

/// Gaussian sensor noise, per coordinate, with its own seeded generator.
struct SensorNoise {
  Vector5 angle_std = Vector5::Zero();  ///< rad
  Vector5 rate_std = Vector5::Zero();   ///< rad/s
  std::uint64_t seed = 0;
  void validate() const;
  /// The noise of the `realistic` sensors (SensorModel::realistic(), docs/controller.md): on the
  /// body (index 1) a MEMS IMU of the Bosch BMI088 class, rate_std = 0.014 °/s/√Hz over the
  /// 500 Hz Nyquist band of a 1 kHz sample = 5.5e-3 rad/s, angle_std = 1e-3 rad for the IMU's
  /// fused inclination; nothing on the encoders, whose error is their quantization.
  static SensorNoise realistic(std::uint64_t seed = 0);

  /// Every field once, in declaration order, as `visit("name", &SensorNoise::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("angle_std", &SensorNoise::angle_std);
    visit("rate_std", &SensorNoise::rate_std);
    visit("seed", &SensorNoise::seed);
  }
};

/// A sensor fault on one coordinate (its angle and its rate) during [start_time, end_time):
/// `freeze` holds the last measurement before the fault (the sensor's first reading if the
/// fault starts at t = 0); `nan` feeds NaN to the controller. The noise sequence of the other
/// coordinates is the same with and without faults.
struct SensorFault {
  enum class Mode { freeze, nan };
  int coordinate = 1;       ///< index into q: 0 θw, 1 θ0 (the inclination sensor), 2..4 the arm
  double start_time = 0.0;  ///< s
  double end_time = std::numeric_limits<double>::infinity();  ///< s
  Mode mode = Mode::freeze;
  bool active(double t) const { return t >= start_time && t < end_time; }
  /// Throws std::invalid_argument naming `name`.field, the expected form and the value.
  void validate(const std::string& name) const;

  /// Every field once, in declaration order, as `visit("name", &SensorFault::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("coordinate", &SensorFault::coordinate);
    visit("start_time", &SensorFault::start_time);
    visit("end_time", &SensorFault::end_time);
    visit("mode", &SensorFault::mode);
  }
};

/// What the sensors are, per coordinate of q = (θw, θ0, θ1, θ2, θ3), besides their noise
/// (SensorNoise): the default is ideal sensors (the paper reproduction). In the order applied:
/// the true angle plus `angle_bias` and the noise, quantized to `encoder_counts` per revolution
/// (the nearest count); the rate either the true rate plus `rate_bias` and the noise or, with
/// `rates_from_counts`, the pseudo-derivative (s·g/(s+g), g = `rate_cutoff`) of the quantized
/// angle; then everything `delay` old.
struct SensorModel {
  static constexpr double kIdeal = std::numeric_limits<double>::infinity();
  /// Counts per revolution of each coordinate's encoder, (5,); a whole number > 0, or inf for an
  /// angle that is not quantized. Index 1 is the body's inclination (an IMU, not an encoder).
  Vector5 encoder_counts = Vector5::Constant(kIdeal);
  /// Rates of the quantized coordinates (finite encoder_counts) from their counts through a
  /// pseudo-differentiator, as an encoder gives positions only; false: measured rates.
  bool rates_from_counts = false;
  /// g of that pseudo-differentiator, rad/s, below the Nyquist rate π / Ts.
  double rate_cutoff = 300.0;
  Vector5 angle_bias = Vector5::Zero();  ///< constant offset of each angle, rad (the IMU's: 1)
  Vector5 rate_bias = Vector5::Zero();   ///< constant offset of each rate, rad/s (the gyro's: 1)
  /// How old the measurement is when the controller gets it, s: 0 or a whole number of samples
  /// of the controller's Ts (until then it gets the first measurement).
  double delay = 0.0;

  /// Throws std::invalid_argument naming `sensors.<field>` and the value; `sample_time` (s)
  /// is the controller's Ts, which bounds rate_cutoff and divides delay.
  void validate(double sample_time) const;
  /// Whether every sensor is ideal (no quantization, bias or delay).
  bool ideal() const;
  /// A real robot's sensors (docs/controller.md, "Sensors"): 17-bit encoders (131072 counts per
  /// revolution) on the four motors, their rates from the counts through a 300 rad/s
  /// pseudo-differentiator; the body's IMU with a gyro bias of 8.7e-4 rad/s (0.05 °/s: a BMI088
  /// class gyro's 0.015 °/s/K offset drift over about 3 K after a start-up calibration) and an
  /// inclination bias of 1e-3 rad (a level calibration to 0.06°); no delay. Its noise:
  /// SensorNoise::realistic().
  static SensorModel realistic();

  /// Every field once, in declaration order, as `visit("name", &SensorModel::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("encoder_counts", &SensorModel::encoder_counts);
    visit("rates_from_counts", &SensorModel::rates_from_counts);
    visit("rate_cutoff", &SensorModel::rate_cutoff);
    visit("angle_bias", &SensorModel::angle_bias);
    visit("rate_bias", &SensorModel::rate_bias);
    visit("delay", &SensorModel::delay);
  }
};

/// The angle (rad) an encoder of `counts` per revolution reports for `angle` (rad): the nearest
/// multiple of 2π / counts; `angle` itself when counts is inf.
double quantize_angle(double angle, double counts);

/// "freeze" or "nan".
const char* to_string(SensorFault::Mode mode);

/// "q[0]".."q[4]" for i = 0..4 and "dq[0]".."dq[4]" for i = 5..9: entry i of the state (q, q̇).
const char* state_entry_name(int i);

/// Standard normal deviates from mt19937_64 by Box–Muller: unlike std::normal_distribution,
/// whose algorithm each standard library chooses, the sequence is the same everywhere.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The sensors of one run: holds its own copy of the noise and the faults, the generator and
/// the last good readings, so a run's measurements depend on nothing the caller may change.
class Sensors {
 public:
  /// `model` (checked with `sample_time`, the controller's Ts in s) defaults to ideal sensors.
  Sensors(const SensorNoise& noise, const std::vector<SensorFault>& faults,
          const SensorModel& model = SensorModel{}, double sample_time = 1e-3);

  /// What the controller sees at time t (s) of the true q (5,) rad and q̇ (5,) rad/s: the noise
  /// added (angles first, then rates, one deviate each), then the faults applied in order.
  /// Call once per sample, in time order (it draws from the generator and holds readings).
  /// With a SensorModel: the biases, noise, quantization, rates from counts and delay first
  /// (SensorModel), the faults on what the controller gets at `time`.
  Measurement measure(double time, const Vector5& q, const Vector5& dq);

  /// What made a measurement non-finite, for SimulationError messages: "" if it is finite,
  /// else "; the measurement had q[1] = nan (sensor_faults[0]: nan on q[1] from 0.3 s to 0.5 s)".
  std::string non_finite_note(const Measurement& measurement) const;

 private:
  SensorNoise noise_;
  std::vector<SensorFault> faults_;
  NormalSource normal_;
  bool noisy_;
  SensorModel model_;
  bool ideal_model_;
  long delay_samples_ = 0;
  std::array<std::optional<PseudoDifferentiator>, 5> rate_filters_;
  // The last delay_samples_ + 1 readings as a ring (sized once: a run allocates nothing per
  // sample); next_ is where the newest goes, and after it the oldest is delay_samples_ on.
  std::vector<Measurement> pending_;
  long next_ = 0, recorded_ = 0;
  // The last good reading of each coordinate (angle, rate): taken while no fault was active.
  Vector5 held_q_ = Vector5::Zero(), held_dq_ = Vector5::Zero();
  bool first_measurement_ = true;
};

}  // namespace twowheel
