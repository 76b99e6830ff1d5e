#include "twowheel/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "compliant_simulation.hpp"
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
  contact.validate();
  require_positive(sample_time, "sample_time");
  sensors.validate(sample_time);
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

// Resources a run will take, checked before it takes them: the log's bytes (samples × channels
// doubles) and the RK4 steps (samples × steps per sample), each against a stated bound, the
// message naming the option to change and what the run would have needed.
void check_run_size(const SimulationOptions& options, double sample_time, long samples,
                    long substeps, long channels) {
  const double bytes = static_cast<double>(samples) * static_cast<double>(channels) * 8.0;
  if (bytes > SimulationOptions::kMaxLogBytes) {
    throw std::invalid_argument(
        "duration = " + format_value(options.duration) + " s at sample_time = " +
        format_value(sample_time) + " s logs " + std::to_string(samples) + " samples of " +
        std::to_string(channels) + " values, " + format_value(std::round(bytes / 1e8) / 10.0) +
        " GB, more than the " + format_value(SimulationOptions::kMaxLogBytes / 1e9) +
        " GB a run may log: shorten duration or split the run");
  }
  const double steps = static_cast<double>(samples) * static_cast<double>(substeps);
  if (steps > SimulationOptions::kMaxPlantSteps) {
    throw std::invalid_argument(
        "plant_step = " + format_value(options.plant_step) + " s over duration = " +
        format_value(options.duration) + " s takes " + format_value(steps) +
        " RK4 steps, more than the " + format_value(SimulationOptions::kMaxPlantSteps) +
        " a run may take (about 20 min at 1 µs a step): raise plant_step or shorten duration");
  }
}

// The wheel as the floor contact has it at (q, q̇): the centre path's point (the kink's while
// wedged), its velocity from the path's tangent, and the touching point R below along the normal.
ContactState contact_state(const FloorContact& contact, double wheel_radius, const Vector5& q,
                           const Vector5& dq) {
  const CentrePathPoint point = contact.path_point(q);
  ContactState state;
  state.axle_position = point.position;
  state.axle_velocity = point.tangent * (dq[kWheel] + dq[kBody]);
  state.wheel_radius = wheel_radius;
  state.wedged = contact.wedged();
  // Wedged, the point's tangent is zero: the floor under the wheel is the stretch before the kink.
  const Vector2 tangent =
      state.wedged ? contact.path()
                         .at(contact.path().kinks()[contact.kink()] / wheel_radius, contact.kink())
                         .tangent
                   : point.tangent;
  // |dc/dφ| = R while rolling: R·n̂ is the tangent turned a quarter (no square root per stage).
  state.floor_point = point.position - Vector2(-tangent.y(), tangent.x());
  return state;
}

// One sample of the controller: reset() first at step 0, then update(). A rejected
// measurement or a non-finite current is a SimulationError naming step k, the time and, where
// a sensor fault made the measurement non-finite, the fault.
Vector4 controller_step(Controller& controller, const Measurement& m, bool first, long k,
                        const Sensors& sensors) {
  const double t = m.time;
  Vector4 currents;
  bool resetting = first;
  try {
    if (resetting) controller.reset(m);
    resetting = false;
    currents = controller.update(m);
  } catch (const std::invalid_argument& error) {
    // A controller that rejects a non-finite measurement (a sensor fault), or whose own
    // signals went non-finite inside update(), is a failure of the run, not a bad argument
    // of the caller's; reset() with a finite measurement is where a bad configuration shows.
    const std::string note = sensors.non_finite_note(m);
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
                            " (t = " + format_value(t) + " s)" + sensors.non_finite_note(m));
    }
  }
  return currents;
}

// The plant over controller interval k, [t, t + ts] (s), in `substeps` RK4 steps, the first
// from `start` (what sample k computed at t). A non-finite state is a SimulationError naming
// the entry, the step and the interval.
// Rates no robot of this kind reaches (an axle at 1 km/s, a link at 1e4 rad/s, ~95,000 rpm):
// a state beyond them is a diverged integration, not physics.
constexpr double kMaxAxleSpeed = 1e3;  // m/s
constexpr double kMaxLinkRate = 1e4;   // rad/s

// Calls `interrupt` once per kInterruptInterval plant steps of the whole run: `steps_unchecked`
// carries the count across intervals, so a run of one substep per sample and a run of a
// million are both checked as often in plant steps.
void advance_interval(FloorContact& contact, FloorContact::State& x, double t, double ts,
                      long substeps, const FloorContact::Forces& forces,
                      const FloorContact::StepStart& start, long k, double wheel_radius,
                      const InterruptCheck& interrupt, long& steps_unchecked) {
  const double h = ts / static_cast<double>(substeps);
  for (long i = 0; i < substeps; ++i) {
    contact.step(t + static_cast<double>(i) * h, x, h, forces, i == 0 ? &start : nullptr);
    if (interrupt && ++steps_unchecked >= kInterruptInterval) {
      steps_unchecked = 0;
      interrupt();
    }
  }
  for (int i = 0; i < 10; ++i) {
    if (!std::isfinite(x[i])) {
      throw SimulationError("plant state " + std::string(state_entry_name(i)) + " became " +
                            format_value(x[i]) + " during step " + std::to_string(k) +
                            " (t = " + format_value(t) + " s to " + format_value(t + ts) +
                            " s)");
    }
  }
  // Finite but beyond what any robot of these parameters does: the integration diverged (a
  // plant step too large for the parameters), which must not be reported as a fall.
  const double axle_speed = std::abs(wheel_radius * (x[5 + kWheel] + x[5 + kBody]));
  const auto diverged = [&](const std::string& signal, double value, double bound,
                            const char* unit) {
    throw SimulationError("plant state " + signal + " = " + format_value(value) + " " + unit +
                          " during step " + std::to_string(k) + " (t = " + format_value(t) +
                          " s to " + format_value(t + ts) + " s) is beyond " +
                          format_value(bound) + " " + unit +
                          ": the integration diverged (plant_step = " + format_value(h) +
                          " s too large for these parameters?)");
  };
  if (axle_speed > kMaxAxleSpeed) diverged("axle speed", axle_speed, kMaxAxleSpeed, "m/s");
  for (int i = kBody; i < 5; ++i) {
    if (std::abs(x[5 + i]) > kMaxLinkRate) {
      diverged(state_entry_name(5 + i), x[5 + i], kMaxLinkRate, "rad/s");
    }
  }
}

}  // namespace

