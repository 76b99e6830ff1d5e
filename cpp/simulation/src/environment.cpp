#include "twowheel/simulation/environment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

void require_window(double start_time, double end_time) {
  if (std::isnan(start_time) || std::isnan(end_time) || !(end_time >= start_time)) {
    throw std::invalid_argument("end_time must be >= start_time (both not NaN), got start_time = " +
                                format_value(start_time) +
                                ", end_time = " + format_value(end_time));
  }
}

}  // namespace

ContactState ContactState::level(double wheel_radius, double wheel_angle, double wheel_angle_rate) {
  require_positive(wheel_radius, "wheel_radius");
  ContactState c;
  c.axle_position = Vector2(wheel_radius * wheel_angle, wheel_radius);
  c.axle_velocity = Vector2(wheel_radius * wheel_angle_rate, 0.0);
  c.floor_point = Vector2(wheel_radius * wheel_angle, 0.0);
  c.wheel_radius = wheel_radius;
  return c;
}

ConstantWheelForce::ConstantWheelForce(double force, double start_time, double end_time)
    : force_(force), start_time_(start_time), end_time_(end_time) {
  require_finite(force, "force");
  require_window(start_time, end_time);
}

std::unique_ptr<Environment> ConstantWheelForce::clone() const {
  return std::make_unique<ConstantWheelForce>(*this);
}

SpringDamperObstacle::SpringDamperObstacle(double stiffness, double damping, double start_time,
                                           double end_time, double surface)
    : stiffness_(stiffness),
      damping_(damping),
      start_time_(start_time),
      end_time_(end_time),
      surface_(surface),
      placed_(surface) {
  require_non_negative(stiffness, "stiffness");
  require_non_negative(damping, "damping");
  require_window(start_time, end_time);
  if (std::isinf(surface)) {
    throw std::invalid_argument("surface must be finite or NaN (placed at start), got " +
                                format_value(surface));
  }
}

double SpringDamperObstacle::law(double penetration, double rate) const {
  if (penetration <= 0.0) return 0.0;
  const double ramped = damping_ * std::min(1.0, penetration / kDampingDepth);
  return std::min(0.0, -(stiffness_ * penetration + ramped * rate));
}

void SpringDamperObstacle::reset() { placed_ = surface_; }

void SpringDamperObstacle::place(double time, double front) {
  if (std::isnan(placed_) && time >= start_time_) placed_ = front;
}

SpringDamperContact::SpringDamperContact(double stiffness, double damping, double start_time,
                                         double end_time, double surface)
    : SpringDamperObstacle(stiffness, damping, start_time, end_time, surface) {}

SpringDamperContact SpringDamperContact::paper_injection() {
  return SpringDamperContact(6000.0, 600.0, 4.5, 5.0);
}

std::unique_ptr<Environment> SpringDamperContact::clone() const {
  return std::make_unique<SpringDamperContact>(*this);
}

void SpringDamperContact::reset() {
  SpringDamperObstacle::reset();
  active_ = false;
}

void SpringDamperContact::sample(double time, const Vector5&, const Vector5&,
                                 const ContactState& contact) {
  active_ = in_window(time);
  place(time, contact.axle_position.x() + contact.wheel_radius);
}

double SpringDamperContact::wheel_force(double, const Vector5&, const Vector5&,
                                        const ContactState& contact) const {
  if (!active_ || std::isnan(placed_surface())) return 0.0;
  return law(contact.axle_position.x() + contact.wheel_radius - placed_surface(),
             contact.axle_velocity.x());
}

ReferenceSpringDamperContact::ReferenceSpringDamperContact(double stiffness, double damping,
                                                           double start_time, double end_time,
                                                           double surface)
    : SpringDamperObstacle(stiffness, damping, start_time, end_time, surface) {}

ReferenceSpringDamperContact ReferenceSpringDamperContact::paper_injection() {
  return ReferenceSpringDamperContact(6000.0, 600.0, 4.5, 5.0);
}

std::unique_ptr<Environment> ReferenceSpringDamperContact::clone() const {
  return std::make_unique<ReferenceSpringDamperContact>(*this);
}

void ReferenceSpringDamperContact::reset() {
  SpringDamperObstacle::reset();
  held_force_ = 0.0;
}

double ReferenceSpringDamperContact::force(double reference_position, double reference_velocity,
                                           double wheel_radius, double surface) const {
  // (53): Δx = x_env − x^ref, so the penetration −Δx is the reference's front past the surface.
  return law(reference_position + wheel_radius - surface, reference_velocity);
}

void ReferenceSpringDamperContact::sample(double time, const Vector5&, const Vector5&,
                                          const ContactState& contact) {
  held_force_ = 0.0;
  if (!in_window(time)) return;
  if (!std::isfinite(contact.reference_position) || !std::isfinite(contact.reference_velocity)) {
    throw std::invalid_argument(
        std::string("ReferenceSpringDamperContact measures (53)'s Δx from the controller's "
                    "position reference, but at t = ") +
        format_value(time) + " s it is (" + format_value(contact.reference_position) + " m, " +
        format_value(contact.reference_velocity) +
        " m/s): the controller must publish signals "
        "named '" +
        kReferencePositionSignal + "' (m) and '" + kReferenceVelocitySignal +
        "' (m/s), as PaperController does; for a wall on the wheel's actual position use "
        "SpringDamperContact");
  }
  place(time, contact.reference_position + contact.wheel_radius);
  held_force_ = force(contact.reference_position, contact.reference_velocity, contact.wheel_radius,
                      placed_surface());
}

}  // namespace twowheel
