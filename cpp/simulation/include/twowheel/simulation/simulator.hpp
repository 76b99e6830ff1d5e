#pragma once
/// \file simulator.hpp
/// The closed loop: a sampled controller (zero-order hold) on the continuous plant, integrated
/// by RK4 at a finer step, with the environment acting on the wheel.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "twowheel/control/controller.hpp"
#include "twowheel/model/actuator.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/sensors.hpp"
#include "twowheel/simulation/simulation_log.hpp"
#include "twowheel/terrain/compliant_contact.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

/// The plant: rigid-body dynamics plus one actuator per motor (wheel, arm 1..3).
struct PlantParams {
  RobotParams robot;
  std::array<ActuatorParams, 4> actuators;
  /// The defaults of the paper scenario (docs/controller.md): Table 6 with reflected rotor
  /// inertias (0.5, 0.05, 0.05, 0.05) kg·m²; wheel Kt = 2 N·m/A, 30 A; arm Kt = 1 N·m/A,
  /// 20 A; wheel friction 0.96 N·m + 13.6 N·m·s/rad (eq. (54)); arm friction 0.1 + 0.1.
  static PlantParams paper();
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &PlantParams::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("robot", &PlantParams::robot);
    visit("actuators", &PlantParams::actuators);
  }
};

struct SimulationOptions {
  double duration = 10.0;    ///< s
  double plant_step = 1e-3;  ///< the largest RK4 step, s: each controller interval Ts is
                             ///< split into ⌈Ts / plant_step⌉ equal steps (the log's
                             ///< plant_step is the step taken). 1e-3 s (at Ts = 1 ms one step
                             ///< per sample, the currents held over it): halving it changes the
                             ///< paper scenario's q by 1.8e-5 rad, θ0 by 2.7e-6 rad, the contact
                             ///< force by 3.7 mN; halving again by 1.9e-6 rad
                             ///< (tests/cpp/closed_loop_test)
  double fall_angle = 0.8;   ///< |θ0| beyond this (rad) is a fall and ends the run
  Vector5 initial_q = (Vector5() << 0.0, 0.05, 0.8, -1.4, 0.6).finished();  ///< rad
  Vector5 initial_dq = Vector5::Zero();                                     ///< rad/s
  SensorNoise noise;
  std::vector<SensorFault> sensor_faults;  ///< applied after the noise, in order
  /// The wheel's contact with the floor: the axle free in the plane on a compliant tyre and
  /// floor (CompliantContact; docs/terrain.md) on a floor with features, rigid rolling
  /// (FloorContact) on the level floor, unless `contact.compliant` chooses one for every floor
  /// (ContactParams::uses_compliant).
  ContactParams contact;
  /// Quantization, biases, rates from counts and delay (default: ideal, the paper
  /// reproduction; SensorModel::realistic() a real robot's).
  SensorModel sensors;
  /// RK4 steps per controller interval of `sample_time` (s): ⌈sample_time / plant_step⌉.
  double steps_per_sample(double sample_time) const;
  /// The most steps an interval may take (a plant_step far below Ts is a mistake, not a plan).
  static constexpr double kMaxStepsPerSample = 1e6;
  /// The most a run may log, bytes (4 GB: an hour at 1 kHz with the paper controller's
  /// 18 signals takes 1.8 GB). simulate() checks it before it allocates, naming `duration`.
  static constexpr double kMaxLogBytes = 4e9;
  /// The most RK4 steps a run may take (1e9: about 20 min at the 1 µs a step measured for the
  /// paper scenario). simulate() checks it before it starts, naming `plant_step`.
  static constexpr double kMaxPlantSteps = 1e9;
  void validate(double sample_time) const;

  /// Every field once, in declaration order, as `visit("name", &SimulationOptions::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("duration", &SimulationOptions::duration);
    visit("plant_step", &SimulationOptions::plant_step);
    visit("fall_angle", &SimulationOptions::fall_angle);
    visit("initial_q", &SimulationOptions::initial_q);
    visit("initial_dq", &SimulationOptions::initial_dq);
    visit("noise", &SimulationOptions::noise);
    visit("sensor_faults", &SimulationOptions::sensor_faults);
    visit("contact", &SimulationOptions::contact);
    visit("sensors", &SimulationOptions::sensors);
  }
};

/// Runs `controller` against the plant in `environment`, the wheel rolling on `floor`.
/// The run owns its state: it runs its own clone() of `controller` (reset with the first
/// measurement, then updated every sample) and of `environment` (its state starts afresh), so
/// the caller's instances are never written and one of each can serve concurrent runs.
/// Deterministic: the same inputs give bitwise the same log. The log's outputs end with the
/// controller's signals, under the names its signal_names() gives (read once, before
/// reset()). Throws std::invalid_argument for
/// bad options and SimulationError if a current or the state becomes non-finite, or if the
/// controller rejects a non-finite measurement (a `nan` sensor fault), naming the step, the
/// time and the signal (and the fault). A fall and a wheel leaving the floor are outcomes: the log
/// ends at the first sample with |θ0| > fall_angle or a negative normal force.
/// `progress`, if set, is called with (samples done, samples in all) every kProgressInterval
/// samples and once at the end; it may throw to stop the run.
/// `interrupt`, if set, is called every kInterruptInterval plant steps, however the steps fall
/// into samples, so that a run can be stopped within a bounded time (about a millisecond of
/// plant steps with a C++ environment); it throws to stop the run (the bindings raise Python's
/// KeyboardInterrupt there on SIGINT or when the run's cancel token is set).
using ProgressCallback = std::function<void(long done, long total)>;
using InterruptCheck = std::function<void()>;
inline constexpr long kProgressInterval = 1000;
inline constexpr long kInterruptInterval = 256;
SimulationLog simulate(const PlantParams& plant, const Controller& controller,
                       const Environment& environment, const SimulationOptions& options,
                       const FloorProfile& floor = FloorProfile(),
                       const ProgressCallback& progress = nullptr,
                       const InterruptCheck& interrupt = nullptr);

}  // namespace twowheel
