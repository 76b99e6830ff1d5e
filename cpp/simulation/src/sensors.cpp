#include "twowheel/simulation/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void SensorNoise::validate() const {
  require_finite(angle_std, "noise.angle_std");
  require_finite(rate_std, "noise.rate_std");
  for (int i = 0; i < 5; ++i) {
    for (const auto& [values, name] :
         {std::pair{&angle_std, "noise.angle_std"}, std::pair{&rate_std, "noise.rate_std"}}) {
      if ((*values)[i] < 0.0) {
        throw std::invalid_argument(std::string(name) + " must be >= 0 (rad, rad/s), got " +
                                    format_value((*values)[i]) + " at index " + std::to_string(i));
      }
    }
  }
}

SensorNoise SensorNoise::realistic(std::uint64_t seed) {
  SensorNoise noise;
  // BMI088-class gyro: 0.014 °/s/√Hz white rate noise, sampled at 1 kHz (a 500 Hz band).
  constexpr double kDegree = 3.141592653589793 / 180.0;
  noise.rate_std[1] = 0.014 * kDegree * std::sqrt(500.0);
  noise.angle_std[1] = 1e-3;  // the IMU's fused inclination
  noise.seed = seed;
  return noise;
}

void SensorModel::validate(double sample_time) const {
  require_positive(sample_time, "sample_time");
  for (int i = 0; i < 5; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    const double counts = encoder_counts[i];
    if (!(counts > 0.0) || (std::isfinite(counts) && counts != std::floor(counts)) ||
        (std::isfinite(counts) && counts > 9.007199254740992e15)) {
      throw std::invalid_argument("sensors.encoder_counts" + index +
                                  " must be a whole number of counts per revolution > 0, or inf "
                                  "(not quantized), got " +
                                  format_value(counts));
    }
    require_finite(angle_bias[i], ("sensors.angle_bias" + index).c_str());
    require_finite(rate_bias[i], ("sensors.rate_bias" + index).c_str());
  }
  validate_differentiator_cutoff(rate_cutoff, sample_time, "sensors.rate_cutoff");
  require_non_negative(delay, "sensors.delay");
  const double samples = delay / sample_time;
  if (std::abs(samples - std::round(samples)) > 1e-9 * std::max(1.0, samples) || samples > 1e6) {
    throw std::invalid_argument(
        "sensors.delay must be a whole number of samples of sample_time = " +
        format_value(sample_time) + " s (at most 1e6), got " + format_value(delay) + " s (" +
        format_value(samples) + " samples)");
  }
}

bool SensorModel::ideal() const {
  return !(encoder_counts.array().isFinite().any()) && (angle_bias.array() == 0.0).all() &&
         (rate_bias.array() == 0.0).all() && delay == 0.0;
}

SensorModel SensorModel::realistic() {
  SensorModel model;
  const double counts = 131072.0;  // 17 bits
  for (const int joint : {0, 2, 3, 4}) model.encoder_counts[joint] = counts;
  model.rates_from_counts = true;
  model.rate_cutoff = 300.0;
  model.rate_bias[1] = 0.05 * 3.141592653589793 / 180.0;
  model.angle_bias[1] = 1e-3;
  return model;
}

double quantize_angle(double angle, double counts) {
  if (!std::isfinite(counts)) return angle;
  const double step = 6.283185307179586 / counts;
  return std::round(angle / step) * step;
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

Sensors::Sensors(const SensorNoise& noise, const std::vector<SensorFault>& faults,
                 const SensorModel& model, double sample_time)
    : noise_(noise),
      faults_(faults),
      normal_(noise.seed),
      noisy_((noise.angle_std.array() > 0).any() || (noise.rate_std.array() > 0).any()),
      model_(model),
      ideal_model_(model.ideal()) {
  model_.validate(sample_time);
  delay_samples_ = static_cast<long>(std::round(model_.delay / sample_time));
  if (model_.rates_from_counts) {
    for (int i = 0; i < 5; ++i) {
      if (std::isfinite(model_.encoder_counts[i]))
        rate_filters_[i].emplace(model_.rate_cutoff, sample_time);
    }
  }
  pending_.resize(static_cast<std::size_t>(delay_samples_ + 1));
}

Measurement Sensors::measure(double t, const Vector5& q, const Vector5& dq) {
  Measurement m{t, q, dq};
  if (!ideal_model_) {
    m.q += model_.angle_bias;
    m.dq += model_.rate_bias;
  }
  if (noisy_) {
    for (int i = 0; i < 5; ++i) m.q[i] += noise_.angle_std[i] * normal_.next();
    for (int i = 0; i < 5; ++i) m.dq[i] += noise_.rate_std[i] * normal_.next();
  }
  if (!ideal_model_) {
    for (int i = 0; i < 5; ++i) {
      m.q[i] = quantize_angle(m.q[i], model_.encoder_counts[i]);
      if (!rate_filters_[i]) continue;
      // The encoder gives positions only: its rate is the pseudo-derivative of its counts,
      // starting from rest at the first reading.
      if (recorded_ == 0) rate_filters_[i]->reset(m.q[i]);
      m.dq[i] = rate_filters_[i]->update(m.q[i]);
    }
    if (delay_samples_ > 0) {
      const long size = delay_samples_ + 1;
      pending_[static_cast<std::size_t>(next_)] = m;
      ++recorded_;
      next_ = (next_ + 1) % size;
      // Until delay_samples_ readings are old, the controller gets the first one.
      const long oldest = recorded_ < size ? 0 : next_;
      const Measurement& delayed = pending_[static_cast<std::size_t>(oldest)];
      m.q = delayed.q;
      m.dq = delayed.dq;
    } else {
      ++recorded_;
    }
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
    std::string note =
        std::string("; the measurement had ") + state_entry_name(i) + " = " + format_value(v);
    for (std::size_t f = 0; f < faults_.size(); ++f) {
      const SensorFault& fault = faults_[f];
      if (fault.coordinate == coordinate && fault.active(m.time)) {
        note += " (sensor_faults[" + std::to_string(f) + "]: " + to_string(fault.mode) + " on q[" +
                std::to_string(coordinate) + "] from " + format_value(fault.start_time) + " s to " +
                format_value(fault.end_time) + " s)";
        break;
      }
    }
    return note;
  }
  return "";
}

}  // namespace twowheel
