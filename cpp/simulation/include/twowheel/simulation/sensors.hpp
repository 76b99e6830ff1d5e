#pragma once
/// \file sensors.hpp
/// The robot's sensors in a run: the true state seen through seeded Gaussian noise and then
/// through the configured faults (frozen or NaN readings), as the controller receives it.

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "twowheel/control/controller.hpp"
#include "twowheel/core/types.hpp"

namespace twowheel {

/// Gaussian sensor noise, per coordinate, with its own seeded generator.
struct SensorNoise {
  Vector5 angle_std = Vector5::Zero();  ///< rad
  Vector5 rate_std = Vector5::Zero();   ///< rad/s
  std::uint64_t seed = 0;
  void validate() const;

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
  int coordinate = 1;  ///< index into q: 0 θw, 1 θ0 (the inclination sensor), 2..4 the arm
  double start_time = 0.0;                                     ///< s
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
  Sensors(const SensorNoise& noise, const std::vector<SensorFault>& faults);

  /// What the controller sees at time t (s) of the true q (5,) rad and q̇ (5,) rad/s: the noise
  /// added (angles first, then rates, one deviate each), then the faults applied in order.
  /// Call once per sample, in time order (it draws from the generator and holds readings).
  Measurement measure(double time, const Vector5& q, const Vector5& dq);

  /// What made a measurement non-finite, for SimulationError messages: "" if it is finite,
  /// else "; the measurement had q[1] = nan (sensor_faults[0]: nan on q[1] from 0.3 s to 0.5 s)".
  std::string non_finite_note(const Measurement& measurement) const;

 private:
  SensorNoise noise_;
  std::vector<SensorFault> faults_;
  NormalSource normal_;
  bool noisy_;
  // The last good reading of each coordinate (angle, rate): taken while no fault was active.
  Vector5 held_q_ = Vector5::Zero(), held_dq_ = Vector5::Zero();
  bool first_measurement_ = true;
};

}  // namespace twowheel
