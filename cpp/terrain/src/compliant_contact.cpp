#include "twowheel/terrain/compliant_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

void require_stiffness(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a finite number > 0 N/m, got " +
                                format_value(value));
  }
}

void require_damping(double value, const char* name) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a finite number >= 0 s/m, got " +
                                format_value(value));
  }
}

// Springs in series, each a Hunt–Crossley element: the stiffness k_t k_s/(k_t + k_s) and the
// damping weighted by the compliances (the share of the deflection each takes).
void in_series(double tyre_k, double tyre_a, double surface_k, double surface_a, double& k,
               double& a) {
  k = tyre_k * surface_k / (tyre_k + surface_k);
  a = (tyre_a / tyre_k + surface_a / surface_k) / (1.0 / tyre_k + 1.0 / surface_k);
}

}  // namespace

void ContactParams::validate() const {
  if (!(std::isfinite(friction_coefficient) && friction_coefficient >= 0.0)) {
    throw std::invalid_argument("friction_coefficient must be a finite number >= 0, got " +
                                format_value(friction_coefficient));
  }
  require_stiffness(tyre_stiffness, "tyre_stiffness");
  require_damping(tyre_damping, "tyre_damping");
  require_stiffness(floor_stiffness, "floor_stiffness");
  require_damping(floor_damping, "floor_damping");
  require_positive(slip_velocity, "slip_velocity");
  require_positive(air_time_limit, "air_time_limit");
}

CompliantContact::CompliantContact(const FloorProfile& floor, const ContactParams& params,
                                   double wheel_radius)
    : params_(params), radius_(wheel_radius), pieces_(floor.pieces()) {
  params_.validate();
  require_positive(wheel_radius, "wheel_radius");
  in_series(params_.tyre_stiffness, params_.tyre_damping, params_.floor_stiffness,
            params_.floor_damping, flat_stiffness_, flat_damping_);
  const std::vector<FloorFeature>& features = floor.features();
  stiffness_.resize(pieces_.size());
  damping_.resize(pieces_.size());
  convex_start_.assign(pieces_.size(), false);
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    const ProfilePiece& p = pieces_[i];
    const double middle = 0.5 * (p.start.x() + p.end.x());
    double k_s = params_.floor_stiffness, a_s = params_.floor_damping;
    for (auto it = features.rbegin(); it != features.rend(); ++it) {
      if (it->start <= middle + 1e-12) {
        if (it->has_material()) k_s = it->stiffness, a_s = it->damping;
        break;
      }
    }
    in_series(params_.tyre_stiffness, params_.tyre_damping, k_s, a_s, stiffness_[i], damping_[i]);
    if (i > 0 && !p.is_arc && !pieces_[i - 1].is_arc) {
      const ProfilePiece& before = pieces_[i - 1];
      const Vector2 d1 = (before.end - before.start).normalized();
      const Vector2 d2 = (p.end - p.start).normalized();
      convex_start_[i] = cross(d1, d2) < -1e-12;  // a right (clockwise) turn: the floor bends down
    }
  }
}

double CompliantContact::stiffness(int piece) const {
  return piece < 0 ? flat_stiffness_ : stiffness_.at(static_cast<std::size_t>(piece));
}

double CompliantContact::damping(int piece) const {
  return piece < 0 ? flat_damping_ : damping_.at(static_cast<std::size_t>(piece));
}

double CompliantContact::max_stiffness() const {
  double k = flat_stiffness_;
  for (double s : stiffness_) k = std::max(k, s);
  return k;
}

