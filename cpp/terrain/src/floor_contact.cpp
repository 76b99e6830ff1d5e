#include "twowheel/terrain/floor_contact.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace twowheel {

namespace {

// A wedged wheel's centre is fixed, so φ̇ = θ̇w + θ̇0 = 0: q̇ = P r with r = (θ̇0, θ̇1, θ̇2, θ̇3).
using Basis = Eigen::Matrix<double, kNumCoordinates, kNumCoordinates - 1>;
const Basis& wedged_basis() {
  static const Basis p = (Basis() << -1, 0, 0, 0,  //
                          1, 0, 0, 0,              //
                          0, 1, 0, 0,              //
                          0, 0, 1, 0,              //
                          0, 0, 0, 1)
                             .finished();
  return p;
}

// Crossings handled in one step. Only a wheel bouncing ever faster between the two sides of a
// kink (coming to rest in it) reaches this; it is then wedged there.
constexpr int kMaxEventsPerStep = 16;
// A wheel that leaves a kink slower than this (rad/s; 0.2 µm/s at R = 0.2 m) comes to rest in
// it. Without a floor, a wheel pushed into a corner it cannot climb would bounce between the
// corner's two sides for ever, each plastic impact shrinking its speed by a fixed factor.
constexpr double kRestSpeed = 1e-6;

}  // namespace

FloorContact::FloorContact(const RobotModel& model, const FloorProfile& floor)
    : model_(model), path_(floor, model.params().wheel_radius) {}

void FloorContact::reset(const Vector5& q) {
  wedged_ = false;
  kink_ = -1;
  const double sigma = model_.params().wheel_radius * (q[kWheel] + q[kBody]);
  stretch_ = path_.stretch_at(sigma);
  piece_ = path_.is_flat() ? 0 : path_.piece_index(sigma, stretch_);
  impact_count_ = 0;
  impact_energy_loss_ = 0.0;
}

double FloorContact::arc_length(const State& x) const {
  return model_.params().wheel_radius * (x[kWheel] + x[kBody]);
}

CentrePathPoint FloorContact::path_point(const Vector5& q) const {
  const double phi = q[kWheel] + q[kBody];
  if (!wedged_) return path_.at_piece(phi, piece_);
  CentrePathPoint p;
  p.position = path_.at(path_.kinks()[kink_] / path_.radius(), kink_).position;
  return p;
}

LinkKinematics FloorContact::kinematics(const Vector5& q) const {
  return model_.kinematics(q, path_point(q));
}

LinkKinematics FloorContact::kinematics(const Vector5& q, const LinkKinematics& nearby) const {
  return model_.kinematics(q, path_point(q), nearby);
}

Vector5 FloorContact::acceleration(const Vector5& q, const Vector5& dq, const Vector5& tau,
                                   double wheel_force) const {
  return acceleration(kinematics(q), dq, tau, wheel_force);
}

Vector5 FloorContact::acceleration(const LinkKinematics& k, const Vector5& dq, const Vector5& tau,
                                   double wheel_force) const {
  if (!wedged_) return model_.forward_dynamics(k, dq, tau, wheel_force);
  // The centre is fixed: the environment's force on the axle does no work.
  const DynamicsTerms terms = model_.dynamics_terms(k, dq);
  const Basis& p = wedged_basis();
  const Eigen::Matrix<double, 4, 4> reduced = p.transpose() * terms.mass_matrix * p;
  const Eigen::Matrix<double, 4, 1> rhs =
      p.transpose() * (tau - terms.coriolis_centrifugal - terms.gravity);
  return p * reduced.llt().solve(rhs);
}

FloorReaction FloorContact::reaction(const Vector5& q, const Vector5& dq, const Vector5& tau,
                                     double wheel_force) const {
  const LinkKinematics k = kinematics(q);
  return reaction(k, dq, acceleration(k, dq, tau, wheel_force), tau, wheel_force);
}

FloorReaction FloorContact::reaction(const LinkKinematics& k, const Vector5& dq, const Vector5& ddq,
                                     const Vector5& tau, double wheel_force) const {
  if (!wedged_) return model_.floor_reaction(k, dq, ddq, wheel_force);
  LinkKinematics before = k;  // the same angles, the path of the stretch before the kink
  before.path = path_.at(path_.kinks()[kink_] / path_.radius(), kink_);
  FloorReaction r = model_.floor_reaction(before, dq, ddq, wheel_force);
  // Two contacts: the torque about the axle is what the wheel's row leaves unbalanced.
  const DynamicsTerms terms = model_.dynamics_terms(k, dq);
  r.axle_torque =
      (terms.mass_matrix * ddq + terms.coriolis_centrifugal + terms.gravity - tau)[kWheel];
  return r;
}

double FloorContact::kinetic_energy(const Vector5& q, const Vector5& dq) const {
  return model_.kinetic_energy(model_.kinematics(q, path_point(q)), dq);
}

double FloorContact::potential_energy(const Vector5& q) const {
  return model_.potential_energy(model_.kinematics(q, path_point(q)));
}

FloorContact::State FloorContact::derivative(double t, const State& x, const Forces& forces,
                                             const LinkKinematics& nearby) const {
  const Vector5 q = x.head<kNumCoordinates>(), dq = x.tail<kNumCoordinates>();
  Vector5 tau = Vector5::Zero();
  double wheel_force = 0.0;
  forces(t, q, dq, tau, wheel_force);
  State dx;
  dx << dq, acceleration(kinematics(q, nearby), dq, tau, wheel_force);
  return dx;
}

