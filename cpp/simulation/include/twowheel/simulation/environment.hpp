#pragma once
/// \file environment.hpp
/// What the world does to the wheel: the interface the simulator calls, the contact state it
/// hands over, and the paper's spring–damper contact (52) in its two readings of (53): Δx from
/// the controller's position reference (the paper's, ReferenceSpringDamperContact) and from the
/// wheel's actual position (a physical wall, SpringDamperContact).

#include <limits>
#include <memory>

#include "twowheel/core/types.hpp"

namespace twowheel {

/// Where the wheel is, as the simulator's floor contact has it at one instant: what an
/// environment acts on. Read from the contact, never re-derived from the angles, so that it is
/// right on a floor profile and the wheel radius has one source (the plant's RobotParams).
struct ContactState {
  Vector2 axle_position = Vector2::Zero();  ///< (x, z) of the wheel centre, m
  Vector2 axle_velocity = Vector2::Zero();  ///< its (ẋ, ż), m/s (zero while wedged)
  /// (x, z) where the wheel touches the floor, m: below the axle by R along the path's normal
  /// (wedged in a kink: the contact on the stretch before the kink).
  Vector2 floor_point = Vector2::Zero();
  double wheel_radius = 0.0;  ///< R, m (the plant's)
  bool wedged = false;        ///< the wheel sits in a kink of the floor, its centre fixed
  /// The controller's published position reference x^ref of (53), m (the axle's travel it
  /// wants), and its rate ẋ^ref, m/s: the values of the controller's signals named
  /// kReferencePositionSignal and kReferenceVelocitySignal at its last sample, held until the
  /// next (NaN when the controller publishes none, as before its first sample).
  double reference_position = std::numeric_limits<double>::quiet_NaN();
  double reference_velocity = std::numeric_limits<double>::quiet_NaN();

  /// The level floor at wheel angle φ = θw + θ0 (rad) and its rate φ̇ (rad/s):
  /// axle (R φ, R), velocity (R φ̇, 0), floor point (R φ, 0). For tests and direct calls.
  static ContactState level(double wheel_radius, double wheel_angle, double wheel_angle_rate);
};

/// The controller signals the simulator hands an environment as ContactState::reference_position
/// (m) and ::reference_velocity (m/s): a controller publishes its position reference by logging
/// signals of these names (PaperController does; a Python controller lists them in
/// signal_names() and returns them from signals()).
inline constexpr const char* kReferencePositionSignal = "wheel_reference_position";
inline constexpr const char* kReferenceVelocitySignal = "wheel_reference_velocity";

/// The environment's action on the robot, as parameters: an instance describes the law and
/// never changes during a run. simulate() runs its own clone() (made at the start, reset before
/// the first sample), so whatever a run switches or places lives in that copy, and one instance
/// can serve any number of runs, also at once.
///
/// The run's copy is called at each controller sample with sample() (where stateful
/// environments may update), after the controller's update at that sample (so the contact
/// state carries the reference it just published), and at every integrator stage with
/// wheel_force(), which must depend only on its arguments and the state set in sample().
///
/// A force switched on or off at an instant is switched in sample(), not by the stage times
/// in wheel_force: a switch at a sample instant T then holds over whole intervals, and the run
/// converges with the plant step at RK4's order. Tested against the stage time, the last stage
/// of the interval before T lands on T or just past it (floating point decides), and the force
/// leaks into that interval, a first-order error (test_simulation.py,
/// test_constant_wheel_force_switched_at_a_sample_instant_converges_like_the_smooth_run).
class Environment {
 public:
  virtual ~Environment() = default;
  /// A copy holding the same parameters, for one run (its state is reset by the run).
  virtual std::unique_ptr<Environment> clone() const = 0;
  /// Called once before the first sample of a run.
  virtual void reset() {}
  /// Called at each controller sample k, t = k·Ts (s), with the true state.
  /// \param q (5,) rad \param dq (5,) rad/s \param contact the wheel at t
  virtual void sample(double time, const Vector5& q, const Vector5& dq,
                      const ContactState& contact) {
    (void)time, (void)q, (void)dq, (void)contact;
  }
  /// Horizontal force on the wheel centre, N, +X. \param time s \param q (5,) rad
  /// \param dq (5,) rad/s \param contact the wheel at this stage
  virtual double wheel_force(double time, const Vector5& q, const Vector5& dq,
                             const ContactState& contact) const = 0;
  /// True for an environment whose wheel_force() ignores its arguments, depending only on what
  /// the last sample() set: the run then evaluates it once per sample interval and holds it
  /// over the integrator's stages, without building a ContactState for each stage. The force is
  /// the same either way (a shortcut, not a change of law); false unless a class says so, as
  /// for any Python subclass.
  virtual bool force_held_over_interval() const { return false; }
};

/// Flat, free floor: no force.
class FreeFloor : public Environment {
 public:
  std::unique_ptr<Environment> clone() const override { return std::make_unique<FreeFloor>(*this); }
  double wheel_force(double, const Vector5&, const Vector5&, const ContactState&) const override {
    return 0.0;
  }
  bool force_held_over_interval() const override { return true; }
};

/// A known horizontal force on the wheel (N, +X) over the sample intervals whose start lies in
/// [start_time, end_time): a push, a tow, or a calibration load for the reaction torque
/// observer. The window is decided in sample(): wheel_force ignores its time argument and
/// gives the force the last sample() switched on (none before the first). A window that holds
/// no sample instant never acts.
class ConstantWheelForce : public Environment {
 public:
  /// \param force N, +X \param start_time, end_time s, end_time >= start_time
  ConstantWheelForce(double force, double start_time,
                     double end_time = std::numeric_limits<double>::infinity());
  std::unique_ptr<Environment> clone() const override;
  void reset() override { active_ = false; }
  void sample(double time, const Vector5&, const Vector5&, const ContactState&) override {
    active_ = time >= start_time_ && time < end_time_;
  }
  double wheel_force(double, const Vector5&, const Vector5&, const ContactState&) const override {
    return active_ ? force_ : 0.0;
  }
  bool force_held_over_interval() const override { return true; }
  double force() const { return force_; }
  double start_time() const { return start_time_; }
  double end_time() const { return end_time_; }
  /// Whether the last sample() switched the force on (this instance's own calls; a run's
  /// are made on its copy).
  bool active() const { return active_; }

