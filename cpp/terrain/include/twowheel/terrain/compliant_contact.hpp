#pragma once
/// \file compliant_contact.hpp
/// The wheel against the floor as two compliant bodies (docs/terrain.md, "The compliant
/// contact"): a tyre that envelops the floor under it, modelled as springs distributed over the
/// contact length (each with its own deflection, tyre and floor in series), pressed into a
/// floor profile whose features have their own stiffness and damping (a carpet), Hunt–Crossley
/// damping on each spring's deflection rate that never pulls, and a regularized Coulomb
/// friction that lets the wheel slip.

#include <optional>
#include <vector>

#include "twowheel/core/types.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

/// The contact's parameters: the [contact] table of a scenario file. The defaults are a solid
/// rubber tyre on carpet; the reasoning for each number is in docs/terrain.md ("Defaults").
/// Stiffnesses are per metre of contact length along the floor (N/m per m = N/m²), for the
/// planar model's one wheel, which stands for the robot's two.
struct ContactParams {
  /// Which contact the simulator uses. Unset (the default): the compliant contact (the axle
  /// free in the plane) on a floor with features, rigid rolling on the level floor, where the
  /// two agree (docs/terrain.md). true: the compliant contact on every floor. false: rigid
  /// rolling without slip (FloorContact, the stiff limit) on every floor.
  std::optional<bool> compliant;
  double friction_coefficient = 0.8;  ///< μ, Coulomb's, rubber on carpet
  /// N/m², the tyre's radial stiffness per metre of contact length: rubber (E ≈ 3.6 MPa)
  /// 10 mm thick over 2 × 30 mm of tread width, E b / t.
  double tyre_stiffness = 2.0e7;
  double tyre_damping = 0.5;  ///< s/m, Hunt–Crossley α: restitution ≈ 0.67 at 1 m/s
  /// N/m², the floor's (carpet) per metre of contact length: pile compressing 2 mm under
  /// 100 kPa over the 60 mm of tread width.
  double floor_stiffness = 3.0e6;
  double floor_damping = 1.0;  ///< s/m, Hunt–Crossley α of the carpet
  /// m/s: the friction's regularization, F_t = −μ F_n v / √(v² + v_s²) for a slip velocity v;
  /// below v_s the friction acts as a steep viscous law, so a wheel transmitting traction F
  /// creeps at v_s · r/√(1 − r²), r = F/(μ F_n).
  double slip_velocity = 0.05;
  /// s: a wheel longer than this in the air ends the run with `left_floor` (a hop shorter than
  /// it is simulated through and logged).
  double air_time_limit = 0.5;

  /// std::invalid_argument naming the field and the value: stiffnesses finite > 0, dampings
  /// finite >= 0 (0 is the elastic limit), μ finite >= 0, slip_velocity and air_time_limit
  /// finite > 0.
  void validate() const;

  /// Whether a run on `floor` uses the compliant contact: `compliant` if set, else whether the
  /// floor has features.
  bool uses_compliant(const FloorProfile& floor) const {
    return compliant.value_or(!floor.is_flat());
  }

  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("compliant", &ContactParams::compliant);
    visit("friction_coefficient", &ContactParams::friction_coefficient);
    visit("tyre_stiffness", &ContactParams::tyre_stiffness);
    visit("tyre_damping", &ContactParams::tyre_damping);
    visit("floor_stiffness", &ContactParams::floor_stiffness);
    visit("floor_damping", &ContactParams::floor_damping);
    visit("slip_velocity", &ContactParams::slip_velocity);
    visit("air_time_limit", &ContactParams::air_time_limit);
  }
};

