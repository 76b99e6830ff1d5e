#pragma once
/// \file motion_command.hpp
/// The straight-line trajectory the robot follows once balanced, and the outer loop that turns
/// its tracking error into a COG command (the paper leaves this loop implicit).

#include <limits>

namespace twowheel {

/// The reference at one instant: travel (m), velocity (m/s), acceleration (m/s²).
struct MotionSample {
  double position = 0.0, velocity = 0.0, acceleration = 0.0;
};

/// A trapezoidal velocity profile of the wheel's travel x (m): at rest until `start_time`,
/// then accelerating at `acceleration` to `speed`, cruising, and decelerating to stop after
/// `distance` (infinite: never stops).
struct MotionProfile {
  double start_time = 2.0;     ///< s: the robot balances in place before this (inf: always)
  double speed = 0.1;          ///< m/s (signed: negative drives backwards)
  double acceleration = 0.2;   ///< m/s², > 0
  double distance = std::numeric_limits<double>::infinity();  ///< m (inf: never stops)

  /// The reference at time t (s; not NaN, ±inf allowed), the travel relative to the start
  /// position. Checks the profile first (validate()). With τ = t − start_time, v = |speed|,
  /// a = acceleration, d = distance: ramp ½aτ² up to τ = v/a, cruise at v, ramp down, rest at d;
  /// when d < v²/a the profile is triangular, peaking at √(a d) after √(d/a).
  MotionSample evaluate(double t) const;
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &MotionProfile::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("start_time", &MotionProfile::start_time);
    visit("speed", &MotionProfile::speed);
    visit("acceleration", &MotionProfile::acceleration);
    visit("distance", &MotionProfile::distance);
  }
};

/// Outer loop: the acceleration wanted from the tracking error,
///   a = a_ref + k_x (x_ref − x) + k_v (ẋ_ref − ẋ), clipped to ±max_acceleration,
/// with the profile starting from wherever the robot is at its start time; before that,
/// a = −k_hold ẋ.
/// realized the way an inverted pendulum accelerates: by leaning its COG forward by
/// z_cog · a / g. The COG command goes to the arm COG task, and the body-angle command to the
/// balance law is the lean that puts the COG there at the nominal arm posture.
struct MotionGains {
  double position_gain = 3.0;     ///< k_x, s⁻², while following the profile
  double velocity_gain = 4.0;     ///< k_v, s⁻¹, while following the profile
  /// Before the profile starts the robot only balances: the outer loop just damps its drift,
  /// a = −k_hold ẋ, gently enough that the lean it asks for (a·z/(g·l0)) stays below ~1e-3 rad
  /// for the drift left by a 0.05 rad start. s⁻¹.
  double hold_velocity_gain = 0.1;
  double max_acceleration = 1.0;  ///< m/s²

  /// Both accelerations check the gains first (validate()).
  /// Before the profile starts: a = −k_hold ẋ, clipped to ±max_acceleration, m/s².
  /// \param velocity ẋ, m/s, finite
  double hold_acceleration(double velocity) const;
  /// While following the profile: a = a_ref + k_x (x_ref − x) + k_v (ẋ_ref − ẋ), clipped to
  /// ±max_acceleration, m/s². \param reference x_ref (m, absolute travel), ẋ_ref (m/s),
  /// a_ref (m/s²) \param position x, m \param velocity ẋ, m/s; all finite
  double tracking_acceleration(const MotionSample& reference, double position,
                               double velocity) const;
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &MotionGains::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("position_gain", &MotionGains::position_gain);
    visit("velocity_gain", &MotionGains::velocity_gain);
    visit("hold_velocity_gain", &MotionGains::hold_velocity_gain);
    visit("max_acceleration", &MotionGains::max_acceleration);
  }
};

}  // namespace twowheel