 private:
  double force_, start_time_, end_time_;
  bool active_ = false;
};

/// The spring–damper law (52) and the window both readings of (53) share: with p (m) the
/// penetration of the surface at x_s and ṗ (m/s) its rate,
///   F = −(K_e p + D_e·min(1, p/1 mm)·ṗ) while p > 0, clipped to F ≤ 0, else 0 (N, +X):
/// a contact pushes, never pulls, and the damping ramps in over the first millimetre so that F
/// is continuous at first touch (the printed (52) jumps by −D_e·ṗ there, which no fixed-step
/// integrator converges through: RK4 dropped to first order). K_e is a stiffness (N/m) and D_e
/// a damping (N·s/m), though the paper calls them damping and viscosity.
///
/// The surface is either fixed (`surface` finite) or, as in the paper's simulation, placed at
/// the first sample at or after `start_time` where the derived class's front is (the wheel's
/// or the reference's); the contact exists over the sample intervals whose start lies in
/// [start_time, end_time), decided in sample(). Only what p is measured from differs between
/// SpringDamperContact (the wheel) and ReferenceSpringDamperContact (the controller's
/// reference).
class SpringDamperObstacle : public Environment {
 public:
  static constexpr double kPlaceAtStart = std::numeric_limits<double>::quiet_NaN();
  /// Penetration (m) over which the damping engages linearly.
  static constexpr double kDampingDepth = 1e-3;

  /// (52) as above: F (N, +X) for the penetration p (m) at the rate ṗ (m/s).
  double law(double penetration, double rate) const;

  void reset() override;

  double stiffness() const { return stiffness_; }
  double damping() const { return damping_; }
  double start_time() const { return start_time_; }
  double end_time() const { return end_time_; }
  /// The surface position as configured, m (NaN: placed at start_time).
  double surface() const { return surface_; }
  /// The surface this instance's own sample() calls placed, m (NaN until placed; a run places
  /// it in its copy, never here).
  double placed_surface() const { return placed_; }

 protected:
  /// \param stiffness K_e, N/m (Table 5: 6000), ≥ 0 \param damping D_e, N·s/m (Table 5: 600),
  /// ≥ 0 \param start_time, end_time s, end_time >= start_time \param surface x_s, m, or
  /// kPlaceAtStart; std::invalid_argument naming the argument otherwise
  SpringDamperObstacle(double stiffness, double damping, double start_time, double end_time,
                       double surface);
  /// Whether the window holds the sample instant `time` (s).
  bool in_window(double time) const { return time >= start_time_ && time < end_time_; }
  /// At a sample at `time` (s): places the surface at `front` (m) if it is still unplaced and
  /// the window has opened.
  void place(double time, double front);

