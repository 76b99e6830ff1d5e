#pragma once
/// \file actuator.hpp
/// The plant side of one motor: ideal current driver, torque constant, limit, friction.

#include <algorithm>

#include "twowheel/model/friction.hpp"

namespace twowheel {

/// A motor of the plant (the truth the simulator uses; the controller has only nominal values).
/// The ideal current driver applies the reference current (eq. (38)), clipped to
/// ±current_limit; the joint then receives Kt·I minus its friction.
struct ActuatorParams {
  double torque_constant = 1.0;  ///< Kt, N·m/A, at the joint (gear ratio included)
  double current_limit = 1e300;  ///< A, > 0 (inf: no limit); the torque limit is Kt·current_limit
  JointFriction friction;        ///< the joint's true friction

  /// Torque the motor applies for `current_reference` (A): Kt·clip(I), N·m.
  double motor_torque(double current_reference) const {
    return torque_constant * std::clamp(current_reference, -current_limit, current_limit);
  }

  /// Torque on the joint, N·m: motor_torque(current) − friction.torque(velocity).
  double joint_torque(double current_reference, double velocity) const {
    return joint_torque_from_motor(motor_torque(current_reference), velocity);
  }

  /// The same from the motor's torque `motor` (N·m) already computed: the simulator holds the
  /// current over a sample interval, so it computes motor_torque once a sample and this at
  /// each RK4 stage. Inline, like friction.torque: four calls per stage.
  double joint_torque_from_motor(double motor, double velocity) const {
    return motor - friction.torque(velocity);
  }

  /// Throws std::invalid_argument naming `name`.field.
  void validate(const char* name = "actuator") const;

  /// Every field once, in declaration order, as `visit("name", &ActuatorParams::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("torque_constant", &ActuatorParams::torque_constant);
    visit("current_limit", &ActuatorParams::current_limit);
    visit("friction", &ActuatorParams::friction);
  }
};

}  // namespace twowheel
