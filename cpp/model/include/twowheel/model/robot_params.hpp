#pragma once
/// \file robot_params.hpp
/// Physical parameters of the planar two-wheel mobile manipulator.

#include <array>

namespace twowheel {

/// Physical parameters of the robot (SI units). Defaults are the paper's Table 6 with a
/// uniform-disk wheel, `wheel_inertia = ½ m_w R²`, and every other inertia zero (the paper's
/// point masses at the link tips).
///
/// Mass model: the body mass sits at distance `body_length` (l0) from the wheel axle, where the
/// shoulder joint is; the mass of arm link i sits at the tip of link i. Rotational inertias are
/// about each mass's own point (body and links) or about the axle (wheel).
struct RobotParams {
  double wheel_mass = 8.5;  ///< m_w, kg: the lumped wheel(s); translates with the axle
  double body_mass = 13.0;  ///< m0, kg: point mass at l0 from the axle
  std::array<double, 3> link_masses{{1.06, 0.84, 0.5}};  ///< m1..m3, kg: at the link tips
  double wheel_radius = 0.2;                             ///< R, m
  double body_length = 0.125;  ///< l0, m: axle to body mass and shoulder joint
  std::array<double, 3> link_lengths{{0.2, 0.2, 0.18}};  ///< l1..l3, m
  double gravity = 9.81;                         ///< g, m/s²: magnitude of gravity, acting along −Z
  double wheel_inertia = 0.5 * 8.5 * 0.2 * 0.2;  ///< I_w, kg·m²: about the axle (½ m_w R²)
  double body_inertia = 0.0;                     ///< I0, kg·m²: of the body about its mass point
  std::array<double, 3> link_inertias{{0.0, 0.0, 0.0}};  ///< I1..I3, kg·m²: about the tips
  /// Reflected rotor inertia J·N² of the wheel motor and the three arm motors, kg·m², added to
  /// the diagonal of M at (θw, θ1, θ2, θ3) (Pinocchio and MuJoCo call it "armature"). Zero by
  /// default; the paper's model has none.
  std::array<double, 4> rotor_inertias{{0.0, 0.0, 0.0, 0.0}};

  /// Throws std::invalid_argument naming the first invalid field and its value. Masses,
  /// lengths and the radius must be finite and > 0 (a massless tip or a zero length makes M
  /// singular); gravity and the inertias finite and >= 0.
  void validate() const;

  /// The paper's Table 6 (identical to the defaults).
  static RobotParams paper();

  /// Sum of all masses, kg.
  double total_mass() const;

  bool operator==(const RobotParams& other) const;
  bool operator!=(const RobotParams& other) const { return !(*this == other); }

  /// Every field once, in declaration order, as `visit("name", &RobotParams::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("wheel_mass", &RobotParams::wheel_mass);
    visit("body_mass", &RobotParams::body_mass);
    visit("link_masses", &RobotParams::link_masses);
    visit("wheel_radius", &RobotParams::wheel_radius);
    visit("body_length", &RobotParams::body_length);
    visit("link_lengths", &RobotParams::link_lengths);
    visit("gravity", &RobotParams::gravity);
    visit("wheel_inertia", &RobotParams::wheel_inertia);
    visit("body_inertia", &RobotParams::body_inertia);
    visit("link_inertias", &RobotParams::link_inertias);
    visit("rotor_inertias", &RobotParams::rotor_inertias);
  }
};

}  // namespace twowheel
