#include "twowheel/simulation/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "closed_loop_step.hpp"
#include "compliant_simulation.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/integrators.hpp"
#include "twowheel/terrain/floor_contact.hpp"

namespace twowheel {

PlantParams PlantParams::paper() {
  PlantParams p;
  p.robot.rotor_inertias = {0.5, 0.05, 0.05, 0.05};
  p.actuators[0] = ActuatorParams{2.0, 30.0, JointFriction::symmetric(0.96, 13.6)};
  for (int i = 1; i < 4; ++i)
    p.actuators[i] = ActuatorParams{1.0, 20.0, JointFriction::symmetric(0.1, 0.1)};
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
        "plant_step = " + format_value(options.plant_step) +
        " s over duration = " + format_value(options.duration) + " s takes " + format_value(steps) +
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
                            " (t = " + format_value(t) + " s to " + format_value(t + ts) + " s)");
    }
  }
  // Finite but beyond what any robot of these parameters does: the integration diverged (a
  // plant step too large for the parameters), which must not be reported as a fall.
  const double axle_speed = std::abs(wheel_radius * (x[5 + kWheel] + x[5 + kBody]));
  const auto diverged = [&](const std::string& signal, double value, double bound,
                            const char* unit) {
    throw SimulationError("plant state " + signal + " = " + format_value(value) + " " + unit +
                          " during step " + std::to_string(k) + " (t = " + format_value(t) +
                          " s to " + format_value(t + ts) + " s) is beyond " + format_value(bound) +
                          " " + unit + ": the integration diverged (plant_step = " +
                          format_value(h) + " s too large for these parameters?)");
  };
  if (axle_speed > kMaxAxleSpeed) diverged("axle speed", axle_speed, kMaxAxleSpeed, "m/s");
  for (int i = kBody; i < 5; ++i) {
    if (std::abs(x[5 + i]) > kMaxLinkRate) {
      diverged(state_entry_name(5 + i), x[5 + i], kMaxLinkRate, "rad/s");
    }
  }
}

}  // namespace

SimulationLog simulate(const PlantParams& plant, const Controller& controller_parameters,
                       const Environment& environment_parameters, const SimulationOptions& options,
                       const FloorProfile& floor, const ProgressCallback& progress,
                       const InterruptCheck& interrupt) {
  plant.validate();
  const double ts = controller_parameters.sample_time();
  options.validate(ts);
  const RobotModel model(plant.robot);
  const long substeps = static_cast<long>(options.steps_per_sample(ts));
  const double h = ts / static_cast<double>(substeps);
  const long samples = static_cast<long>(std::floor(options.duration / ts + 1e-9)) + 1;
  const constexpr int motor_joint[4] = {kWheel, kArm1, kArm2, kArm3};

  std::vector<std::string> signal_names = controller_parameters.signal_names();
  check_run_size(options, ts, samples, substeps,
                 SimulationLog::kFixedChannels + static_cast<long>(signal_names.size()));
  // The run's own controller and environment: their resets, updates, switches and placements
  // never reach the caller's instances.
  const std::unique_ptr<Controller> run_controller = controller_parameters.clone();
  Controller& controller = *run_controller;
  const std::unique_ptr<Environment> run_environment = environment_parameters.clone();
  Environment& environment = *run_environment;
  environment.reset();
  if (options.contact.uses_compliant(floor)) {
    return simulate_compliant(plant, controller, environment, options, floor,
                              std::move(signal_names), progress, interrupt);
  }
  SimulationLog log(samples, std::move(signal_names));
  log.sample_time = ts;
  log.plant_step = h;
  ClosedLoopStep loop(plant, controller, options, ts, log, progress);

  using State = FloorContact::State;
  State x;
  x << options.initial_q, options.initial_dq;
  const double wheel_radius = plant.robot.wheel_radius;
  FloorContact contact(model, floor);
  contact.reset(options.initial_q);
  // The joints' torques (5,) N·m at q̇ from the currents held over the interval: the motors'
  // (fixed over it) less the friction (ActuatorParams::joint_torque_from_motor).
  const auto joint_torques = [&](const Vector5& dq, Vector5& tau) {
    tau.setZero();
    const Vector4& motor = loop.motor_torques();
    for (int j = 0; j < 4; ++j) {
      tau[motor_joint[j]] =
          plant.actuators[j].joint_torque_from_motor(motor[j], dq[motor_joint[j]]);
    }
  };
  // The wheel as the environment sees it at (q, q̇), with the reference of the last sample.
  const auto wheel_contact = [&](const Vector5& q, const Vector5& dq) {
    return loop.with_reference(contact_state(contact, wheel_radius, q, dq));
  };
  // An environment whose force only its sample() decides is asked once a sample, not at every
  // stage with a contact state built for it (Environment::force_held_over_interval).
  const bool force_held = environment.force_held_over_interval();
  double sample_force = 0.0;
  const FloorContact::Forces forces = [&](double t, const Vector5& q, const Vector5& dq,
                                          Vector5& tau, double& force) {
    joint_torques(dq, tau);
    force = force_held ? sample_force
                       : checked_wheel_force(environment, t, q, dq, wheel_contact(q, dq));
  };

  // The last sample's kinematics computed by sin and cos: later samples within a series step
  // of it take theirs by angle addition (as accurate, RobotModel::kinematics).
  LinkKinematics anchor = contact.kinematics(x.head<5>());
  long steps_unchecked = 0;
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * ts;
    const Vector5 q = x.head<5>(), dq = x.tail<5>();
    loop.control(k, t, q, dq);
    const ContactState wheel = wheel_contact(q, dq);
    environment.sample(t, q, dq, wheel);
    // Log sample k. The forces and q̈ at t_k give the floor's reaction and are also the
    // first RK4 stage of the step from t_k; one set of sines and cosines serves them and the
    // COGs.
    LogSample sample = loop.sample(t, q, dq);
    sample.wheel_position = plant.robot.wheel_radius * (q[kWheel] + q[kBody]);
    Vector5 tau;
    joint_torques(dq, tau);
    const double force = sample_force = checked_wheel_force(environment, t, q, dq, wheel);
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
    loop.write(k, sample);

    if (loop.fell(t, q)) break;
    if ((contact.wedged() ? reaction.force.y() : reaction.normal) < 0.0) {
      log.left_floor = true;
      log.left_floor_time = t;
      break;
    }
    if (!loop.more(k)) break;
    advance_interval(contact, x, t, ts, substeps, forces, start, k, wheel_radius, interrupt,
                     steps_unchecked);
  }
  log.impact_count = contact.impact_count();
  log.impact_energy_loss = contact.impact_energy_loss();
  loop.finish();
  return log;
}

}  // namespace twowheel