void FloorContact::impact(State& x, int kink, int direction, bool come_to_rest) {
  const Vector5 q = x.head<kNumCoordinates>();
  const Vector5 before = x.tail<kNumCoordinates>();
  const double phi = q[kWheel] + q[kBody];
  const double energy_before = kinetic_energy(q, before);
  const Vector2 tangent_before = path_point(q).tangent;  // zero when leaving a wedge (no impact)
  const int next = direction > 0 ? kink + 1 : kink;
  const CentrePathPoint after = path_.at(phi, next);
  const Vector5 rolled =
      model_.mass_matrix(model_.kinematics(q, after))
          .llt()
          .solve(model_.impact_momentum_map(q, tangent_before, after.tangent) * before);
  const double phi_rate = rolled[kWheel] + rolled[kBody];
  Vector5 velocity;
  if (!come_to_rest && direction * phi_rate > kRestSpeed) {
    velocity = rolled;
    wedged_ = false;
    stretch_ = next;
    piece_ = path_.piece_index(path_.kinks()[kink], next);
  } else {
    // The new contact would send the wheel back: it stays in the corner, centre fixed.
    const Basis& p = wedged_basis();
    CentrePathPoint fixed;
    fixed.position = after.position;
    const Eigen::Matrix<double, 4, 4> reduced =
        p.transpose() * model_.mass_matrix(model_.kinematics(q, fixed)) * p;
    const Eigen::Matrix<double, 4, 1> momentum =
        p.transpose() * model_.impact_momentum_map(q, tangent_before, Vector2::Zero()) * before;
    velocity = p * reduced.llt().solve(momentum);
    wedged_ = true;
    kink_ = kink;
  }
  x.tail<kNumCoordinates>() = velocity;
  ++impact_count_;
  impact_energy_loss_ += energy_before - kinetic_energy(q, velocity);
}

void FloorContact::leave_wedge_if_free(double t, const State& x, const Forces& forces) {
  const Vector5 q = x.head<kNumCoordinates>(), dq = x.tail<kNumCoordinates>();
  Vector5 tau = Vector5::Zero();
  double wheel_force = 0.0;
  forces(t, q, dq, tau, wheel_force);
  const double phi = path_.kinks()[kink_] / path_.radius();
  const auto free_acceleration = [&](int stretch) {
    const Vector5 ddq =
        model_.forward_dynamics(model_.kinematics(q, path_.at(phi, stretch)), dq, tau, wheel_force);
    return ddq[kWheel] + ddq[kBody];
  };
  const int stretch = free_acceleration(kink_ + 1) > 0.0 ? kink_ + 1
                      : free_acceleration(kink_) < 0.0   ? kink_
                                                         : -1;
  if (stretch >= 0) {
    wedged_ = false;
    stretch_ = stretch;
    piece_ = path_.piece_index(path_.kinks()[kink_], stretch);
  }
}

void FloorContact::step(double t, State& x, double h, const Forces& forces,
                        const StepStart* start) {
  if (wedged_ && !path_.is_flat()) {
    leave_wedge_if_free(t, x, forces);
    start = nullptr;  // its rate may be the other mode's
  }
  StepStart own;
  if (start == nullptr) {
    own.anchor = kinematics(x.head<kNumCoordinates>());
    own.rate = derivative(t, x, forces, own.anchor);
    start = &own;
  }
  // Every stage is near the step's start: its sines and cosines follow from the anchor's.
  const auto rate = [&](double time, const State& s) {
    return derivative(time, s, forces, start->anchor);
  };
  if (path_.is_flat()) {
    x = rk4_step(rate, t, x, h, start->rate);
    return;
  }
  // Until the first crossing every trial step starts from (t, x): they share the first stage.
  const auto step_from = [&](double time, const State& from, double dt, bool at_start) {
    return at_start ? rk4_step(rate, time, from, dt, start->rate) : rk4_step(rate, time, from, dt);
  };
  double remaining = h, time = t;
  for (int event = 0; remaining > 0.0; ++event) {
    const State trial = step_from(time, x, remaining, event == 0);
    if (wedged_) {
      x = trial;
      return;
    }
    const Vector2 range = path_.piece_range(piece_);
    const double sigma = arc_length(trial);
    const int direction = sigma > range[1] ? 1 : sigma < range[0] ? -1 : 0;
    if (direction == 0 || event >= 4 * kMaxEventsPerStep) {  // the latter: a safety net only
      x = trial;
      return;
    }
    // Locate the crossing: the sub-step τ whose RK4 state reaches the piece's end (bisection,
    // which needs only the sign change and converges for any path).
    const double target = direction > 0 ? range[1] : range[0];
    double lo = 0.0, hi = remaining;
    State before = x;
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      const State s = step_from(time, x, mid, event == 0);
      const double miss = direction * (arc_length(s) - target);
      if (std::abs(miss) < 1e-12) {  // at the boundary (on either side): take this state
        lo = mid;
        before = s;
        break;
      }
      if (miss > 0.0) {
        hi = mid;
      } else {
        lo = mid;
        before = s;
      }
      if (hi - lo < 1e-15) break;
    }
    x = before;
    time += lo;
    remaining -= lo;
    const auto& kinks = path_.kinks();
    if (!std::binary_search(kinks.begin(), kinks.end(), target)) {
      piece_ += direction;  // a smooth junction: the next piece takes over
      continue;
    }
    impact(x, direction > 0 ? stretch_ : stretch_ - 1, direction, event >= kMaxEventsPerStep);
    if (wedged_) {
      x = rk4_step(rate, time, x, remaining);
      return;
    }
  }
}

}  // namespace twowheel
