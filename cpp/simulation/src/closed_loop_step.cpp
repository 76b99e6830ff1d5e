#include "closed_loop_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "twowheel/core/errors.hpp"

namespace twowheel {

double checked_wheel_force(const Environment& environment, double t, const Vector5& q,
                           const Vector5& dq, const ContactState& contact) {
  const double force = environment.wheel_force(t, q, dq, contact);
  if (!std::isfinite(force)) {
    throw SimulationError("environment returned wheel_force = " + format_value(force) +
                          " at t = " + format_value(t) + " s");
  }
  return force;
}

ClosedLoopStep::ClosedLoopStep(const PlantParams& plant, Controller& controller,
                               const SimulationOptions& options, double sample_time,
                               SimulationLog& log, const ProgressCallback& progress)
    : plant_(plant),
      controller_(controller),
      log_(log),
      progress_(progress),
      fall_angle_(options.fall_angle),
      samples_(static_cast<long>(log.samples())),
      sensors_(options.noise, options.sensor_faults, options.sensors, sample_time),
      reference_(Vector2::Constant(std::numeric_limits<double>::quiet_NaN())) {
  const std::vector<std::string>& names = log.signal_names();
  const auto signal_index = [&](const char* name) {
    const auto found = std::find(names.begin(), names.end(), name);
    return found == names.end() ? Eigen::Index{-1} : Eigen::Index(found - names.begin());
  };
  reference_signals_[0] = signal_index(kReferencePositionSignal);
  reference_signals_[1] = signal_index(kReferenceVelocitySignal);
}

void ClosedLoopStep::control(long k, double t, const Vector5& q, const Vector5& dq) {
  measurement_ = sensors_.measure(t, q, dq);
  const Measurement& m = measurement_;
  bool resetting = k == 0;
  try {
    if (resetting) controller_.reset(m);
    resetting = false;
    currents_ = controller_.update(m);
  } catch (const std::invalid_argument& error) {
    // A controller that rejects a non-finite measurement (a sensor fault), or whose own
    // signals went non-finite inside update(), is a failure of the run, not a bad argument
    // of the caller's; reset() with a finite measurement is where a bad configuration shows.
    const std::string note = sensors_.non_finite_note(m);
    if (resetting && note.empty()) throw;
    throw SimulationError((note.empty() ? "controller failed at step "
                                        : "controller rejected the measurement at step ") +
                          std::to_string(k) + " (t = " + format_value(t) + " s)" + note + ": " +
                          error.what());
  }
  for (int j = 0; j < 4; ++j) {
    if (!std::isfinite(currents_[j])) {
      throw SimulationError("controller returned current[" + std::to_string(j) +
                            "] = " + format_value(currents_[j]) + " at step " + std::to_string(k) +
                            " (t = " + format_value(t) + " s)" + sensors_.non_finite_note(m));
    }
  }
  for (int j = 0; j < 4; ++j) motor_torques_[j] = plant_.actuators[j].motor_torque(currents_[j]);
  log_.write_signals(k, controller_);
  // The environment samples after the controller, with the reference it just published.
  for (int i = 0; i < 2; ++i) {
    if (reference_signals_[i] >= 0)
      reference_[i] = log_.controller_signals(k, reference_signals_[i]);
  }
}

LogSample ClosedLoopStep::sample(double t, const Vector5& q, const Vector5& dq) const {
  LogSample sample;
  sample.time = t;
  sample.q = q;
  sample.dq = dq;
  sample.measurement = measurement_;
  sample.currents = currents_;
  sample.motor_torques = motor_torques_;
  return sample;
}

void ClosedLoopStep::write(long k, const LogSample& sample) {
  log_.write(k, sample);
  logged_ = k + 1;
}

bool ClosedLoopStep::fell(double t, const Vector5& q) {
  if (!(std::abs(q[kBody]) > fall_angle_)) return false;
  log_.fell = true;
  log_.fall_time = t;
  return true;
}

bool ClosedLoopStep::more(long k) {
  if (k + 1 == samples_) return false;
  if (progress_ && (k + 1) % kProgressInterval == 0) progress_(k + 1, samples_);
  return true;
}

void ClosedLoopStep::finish() {
  if (progress_) progress_(logged_, samples_);
  if (logged_ < samples_) log_.truncate(logged_);  // a fall: keep the samples taken
}

}  // namespace twowheel