/// The contact's action on the wheel at one state, integrated over the contact length.
struct ContactForces {
  Vector2 force = Vector2::Zero();  ///< (x, z) N, on the wheel, through the axle
  double axle_torque = 0.0;         ///< N·m, about the axle, positive as the wheel angle φ
  double normal_force = 0.0;        ///< N, the integral of the normal (radial) load (>= 0)
  double tangential_force = 0.0;    ///< N, the integral of the friction along each tangent
  int contacts = 0;                 ///< stretches of the floor in contact (0: in the air)
  // The deepest point's geometry:
  Vector2 point = Vector2::Zero();     ///< (x, z) m, on the floor's surface
  Vector2 normal = Vector2(0.0, 1.0);  ///< unit, radial there, towards the axle
  double penetration = 0.0;            ///< m, the floor's height above the undeformed rim (>= 0)
  double penetration_rate = 0.0;       ///< m/s, its rate (> 0 compressing)
  double slip_velocity = 0.0;          ///< m/s, the wheel's surface against the floor's, along t
  double elastic_energy = 0.0;         ///< J, ∫ ½ k δ² dξ over the contact length
};

/// The wheel (radius R) against a floor profile, an enveloping tyre: at every x = ξ under the
/// wheel the floor's height f(ξ) above the undeformed rim w(ξ) = z_c − √(R² − (ξ − x_c)²) is
/// the local deflection δ(ξ) = f − w of the tyre and the floor in series, with stiffness
/// k = k_t k_s/(k_t + k_s) per metre of contact length (N/m²). The load per metre
/// p = max(0, k δ (1 + α δ̇)) (Hunt–Crossley on the local rate δ̇, never pulling) acts along
/// the rim's normal, radially through the axle, and the elastic part is the gradient of
/// V = ∫ ½ k δ² dξ (a Winkler foundation under a frictionless rim: conservative). A small step
/// loads only the part of the patch past its edge: the tyre wraps it. Friction per metre
/// −μ (p/cos ψ) v/√(v² + v_s²) on the slip v = ċ·t − R φ̇ along the rim's tangent t. The
/// integral is Gauss–Legendre over each stretch of a profile piece in contact, its ends found
/// exactly (line–circle, circle–circle), so the forces are smooth in the state. A piece's
/// surface is the material of the feature that holds its middle (FloorFeature::stiffness, then
/// also per metre), else the floor's. Const, allocation-free after construction, thread-safe.
class CompliantContact {
 public:
  /// Validates `params` and `wheel_radius` (m, finite > 0) (std::invalid_argument naming them).
  CompliantContact(const FloorProfile& floor, const ContactParams& params, double wheel_radius);

  /// The contact forces on a wheel with its centre at `centre` (x, z) m moving at
  /// `velocity` (m/s) and turning at `wheel_rate` φ̇ (rad/s, positive rolling towards +X).
  ContactForces forces(const Vector2& centre, const Vector2& velocity, double wheel_rate) const;

  /// The axle's height (m) at which a wheel at rest at `x` (m) carries `load` (N, > 0)
  /// vertically: the floor under it minus the static deflection (bisection to 1e-13 m).
  double resting_height(double x, double load) const;

  /// The combined stiffness (N/m²) and damping (s/m) of the tyre on piece `piece` (-1: the
  /// level floor of a flat profile).
  double stiffness(int piece) const;
  double damping(int piece) const;
  /// N/m: a bound on the contact's normal stiffness dF_z/dz on this floor, the stiffest
  /// piece's per-metre stiffness over the whole width 2R of the disc (what bounds the plant
  /// step).
  double max_stiffness() const;

  const ContactParams& params() const { return params_; }
  double wheel_radius() const { return radius_; }

 private:
  // One stretch [from, to] of piece `piece` (-1: the flat floor) that the rim dips under.
  void integrate(int piece, double from, double to, const Vector2& centre, const Vector2& velocity,
                 double wheel_rate, ContactForces& out) const;
  // The floor's height on piece `piece` at x (within its x-range).
  double piece_height(int piece, double x) const;
  // Adds piece `piece`'s stretches in contact within its x-range ∩ [x_c − R, x_c + R].
  void add_piece(int piece, const Vector2& centre, const Vector2& velocity, double wheel_rate,
                 ContactForces& out) const;

  ContactParams params_;
  double radius_;
  std::vector<ProfilePiece> pieces_;
  std::vector<double> stiffness_, damping_;  // per piece, combined with the tyre
  double flat_stiffness_, flat_damping_;
  double highest_ = 0.0;  // m, above every point of the floor
};

}  // namespace twowheel
