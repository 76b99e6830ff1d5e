#include "twowheel/robot_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "twowheel/errors.hpp"

namespace twowheel {

// The model is derived in absolute coordinates P = (φ, α0, α1, α2, α3): φ = θw + θ0 the
// wheel's absolute angle and α_j = θ0 + … + θj the absolute angle of link j (link 0 = body).
// There the chain of point masses on a rolling wheel has the textbook form
//   Ma(φ,φ)     = m_total R² + I_w
//   Ma(φ,α_j)   = R μ_j L_j cos α_j
//   Ma(α_i,α_j) = μ_max(i,j) L_i L_j cos(α_i − α_j) + δ_ij I_i
//   h_φ   = −R Σ_j μ_j L_j sin α_j α̇_j²,   h_αi = Σ_j μ_max(i,j) L_i L_j sin(α_i − α_j) α̇_j²
//   g_φ   = 0,                              g_αj = −g μ_j L_j sin α_j
// with μ_j the mass at or beyond link j. Since P = T q with a constant T, the equations in q
// are Tᵀ(Ma T q̈ + h + g) = τ: M = Tᵀ Ma T, H = Tᵀ h, G = Tᵀ g (see docs/dynamics.md).

namespace {

// P = T q.
const Matrix5& coordinate_map() {
  static const Matrix5 t = (Matrix5() << 1, 1, 0, 0, 0,  //
                            0, 1, 0, 0, 0,               //
                            0, 1, 1, 0, 0,               //
                            0, 1, 1, 1, 0,               //
                            0, 1, 1, 1, 1)
                               .finished();
  return t;
}

// Tᵀ v, the generalized force in q of a generalized force v in P.
Vector5 to_joint_space(const Vector5& v) {
  Vector5 out;
  out[kArm3] = v[4];
  out[kArm2] = v[3] + out[kArm3];
  out[kArm1] = v[2] + out[kArm2];
  out[kBody] = v[0] + v[1] + out[kArm1];
  out[kWheel] = v[0];
  return out;
}

}  // namespace

struct RobotModel::Trig {
  double s[4];  // sin α_j
  double c[4];  // cos α_j
  Vector2 tangent;    // dc/dφ of the centre path, m/rad
  Vector2 curvature;  // d²c/dφ², m/rad²
};

RobotModel::RobotModel(const RobotParams& params) : params_(params) {
  params_.validate();
  mass_[0] = params_.body_mass;
  length_[0] = params_.body_length;
  inertia_[0] = params_.body_inertia;
  for (int i = 0; i < 3; ++i) {
    mass_[i + 1] = params_.link_masses[i];
    length_[i + 1] = params_.link_lengths[i];
    inertia_[i + 1] = params_.link_inertias[i];
  }
  double outboard = 0.0;
  for (int j = 3; j >= 0; --j) {
    outboard += mass_[j];
    outboard_mass_[j] = outboard;
  }
  carried_mass_ = outboard_mass_[0];
  arm_mass_ = outboard_mass_[1];
  total_mass_ = carried_mass_ + params_.wheel_mass;
}

CentrePathPoint RobotModel::flat_path(const Vector5& q) const {
  return CentrePathPoint::flat(params_.wheel_radius, q[kWheel] + q[kBody]);
}

RobotModel::Trig RobotModel::trig(const Vector5& q, const CentrePathPoint& path) const {
  require_finite(q, "q");
  Trig t;
  double alpha = 0.0;
  for (int j = 0; j < 4; ++j) {
    alpha += q[kBody + j];
    t.s[j] = std::sin(alpha);
    t.c[j] = std::cos(alpha);
  }
  t.tangent = path.tangent;
  t.curvature = path.curvature;
  return t;
}

Matrix5 RobotModel::mass_matrix(const Trig& t) const {
  const double tx = t.tangent.x(), tz = t.tangent.y();
  // Ma in P = (φ, α0..α3); index 0 is φ, 1 + j is α_j.
  double ma[5][5];
  ma[0][0] = total_mass_ * t.tangent.squaredNorm() + params_.wheel_inertia;
  for (int i = 0; i < 4; ++i) {
    ma[0][1 + i] = ma[1 + i][0] = outboard_mass_[i] * length_[i] * (tx * t.c[i] - tz * t.s[i]);
    for (int j = i; j < 4; ++j) {
      const double cos_ij = t.c[i] * t.c[j] + t.s[i] * t.s[j];
      ma[1 + i][1 + j] = ma[1 + j][1 + i] = outboard_mass_[j] * length_[i] * length_[j] * cos_ij;
    }
    ma[1 + i][1 + i] += inertia_[i];
  }
  // M = Tᵀ Ma T without the products: q_j (j >= 2) moves α_{j-1}..α3, θ0 moves φ and every α,
  // θw moves φ alone, so M sums blocks of Ma. row[l] = Σ_{b>=l} Ma(φ, b) and
  // corner[k][l] = Σ_{a>=k, b>=l} Ma(a, b) over the α indices.
  double row[6] = {0, 0, 0, 0, 0, 0};
  double corner[6][6] = {};
  for (int l = 4; l >= 1; --l) row[l] = row[l + 1] + ma[0][l];
  for (int k = 4; k >= 1; --k) {
    for (int l = 4; l >= k; --l) {
      corner[k][l] = ma[k][l] + corner[k + 1][l] + corner[k][l + 1] - corner[k + 1][l + 1];
      corner[l][k] = corner[k][l];
    }
  }
  Matrix5 m;
  m(kWheel, kWheel) = ma[0][0];
  m(kWheel, kBody) = m(kBody, kWheel) = ma[0][0] + row[1];
  m(kBody, kBody) = ma[0][0] + 2.0 * row[1] + corner[1][1];
  for (int j = kArm1; j <= kArm3; ++j) {
    m(kWheel, j) = m(j, kWheel) = row[j];
    m(kBody, j) = m(j, kBody) = row[j] + corner[1][j];
    for (int i = kArm1; i <= j; ++i) m(i, j) = m(j, i) = corner[i][j];
  }
  m(kWheel, kWheel) += params_.rotor_inertias[0];
  for (int i = 0; i < 3; ++i) m(kArm1 + i, kArm1 + i) += params_.rotor_inertias[1 + i];
  return m;
}

Vector5 RobotModel::coriolis_centrifugal(const Trig& t, const Vector5& dq) const {
  const double tx = t.tangent.x(), tz = t.tangent.y();
  const double kx = t.curvature.x(), kz = t.curvature.y();
  const double phi_rate = dq[kWheel] + dq[kBody];
  const double phi_rate_sq = phi_rate * phi_rate;
  double omega_sq[4];
  double omega = 0.0;
  for (int j = 0; j < 4; ++j) {
    omega += dq[kBody + j];
    omega_sq[j] = omega * omega;
  }
  Vector5 h = Vector5::Zero();
  h[0] = total_mass_ * t.tangent.dot(t.curvature) * phi_rate_sq;
  for (int j = 0; j < 4; ++j) {
    h[0] -= outboard_mass_[j] * length_[j] * (tx * t.s[j] + tz * t.c[j]) * omega_sq[j];
  }
  for (int i = 0; i < 4; ++i) {
    h[1 + i] = outboard_mass_[i] * length_[i] * (kx * t.c[i] - kz * t.s[i]) * phi_rate_sq;
    for (int j = 0; j < 4; ++j) {
      if (i == j) continue;
      const double sin_ij = t.s[i] * t.c[j] - t.c[i] * t.s[j];
      h[1 + i] += outboard_mass_[std::max(i, j)] * length_[i] * length_[j] * sin_ij * omega_sq[j];
    }
  }
  return to_joint_space(h);
}

Vector5 RobotModel::gravity(const Trig& t) const {
  Vector5 g = Vector5::Zero();
  g[0] = params_.gravity * total_mass_ * t.tangent.y();
  for (int j = 0; j < 4; ++j) {
    g[1 + j] = -params_.gravity * outboard_mass_[j] * length_[j] * t.s[j];
  }
  return to_joint_space(g);
}

Matrix5 RobotModel::mass_matrix(const Vector5& q) const { return mass_matrix(q, flat_path(q)); }

Vector5 RobotModel::coriolis_centrifugal(const Vector5& q, const Vector5& dq) const {
  return coriolis_centrifugal(q, dq, flat_path(q));
}

Vector5 RobotModel::gravity(const Vector5& q) const { return gravity(q, flat_path(q)); }

DynamicsTerms RobotModel::dynamics_terms(const Vector5& q, const Vector5& dq) const {
  return dynamics_terms(q, dq, flat_path(q));
}

Vector5 RobotModel::forward_dynamics(const Vector5& q, const Vector5& dq, const Vector5& tau,
                                     double wheel_force) const {
  return forward_dynamics(q, dq, tau, wheel_force, flat_path(q));
}

Vector5 RobotModel::inverse_dynamics(const Vector5& q, const Vector5& dq,
                                     const Vector5& ddq) const {
  return inverse_dynamics(q, dq, ddq, flat_path(q));
}

Matrix5 RobotModel::mass_matrix(const Vector5& q, const CentrePathPoint& path) const {
  return require_finite_result(mass_matrix(trig(q, path)), "mass_matrix");
}

Vector5 RobotModel::coriolis_centrifugal(const Vector5& q, const Vector5& dq,
                                         const CentrePathPoint& path) const {
  const Trig t = trig(q, path);
  require_finite(dq, "dq");
  return require_finite_result(coriolis_centrifugal(t, dq), "coriolis_centrifugal");
}

Vector5 RobotModel::gravity(const Vector5& q, const CentrePathPoint& path) const {
  return require_finite_result(gravity(trig(q, path)), "gravity");
}

DynamicsTerms RobotModel::dynamics_terms(const Vector5& q, const Vector5& dq,
                                         const CentrePathPoint& path) const {
  const Trig t = trig(q, path);
  require_finite(dq, "dq");
  return DynamicsTerms{require_finite_result(mass_matrix(t), "mass_matrix"),
                       require_finite_result(coriolis_centrifugal(t, dq), "coriolis_centrifugal"),
                       require_finite_result(gravity(t), "gravity")};
}

Vector5 RobotModel::forward_dynamics(const Vector5& q, const Vector5& dq, const Vector5& tau,
                                     double wheel_force, const CentrePathPoint& path) const {
  require_finite(tau, "tau");
  require_finite(wheel_force, "wheel_force");
  const Trig t = trig(q, path);
  require_finite(dq, "dq");
  // Only the result is checked: a non-finite M, H or G would make it non-finite too.
  const Vector5 rhs = tau + wheel_force * wheel_jacobian(path) - coriolis_centrifugal(t, dq) - gravity(t);
  return require_finite_result(Vector5(mass_matrix(t).llt().solve(rhs)), "forward_dynamics");
}

Vector5 RobotModel::inverse_dynamics(const Vector5& q, const Vector5& dq, const Vector5& ddq,
                                     const CentrePathPoint& path) const {
  require_finite(ddq, "ddq");
  const DynamicsTerms terms = dynamics_terms(q, dq, path);
  return require_finite_result(
      Vector5(terms.mass_matrix * ddq + terms.coriolis_centrifugal + terms.gravity),
      "inverse_dynamics");
}

Matrix5 RobotModel::impact_momentum_map(const Vector5& q, const Vector2& tangent_before,
                                        const Vector2& tangent_after) const {
  require_finite(tangent_before, "tangent_before");
  require_finite(tangent_after, "tangent_after");
  if (!(tangent_before.squaredNorm() > 0.0)) {
    // Before the impact the wheel rolls; a zero tangent after it is allowed (the centre stops).
    throw std::invalid_argument("tangent_before must be nonzero (the wheel rolls before the impact), got (" +
                                format_value(tangent_before.x()) + ", " + format_value(tangent_before.y()) + ")");
  }
  CentrePathPoint after;
  after.tangent = tangent_after;
  const Trig t = trig(q, after);
  Matrix5 m = mass_matrix(t);
  // M(after) has the φ row and column from c'⁺; N keeps the row (B⁺ᵀ) and takes the column
  // (B⁻) and the corner from c'⁻. In q, the φ column of Tᵀ Na T is spread by T: redo that part.
  Matrix5 na = Matrix5::Zero();
  na(0, 0) = total_mass_ * (tangent_after.dot(tangent_before) - tangent_after.squaredNorm());
  for (int i = 0; i < 4; ++i) {
    const double w = outboard_mass_[i] * length_[i];
    na(1 + i, 0) = w * ((tangent_before.x() - tangent_after.x()) * t.c[i] -
                        (tangent_before.y() - tangent_after.y()) * t.s[i]);
  }
  const Matrix5& tmap = coordinate_map();
  m += tmap.transpose() * na * tmap;
  return require_finite_result(m, "impact_momentum_map");
}

FloorReaction RobotModel::floor_reaction(const Vector5& q, const Vector5& dq, const Vector5& ddq,
                                         double wheel_force, const CentrePathPoint& path) const {
  require_finite(ddq, "ddq");
  require_finite(wheel_force, "wheel_force");
  const Trig t = trig(q, path);
  require_finite(dq, "dq");
  const double phi_rate = dq[kWheel] + dq[kBody];
  const double phi_acc = ddq[kWheel] + ddq[kBody];
  // Σ m a: the axle's acceleration carried by every mass, plus each link's swing.
  Vector2 momentum_rate =
      total_mass_ * (t.tangent * phi_acc + t.curvature * (phi_rate * phi_rate));
  double omega = 0.0, alpha_acc = 0.0;
  for (int j = 0; j < 4; ++j) {
    omega += dq[kBody + j];
    alpha_acc += ddq[kBody + j];
    momentum_rate += outboard_mass_[j] * length_[j] *
                     (Vector2(t.c[j], -t.s[j]) * alpha_acc - Vector2(t.s[j], t.c[j]) * (omega * omega));
  }
  FloorReaction r;
  r.force = momentum_rate + Vector2(-wheel_force, total_mass_ * params_.gravity);
  const double speed = t.tangent.norm();
  const Vector2 along = speed > 0.0 ? Vector2(t.tangent / speed) : Vector2(1.0, 0.0);
  const Vector2 normal(-along.y(), along.x());
  r.normal = r.force.dot(normal);
  r.tangential = r.force.dot(along);
  const Vector2 arm = -params_.wheel_radius * normal;  // axle to contact point
  r.axle_torque = arm.y() * r.force.x() - arm.x() * r.force.y();
  require_finite_result(r.force, "floor_reaction");
  return r;
}

double RobotModel::interactive_torque(const Vector5& q, const Vector5& dq, const Vector5& ddq,
                                      int joint, double nominal_inertia) const {
  if (joint < 0 || joint >= kNumCoordinates) {
    throw std::invalid_argument("joint must be in 0..4, got " + std::to_string(joint));
  }
  require_finite(nominal_inertia, "nominal_inertia");
  return inverse_dynamics(q, dq, ddq)[joint] - nominal_inertia * ddq[joint];
}

Vector5 RobotModel::wheel_jacobian() const {
  Vector5 j = Vector5::Zero();
  j[kWheel] = j[kBody] = params_.wheel_radius;
  return j;
}

Vector5 RobotModel::wheel_jacobian(const CentrePathPoint& path) const {
  Vector5 j = Vector5::Zero();
  j[kWheel] = j[kBody] = path.tangent.x();
  return j;
}

double RobotModel::kinetic_energy(const Vector5& q, const Vector5& dq) const {
  return kinetic_energy(q, dq, flat_path(q));
}

double RobotModel::kinetic_energy(const Vector5& q, const Vector5& dq,
                                  const CentrePathPoint& path) const {
  require_finite(dq, "dq");
  const double energy = 0.5 * dq.dot(mass_matrix(q, path) * dq);
  return require_finite_result(Eigen::Matrix<double, 1, 1>(energy), "kinetic_energy")(0);
}

double RobotModel::potential_energy(const Vector5& q) const {
  return potential_energy(q, flat_path(q));
}

double RobotModel::potential_energy(const Vector5& q, const CentrePathPoint& path) const {
  const MassPositions p = mass_positions(q, path);
  double weighted_height = params_.wheel_mass * p(0, 1);
  for (int k = 0; k < 4; ++k) weighted_height += mass_[k] * p(1 + k, 1);
  return params_.gravity * weighted_height;
}

Vector2 RobotModel::cog(const Vector5& q, bool include_wheel) const {
  const MassPositions p = mass_positions(q);
  Vector2 moment = Vector2::Zero();
  for (int k = 0; k < 4; ++k) {
    moment += mass_[k] * (p.row(1 + k) - p.row(0)).transpose();
  }
  return moment / (include_wheel ? total_mass_ : carried_mass_);
}

// cog = Σ_j (μ_j / Σm) L_j (sin α_j, cos α_j): each link vector weighted by the mass it carries.
Eigen::Matrix<double, 2, kNumCoordinates> RobotModel::cog_jacobian(const Vector5& q) const {
  const Trig t = trig(q, flat_path(q));
  Eigen::Matrix<double, 2, kNumCoordinates> j = Eigen::Matrix<double, 2, kNumCoordinates>::Zero();
  // α_j depends on θ_i for every i ≤ j: accumulate from the tip inwards.
  Vector2 outward = Vector2::Zero();
  for (int link = 3; link >= 0; --link) {
    const double w = outboard_mass_[link] * length_[link] / carried_mass_;
    outward += w * Vector2(t.c[link], -t.s[link]);
    j.col(kBody + link) = outward;
  }
  return j;
}

Vector2 RobotModel::cog_acceleration_bias(const Vector5& q, const Vector5& dq) const {
  const Trig t = trig(q, flat_path(q));
  require_finite(dq, "dq");
  Vector2 bias = Vector2::Zero();
  double omega = 0.0;
  for (int link = 0; link < 4; ++link) {
    omega += dq[kBody + link];
    const double w = outboard_mass_[link] * length_[link] / carried_mass_;
    bias += w * omega * omega * Vector2(-t.s[link], -t.c[link]);
  }
  return bias;
}

// arm_cog = Σ_{j≥1} (μ_j / M1) L_j (sin α_j, cos α_j), μ_j the arm mass at or beyond link j.
Vector2 RobotModel::arm_cog(const Vector5& q) const {
  const Trig t = trig(q, flat_path(q));
  Vector2 c = Vector2::Zero();
  for (int link = 1; link < 4; ++link) {
    c += (outboard_mass_[link] * length_[link] / arm_mass_) * Vector2(t.s[link], t.c[link]);
  }
  return c;
}

Eigen::Matrix<double, 2, kNumCoordinates> RobotModel::arm_cog_jacobian(const Vector5& q) const {
  const Trig t = trig(q, flat_path(q));
  Eigen::Matrix<double, 2, kNumCoordinates> j = Eigen::Matrix<double, 2, kNumCoordinates>::Zero();
  Vector2 outward = Vector2::Zero();
  for (int link = 3; link >= 1; --link) {
    outward += (outboard_mass_[link] * length_[link] / arm_mass_) * Vector2(t.c[link], -t.s[link]);
    j.col(kBody + link) = outward;
  }
  j.col(kBody) = j.col(kArm1);
  return j;
}

Vector2 RobotModel::arm_cog_acceleration_bias(const Vector5& q, const Vector5& dq) const {
  const Trig t = trig(q, flat_path(q));
  require_finite(dq, "dq");
  Vector2 bias = Vector2::Zero();
  double omega = dq[kBody];
  for (int link = 1; link < 4; ++link) {
    omega += dq[kBody + link];
    bias += (outboard_mass_[link] * length_[link] / arm_mass_) * omega * omega *
            Vector2(-t.s[link], -t.c[link]);
  }
  return bias;
}

MassPositions RobotModel::mass_positions(const Vector5& q) const {
  return mass_positions(q, flat_path(q));
}

MassPositions RobotModel::mass_positions(const Vector5& q, const CentrePathPoint& path) const {
  require_finite(path.position, "path.position");
  const Trig t = trig(q, path);
  MassPositions p;
  p(0, 0) = path.position.x();
  p(0, 1) = path.position.y();
  for (int k = 0; k < 4; ++k) {
    p(1 + k, 0) = p(k, 0) + length_[k] * t.s[k];
    p(1 + k, 1) = p(k, 1) + length_[k] * t.c[k];
  }
  // Row 1 (the body) hangs from the axle (row 0); rows 2..4 chain from the previous mass.
  return p;
}

}  // namespace twowheel