 private:
  double stiffness_, damping_, start_time_, end_time_, surface_;
  double placed_;
};

/// Spring–damper contact (52) on the wheel's actual position, a physical wall (the named
/// variant of the paper's; ReferenceSpringDamperContact is (53) as printed): the penetration is
/// the wheel's front x + R past the surface, p = x + R − x_s, at the rate ẋ, with x, ẋ and R the
/// contact state's axle position, velocity and wheel radius (SpringDamperObstacle's law and
/// window). The paper's (53) measures Δx from the controller's reference x^ref; a physical
/// surface acts on the wheel's actual position (errata 9), as here: the wheel rebounds, and in
/// the paper scenario the force lasts 4.501–4.624 s. wheel_force evaluates the law at every
/// integrator stage while the last sample() left the window open (it ignores its time).
class SpringDamperContact : public SpringDamperObstacle {
 public:
  /// \param stiffness K_e, N/m (Table 5: 6000) \param damping D_e, N·s/m (Table 5: 600)
  /// \param start_time, end_time s \param surface x_s, m, or kPlaceAtStart
  SpringDamperContact(double stiffness, double damping, double start_time, double end_time,
                      double surface = kPlaceAtStart);

  /// The paper's force injection: contact from 4.5 s to 5.0 s, Table 5's K_e and D_e,
  /// the surface where the wheel's front is at 4.5 s.
  static SpringDamperContact paper_injection();

  std::unique_ptr<Environment> clone() const override;
  void reset() override;
  void sample(double time, const Vector5& q, const Vector5& dq,
              const ContactState& contact) override;
  double wheel_force(double time, const Vector5& q, const Vector5& dq,
                     const ContactState& contact) const override;

 private:
  bool active_ = false;
};

/// The paper's obstacle as (52)–(53) print it: Δx = x_env − x^ref is measured from the
/// controller's position reference x^ref (ContactState::reference_position, the controller's
/// signal kReferencePositionSignal), not from the wheel: p = x^ref + R − x_s (m), the
/// reference's penetration of the surface at x_s, and ṗ = ẋ^ref (m/s), in SpringDamperObstacle's
/// law. So a reference that keeps moving into the object keeps the force on, and what yields to
/// it is the compliance (24)–(25), which moves the reference back: the paper's "force injected
/// into the wheel controller" for the whole 4.5–5.0 s. Which of the controller's references is
/// x^ref is the controller's choice (PaperControllerConfig::obstacle_reference).
///
/// The force is decided in sample() from the reference the controller published at that sample
/// and held over the interval (wheel_force ignores its arguments): the reference itself is held.
/// The surface is placed where the reference's front is, x^ref + R, when the window opens. A
/// sample inside the window whose reference is not finite (a controller that publishes none)
/// throws std::invalid_argument naming the signals and the time.
class ReferenceSpringDamperContact : public SpringDamperObstacle {
 public:
  /// \param stiffness K_e, N/m (Table 5: 6000) \param damping D_e, N·s/m (Table 5: 600)
  /// \param start_time, end_time s \param surface x_s, m, or kPlaceAtStart
  ReferenceSpringDamperContact(double stiffness, double damping, double start_time, double end_time,
                               double surface = kPlaceAtStart);

  /// The paper's force injection (§6A): contact from 4.5 s to 5.0 s, Table 5's K_e and D_e, the
  /// surface where the reference's front is at 4.5 s.
  static ReferenceSpringDamperContact paper_injection();

  /// F (N, +X) of (52)–(53) for the reference x^ref (m) and ẋ^ref (m/s), the wheel radius R (m)
  /// and the surface x_s (m): the closed form sample() evaluates.
  double force(double reference_position, double reference_velocity, double wheel_radius,
               double surface) const;

  std::unique_ptr<Environment> clone() const override;
  void reset() override;
  void sample(double time, const Vector5& q, const Vector5& dq,
              const ContactState& contact) override;
  double wheel_force(double, const Vector5&, const Vector5&, const ContactState&) const override {
    return held_force_;
  }
  bool force_held_over_interval() const override { return true; }

 private:
  double held_force_ = 0.0;
};

}  // namespace twowheel
