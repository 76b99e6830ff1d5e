#include "twowheel/simulation/environment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

void require_window(double start_time, double end_time) {
  if (std::isnan(start_time) || std::isnan(end_time) || !(end_time >= start_time)) {
    throw std::invalid_argument("end_time must be >= start_time (both not NaN), got start_time = " +
                                format_value(start_time) + ", end_time = " +
                                format_value(end_time));
  }
}

}  // namespace

ContactState ContactState::level(double wheel_radius, double wheel_angle,
                                 double wheel_angle_rate) {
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

SpringDamperContact::SpringDamperContact(double stiffness, double damping, double start_time,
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

SpringDamperContact SpringDamperContact::paper_injection() {
  return SpringDamperContact(6000.0, 600.0, 4.5, 5.0);
}

std::unique_ptr<Environment> SpringDamperContact::clone() const {
  return std::make_unique<SpringDamperContact>(*this);
}

void SpringDamperContact::reset() {
  placed_ = surface_;
  active_ = false;
}

void SpringDamperContact::sample(double time, const Vector5&, const Vector5&,
                                 const ContactState& contact) {
  active_ = time >= start_time_ && time < end_time_;
  if (std::isnan(placed_) && time >= start_time_) {
    placed_ = contact.axle_position.x() + contact.wheel_radius;
  }
}

double SpringDamperContact::wheel_force(double, const Vector5&, const Vector5&,
                                        const ContactState& contact) const {
  if (!active_ || std::isnan(placed_)) return 0.0;
  const double penetration = contact.axle_position.x() + contact.wheel_radius - placed_;
  if (penetration <= 0.0) return 0.0;
  const double rate = contact.axle_velocity.x();
  // The damper engages over the first kDampingDepth of penetration: (52) as printed jumps by
  // −D·ṗ at first touch, a discontinuity in the state that no fixed-step integrator converges
  // through (RK4 dropped to first order); the ramp keeps the force continuous.
  const double damping = damping_ * std::min(1.0, penetration / kDampingDepth);
  return std::min(0.0, -(stiffness_ * penetration + damping * rate));
}

}  // namespace twowheel
