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
  double start_time = 2.0;    ///< s: the robot balances in place before this (inf: always)
  double speed = 0.1;         ///< m/s (signed: negative drives backwards)
  double acceleration = 0.2;  ///< m/s², > 0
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
///   a = clip(a_ref + k_x sat_b(x_ref − x) + k_v (ẋ_ref − ẋ), ±max_acceleration) + I,
/// I the load integral (LoadIntegrator: k_i = integral_gain, 0 by default, off; |I| ≤ max_push),
/// sat_b clamping the error to ±tracking_error_bound (b), and the reference waiting
/// (MotionReference) while the robot lags it by more than b,
/// with the profile starting from wherever the robot is at its start time; before that,
/// a = −k_hold ẋ.
/// realized the way an inverted pendulum accelerates: by leaning its COG forward by
/// z_cog · a / g. The COG command goes to the arm COG task, and the body-angle command to the
/// balance law is the lean that puts the COG there at the nominal arm posture.
struct MotionGains {
  /// The defaults are robot_design()'s, the gains of the default PaperControllerConfig.
  double position_gain = 1.0;  ///< k_x, s⁻², while following the profile
  double velocity_gain = 2.0;  ///< k_v, s⁻¹, while following the profile
  /// Before the profile starts the robot only balances: the outer loop just damps its drift,
  /// a = −k_hold ẋ, gently enough that the lean it asks for stays below ~1e-3 rad for the drift
  /// left by a 0.05 rad start (docs/controller.md). s⁻¹.
  double hold_velocity_gain = 0.03;
  /// m/s²: 0.3, the acceleration the clip of 1 m/s² really allowed with the cart model's lean
  /// (a third of the true one); with the true lean 1 m/s² asks for a 0.39 rad lean and the
  /// robot pushed back in the paper scenario fell (docs/controller.md, "Motion").
  double max_acceleration = 0.3;
  /// b, m: the largest tracking error the loop acts on. The reference slows from a lag of b/2
  /// and waits at b (MotionReference), and the error is clamped to ±b, so a robot held back does
  /// not wind the loop up; inf: neither (the loop before issue 15).
  double tracking_error_bound = 0.3;
  /// k_i, s⁻³: the load integral I (LoadIntegrator) grows at k_i sat_b(x_ref − x), so a steady
  /// load (a drag, a slope) is held with no steady tracking error; 0: no integral
  /// (robot_design_without_integral()). 0.3: the loop s³ + k_v s² + k_x s + k_i has its poles at
  /// −1.45 and −0.27 ± 0.36j (ζ = 0.6); held at e = b it reaches max_push in 5.6 s.
  double integral_gain = 0.3;
  /// k_u, s⁻²: while the robot runs faster than the commanded speed ẋ_c (the profile's, not
  /// the waiting reference's) in the direction I pushes by more than the margin m, I also falls
  /// by k_u·(|ẋ − ẋ_c| − m) per s (to zero, not beyond): the integral holds a load and does not
  /// push a robot that is already faster than commanded, as one released over an edge.
  double integral_release_gain = 20.0;
  /// m, m/s: the speed excess the release ignores, above the ripple of a steady cruise (whose
  /// one-sided mean would otherwise bias I and leave a steady error).
  double integral_release_margin = 0.05;
  /// m/s²: |I| ≤ max_push, so |a| ≤ max_acceleration + max_push. 0.5: the lean for 0.8 m/s² is
  /// 0.31 rad, 0.49 rad short of the 0.8 rad fall angle, a push of about 29 N held by the lean
  /// (docs/controller.md, "Motion").
  double max_push = 0.5;

  /// The defaults before issue 15, tuned with the balance gains designed on the cart model (13)
  /// (BalanceGains::default_design) and the cart model's lean: k_x = 3, k_v = 4, k_hold = 0.1,
  /// 1 m/s², no error bound (PaperControllerConfig::cart_model_design()).
  static MotionGains cart_model_default();
  /// The defaults, for the lean with the wheel's reaction (which realizes the acceleration
  /// asked for): k_x = 1 s⁻², k_v = 2 s⁻¹ (a double pole at −1 rad/s), k_hold = 0.03 s⁻¹,
  /// 0.3 m/s², b = 0.3 m, and the load integral k_i = 0.3 s⁻³, k_u = 20 s⁻², m = 0.05 m/s,
  /// max_push = 0.5 m/s² (docs/controller.md, "Motion").
  static MotionGains robot_design();
  /// robot_design() without the load integral (k_i = 0): the defaults of issue 15 before it.
  static MotionGains robot_design_without_integral();