void CompliantContact::add_touch(const Touch& touch, const Vector2& velocity, double wheel_rate,
                                 ContactForces& out) const {
  const double penetration = radius_ - touch.distance;
  if (!(penetration > 0.0)) return;
  const double rate = -velocity.dot(touch.normal);
  const double k = stiffness(touch.piece), alpha = damping(touch.piece);
  const double normal = std::max(0.0, k * penetration * (1.0 + alpha * rate));
  const Vector2 tangent(touch.normal.y(), -touch.normal.x());
  // The tread runs at R φ̇ however far the tyre is pressed in (its circumference does not
  // shorten): slip and friction torque on the free radius R, so that rolling without slip is
  // x = R φ as in the rigid model (a lever d = R − δ would make odometry drift by δ/R).
  const double slip = velocity.dot(tangent) - radius_ * wheel_rate;
  const double v_s = params_.slip_velocity;
  const double friction =
      -params_.friction_coefficient * normal * slip / std::sqrt(slip * slip + v_s * v_s);
  out.force += normal * touch.normal + friction * tangent;
  out.axle_torque -= radius_ * friction;
  out.normal_force += normal;
  out.elastic_energy += 0.5 * k * penetration * penetration;
  out.tangential_force += friction;
  if (out.contacts == 0 || penetration > out.penetration) {
    out.point = touch.point;
    out.normal = touch.normal;
    out.penetration = penetration;
    out.penetration_rate = rate;
    out.slip_velocity = slip;
  }
  ++out.contacts;
}

ContactForces CompliantContact::forces(const Vector2& centre, const Vector2& velocity,
                                       double wheel_rate) const {
  ContactForces out;
  const double r = radius_;
  if (pieces_.empty()) {
    add_touch({Vector2(centre.x(), 0.0), Vector2(0.0, 1.0), centre.y(), -1}, velocity,
              wheel_rate, out);
    return out;
  }
  // The pieces run left to right in x (FloorProfile's chain); those within R of the axle in x.
  const double left = centre.x() - r, right = centre.x() + r;
  auto it = std::lower_bound(pieces_.begin(), pieces_.end(), left,
                             [](const ProfilePiece& p, double value) {
                               return std::max(p.start.x(), p.end.x()) < value;
                             });
  if (it == pieces_.end()) --it;  // beyond the chain: its last piece, the level floor, extended
  for (; it != pieces_.end(); ++it) {
    const ProfilePiece& p = *it;
    const std::size_t i = static_cast<std::size_t>(it - pieces_.begin());
    if (std::min(p.start.x(), p.end.x()) > right && i > 0) break;
    const bool first = i == 0, last = i + 1 == pieces_.size();
    const int index = static_cast<int>(i);
    if (!p.is_arc) {
      const Vector2 along = p.end - p.start;
      const double length = along.norm();
      const Vector2 d = along / length;
      const Vector2 n(-d.y(), d.x());  // out of the floor: the solid is to the right
      const Vector2 rel = centre - p.start;
      const double u = rel.dot(d), distance = rel.dot(n);
      if ((u >= 0.0 || first) && (u <= length || last)) {
        if (distance > 0.0 && distance < r) {
          add_touch({p.start + u * d, n, distance, index}, velocity, wheel_rate, out);
        }
      } else if (u < 0.0 && convex_start_[i]) {
        // Beyond both pieces that meet at a sharp convex corner: the corner itself.
        const ProfilePiece& before = pieces_[i - 1];
        const Vector2 d1 = (before.end - before.start).normalized();
        if ((centre - p.start).dot(d1) > 0.0) {
          const double to_corner = rel.norm();
          if (to_corner > 0.0 && to_corner < r) {
            add_touch({p.start, rel / to_corner, to_corner, index - 1}, velocity, wheel_rate, out);
          }
        }
      }
    } else {
      const Vector2 rel = centre - p.centre;
      const double from_centre = rel.norm();
      if (!(from_centre > 0.0)) continue;
      const Vector2 radial = rel / from_centre;
      const Vector2 point = p.centre + p.radius * radial;
      // Within the arc's span: the point between its ends, seen from the arc's centre.
      const Vector2 a = p.start - p.centre, b = p.end - p.centre, c = point - p.centre;
      const double span = cross(a, b);
      if (cross(a, c) * span < 0.0 || cross(c, b) * span < 0.0 || c.dot(a + b) < 0.0) continue;
      const double distance = p.concave ? p.radius - from_centre : from_centre - p.radius;
      const Vector2 n = p.concave ? Vector2(-radial) : radial;
      if (distance > 0.0 && distance < r) add_touch({point, n, distance, index}, velocity, wheel_rate, out);
    }
  }
  return out;
}

}  // namespace twowheel