SimulationLog simulate(const PlantParams& plant, Controller& controller,
                       const Environment& environment_parameters,
                       const SimulationOptions& options, const FloorProfile& floor,
                       const ProgressCallback& progress, const InterruptCheck& interrupt) {
  plant.validate();
  const double ts = controller.sample_time();
  options.validate(ts);
  const RobotModel model(plant.robot);
  const long substeps = static_cast<long>(options.steps_per_sample(ts));
  const double h = ts / static_cast<double>(substeps);
  const long samples = static_cast<long>(std::floor(options.duration / ts + 1e-9)) + 1;
  const constexpr int motor_joint[4] = {kWheel, kArm1, kArm2, kArm3};

  std::vector<std::string> signal_names = controller.signal_names();
  // The controller's published position reference (53), by its signals' names (-1: none).
  const auto signal_index = [&](const char* name) {
    const auto found = std::find(signal_names.begin(), signal_names.end(), name);
    return found == signal_names.end() ? Eigen::Index{-1} : Eigen::Index(found - signal_names.begin());
  };
  const Eigen::Index reference_signals[2] = {signal_index(kReferencePositionSignal),
                                             signal_index(kReferenceVelocitySignal)};
  Vector2 reference = Vector2::Constant(std::numeric_limits<double>::quiet_NaN());
  check_run_size(options, ts, samples, substeps,
                 SimulationLog::kFixedChannels + static_cast<long>(signal_names.size()));
  if (options.contact.uses_compliant(floor)) {
    return simulate_compliant(plant, controller, environment_parameters, options, floor, progress,
                              interrupt);
  }
  SimulationLog log(samples, std::move(signal_names));
  log.sample_time = ts;
  log.plant_step = h;

  using State = FloorContact::State;
  State x;
  x << options.initial_q, options.initial_dq;
  Sensors sensors(options.noise, options.sensor_faults, options.sensors, ts);

  // The run's own environment: its switches and placements never reach the caller's instance.
  const std::unique_ptr<Environment> run_environment = environment_parameters.clone();
  Environment& environment = *run_environment;
  environment.reset();
  const double wheel_radius = plant.robot.wheel_radius;
  FloorContact contact(model, floor);
  contact.reset(options.initial_q);
  Vector4 currents = Vector4::Zero();
  const FloorContact::Forces forces = [&](double t, const Vector5& q, const Vector5& dq,
                                          Vector5& tau, double& force) {
    tau.setZero();
    for (int j = 0; j < 4; ++j) {
      tau[motor_joint[j]] = plant.actuators[j].joint_torque(currents[j], dq[motor_joint[j]]);
    }
    ContactState stage = contact_state(contact, wheel_radius, q, dq);
    stage.reference_position = reference[0];
    stage.reference_velocity = reference[1];
    force = environment.wheel_force(t, q, dq, stage);
    if (!std::isfinite(force)) {
      // The environment failed, at the first sample as at any other: a failure of the run.
      throw SimulationError("environment returned wheel_force = " + format_value(force) +
                            " at t = " + format_value(t) + " s");
    }
  };

  // The last sample's kinematics computed by sin and cos: later samples within a series step
  // of it take theirs by angle addition (as accurate, RobotModel::kinematics).
  LinkKinematics anchor = contact.kinematics(x.head<5>());
  long logged = 0;
  long steps_unchecked = 0;
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * ts;
    const Vector5 q = x.head<5>(), dq = x.tail<5>();
    const Measurement m = sensors.measure(t, q, dq);
    currents = controller_step(controller, m, k == 0, k, sensors);
    log.write_signals(k, controller);
    // The environment samples after the controller, with the reference it just published.
    for (int i = 0; i < 2; ++i) {
      if (reference_signals[i] >= 0) reference[i] = log.controller_signals(k, reference_signals[i]);
    }
    ContactState now = contact_state(contact, wheel_radius, q, dq);
    now.reference_position = reference[0];
    now.reference_velocity = reference[1];
    environment.sample(t, q, dq, now);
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
    // The load the wheel's observer sees, against the level rolling model (simulation_log.hpp).
    const LinkKinematics level = floor.is_flat() ? kinematics : model.kinematics(q);
    sample.wheel_load_force =
        (model.interactive_torque(level, dq, start.rate.tail<5>(), kWheel, 0.0) - tau[kWheel]) /
        wheel_radius;
    log.write(k, sample);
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
    advance_interval(contact, x, t, ts, substeps, forces, start, k, wheel_radius, interrupt,
                     steps_unchecked);
  }
  if (progress) progress(logged, samples);
  log.impact_count = contact.impact_count();
  log.impact_energy_loss = contact.impact_energy_loss();
  if (logged < samples) log.truncate(logged);  // a fall: keep the samples taken
  return log;
}

}  // namespace twowheel
