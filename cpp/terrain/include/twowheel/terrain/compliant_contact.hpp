#pragma once
/// \file compliant_contact.hpp
/// The wheel against the floor as two compliant bodies (docs/terrain.md, "The compliant
/// contact"): a tyre of finite radial stiffness pressed into a floor profile whose features
/// have their own stiffness and damping (a carpet), a Hunt–Crossley normal force that never
/// pulls, and a regularized Coulomb friction that lets the wheel slip.

#include <vector>

#include "twowheel/core/types.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

/// The contact's parameters: the [contact] table of a scenario file. The defaults are a rubber
/// tyre on carpet; the reasoning for each number is in docs/terrain.md ("Defaults").
struct ContactParams {
  /// Whether the simulator uses the compliant contact (the axle free in the plane) instead of
  /// the rigid rolling model (FloorContact, the stiff limit). Off by default.
  bool compliant = false;
  double friction_coefficient = 0.8;  ///< μ, Coulomb's, rubber on carpet
  double tyre_stiffness = 1.0e5;      ///< N/m, radial: the robot's 234 N compress it 2.3 mm
  double tyre_damping = 0.5;          ///< s/m, Hunt–Crossley α: restitution ≈ 0.67 at 1 m/s
  double floor_stiffness = 1.0e5;     ///< N/m, the floor's (carpet) under a wheel-sized patch
  double floor_damping = 1.0;         ///< s/m, Hunt–Crossley α of the carpet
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

/// The contact's action on the wheel at one state, summed over the points where it touches.
struct ContactForces {
  Vector2 force = Vector2::Zero();  ///< (x, z) N, on the wheel, through the axle
  double axle_torque = 0.0;  ///< N·m, about the axle, positive as the wheel angle φ
  double normal_force = 0.0;      ///< N, the sum of the normal forces (>= 0)
  double tangential_force = 0.0;  ///< N, the sum of the friction forces along each tangent
  int contacts = 0;               ///< points touching (0: in the air)
  // The deepest point's geometry:
  Vector2 point = Vector2::Zero();   ///< (x, z) m, on the floor's surface
  Vector2 normal = Vector2(0.0, 1.0);  ///< unit, out of the floor towards the axle
  double penetration = 0.0;       ///< m, R − distance from the axle to the surface (>= 0)
  double penetration_rate = 0.0;  ///< m/s, its rate (> 0 compressing)
  double slip_velocity = 0.0;     ///< m/s, the wheel's surface against the floor's, along t
  double elastic_energy = 0.0;    ///< J, Σ ½ k δ² over the touching points
};

/// The wheel (radius R) against a floor profile: where it touches and with what force.
/// Each piece of the profile (FloorProfile::pieces, a chain of lines and arcs, rounded where a
/// step has an edge_radius) that the wheel's disc reaches is a contact: penetration δ = R − d
/// with d the axle's distance to the piece, normal force F_n = max(0, k δ (1 + α δ̇))
/// (Hunt–Crossley, exponent 1: zero at first touch, never pulling), friction
/// F_t = −μ F_n v/√(v² + v_s²) on the slip v = ċ·t − d φ̇ along the tangent t = (n_z, −n_x).
/// A sharp convex corner is one contact (the corner point, normal from it to the axle). The
/// tyre and the surface are springs in series: k = k_t k_s/(k_t + k_s), and α the compliances'
/// weighted mean (α_t/k_t + α_s/k_s)/(1/k_t + 1/k_s). A piece's surface is the material of
/// the feature that holds its middle (FloorFeature::stiffness), else the floor's.
/// Const, allocation-free after construction, thread-safe.
class CompliantContact {
 public:
  /// Validates `params` and `wheel_radius` (m, finite > 0) (std::invalid_argument naming them).
  CompliantContact(const FloorProfile& floor, const ContactParams& params, double wheel_radius);

  /// The contact forces on a wheel with its centre at `centre` (x, z) m moving at
  /// `velocity` (m/s) and turning at `wheel_rate` φ̇ (rad/s, positive rolling towards +X).
  ContactForces forces(const Vector2& centre, const Vector2& velocity, double wheel_rate) const;

  /// The combined stiffness (N/m) and damping (s/m) of the tyre on piece `piece` (-1: the
  /// level floor of a flat profile).
  double stiffness(int piece) const;
  double damping(int piece) const;
  /// The stiffest combined stiffness on this floor, N/m (what bounds the plant step).
  double max_stiffness() const;

  const ContactParams& params() const { return params_; }
  double wheel_radius() const { return radius_; }

 private:
  struct Touch {
    Vector2 point, normal;
    double distance;
    int piece;
  };
  void add_touch(const Touch& touch, const Vector2& velocity, double wheel_rate,
                 ContactForces& out) const;

  ContactParams params_;
  double radius_;
  std::vector<ProfilePiece> pieces_;
  std::vector<double> stiffness_, damping_;  // per piece, combined with the tyre
  std::vector<bool> convex_start_;           // the piece starts at a sharp convex corner
  double flat_stiffness_, flat_damping_;
};

}  // namespace twowheel
