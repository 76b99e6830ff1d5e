#pragma once
/// \file floor_contact.hpp
/// The wheel on the floor as a hybrid system. The wheel either rolls without slip along one
/// smooth stretch of the centre path, or sits wedged in a kink (touching the floor and a step's
/// edge at once, its centre fixed). Crossing a kink is a plastic impact: the generalized momentum
/// along the motions the new contact allows is conserved (RobotModel::impact_momentum_map),
/// which loses kinetic energy and never gains it. A wedged wheel leaves the kink on the side
/// where its free acceleration points out (docs/terrain.md).

#include <functional>

#include "twowheel/model/integrators.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/terrain/centre_path.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {

class FloorContact {
 public:
  using State = Eigen::Matrix<double, 2 * kNumCoordinates, 1>;  ///< (q, q̇), rad and rad/s
  /// Generalized forces (5,) N·m and the environment's horizontal force on the axle (N, +X)
  /// at time t (s) and state (q, q̇). The callback refuses a non-finite force itself (the
  /// simulator's names the environment, closed_loop_step.hpp): the contact uses what it gets.
  using Forces = std::function<void(double t, const Vector5& q, const Vector5& dq, Vector5& tau,
                                    double& wheel_force)>;

  /// At the start of a step (t, x): ẋ = (q̇, acceleration(...)) in the current mode with the
  /// forces at t, and the kinematics from sin and cos (by_angle_addition false) at or near q
  /// that the stages' kinematics come from by angle addition.
  struct StepStart {
    State rate = State::Zero();
    LinkKinematics anchor;
  };

  /// Keeps a reference to `model` (it must outlive this object) and builds the centre path of
  /// its wheel on `floor`.
  FloorContact(const RobotModel& model, const FloorProfile& floor);

  const CentrePath& path() const { return path_; }
  bool is_flat() const { return path_.is_flat(); }

  /// Sets the mode for a wheel at rest on the floor at q: rolling on the stretch under it.
  void reset(const Vector5& q);
  bool wedged() const { return wedged_; }
  /// The stretch the wheel rolls on, or the kink it is wedged in.
  int stretch() const { return stretch_; }
  int kink() const { return kink_; }
  /// The piece of the centre path the wheel rolls on (CentrePath::piece_range).
  int piece() const { return piece_; }

  /// The centre path at q in the current mode (a wedged wheel: the kink point, zero tangent).
  CentrePathPoint path_point(const Vector5& q) const;
  /// The model's kinematics at q with the centre on path_point(q); from `nearby`'s by angle
  /// addition if given (RobotModel::kinematics).
  LinkKinematics kinematics(const Vector5& q) const;
  LinkKinematics kinematics(const Vector5& q, const LinkKinematics& nearby) const;
  /// q̈ in the current mode, (5,) rad/s². \param tau (5,) N·m \param wheel_force N, +X
  Vector5 acceleration(const Vector5& q, const Vector5& dq, const Vector5& tau,
                       double wheel_force) const;
  /// The same from kinematics(q).
  Vector5 acceleration(const LinkKinematics& k, const Vector5& dq, const Vector5& tau,
                       double wheel_force) const;
  /// The floor's reaction in the current mode (wedged: the sum over both contact points, with
  /// normal and tangential taken along the path before the kink, and the torque the two
  /// contacts exert about the axle).
  FloorReaction reaction(const Vector5& q, const Vector5& dq, const Vector5& tau,
                         double wheel_force) const;
  /// The same from kinematics(q) and the motion's q̈ = acceleration(k, dq, tau, wheel_force),
  /// (5,) rad/s², for a caller that has both already.
  FloorReaction reaction(const LinkKinematics& k, const Vector5& dq, const Vector5& ddq,
                         const Vector5& tau, double wheel_force) const;
  /// Kinetic energy in the current mode, J.
  double kinetic_energy(const Vector5& q, const Vector5& dq) const;
  /// Potential energy, J (the axle at the centre path's height).
  double potential_energy(const Vector5& q) const;

  /// Advances `x` from time t by one RK4 step h (s). A wedged wheel first leaves its kink if
  /// its free acceleration points out of it. The stages of a step all use the piece of the path
  /// the step started on; where the step leaves that piece, the crossing is located (to 1e-12 m
  /// of arc) and the rest of the step integrated on the next piece, after the impact if the
  /// junction is a kink. So RK4 keeps its order across the curvature's jumps. On a flat floor
  /// this is exactly rk4_step. The stages' kinematics come from the start's anchor by angle
  /// addition (RobotModel::kinematics with `nearby`).
  /// \param start what the caller has already at (t, x) (the simulator, from the logged floor
  ///        reaction); computed here if null, with the direct kinematics at x as the anchor.
  ///        Given that same anchor, the result is the same to the bit; with an earlier anchor
  ///        (the simulator's) the stages' sines differ by round-off.
  void step(double t, State& x, double h, const Forces& forces, const StepStart* start = nullptr);

  /// Impacts so far and the kinetic energy they removed (J, >= 0).
  int impact_count() const { return impact_count_; }
  double impact_energy_loss() const { return impact_energy_loss_; }

 private:
  double arc_length(const State& x) const;
  State derivative(double t, const State& x, const Forces& forces,
                   const LinkKinematics& nearby) const;
  // Applies the impact of crossing kink `kink` in direction `direction` (+1 forward); with
  // `come_to_rest` the wheel is wedged in the kink whatever its speed.
  void impact(State& x, int kink, int direction, bool come_to_rest);
  void leave_wedge_if_free(double t, const State& x, const Forces& forces);

  const RobotModel& model_;
  CentrePath path_;
  bool wedged_ = false;
  int stretch_ = 0;
  int kink_ = -1;
  int piece_ = 0;
  int impact_count_ = 0;
  double impact_energy_loss_ = 0.0;
};

}  // namespace twowheel
