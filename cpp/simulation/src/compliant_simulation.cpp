// The closed loop on the compliant contact (SimulationOptions::contact.compliant): the
// sampling, sensors, controller and log of simulate()'s rigid rolling loop (simulator.cpp),
// shared with it in closed_loop_step.hpp, with the plant the free-plane robot on a
// CompliantContact, sub-stepped as the contact's stiffness requires (CompliantPlant::substeps),
// and the wheel's flights logged as hops.

#include "compliant_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "closed_loop_step.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/simulation/compliant_plant.hpp"

namespace twowheel {

namespace {

using State = CompliantPlant::State;
constexpr int kN = kFreeCoordinates;

// The environment's view of the wheel at x (the controller's reference added by
// ClosedLoopStep::with_reference, as in the rigid loop).
ContactState contact_state_of(const State& x, const ContactForces& contact, double radius) {
  ContactState state;
  state.axle_position = Vector2(x[kFreeX], x[kFreeZ]);
  state.axle_velocity = Vector2(x[kN + kFreeX], x[kN + kFreeZ]);
  state.wheel_radius = radius;
  state.floor_point =
      contact.contacts > 0 ? contact.point : Vector2(state.axle_position - Vector2(0.0, radius));
  return state;
}

// Beyond these the integration diverged (as simulator.cpp's bounds).
constexpr double kMaxAxleSpeed = 1e3;  // m/s
constexpr double kMaxLinkRate = 1e4;   // rad/s

void check_state(const State& x, long k, double t, double ts, double step, double radius,
                 double penetration) {
  for (int i = 0; i < 2 * kN; ++i) {
    if (!std::isfinite(x[i])) {
      throw SimulationError("compliant plant state " + std::to_string(i) + " became " +
                            format_value(x[i]) + " during step " + std::to_string(k) +
                            " (t = " + format_value(t) + " s to " + format_value(t + ts) + " s)");
    }
  }
  const double speed = std::hypot(x[kN + kFreeX], x[kN + kFreeZ]);
  double rate = 0.0;
  for (int i = kFreeWheel; i < kN; ++i) rate = std::max(rate, std::abs(x[kN + i]));
  if (speed > kMaxAxleSpeed || rate > kMaxLinkRate || penetration > 0.5 * radius) {
    throw SimulationError("the compliant plant diverged during step " + std::to_string(k) +
                          " (t = " + format_value(t) + " s): axle speed " + format_value(speed) +
                          " m/s, fastest joint " + format_value(rate) + " rad/s, penetration " +
                          format_value(penetration) +
                          " m (bounds 1e3 m/s, 1e4 rad/s, R/2; RK4 substep " + format_value(step) +
                          " s)");
  }
}

// The wheel's flights, followed at every RK4 step's start.
struct HopTracker {
  bool airborne = false, landing = false;
  double air_start = 0.0;
  Hop current;
  void update(double t, const ContactForces& contact, double step, std::vector<Hop>& hops) {
    if (contact.contacts == 0) {
      if (landing) hops.push_back(current), landing = false;
      if (!airborne) airborne = true, air_start = t;
      return;
    }
    if (airborne) {
      airborne = false;
      landing = true;
      current = Hop{air_start, t - air_start, 0.0};
    }
    if (landing) {
      current.landing_impulse += contact.normal_force * step;
      if (contact.penetration_rate <= 0.0) hops.push_back(current), landing = false;
    }
  }
};

}  // namespace

SimulationLog simulate_compliant(const PlantParams& plant, Controller& controller,
                                 Environment& environment, const SimulationOptions& options,
                                 const FloorProfile& floor, std::vector<std::string> signal_names,
                                 const ProgressCallback& progress,
                                 const InterruptCheck& interrupt) {
  const double ts = controller.sample_time();
  const RobotModel model(plant.robot);
  const CompliantPlant compliant(model, floor, options.contact);
  const long steps = static_cast<long>(options.steps_per_sample(ts));
  const double h = ts / static_cast<double>(steps);
  State x = compliant.initial_state(options.initial_q, options.initial_dq);
  const long substeps = steps * compliant.substeps(h, x);
  const double hc = ts / static_cast<double>(substeps);
  const long samples = static_cast<long>(std::floor(options.duration / ts + 1e-9)) + 1;
  if (static_cast<double>(samples) * static_cast<double>(substeps) >
      SimulationOptions::kMaxPlantSteps) {
    throw std::invalid_argument("plant_step = " + format_value(options.plant_step) +
                                " s with the contact's " + std::to_string(substeps / steps) +
                                " substeps over duration = " + format_value(options.duration) +
                                " s takes more than " +
                                format_value(SimulationOptions::kMaxPlantSteps) +
                                " RK4 steps: shorten duration or soften the contact");
  }
  const double radius = plant.robot.wheel_radius;
  const constexpr int motor_row[4] = {kFreeWheel, kFreeBody + 1, kFreeBody + 2, kFreeBody + 3};

  SimulationLog log(samples, std::move(signal_names));
  log.sample_time = ts;
  log.plant_step = hc;
  ClosedLoopStep loop(plant, controller, options, ts, log, progress);

  // An environment whose force only its sample() decides is asked at the sample and held over
  // the interval's stages (Environment::force_held_over_interval).
  const bool force_held = environment.force_held_over_interval();
  double sample_force = 0.0;
  // The generalized forces besides the contact's at (t, x): the motors through their
  // actuators (current held, friction at the joint's rate) and the environment's force on x.
  // `force_out` is given at a sample (which asks the environment), null at the stages.
  const auto applied = [&](double t, const State& xs, const ContactForces& contact,
                           double* force_out) {
    Vector7 q = Vector7::Zero();
    const Vector4& motor = loop.motor_torques();  // fixed over the interval
    for (int j = 0; j < 4; ++j) {
      q[motor_row[j]] = plant.actuators[j].joint_torque_from_motor(motor[j], xs[kN + motor_row[j]]);
    }
    const Vector5 qs = xs.segment<5>(kFreeWheel), dqs = xs.segment<5>(kN + kFreeWheel);
    const double force =
        force_held && !force_out
            ? sample_force
            : checked_wheel_force(environment, t, qs, dqs,
                                  loop.with_reference(contact_state_of(xs, contact, radius)));
    q[kFreeX] += force;
    if (force_out) *force_out = sample_force = force;
    return q;
  };
  // ẋ at (t, x) with `angles` the kinematics of x's angles and `contact` the contact at x
  // (the environment reads where the wheel touches).
  const auto derivative_with = [&](double t, const State& xs, const LinkKinematics& angles,
                                   const ContactForces& contact, double* force_out,
                                   Vector7* applied_out) {
    const Vector7 forces = applied(t, xs, contact, force_out);
    if (applied_out) *applied_out = forces;
    const Vector7 ds = xs.tail<kN>();
    State out;
    out << ds, free_plane_acceleration(model, angles, ds,
                                       forces + CompliantPlant::generalized_force(contact));
    return out;
  };
  // A stage's kinematics from the step start's (`anchor`, from sin and cos) by angle addition,
  // as the rigid loop's stages take theirs.
  const auto stage = [&](double t, const State& xs, const LinkKinematics& anchor) {
    return derivative_with(t, xs, model.kinematics(xs.segment<5>(kFreeWheel), anchor),
                           compliant.contact_forces(xs), nullptr, nullptr);
  };

  HopTracker hops;
  long steps_unchecked = 0;  // plant steps since the last interrupt check
  for (long k = 0; k < samples; ++k) {
    const double t = static_cast<double>(k) * ts;
    const Vector5 q = x.segment<5>(kFreeWheel), dq = x.segment<5>(kN + kFreeWheel);
    ContactForces contact = compliant.contact_forces(x);
    loop.control(k, t, q, dq);
    environment.sample(t, q, dq, loop.with_reference(contact_state_of(x, contact, radius)));
    double force = 0.0;
    Vector7 forces;
    const LinkKinematics kinematics = model.kinematics(q);
    // The sample's contact serves the environment, the log and the first RK4 stage alike.
    State rate = derivative_with(t, x, kinematics, contact, &force, &forces);
    LogSample sample = loop.sample(t, q, dq);
    sample.wheel_position = x[kFreeX];
    sample.wheel_force = force;
    sample.wheel_centre = Vector2(x[kFreeX], x[kFreeZ]);
    sample.floor.force = contact.force;
    sample.floor.normal = contact.normal_force;
    sample.floor.tangential = contact.tangential_force;
    sample.floor.axle_torque = contact.axle_torque;
    sample.cog = model.cog(kinematics);
    sample.arm_cog = model.arm_cog(kinematics);
    const Vector5 ddq = rate.segment<5>(kN + kFreeWheel);
    sample.wheel_load_force =
        (model.interactive_torque(kinematics, dq, ddq, kWheel, 0.0) - forces[kFreeWheel]) / radius;
    loop.write(k, sample);

    if (loop.fell(t, q)) break;
    if (hops.airborne && t - hops.air_start > options.contact.air_time_limit) {
      log.left_floor = true;
      log.left_floor_time = t;
      break;
    }
    if (!loop.more(k)) break;
    double deepest = 0.0;
    LinkKinematics anchor = kinematics;
    for (long i = 0; i < substeps; ++i) {
      const double t0 = t + static_cast<double>(i) * hc;
      if (i > 0) {
        anchor = model.kinematics(x.segment<5>(kFreeWheel));
        contact = compliant.contact_forces(x);
        rate = derivative_with(t0, x, anchor, contact, nullptr, nullptr);
      }
      hops.update(t0, contact, hc, log.hops);
      deepest = std::max(deepest, contact.penetration);
      const State k2 = stage(t0 + 0.5 * hc, x + 0.5 * hc * rate, anchor);
      const State k3 = stage(t0 + 0.5 * hc, x + 0.5 * hc * k2, anchor);
      const State k4 = stage(t0 + hc, x + hc * k3, anchor);
      x += (hc / 6.0) * (rate + 2.0 * k2 + 2.0 * k3 + k4);
      if (interrupt && ++steps_unchecked >= kInterruptInterval) {
        steps_unchecked = 0;
        interrupt();
      }
    }
    check_state(x, k, t, ts, hc, radius, deepest);
  }
  loop.finish();
  return log;
}

}  // namespace twowheel
