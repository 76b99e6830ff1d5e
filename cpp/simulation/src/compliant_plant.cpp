#include "twowheel/simulation/compliant_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "twowheel/core/errors.hpp"

namespace twowheel {

CompliantPlant::CompliantPlant(const RobotModel& model, const FloorProfile& floor,
                               const ContactParams& params)
    : model_(model), floor_(floor), contact_(floor, params, model.params().wheel_radius) {}

CompliantPlant::State CompliantPlant::initial_state(const Vector5& q, const Vector5& dq) const {
  const Vector7 s0 = free_plane_coordinates(model_, q);
  require_finite(dq, "dq");
  const double r = model_.params().wheel_radius;
  State x = State::Zero();
  x.head<kFreeCoordinates>() = s0;
  // The axle's height at which the contact carries the whole weight at rest.
  x[kFreeZ] = contact_.resting_height(s0[kFreeX], model_.total_mass() * model_.params().gravity);
  x.tail<kFreeCoordinates>() << r * (dq[kWheel] + dq[kBody]), 0.0, dq;
  return x;
}

ContactForces CompliantPlant::contact_forces(const State& x) const {
  return contact_.forces(Vector2(x[kFreeX], x[kFreeZ]),
                         Vector2(x[kFreeCoordinates + kFreeX], x[kFreeCoordinates + kFreeZ]),
                         x[kFreeCoordinates + kFreeWheel] + x[kFreeCoordinates + kFreeBody]);
}

Vector7 CompliantPlant::generalized_force(const ContactForces& forces) {
  Vector7 q = Vector7::Zero();
  q[kFreeX] = forces.force.x();
  q[kFreeZ] = forces.force.y();
  q[kFreeWheel] = forces.axle_torque;
  q[kFreeBody] = forces.axle_torque;
  return q;
}

CompliantPlant::State CompliantPlant::rate(const State& x, const Vector7& applied,
                                           ContactForces* contact) const {
  const ContactForces forces = contact_forces(x);
  if (contact) *contact = forces;
  const Vector7 s = x.head<kFreeCoordinates>(), ds = x.tail<kFreeCoordinates>();
  State out;
  out << ds, free_plane_acceleration(model_, s, ds, applied + generalized_force(forces));
  return out;
}

double CompliantPlant::mechanical_energy(const State& x) const {
  const Vector7 s = x.head<kFreeCoordinates>(), ds = x.tail<kFreeCoordinates>();
  return free_plane_kinetic_energy(model_, s, ds) + free_plane_potential_energy(model_, s);
}

double CompliantPlant::contact_energy(const State& x) const {
  return contact_forces(x).elastic_energy;
}

int CompliantPlant::substeps(double plant_step, const State& x) const {
  require_positive(plant_step, "plant_step");
  const FreePlaneTerms terms =
      free_plane_terms(model_, x.head<kFreeCoordinates>(), Vector7::Zero());
  const Matrix7 mobility = terms.mass_matrix.inverse();
  const double r = model_.params().wheel_radius;
  Vector7 tangential = Vector7::Zero();
  tangential << 1.0, 0.0, -r, -r, 0.0, 0.0, 0.0;  // slip ẋ − R φ̇ on the level floor
  const ContactParams& p = contact_.params();
  const double k = contact_.max_stiffness();
  const double omega = std::sqrt(k * mobility(kFreeZ, kFreeZ));
  const double weight = model_.total_mass() * model_.params().gravity;
  const double lambda = p.friction_coefficient * 2.0 * weight *
                        tangential.dot(mobility * tangential) / p.slip_velocity;
  const double normal_steps = std::ceil(plant_step * omega / 0.5 * (1.0 - 1e-12));
  const double friction_steps = std::ceil(plant_step * lambda / 2.0 * (1.0 - 1e-12));
  const double steps = std::max({1.0, normal_steps, friction_steps});
  if (steps > kMaxSubsteps) {
    const bool normal = normal_steps >= friction_steps;
    const std::string key =
        normal ? "contact.tyre_stiffness = " + format_value(p.tyre_stiffness) +
                     " N/m² (in series with the floor's, at most " + format_value(k) +
                     " N/m over the disc's width)"
               : "contact.slip_velocity = " + format_value(p.slip_velocity) + " m/s";
    throw std::invalid_argument(
        key + " is too stiff for plant_step = " + format_value(plant_step) + " s: it needs " +
        format_value(steps) + " RK4 substeps per step, more than " + std::to_string(kMaxSubsteps) +
        (normal ? " (soften the contact or shorten plant_step)"
                : " (raise slip_velocity, lower friction_coefficient or shorten plant_step)"));
  }
  return static_cast<int>(steps);
}

}  // namespace twowheel
