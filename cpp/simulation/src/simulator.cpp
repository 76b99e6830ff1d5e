#include "twowheel/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "twowheel/core/errors.hpp"
#include "twowheel/terrain/floor_contact.hpp"
#include "twowheel/model/integrators.hpp"

namespace twowheel {

PlantParams PlantParams::paper() {
  PlantParams p;
  p.robot.rotor_inertias = {0.5, 0.05, 0.05, 0.05};
  p.actuators[0] = ActuatorParams{2.0, 30.0, JointFriction::symmetric(0.96, 13.6)};
  for (int i = 1; i < 4; ++i) p.actuators[i] = ActuatorParams{1.0, 20.0, JointFriction::symmetric(0.1, 0.1)};
  return p;
}

void PlantParams::validate() const {
  robot.validate();
  const char* names[4] = {"actuators[0]", "actuators[1]", "actuators[2]", "actuators[3]"};
  for (int j = 0; j < 4; ++j) actuators[j].validate(names[j]);
}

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

double SimulationOptions::steps_per_sample(double sample_time) const {
  // A ratio within 1e-9 of a whole number is that number: 1 ms / 0.25 ms is 4 steps, not 5.
  return std::max(1.0, std::ceil(sample_time / plant_step * (1.0 - 1e-9)));
}

void SimulationOptions::validate(double sample_time) const {
  require_positive(duration, "duration");
  require_positive(plant_step, "plant_step");
  require_positive(fall_angle, "fall_angle");
  require_finite(initial_q, "initial_q");
  require_finite(initial_dq, "initial_dq");
  noise.validate();
  for (std::size_t i = 0; i < sensor_faults.size(); ++i) {
    sensor_faults[i].validate("sensor_faults[" + std::to_string(i) + "]");
  }
  require_positive(sample_time, "sample_time");
  const double steps = steps_per_sample(sample_time);
  if (steps > kMaxStepsPerSample) {
    throw std::invalid_argument("plant_step must be >= sample_time / " +
                                format_value(kMaxStepsPerSample) + " (" +
                                format_value(sample_time / kMaxStepsPerSample) + " s), got " +
                                format_value(plant_step) + " s");
  }
  if (duration / sample_time > 1e8) {
    throw std::invalid_argument("duration / sample_time must be <= 1e8 samples, got " +
                                format_value(duration / sample_time));
  }
}

namespace {

// Standard normal deviates from mt19937_64 by Box–Muller: unlike std::normal_distribution,
// whose algorithm each standard library chooses, the sequence is the same everywhere.
class NormalSource {
 public:
  explicit NormalSource(std::uint64_t seed) : engine_(seed) {}
  double next() {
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

 private:
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

const char* kStateNames[10] = {"q[0]", "q[1]", "q[2]", "q[3]", "q[4]",
                               "dq[0]", "dq[1]", "dq[2]", "dq[3]", "dq[4]"};

// What made a measurement non-finite, for SimulationError messages: "" if it is finite, else
// "; the measurement had q[1] = nan (sensor_faults[0]: nan from 0.3 s to 0.5 s)".
std::string measurement_note(const Measurement& m, const SimulationOptions& options) {
  for (int i = 0; i < 10; ++i) {
    const double v = i < 5 ? m.q[i] : m.dq[i - 5];
    if (std::isfinite(v)) continue;
    const int coordinate = i % 5;
    std::string note = std::string("; the measurement had ") + kStateNames[i] + " = " +
                       format_value(v);
    for (std::size_t f = 0; f < options.sensor_faults.size(); ++f) {
      const SensorFault& fault = options.sensor_faults[f];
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

}  // namespace

SimulationLog simulate(const PlantParams& plant, Controller& controller, Environment& environment,
                       const SimulationOptions& options, const FloorProfile& floor,
                       const ProgressCallback& progress) {
  plant.validate();
  const double ts = controller.sample_time();
  options.validate(ts);
  const RobotModel model(plant.robot);
  const long substeps = static_cast<long>(options.steps_per_sample(ts));
  const double h = ts / static_cast<double>(substeps);
  const long samples = static_cast<long>(std::floor(options.duration / ts + 1e-9)) + 1;
  const constexpr int motor_joint[4] = {kWheel, kArm1, kArm2, kArm3};

  SimulationLog log(samples, controller.signal_names());
  log.sample_time = ts;
  log.plant_step = h;

  using State = FloorContact::State;
  State x;
  x << options.initial_q, options.initial_dq;
  NormalSource noise(options.noise.seed);
  const bool noisy = (options.noise.angle_std.array() > 0).any() ||
                     (options.noise.rate_std.array() > 0).any();
  // The last good reading of each coordinate (angle, rate): taken while no fault was active.
  Vector5 held_q = Vector5::Zero(), held_dq = Vector5::Zero();
  bool first_measurement = true;
  const auto measure = [&](double t) {
    Measurement m{t, x.head<5>(), x.tail<5>()};
    if (noisy) {
      for (int i = 0; i < 5; ++i) m.q[i] += options.noise.angle_std[i] * noise.next();
      for (int i = 0; i < 5; ++i) m.dq[i] += options.noise.rate_std[i] * noise.next();
    }
    if (options.sensor_faults.empty()) return m;
    bool faulty[5] = {false, false, false, false, false};
    for (const SensorFault& fault : options.sensor_faults) {
      if (fault.active(t)) faulty[fault.coordinate] = true;
    }
    for (int i = 0; i < 5; ++i) {
      if (!faulty[i] || first_measurement) {
        held_q[i] = m.q[i];
        held_dq[i] = m.dq[i];
      }
    }
    first_measurement = false;
    for (const SensorFault& fault : options.sensor_faults) {
      if (!fault.active(t)) continue;
      const int i = fault.coordinate;
      if (fault.mode == SensorFault::Mode::freeze) {
        m.q[i] = held_q[i];
        m.dq[i] = held_dq[i];
      } else {
        m.q[i] = m.dq[i] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    return m;
  };

  environment.reset();
  FloorContact contact(model, floor);
  contact.reset(options.initial_q);
  Vector4 currents = Vector4::Zero();
  const FloorContact::Forces forces = [&](double t, const Vector5& q, const Vector5& dq,
                                          Vector5& tau, double& force) {
    tau.setZero();
    for (int j = 0; j < 4; ++j) {
      tau[motor_joint[j]] = plant.actuators[j].joint_torque(currents[j], dq[motor_joint[j]]);
    }
    force = environment.wheel_force(t, q, dq);
  };

  // The last sample's kinematics computed by sin and cos: later samples within a series step
  // of it take theirs by angle addition (as accurate, RobotModel::kinematics).
  LinkKinematics anchor = contact.kinematics(x.head<5>());
  long logged = 0;
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * ts;
    const Vector5 q = x.head<5>(), dq = x.tail<5>();
    environment.sample(t, q, dq);
    const Measurement m = measure(t);
    bool resetting = k == 0;
    try {
      if (resetting) controller.reset(m);
      resetting = false;
      currents = controller.update(m);
    } catch (const std::invalid_argument& error) {
      // A controller that rejects a non-finite measurement (a sensor fault), or whose own
      // signals went non-finite inside update(), is a failure of the run, not a bad argument
      // of the caller's; reset() with a finite measurement is where a bad configuration shows.
      const std::string note = measurement_note(m, options);
      if (resetting && note.empty()) throw;
      if (!note.empty()) {
        throw SimulationError("controller rejected the measurement at step " + std::to_string(k) +
                              " (t = " + format_value(t) + " s)" + note + ": " + error.what());
      }
      throw SimulationError("controller failed at step " + std::to_string(k) + " (t = " +
                            format_value(t) + " s): " + error.what());
    }
    for (int j = 0; j < 4; ++j) {
      if (!std::isfinite(currents[j])) {
        throw SimulationError("controller returned current[" + std::to_string(j) + "] = " +
                              format_value(currents[j]) + " at step " + std::to_string(k) +
                              " (t = " + format_value(t) + " s)" + measurement_note(m, options));
      }
    }
    // Log sample k. The forces and q̈ at t_k give the floor's reaction and are also the
    // first RK4 stage of the step from t_k; one set of sines and cosines serves them and the
    // COGs.
    LogSample sample;
    sample.time = t;
    sample.q = q;
    sample.dq = dq;
    sample.measurement = m;
    sample.currents = currents;
    for (int j = 0; j < 4; ++j) sample.motor_torques[j] = plant.actuators[j].motor_torque(currents[j]);
    sample.wheel_position = plant.robot.wheel_radius * (q[kWheel] + q[kBody]);
    Vector5 tau;
    double force = 0.0;
    forces(t, q, dq, tau, force);
    sample.wheel_force = force;
    FloorContact::StepStart start;
    const LinkKinematics kinematics = contact.kinematics(q, anchor);
    if (!kinematics.by_angle_addition) anchor = kinematics;
    start.anchor = anchor;
    start.rate << dq, contact.acceleration(kinematics, dq, tau, force);
    const FloorReaction reaction =
        contact.reaction(kinematics, dq, start.rate.tail<5>(), tau, force);
    sample.wheel_centre = kinematics.path.position;
    sample.floor = reaction;
    sample.wedged = contact.wedged();
    sample.cog = model.cog(kinematics);
    sample.arm_cog = model.arm_cog(kinematics);
    log.write(k, sample);
    log.write_signals(k, controller);
    logged = k + 1;

    if (std::abs(q[kBody]) > options.fall_angle) {
      log.fell = true;
      log.fall_time = t;
      break;
    }
    if ((contact.wedged() ? reaction.force.y() : reaction.normal) < 0.0) {
      log.left_floor = true;
      log.left_floor_time = t;
      break;
    }
    if (k + 1 == samples) break;
    if (progress && (k + 1) % kProgressInterval == 0) progress(k + 1, samples);
    for (long i = 0; i < substeps; ++i) {
      contact.step(t + static_cast<double>(i) * h, x, h, forces, i == 0 ? &start : nullptr);
    }
    for (int i = 0; i < 10; ++i) {
      if (!std::isfinite(x[i])) {
        throw SimulationError("plant state " + std::string(kStateNames[i]) + " became " +
                              format_value(x[i]) + " during step " + std::to_string(k) +
                              " (t = " + format_value(t) + " s to " + format_value(t + ts) +
                              " s)");
      }
    }
  }
  if (progress) progress(logged, samples);
  log.impact_count = contact.impact_count();
  log.impact_energy_loss = contact.impact_energy_loss();
  if (logged < samples) log.truncate(logged);  // a fall: keep the samples taken
  return log;
}

}  // namespace twowheel
