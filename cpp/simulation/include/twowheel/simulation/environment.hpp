#pragma once
/// \file environment.hpp
/// What the world does to the wheel: the interface the simulator calls, and the paper's
/// spring–damper contact (eq. (52)–(53), corrected to act on the wheel's actual position).

#include <limits>

#include "twowheel/core/types.hpp"

namespace twowheel {

/// The environment's action on the robot. The simulator calls sample() once per controller
/// sample (where stateful environments may update), and wheel_force() at every integrator
/// stage; wheel_force must depend only on its arguments and the state set in sample().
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
  virtual void reset() {}
  /// Called at each controller sample k, t = k·Ts (s), with the true state.
  virtual void sample(double time, const Vector5& q, const Vector5& dq) {
    (void)time, (void)q, (void)dq;
  }
  /// Horizontal force on the wheel centre, N, +X. \param time s \param q (5,) rad
  /// \param dq (5,) rad/s
  virtual double wheel_force(double time, const Vector5& q, const Vector5& dq) const = 0;
};

/// Flat, free floor: no force.
class FreeFloor : public Environment {
 public:
  double wheel_force(double, const Vector5&, const Vector5&) const override { return 0.0; }
};

/// A known horizontal force on the wheel (N, +X) over the sample intervals whose start lies in
/// [start_time, end_time): a push, a tow, or a calibration load for the reaction torque
/// observer. The window is decided in sample(): wheel_force ignores its time argument and
/// gives the force the last sample() switched on (none before the first). A window that holds
/// no sample instant never acts.
class ConstantWheelForce : public Environment {
 public:
  ConstantWheelForce(double force, double start_time,
                     double end_time = std::numeric_limits<double>::infinity());
  void reset() override { active_ = false; }
  void sample(double time, const Vector5&, const Vector5&) override {
    active_ = time >= start_time_ && time < end_time_;
  }
  double wheel_force(double, const Vector5&, const Vector5&) const override {
    return active_ ? force_ : 0.0;
  }
  double force() const { return force_; }
  double start_time() const { return start_time_; }
  double end_time() const { return end_time_; }

 private:
  double force_, start_time_, end_time_;
  bool active_ = false;
};

/// Spring–damper contact (52): while the wheel's front x + R is past the surface at x_s,
/// penetration p = x + R − x_s > 0, the surface pushes back with
///   F = −(K_e p + D_e·min(1, p/1 mm)·ṗ), clipped to F ≤ 0 (a contact pushes, never pulls);
/// the damping ramps in over the first millimetre so that F is continuous at first touch.
/// The paper's (53) measures Δx from the controller's reference x^ref; a physical surface acts
/// on the wheel's actual position (errata 9), as here. K_e is a stiffness (N/m) and D_e a
/// damping (N·s/m), though the paper calls them damping and viscosity.
///
/// The surface is either fixed (`surface` finite) or, as in the paper's simulation, placed
/// where the wheel's front is at the first sample at or after `start_time`; the contact exists
/// over the sample intervals whose start lies in [start_time, end_time) (decided in sample():
/// wheel_force ignores its time argument and acts while the last sample() left it on).
class SpringDamperContact : public Environment {
 public:
  static constexpr double kPlaceAtStart = std::numeric_limits<double>::quiet_NaN();
  /// Penetration (m) over which the damping engages linearly, so that the force is
  /// continuous at first touch (the printed (52) jumps by −D_e·ṗ there).
  static constexpr double kDampingDepth = 1e-3;

  /// \param stiffness K_e, N/m (Table 5: 6000) \param damping D_e, N·s/m (Table 5: 600)
  /// \param radius wheel radius R, m \param start_time, end_time s
  /// \param surface x_s, m, or kPlaceAtStart
  SpringDamperContact(double stiffness, double damping, double radius, double start_time,
                      double end_time, double surface = kPlaceAtStart);

  /// The paper's force injection: contact from 4.5 s to 5.0 s, Table 5's K_e and D_e,
  /// the surface where the wheel is at 4.5 s.
  static SpringDamperContact paper_injection(double radius = 0.2);

  void reset() override;
  void sample(double time, const Vector5& q, const Vector5& dq) override;
  double wheel_force(double time, const Vector5& q, const Vector5& dq) const override;

  double stiffness() const { return stiffness_; }
  double damping() const { return damping_; }
  double start_time() const { return start_time_; }
  double end_time() const { return end_time_; }
  double radius() const { return radius_; }
  /// The surface position in use, m (NaN until placed).
  double surface() const { return placed_; }
  /// The surface position as configured, m (NaN: placed at start_time).
  double configured_surface() const { return surface_; }

 private:
  double stiffness_, damping_, radius_, start_time_, end_time_, surface_;
  double placed_;
  bool active_ = false;
};

}  // namespace twowheel
