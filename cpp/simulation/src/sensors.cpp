#include "twowheel/simulation/sensors.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void SensorNoise::validate() const {
  require_finite(angle_std, "noise.angle_std");
  require_finite(rate_std, "noise.rate_std");
  for (int i = 0; i < 5; ++i) {
    for (const auto& [values, name] : {std::pair{&angle_std, "noise.angle_std"},
                                       std::pair{&rate_std, "noise.rate_std"}}) {
      if ((*values)[i] < 0.0) {
        throw std::invalid_argument(std::string(name) + " must be >= 0 (rad, rad/s), got " +
                                    format_value((*values)[i]) + " at index " +
                                    std::to_string(i));
      }
    }
  }
}

const char* to_string(SensorFault::Mode mode) {
  return mode == SensorFault::Mode::nan ? "nan" : "freeze";
}

void SensorFault::validate(const std::string& name) const {
  const std::string prefix = name.empty() ? "" : name + ".";
  if (coordinate < 0 || coordinate > 4) {
    throw std::invalid_argument(prefix + "coordinate must be an index of q in 0..4, got " +
                                std::to_string(coordinate));
  }
  require_non_negative(start_time, (prefix + "start_time").c_str());
  if (!(end_time > start_time)) {  // inf is allowed: until the end of the run
    throw std::invalid_argument(prefix + "end_time must be > start_time (" +
                                format_value(start_time) + " s) or inf, got " +
                                format_value(end_time));
  }
  if (mode != Mode::freeze && mode != Mode::nan) {
    throw std::invalid_argument(prefix + "mode must be freeze or nan, got " +
                                std::to_string(static_cast<int>(mode)));
  }
}

const char* state_entry_name(int i) {
  static const char* const names[10] = {"q[0]",  "q[1]",  "q[2]",  "q[3]",  "q[4]",
                                        "dq[0]", "dq[1]", "dq[2]", "dq[3]", "dq[4]"};
  return i >= 0 && i < 10 ? names[i] : "?";
}

double NormalSource::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 6.283185307179586 * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

Sensors::Sensors(const SensorNoise& noise, const std::vector<SensorFault>& faults)
    : noise_(noise),
      faults_(faults),
      normal_(noise.seed),
      noisy_((noise.angle_std.array() > 0).any() || (noise.rate_std.array() > 0).any()) {}

Measurement Sensors::measure(double t, const Vector5& q, const Vector5& dq) {
  Measurement m{t, q, dq};
  if (noisy_) {
    for (int i = 0; i < 5; ++i) m.q[i] += noise_.angle_std[i] * normal_.next();
    for (int i = 0; i < 5; ++i) m.dq[i] += noise_.rate_std[i] * normal_.next();
  }
  if (faults_.empty()) return m;
  bool faulty[5] = {false, false, false, false, false};
  for (const SensorFault& fault : faults_) {
    if (fault.active(t)) faulty[fault.coordinate] = true;
  }
  for (int i = 0; i < 5; ++i) {
    if (!faulty[i] || first_measurement_) {
      held_q_[i] = m.q[i];
      held_dq_[i] = m.dq[i];
    }
  }
  first_measurement_ = false;
  for (const SensorFault& fault : faults_) {
    if (!fault.active(t)) continue;
    const int i = fault.coordinate;
    if (fault.mode == SensorFault::Mode::freeze) {
      m.q[i] = held_q_[i];
      m.dq[i] = held_dq_[i];
    } else {
      m.q[i] = m.dq[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return m;
}

std::string Sensors::non_finite_note(const Measurement& m) const {
  for (int i = 0; i < 10; ++i) {
    const double v = i < 5 ? m.q[i] : m.dq[i - 5];
    if (std::isfinite(v)) continue;
    const int coordinate = i % 5;
    std::string note = std::string("; the measurement had ") + state_entry_name(i) + " = " +
                       format_value(v);
    for (std::size_t f = 0; f < faults_.size(); ++f) {
      const SensorFault& fault = faults_[f];
      if (fault.coordinate == coordinate && fault.active(m.time)) {
        note += " (sensor_faults[" + std::to_string(f) + "]: " + to_string(fault.mode) +
                " on q[" + std::to_string(coordinate) + "] from " + format_value(fault.start_time) +
                " s to " + format_value(fault.end_time) + " s)";
        break;
      }
    }
    return note;
  }
  return "";
}

}  // namespace twowheel
