#include "twowheel/observers/reaction_torque_observer.hpp"

#include "twowheel/core/errors.hpp"

namespace twowheel {

ReactionTorqueObserver::ReactionTorqueObserver(double gain, double nominal_inertia,
                                               double nominal_torque_constant, double sample_time,
                                               const JointFriction& friction)
    : DisturbanceObserver(gain, nominal_inertia, nominal_torque_constant, sample_time),
      friction_(friction) {
  friction_.validate("friction");
}

double ReactionTorqueObserver::update(double current, double velocity, double interactive_torque) {
  require_finite(current, "current");
  require_finite(velocity, "velocity");
  require_finite(interactive_torque, "interactive_torque");
  if (!has_previous()) {
    DisturbanceObserver::reset(velocity);
    return estimate();
  }
  const double mean_velocity = 0.5 * (velocity + previous_velocity());
  const double raw =
      raw_disturbance(current, velocity) - interactive_torque - friction_.torque(mean_velocity);
  advance(raw, velocity);
  return estimate();
}

double ReactionTorqueObserver::environment_force(double lever_arm) const {
  require_positive(lever_arm, "lever_arm");
  return estimate() / lever_arm;
}

}  // namespace twowheel
