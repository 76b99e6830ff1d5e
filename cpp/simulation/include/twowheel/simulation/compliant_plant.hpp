#pragma once
/// \file compliant_plant.hpp
/// The plant of the compliant contact mode: the free-plane robot (model/free_plane_dynamics)
/// on a CompliantContact, its state x = (s, ṡ) with s = (x, z, θw, θ0, θ1, θ2, θ3), and the
/// step size the contact's stiffness allows. simulate() runs it when
/// SimulationOptions::contact.compliant is set (compliant_simulation.cpp).

#include "twowheel/model/free_plane_dynamics.hpp"
#include "twowheel/terrain/compliant_contact.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

class CompliantPlant {
 public:
  using State = Eigen::Matrix<double, 2 * kFreeCoordinates, 1>;  ///< (14,) s then ṡ

  /// std::invalid_argument naming the field for bad contact parameters.
  /// `model` and `floor` are held by reference: they must outlive the plant.
  CompliantPlant(const RobotModel& model, const FloorProfile& floor, const ContactParams& params);
  CompliantPlant(const RobotModel&, FloorProfile&&, const ContactParams&) = delete;
  CompliantPlant(RobotModel&&, const FloorProfile&, const ContactParams&) = delete;

  /// The state of the rigid model's (q, q̇) on this floor: x = R (θw + θ0), the axle at rest on
  /// the floor under it pressed in by the static deflection under the weight m g
  /// (CompliantContact::resting_height), ẋ = R (θ̇w + θ̇0), ż = 0.
  State initial_state(const Vector5& q, const Vector5& dq) const;

  /// The contact at state `x` (14,).
  ContactForces contact_forces(const State& x) const;
  /// The generalized force (7,) of the contact forces: (F_x, F_z, τ, τ, 0, 0, 0) with τ the
  /// axle torque (φ = θw + θ0).
  static Vector7 generalized_force(const ContactForces& forces);

  /// ẋ (14,) with `applied` (7,) the generalized forces besides the contact's (the motors on
  /// θw, θ1..θ3, an environment's horizontal force on x); the contact found on the way in
  /// `contact` if given.
  State rate(const State& x, const Vector7& applied, ContactForces* contact = nullptr) const;

  /// Kinetic plus potential energy, J (the contact's stored energy not included).
  double mechanical_energy(const State& x) const;
  /// The contact's stored elastic energy at x, J: Σ ½ k δ² over the touching points.
  double contact_energy(const State& x) const;

  /// RK4 steps per plant step `plant_step` (s) the contact needs at configuration `x`: the
  /// step h is at most 0.5/ω (ω = √(k_max · n·M⁻¹·n) the stiffest normal mode of the wheel on
  /// the floor) and at most 2/λ (λ = μ · 2 m g · t·M⁻¹·t / v_s, the rate at which the
  /// regularized friction brings a slip to rest under twice the weight; RK4 is stable to
  /// λh = 2.78 and at λh = 2 still decays the slip without overshoot). More than
  /// kMaxSubsteps is a std::invalid_argument naming the contact key to change.
  int substeps(double plant_step, const State& x) const;
  static constexpr int kMaxSubsteps = 1000;

  const RobotModel& model() const { return model_; }
  const CompliantContact& contact() const { return contact_; }

 private:
  const RobotModel& model_;
  const FloorProfile& floor_;
  CompliantContact contact_;
};

}  // namespace twowheel