  /// Both accelerations check the gains first (validate()).
  /// Before the profile starts: a = −k_hold ẋ, clipped to ±max_acceleration, m/s².
  /// \param velocity ẋ, m/s, finite
  double hold_acceleration(double velocity) const;
  /// While following the profile: a = a_ref + k_x sat_b(x_ref − x) + k_v (ẋ_ref − ẋ), clipped to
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
    visit("tracking_error_bound", &MotionGains::tracking_error_bound);
    visit("integral_gain", &MotionGains::integral_gain);
    visit("integral_release_gain", &MotionGains::integral_release_gain);
    visit("integral_release_margin", &MotionGains::integral_release_margin);
    visit("max_push", &MotionGains::max_push);
  }
};

/// The motion loop's load integral I, m/s²: the acceleration a steady load takes (a drag F
/// held by the lean it asks for, a slope, an edge the robot pushes against). Each sample, after
/// its value has been used, I advances by
///   I += Ts·k_i·e,                e = sat_b(x_ref − x) (m), the tracking error the loop sees;
///   I −= Ts·k_u·(|ẋ − ẋ_c| − m)   while the robot runs faster than the commanded speed ẋ_c in
///                                 I's direction ((ẋ − ẋ_c)·I > 0) by more than m, to zero but
///                                 not past it;
/// then is clamped to ±max_push. Held at the waiting reference (e = b), I grows at k_i·b to
/// max_push; released, it unwinds as soon as the robot moves faster than the reference.
class LoadIntegrator {
 public:
  /// \param gains its integral_gain, integral_release_gain, _margin, max_push (checked by
  /// MotionGains::validate) \param sample_time Ts, s, > 0; std::invalid_argument otherwise.
  LoadIntegrator(const MotionGains& gains, double sample_time);

  /// I, m/s².
  double value() const { return value_; }
  /// Advances one sample. \param error e = sat_b(x_ref − x), m \param velocity_excess
  /// ẋ − ẋ_c, m/s, ẋ_c the commanded speed (PaperController: the profile's velocity at the
  /// waiting reference's profile time); both finite (std::invalid_argument naming them).
  void update(double error, double velocity_excess);
  void reset() { value_ = 0.0; }

 private:
  double integral_gain_, release_gain_, release_margin_, max_push_, sample_time_;
  double value_ = 0.0;
};

/// The profile's reference with a clock that waits. With L the robot's lag behind the
/// reference in the profile's direction of travel and b = `error_bound` (m), the profile time
/// advances each sample by σ·Ts, σ = clamp(2 (1 − L/b), 0, 1): at full rate while L ≤ b/2,
/// stopped at L = b; the reference's velocity and acceleration are σ times the profile's. A
/// robot held still in the cruise sees the lag approach b as b − L[k] = (b/2)(1 − 2 v Ts/b)^k
/// from L = b/2 on, never beyond it; released, it chases a reference at most b ahead, not the
/// distance the profile would have covered meanwhile (docs/controller.md, "Motion").
class MotionReference {
 public:
  /// \param profile checked (validate()) \param error_bound b, m, > 0 (inf: never waits)
  /// \param sample_time Ts, s, > 0; std::invalid_argument naming the argument otherwise
  MotionReference(const MotionProfile& profile, double error_bound, double sample_time);

  /// Starts the profile at the robot's travel `position` (m), τ = 0: the first update
  /// returns the profile's start.
  void start(double position);
  /// The reference (x_ref absolute, m; ẋ_ref, m/s; ẍ_ref, m/s²) at this sample for the robot at
  /// travel `position` (m, finite); advances τ by σ·Ts first (the first update: τ = 0).
  MotionSample update(double position);

  /// τ, s: how far along the profile the reference is.
  double profile_time() const { return profile_time_; }
  /// Whether the last update slowed the clock (σ < 1).
  bool waiting() const { return waiting_; }
  /// σ of the last update, in [0, 1].
  double clock_rate() const { return rate_; }

 private:
  MotionProfile profile_;
  double error_bound_, sample_time_;
  double start_position_ = 0.0, profile_time_ = 0.0, rate_ = 1.0;
  bool first_ = true, waiting_ = false;
};

}  // namespace twowheel
