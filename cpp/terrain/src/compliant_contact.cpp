#include "twowheel/terrain/compliant_contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

void require_stiffness(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(name) +
                                " must be a finite number > 0 N/m² (per metre of contact "
                                "length), got " +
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

// Gauss–Legendre, 8 nodes on [−1, 1]: exact to degree 15; the integrands are analytic on each
// stretch (its ends are where the rim crosses the floor), so the error is far below round-off
// of the sums at the contact's scales (tested against the closed form of a flat patch).
constexpr std::array<double, 4> kNodes = {0.1834346424956498, 0.5255324099163290,
                                          0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kWeights = {0.3626837833783620, 0.3137066458778873,
                                            0.2223810344533745, 0.1012285362903763};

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
  highest_ = 0.0;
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
    highest_ = std::max({highest_, p.start.y(), p.end.y(),
                         p.is_arc && !p.concave ? p.centre.y() + p.radius : p.start.y()});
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
  return k * 2.0 * radius_;
}

double CompliantContact::piece_height(int piece, double x) const {
  if (piece < 0) return 0.0;
  const ProfilePiece& p = pieces_[static_cast<std::size_t>(piece)];
  if (!p.is_arc) {
    const double run = p.end.x() - p.start.x();
    return p.start.y() + (p.end.y() - p.start.y()) * (x - p.start.x()) / run;
  }
  const double dx = x - p.centre.x();
  const double rise = std::sqrt(std::max(0.0, p.radius * p.radius - dx * dx));
  return p.concave ? p.centre.y() - rise : p.centre.y() + rise;
}

void CompliantContact::integrate(int piece, double from, double to, const Vector2& centre,
                                 const Vector2& velocity, double wheel_rate,
                                 ContactForces& out) const {
  const double r = radius_, half = 0.5 * (to - from), middle = 0.5 * (to + from);
  const double inverse_radius = 1.0 / r;
  const double k = stiffness(piece), alpha = damping(piece);
  const double mu = params_.friction_coefficient, v_s = params_.slip_velocity;
  // On an arc, the nodes are spread in its angle β (x = x_arc + ρ sin β): its height is then
  // smooth up to a vertical end (a rounded edge meeting its face), where it is not in x.
  const ProfilePiece* arc = piece >= 0 && pieces_[static_cast<std::size_t>(piece)].is_arc
                                ? &pieces_[static_cast<std::size_t>(piece)]
                                : nullptr;
  double angle_half = 0.0, angle_middle = 0.0;
  if (arc) {
    const auto angle = [&](double x) {
      return std::asin(std::clamp((x - arc->centre.x()) / arc->radius, -1.0, 1.0));
    };
    angle_half = 0.5 * (angle(to) - angle(from));
    angle_middle = 0.5 * (angle(to) + angle(from));
  }
  // The 8 nodes side by side (Eigen's packets: two at a time with SSE2), so that their square
  // roots and divisions overlap instead of queueing one node after another.
  using Nodes = Eigen::Array<double, 8, 1>;
  static const Nodes offsets = (Nodes() << -kNodes[0], kNodes[0], -kNodes[1], kNodes[1], -kNodes[2],
                                kNodes[2], -kNodes[3], kNodes[3])
                                   .finished();
  static const Nodes weights = (Nodes() << kWeights[0], kWeights[0], kWeights[1], kWeights[1],
                                kWeights[2], kWeights[2], kWeights[3], kWeights[3])
                                   .finished();
  Nodes xi, weight, floor_z;
  if (arc) {
    for (int node = 0; node < 8; ++node) {
      const double beta = angle_middle + angle_half * offsets[node];
      xi[node] = arc->centre.x() + arc->radius * std::sin(beta);
      weight[node] = angle_half * weights[node] * arc->radius * std::cos(beta);
      floor_z[node] = piece_height(piece, xi[node]);
    }
  } else {
    xi = middle + half * offsets;
    weight = half * weights;
    if (piece < 0) {
      floor_z.setZero();
    } else {
      const ProfilePiece& p = pieces_[static_cast<std::size_t>(piece)];
      const double gradient = (p.end.y() - p.start.y()) / (p.end.x() - p.start.x());
      floor_z = p.start.y() + gradient * (xi - p.start.x());
    }
  }
  const Nodes u = xi - centre.x();
  const Nodes r2 = r * r - u.square();
  const Nodes root = r2.max(0.0).sqrt();
  const Nodes deflection = floor_z - (centre.y() - root);
  const auto touching = (r2 > 0.0) && (deflection > 0.0);
  if (!touching.any()) return;
  ++out.contacts;
  // Off the rim (r2 <= 0) the root is 0: 1 there keeps every node's numbers finite, and the
  // nodes not touching weigh 0.
  const Nodes inverse_root = touching.select(root, 1.0).inverse();
  const Nodes slope = u * inverse_root;  // tan ψ, ψ the rim point's angle from the bottom
  const Nodes rate = -velocity.y() + slope * velocity.x();
  // The vertical load per metre; along the rim's normal it is p / cos ψ = p R / √(R² − u²).
  const Nodes load = (k * deflection * (1.0 + alpha * rate)).max(0.0);
  const Nodes normal = load * r * inverse_root;
  // The rim's normal n = (−u, √(R² − u²))/R and tangent t = (√(R² − u²), u)/R.
  const Nodes n_x = -u * inverse_radius, n_z = root * inverse_radius;
  const Nodes t_x = n_z, t_z = u * inverse_radius;
  // The tread runs at R φ̇ however far the tyre is pressed in (its circumference does not
  // shorten), so that rolling without slip is x = R φ as in the rigid model.
  const Nodes slip = velocity.x() * t_x + velocity.y() * t_z - r * wheel_rate;
  const Nodes friction = -mu * normal * slip / (slip.square() + v_s * v_s).sqrt();
  const Nodes w = touching.select(weight, 0.0);
  out.force.x() += (w * (normal * n_x + friction * t_x)).sum();
  out.force.y() += (w * (normal * n_z + friction * t_z)).sum();
  out.axle_torque -= r * (w * friction).sum();
  out.normal_force += (w * normal).sum();
  out.tangential_force += (w * friction).sum();
  out.elastic_energy += 0.5 * k * (w * deflection.square()).sum();
  Eigen::Index deepest = 0;
  const double depth = touching.select(deflection, -1.0).maxCoeff(&deepest);
  if (depth > out.penetration) {
    out.point = Vector2(xi[deepest], floor_z[deepest]);
    out.normal = Vector2(n_x[deepest], n_z[deepest]);
    out.penetration = depth;
    out.penetration_rate = rate[deepest];
    out.slip_velocity = slip[deepest];
  }
}

void CompliantContact::add_piece(int piece, const Vector2& centre, const Vector2& velocity,
                                 double wheel_rate, ContactForces& out) const {
  const double r = radius_;
  double from = centre.x() - r, to = centre.x() + r;
  // Where the rim crosses the piece's graph (at most two points): the stretches between them
  // are each wholly in contact or wholly clear.
  std::array<double, 4> cuts{};
  int n = 0;
  if (piece < 0 || !pieces_[static_cast<std::size_t>(piece)].is_arc) {
    double slope = 0.0, height = 0.0;  // the line z = height + slope (x − x_c)
    if (piece >= 0) {
      const ProfilePiece& p = pieces_[static_cast<std::size_t>(piece)];
      const bool first = piece == 0, last = piece + 1 == static_cast<int>(pieces_.size());
      const double lo = std::min(p.start.x(), p.end.x()), hi = std::max(p.start.x(), p.end.x());
      if (!(hi > lo)) return;  // a vertical face: no length along the floor
      if (!first) from = std::max(from, lo);
      if (!last) to = std::min(to, hi);
      slope = (p.end.y() - p.start.y()) / (p.end.x() - p.start.x());
      height = p.start.y() + slope * (centre.x() - p.start.x());
    }
    // u² + (slope u + e)² = R², u = x − x_c, e = the line's height above the axle at x_c.
    const double e = height - centre.y();
    const double a = 1.0 + slope * slope, disc = r * r * a - e * e;
    if (disc > 0.0) {
      const double s = std::sqrt(disc);
      cuts[n++] = centre.x() + (-slope * e - s) / a;
      cuts[n++] = centre.x() + (-slope * e + s) / a;
    }
  } else {
    const ProfilePiece& p = pieces_[static_cast<std::size_t>(piece)];
    from = std::max(from, std::min(p.start.x(), p.end.x()));
    to = std::min(to, std::max(p.start.x(), p.end.x()));
    // The arc's circle against the rim's.
    const Vector2 between = centre - p.centre;
    const double d = between.norm();
    if (d > 0.0 && d < p.radius + r && d > std::abs(p.radius - r)) {
      const double along = (p.radius * p.radius - r * r + d * d) / (2.0 * d);
      const double across = std::sqrt(std::max(0.0, p.radius * p.radius - along * along));
      const Vector2 e = between / d, perpendicular(-e.y(), e.x());
      cuts[n++] = (p.centre + along * e + across * perpendicular).x();
      cuts[n++] = (p.centre + along * e - across * perpendicular).x();
    }
  }
  if (!(to > from)) return;
  std::sort(cuts.begin(), cuts.begin() + n);
  double left = from;
  for (int i = 0; i <= n; ++i) {
    const double right = i < n ? std::min(std::max(cuts[i], from), to) : to;
    if (right > left) {
      const double middle = 0.5 * (left + right), u = middle - centre.x();
      const double r2 = r * r - u * u;
      if (r2 > 0.0 && piece_height(piece, middle) > centre.y() - std::sqrt(r2)) {
        integrate(piece, left, right, centre, velocity, wheel_rate, out);
      }
      left = right;
    }
  }
}

ContactForces CompliantContact::forces(const Vector2& centre, const Vector2& velocity,
                                       double wheel_rate) const {
  ContactForces out;
  if (pieces_.empty()) {
    add_piece(-1, centre, velocity, wheel_rate, out);
    return out;
  }
  // The pieces run left to right in x (FloorProfile's chain); those within R of the axle in x.
  const double left = centre.x() - radius_, right = centre.x() + radius_;
  auto it = std::lower_bound(
      pieces_.begin(), pieces_.end(), left,
      [](const ProfilePiece& p, double value) { return std::max(p.start.x(), p.end.x()) < value; });
  if (it == pieces_.end()) --it;  // beyond the chain: its last piece, the level floor, extended
  for (; it != pieces_.end(); ++it) {
    const std::size_t i = static_cast<std::size_t>(it - pieces_.begin());
    if (std::min(it->start.x(), it->end.x()) > right && i > 0) break;
    add_piece(static_cast<int>(i), centre, velocity, wheel_rate, out);
  }
  return out;
}

double CompliantContact::resting_height(double x, double load) const {
  require_finite(x, "x");
  require_positive(load, "load");
  // Clear of every piece at the top; deeper than any load at the bottom.
  double high = highest_ + radius_ + 1e-9, low = high - radius_;
  for (int i = 0; i < 200 && high - low > 1e-13; ++i) {
    const double z = 0.5 * (high + low);
    (forces(Vector2(x, z), Vector2::Zero(), 0.0).force.y() > load ? low : high) = z;
  }
  return 0.5 * (high + low);
}

}  // namespace twowheel
