#pragma once
// The controller's side of a sample, the same in simulate()'s two loops (simulator.cpp's rigid
// rolling, compliant_simulation.cpp's compliant contact): the sensors measure the true state,
// the controller returns the currents (reset first at the first sample), its signals are
// logged and the position reference it publishes (53) is read from them; the sample's common
// channels are logged, a fall ends the run, progress is reported. Each loop keeps its plant and
// its floor. Private to the layer.

#include <string>

#include "twowheel/control/controller.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/sensors.hpp"
#include "twowheel/simulation/simulation_log.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {

/// The environment's force on the axle, N (+X), at time t (s) and the true (q (5,) rad,
/// q̇ (5,) rad/s): a non-finite one is a SimulationError naming it and t (the environment
/// failed, at the first sample as at any other: a failure of the run).
double checked_wheel_force(const Environment& environment, double t, const Vector5& q,
                           const Vector5& dq, const ContactState& contact);

class ClosedLoopStep {
 public:
  /// A run of `controller` (the run's own, reset at the first sample) at `sample_time` s,
  /// logging into `log` (sized for the run, with the controller's signal names) and reporting
  /// to `progress` (may be empty). The references must outlive this object.
  ClosedLoopStep(const PlantParams& plant, Controller& controller, const SimulationOptions& options,
                 double sample_time, SimulationLog& log, const ProgressCallback& progress);

  /// Sample k at t = k·Ts (s) of the true q (5,) rad and q̇ (5,) rad/s: the measurement, the
  /// controller's currents (A, held until the next sample), its signals logged at row k and
  /// the reference it published. A rejected measurement or a non-finite current is a
  /// SimulationError naming k, t and, where a sensor fault made the measurement non-finite,
  /// the fault.
  void control(long k, double t, const Vector5& q, const Vector5& dq);
  /// The currents of the last control(), A: (wheel, arm 1, arm 2, arm 3).
  const Vector4& currents() const { return currents_; }
  /// The motors' torques of those currents, N·m (ActuatorParams::motor_torque): fixed over the
  /// interval, so a stage's joint torque is this less the joint's friction at its rate.
  const Vector4& motor_torques() const { return motor_torques_; }
  /// `contact` with the reference the controller published at the last sample, held over the
  /// interval: x^ref (m) and ẋ^ref (m/s) of its signals kReferencePositionSignal and
  /// kReferenceVelocitySignal, NaN where it publishes none.
  ContactState with_reference(ContactState contact) const {
    contact.reference_position = reference_[0];
    contact.reference_velocity = reference_[1];
    return contact;
  }
  /// The channels of the sample at t (s) that both loops log alike: time, the true state,
  /// the measurement, the currents and the motors' torques (N·m); the loop adds the plant's.
  LogSample sample(double t, const Vector5& q, const Vector5& dq) const;
  /// Writes sample k (its row of the log).
  void write(long k, const LogSample& sample);
  /// Whether |θ0| > fall_angle at t (s): then the log says it fell, at t, and the run ends.
  bool fell(double t, const Vector5& q);
  /// After sample k: false at the last sample; else reports progress when due (every
  /// kProgressInterval samples) and returns true, the plant to step to the next sample.
  bool more(long k);
  /// Reports the last progress and keeps the samples logged (a run that ended early).
  void finish();

 private:
  const PlantParams& plant_;
  Controller& controller_;
  SimulationLog& log_;
  const ProgressCallback& progress_;
  const double fall_angle_;
  const long samples_;
  Sensors sensors_;
  Eigen::Index reference_signals_[2];  // the published reference's signal columns (-1: none)
  Vector2 reference_;
  Measurement measurement_;
  Vector4 currents_ = Vector4::Zero();
  Vector4 motor_torques_ = Vector4::Zero();
  long logged_ = 0;
};

}  // namespace twowheel
