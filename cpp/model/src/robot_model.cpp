#include "twowheel/model/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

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

// The level floor's path point (CentrePathPoint::flat): tangent (R, 0), no curvature.
bool level(const CentrePathPoint& path) {
  return path.tangent.y() == 0.0 && path.curvature.x() == 0.0 && path.curvature.y() == 0.0;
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

// x = A⁻¹ b for the symmetric positive definite mass matrix, by LDLᵀ without pivoting (stable
// for SPD), written out for the fixed size: forward dynamics spends a third of Eigen's LLT's
// instructions here. A pivot that is not > 0 (A not positive definite to working precision)
// gives NaN, which the caller's result check reports.
Vector5 solve_positive_definite(const Matrix5& a, Vector5 b) {
  constexpr int n = kNumCoordinates;
  double l[n][n];  // L, unit lower triangular: l[i][k], k < i
  double w[n][n];  // L D: w[i][k] = l[i][k] d_k
  double inverse_pivot[n];
#pragma GCC unroll 5
  for (int j = 0; j < n; ++j) {
    double d = a(j, j);
#pragma GCC unroll 5
    for (int k = 0; k < j; ++k) d -= w[j][k] * l[j][k];
    if (!(d > 0.0)) return Vector5::Constant(std::numeric_limits<double>::quiet_NaN());
    inverse_pivot[j] = 1.0 / d;
#pragma GCC unroll 5
    for (int i = j + 1; i < n; ++i) {
      double v = a(i, j);
#pragma GCC unroll 5
      for (int k = 0; k < j; ++k) v -= w[i][k] * l[j][k];
      w[i][j] = v;
      l[i][j] = v * inverse_pivot[j];
    }
  }
#pragma GCC unroll 5
  for (int i = 0; i < n; ++i) {
#pragma GCC unroll 5
    for (int k = 0; k < i; ++k) b[i] -= l[i][k] * b[k];
  }
#pragma GCC unroll 5
  for (int i = n - 1; i >= 0; --i) {
    b[i] *= inverse_pivot[i];
#pragma GCC unroll 5
    for (int k = i + 1; k < n; ++k) b[i] -= l[k][i] * b[k];
  }
  return b;
}

}  // namespace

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
  for (int a = 0; a < 4; ++a) {
    link_moment_[a] = outboard_mass_[a] * length_[a];
    for (int b = 0; b < 4; ++b) {
      link_coupling_[a][b] = outboard_mass_[std::max(a, b)] * length_[a] * length_[b];
    }
  }
}

CentrePathPoint RobotModel::flat_path(const Vector5& q) const {
  return CentrePathPoint::flat(params_.wheel_radius, q[kWheel] + q[kBody]);
}

LinkKinematics RobotModel::kinematics(const Vector5& q) const {
  return kinematics(q, flat_path(q));
}

LinkKinematics RobotModel::kinematics(const Vector5& q, const CentrePathPoint& path) const {
  require_finite(q, "q");
  LinkKinematics k;
  k.q = q;
  double alpha = 0.0;
  for (int j = 0; j < 4; ++j) {
    alpha += q[kBody + j];
    k.sin_alpha[j] = std::sin(alpha);
    k.cos_alpha[j] = std::cos(alpha);
  }
  k.path = path;
  return k;
}

LinkKinematics RobotModel::kinematics(const Vector5& q, const LinkKinematics& nearby) const {
  return kinematics(q, flat_path(q), nearby);
}

LinkKinematics RobotModel::kinematics(const Vector5& q, const CentrePathPoint& path,
                                      const LinkKinematics& nearby) const {
  require_finite(q, "q");
  LinkKinematics k;
  k.q = q;
  k.path = path;
  double delta[4];  // α_j(q) − α_j(nearby.q)
  double sum = 0.0;
  for (int j = 0; j < 4; ++j) delta[j] = sum += q[kBody + j] - nearby.q[kBody + j];
  for (int j = 0; j < 4; ++j) {
    if (!(std::abs(delta[j]) <= kNearbyAngle)) return kinematics(q, path);
  }
  // The series of sin δ to δ⁵ and cos δ to δ⁶, in Horner form; for |δ| <= kNearbyAngle the
  // terms left out are below 2e-18. The four angles are independent (and vectorize).
  for (int j = 0; j < 4; ++j) {
    const double d2 = delta[j] * delta[j];
    const double sin_delta = delta[j] * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
    const double cos_delta = 1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0)));
    k.sin_alpha[j] = nearby.sin_alpha[j] * cos_delta + nearby.cos_alpha[j] * sin_delta;
    k.cos_alpha[j] = nearby.cos_alpha[j] * cos_delta - nearby.sin_alpha[j] * sin_delta;
  }
  k.by_angle_addition = true;
  return k;
}

Matrix5 RobotModel::assemble_mass_matrix(const LinkKinematics& t) const {
  const double tx = t.path.tangent.x(), tz = t.path.tangent.y();
  const double* s = t.sin_alpha;
  const double* c = t.cos_alpha;
  // Ma in P = (φ, α0..α3): the wheel's entry, the φ–α_a row and the α block.
  // On the level floor c'_z = 0: its terms are left out (assemble_coriolis_centrifugal).
  const bool on_level = level(t.path);
  const double wheel =
      total_mass_ * (on_level ? tx * tx : tx * tx + tz * tz) + params_.wheel_inertia;
  double cross[4];
  double links[4][4];
  for (int a = 0; a < 4; ++a) {
    cross[a] = link_moment_[a] * (on_level ? tx * c[a] : tx * c[a] - tz * s[a]);
    links[a][a] = link_coupling_[a][a] + inertia_[a];
    for (int b = a + 1; b < 4; ++b) {
      links[a][b] = links[b][a] = link_coupling_[a][b] * (c[a] * c[b] + s[a] * s[b]);
    }
  }
  // M = Tᵀ Ma T without the products: θj (j >= 1) moves α_j..α3, θ0 moves φ and every α, θw
  // moves φ alone, so M sums blocks of Ma: cross_tail[k] = Σ_{a>=k} Ma(φ, α_a) and
  // corner[k][l] = Σ_{a>=k, b>=l} Ma(α_a, α_b).
  double cross_tail[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int k = 3; k >= 0; --k) cross_tail[k] = cross_tail[k + 1] + cross[k];
  double row_tail[4][4];  // Σ_{b>=l} Ma(α_a, α_b)
  for (int a = 0; a < 4; ++a) {
    double sum = 0.0;
    for (int l = 3; l >= 0; --l) row_tail[a][l] = sum += links[a][l];
  }
  double corner[4][4];
  for (int l = 0; l < 4; ++l) {
    double sum = 0.0;
    for (int k = 3; k >= 0; --k) corner[k][l] = sum += row_tail[k][l];
  }
  Matrix5 m;
  m(kWheel, kWheel) = wheel + params_.rotor_inertias[0];
  m(kWheel, kBody) = m(kBody, kWheel) = wheel + cross_tail[0];
  m(kBody, kBody) = wheel + 2.0 * cross_tail[0] + corner[0][0];
  for (int j = 1; j < 4; ++j) {
    const int qj = kBody + j;
    m(kWheel, qj) = m(qj, kWheel) = cross_tail[j];
    m(kBody, qj) = m(qj, kBody) = cross_tail[j] + corner[0][j];
    for (int i = 1; i <= j; ++i) m(kBody + i, qj) = m(qj, kBody + i) = corner[i][j];
    m(qj, qj) += params_.rotor_inertias[j];
  }
  return m;
}

Vector5 RobotModel::assemble_coriolis_centrifugal(const LinkKinematics& t,
                                                  const Vector5& dq) const {
  const double tx = t.path.tangent.x(), tz = t.path.tangent.y();
  const double kx = t.path.curvature.x(), kz = t.path.curvature.y();
  const double* s = t.sin_alpha;
  const double* c = t.cos_alpha;
  const double phi_rate = dq[kWheel] + dq[kBody];
  const double phi_rate_sq = phi_rate * phi_rate;
  double omega_sq[4];
  double omega = 0.0;
  for (int j = 0; j < 4; ++j) {
    omega += dq[kBody + j];
    omega_sq[j] = omega * omega;
  }
  // h in P: h_φ = m (c'·c'') φ̇² − Σ_j μ_j L_j (c'_x sin α_j + c'_z cos α_j) α̇_j² and
  // h_αi = μ_i L_i (c''_x cos α_i − c''_z sin α_i) φ̇² + Σ_j μ_max(i,j) L_i L_j sin(α_i − α_j) α̇_j².
  Vector5 h;
  // On the level floor, c' = (R, 0) and c'' = 0: the terms in c'_z and c'' are zero, and
  // leaving them out leaves every sum as it was (x + 0 = x; robot_model_test:
  // TheLevelFloorsShortcutsLeaveOutOnlyZeros). The same in M and in the wheel's row.
  const bool on_level = level(t.path);
  h[0] = on_level ? 0.0 : total_mass_ * (tx * kx + tz * kz) * phi_rate_sq;
  for (int j = 0; j < 4; ++j) {
    h[0] -= link_moment_[j] * (on_level ? tx * s[j] : tx * s[j] + tz * c[j]) * omega_sq[j];
    h[1 + j] = on_level ? 0.0 : link_moment_[j] * (kx * c[j] - kz * s[j]) * phi_rate_sq;
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double coupling = link_coupling_[i][j] * (s[i] * c[j] - c[i] * s[j]);  // sin(α_i − α_j)
      h[1 + i] += coupling * omega_sq[j];
      h[1 + j] -= coupling * omega_sq[i];
    }
  }
  return to_joint_space(h);
}

Vector5 RobotModel::assemble_gravity(const LinkKinematics& t) const {
  Vector5 g = Vector5::Zero();
  g[0] = params_.gravity * total_mass_ * t.path.tangent.y();
  for (int j = 0; j < 4; ++j) {
    g[1 + j] = -params_.gravity * outboard_mass_[j] * length_[j] * t.sin_alpha[j];
  }
  return to_joint_space(g);
}

// The q versions: one LinkKinematics each.

// The forces and accelerations are checked before q, so that with several bad arguments the
// message names the same one as before the kinematics overloads existed.
Vector5 RobotModel::forward_dynamics(const Vector5& q, const Vector5& dq, const Vector5& tau,
                                     double wheel_force) const {
  require_finite(tau, "tau");
  require_finite(wheel_force, "wheel_force");
  return forward_dynamics(kinematics(q), dq, tau, wheel_force);
}

Vector5 RobotModel::inverse_dynamics(const Vector5& q, const Vector5& dq,
                                     const Vector5& ddq) const {
  require_finite(ddq, "ddq");
  return inverse_dynamics(kinematics(q), dq, ddq);
}

// The kinematics versions.

Matrix5 RobotModel::mass_matrix(const LinkKinematics& k) const {
  return require_finite_result(assemble_mass_matrix(k), "mass_matrix");
}

Vector5 RobotModel::coriolis_centrifugal(const LinkKinematics& k, const Vector5& dq) const {
  require_finite(dq, "dq");
  return require_finite_result(assemble_coriolis_centrifugal(k, dq), "coriolis_centrifugal");
}

Vector5 RobotModel::gravity(const LinkKinematics& k) const {
  return require_finite_result(assemble_gravity(k), "gravity");
}

DynamicsTerms RobotModel::dynamics_terms(const LinkKinematics& k, const Vector5& dq) const {
  return DynamicsTerms{mass_matrix(k), coriolis_centrifugal(k, dq), gravity(k)};
}

[[gnu::flatten]] Vector5 RobotModel::forward_dynamics(const LinkKinematics& k, const Vector5& dq,
                                                      const Vector5& tau,
                                                      double wheel_force) const {
  require_finite(tau, "tau");
  require_finite(wheel_force, "wheel_force");
  require_finite(dq, "dq");
  // Only the result is checked: a non-finite M, H or G would make it non-finite too.
  Vector5 rhs = tau - assemble_coriolis_centrifugal(k, dq) - assemble_gravity(k);
  const double force = wheel_force * k.path.tangent.x();  // wheel_jacobian(path) · F
  rhs[kWheel] += force;
  rhs[kBody] += force;
  return require_finite_result(solve_positive_definite(assemble_mass_matrix(k), rhs),
                               "forward_dynamics");
}

Vector5 RobotModel::inverse_dynamics(const LinkKinematics& k, const Vector5& dq,
                                     const Vector5& ddq) const {
  require_finite(dq, "dq");
  require_finite(ddq, "ddq");
  return require_finite_result(Vector5(assemble_mass_matrix(k) * ddq +
                                       assemble_coriolis_centrifugal(k, dq) + assemble_gravity(k)),
                               "inverse_dynamics");
}

Matrix5 RobotModel::impact_momentum_map(const Vector5& q, const Vector2& tangent_before,
                                        const Vector2& tangent_after) const {
  require_finite(tangent_before, "tangent_before");
  require_finite(tangent_after, "tangent_after");
  if (!(tangent_before.squaredNorm() > 0.0)) {
    // Before the impact the wheel rolls; a zero tangent after it is allowed (the centre stops).
    throw std::invalid_argument(
        "tangent_before must be nonzero (the wheel rolls before the impact), got (" +
        format_value(tangent_before.x()) + ", " + format_value(tangent_before.y()) + ")");
  }
  CentrePathPoint after;
  after.tangent = tangent_after;
  const LinkKinematics t = kinematics(q, after);
  Matrix5 m = assemble_mass_matrix(t);
  // M(after) has the φ row and column from c'⁺; N keeps the row (B⁺ᵀ) and takes the column
  // (B⁻) and the corner from c'⁻. In q, the φ column of Tᵀ Na T is spread by T: redo that part.
  Matrix5 na = Matrix5::Zero();
  na(0, 0) = total_mass_ * (tangent_after.dot(tangent_before) - tangent_after.squaredNorm());
  for (int i = 0; i < 4; ++i) {
    const double w = outboard_mass_[i] * length_[i];
    na(1 + i, 0) = w * ((tangent_before.x() - tangent_after.x()) * t.cos_alpha[i] -
                        (tangent_before.y() - tangent_after.y()) * t.sin_alpha[i]);
  }
  const Matrix5& tmap = coordinate_map();
  m += tmap.transpose() * na * tmap;
  return require_finite_result(m, "impact_momentum_map");
}

FloorReaction RobotModel::floor_reaction(const LinkKinematics& t, const Vector5& dq,
                                         const Vector5& ddq, double wheel_force) const {
  require_finite(ddq, "ddq");
  require_finite(wheel_force, "wheel_force");
  require_finite(dq, "dq");
  const double phi_rate = dq[kWheel] + dq[kBody];
  const double phi_acc = ddq[kWheel] + ddq[kBody];
  // Σ m a: the axle's acceleration carried by every mass, plus each link's swing.
  Vector2 momentum_rate =
      total_mass_ * (t.path.tangent * phi_acc + t.path.curvature * (phi_rate * phi_rate));
  double omega = 0.0, alpha_acc = 0.0;
  for (int j = 0; j < 4; ++j) {
    omega += dq[kBody + j];
    alpha_acc += ddq[kBody + j];
    momentum_rate += outboard_mass_[j] * length_[j] *
                     (Vector2(t.cos_alpha[j], -t.sin_alpha[j]) * alpha_acc -
                      Vector2(t.sin_alpha[j], t.cos_alpha[j]) * (omega * omega));
  }
  FloorReaction r;
  r.force = momentum_rate + Vector2(-wheel_force, total_mass_ * params_.gravity);
  const double speed = t.path.tangent.norm();
  const Vector2 along = speed > 0.0 ? Vector2(t.path.tangent / speed) : Vector2(1.0, 0.0);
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
  require_finite(ddq, "ddq");
  return interactive_torque(kinematics(q), dq, ddq, joint, nominal_inertia);
}

double RobotModel::interactive_torque(const LinkKinematics& k, const Vector5& dq,
                                      const Vector5& ddq, int joint, double nominal_inertia) const {
  if (joint < 0 || joint >= kNumCoordinates) {
    throw std::invalid_argument("joint must be in 0..4, got " + std::to_string(joint));
  }
  require_finite(nominal_inertia, "nominal_inertia");
  if (joint != kWheel) return inverse_dynamics(k, dq, ddq)[joint] - nominal_inertia * ddq[joint];
  require_finite(dq, "dq");
  require_finite(ddq, "ddq");
  const Eigen::Matrix<double, 1, 1> row(wheel_row_inverse_dynamics(k, dq, ddq));
  return require_finite_result(row, "interactive_torque")(0) - nominal_inertia * ddq[kWheel];
}

// Tᵀ leaves the φ row alone, so the wheel's row of M q̈ + H + G is the φ row of the absolute
// model, Ma(φ,·) P̈ + h_φ + g_φ with P̈ = T q̈, plus the wheel rotor's inertia: a fifth of the
// work of the whole inverse dynamics, and what the reaction torque observer needs every step.
double RobotModel::wheel_row_inverse_dynamics(const LinkKinematics& t, const Vector5& dq,
                                              const Vector5& ddq) const {
  const double tx = t.path.tangent.x(), tz = t.path.tangent.y();
  const double kx = t.path.curvature.x(), kz = t.path.curvature.y();
  const double phi_rate = dq[kWheel] + dq[kBody], phi_acc = ddq[kWheel] + ddq[kBody];
  // On the level floor the terms in c'_z and c'' are zero and left out
  // (assemble_coriolis_centrifugal).
  const bool on_level = level(t.path);
  double row =
      (total_mass_ * (on_level ? tx * tx : tx * tx + tz * tz) + params_.wheel_inertia) * phi_acc +
      params_.rotor_inertias[0] * ddq[kWheel] +
      (on_level ? 0.0
                : total_mass_ * ((tx * kx + tz * kz) * phi_rate * phi_rate + params_.gravity * tz));
  double omega = 0.0, alpha_acc = 0.0;
  for (int j = 0; j < 4; ++j) {
    omega += dq[kBody + j];
    alpha_acc += ddq[kBody + j];
    const double s = t.sin_alpha[j], c = t.cos_alpha[j];
    row += link_moment_[j] * ((on_level ? tx * c : tx * c - tz * s) * alpha_acc -
                              (on_level ? tx * s : tx * s + tz * c) * omega * omega);
  }
  return row;
}

Vector5 RobotModel::wheel_jacobian() const {
  Vector5 j = Vector5::Zero();
  j[kWheel] = j[kBody] = params_.wheel_radius;
  return j;
}

Vector5 RobotModel::wheel_jacobian(const LinkKinematics& k) const {
  Vector5 j = Vector5::Zero();
  j[kWheel] = j[kBody] = k.path.tangent.x();
  return j;
}

double RobotModel::kinetic_energy(const LinkKinematics& k, const Vector5& dq) const {
  require_finite(dq, "dq");
  const double energy = 0.5 * dq.dot(mass_matrix(k) * dq);
  return require_finite_result(Eigen::Matrix<double, 1, 1>(energy), "kinetic_energy")(0);
}

double RobotModel::potential_energy(const LinkKinematics& k) const {
  const MassPositions p = mass_positions(k);
  double weighted_height = params_.wheel_mass * p(0, 1);
  for (int i = 0; i < 4; ++i) weighted_height += mass_[i] * p(1 + i, 1);
  return params_.gravity * weighted_height;
}

// cog = Σ_j (μ_j / Σm) L_j (sin α_j, cos α_j): each link vector weighted by the mass it carries.
Vector2 RobotModel::cog(const LinkKinematics& t, bool include_wheel) const {
  Vector2 moment = Vector2::Zero();
  for (int link = 0; link < 4; ++link) {
    moment += outboard_mass_[link] * length_[link] * Vector2(t.sin_alpha[link], t.cos_alpha[link]);
  }
  return moment / (include_wheel ? total_mass_ : carried_mass_);
}

Eigen::Matrix<double, 2, kNumCoordinates> RobotModel::cog_jacobian(const LinkKinematics& t) const {
  Eigen::Matrix<double, 2, kNumCoordinates> j = Eigen::Matrix<double, 2, kNumCoordinates>::Zero();
  // α_j depends on θ_i for every i ≤ j: accumulate from the tip inwards.
  Vector2 outward = Vector2::Zero();
  for (int link = 3; link >= 0; --link) {
    const double w = outboard_mass_[link] * length_[link] / carried_mass_;
    outward += w * Vector2(t.cos_alpha[link], -t.sin_alpha[link]);
    j.col(kBody + link) = outward;
  }
  return j;
}

Vector2 RobotModel::cog_acceleration_bias(const LinkKinematics& t, const Vector5& dq) const {
  require_finite(dq, "dq");
  Vector2 bias = Vector2::Zero();
  double omega = 0.0;
  for (int link = 0; link < 4; ++link) {
    omega += dq[kBody + link];
    const double w = outboard_mass_[link] * length_[link] / carried_mass_;
    bias += w * omega * omega * Vector2(-t.sin_alpha[link], -t.cos_alpha[link]);
  }
  return bias;
}

// arm_cog = Σ_{j≥1} (μ_j / M1) L_j (sin α_j, cos α_j), μ_j the arm mass at or beyond link j.
Vector2 RobotModel::arm_cog(const LinkKinematics& t) const {
  Vector2 c = Vector2::Zero();
  for (int link = 1; link < 4; ++link) {
    c += (outboard_mass_[link] * length_[link] / arm_mass_) *
         Vector2(t.sin_alpha[link], t.cos_alpha[link]);
  }
  return c;
}

Eigen::Matrix<double, 2, kNumCoordinates> RobotModel::arm_cog_jacobian(
    const LinkKinematics& t) const {
  Eigen::Matrix<double, 2, kNumCoordinates> j = Eigen::Matrix<double, 2, kNumCoordinates>::Zero();
  Vector2 outward = Vector2::Zero();
  for (int link = 3; link >= 1; --link) {
    outward += (outboard_mass_[link] * length_[link] / arm_mass_) *
               Vector2(t.cos_alpha[link], -t.sin_alpha[link]);
    j.col(kBody + link) = outward;
  }
  j.col(kBody) = j.col(kArm1);
  return j;
}

Vector2 RobotModel::arm_cog_acceleration_bias(const LinkKinematics& t, const Vector5& dq) const {
  require_finite(dq, "dq");
  Vector2 bias = Vector2::Zero();
  double omega = dq[kBody];
  for (int link = 1; link < 4; ++link) {
    omega += dq[kBody + link];
    bias += (outboard_mass_[link] * length_[link] / arm_mass_) * omega * omega *
            Vector2(-t.sin_alpha[link], -t.cos_alpha[link]);
  }
  return bias;
}

MassPositions RobotModel::mass_positions(const LinkKinematics& t) const {
  MassPositions p;
  p(0, 0) = t.path.position.x();
  p(0, 1) = t.path.position.y();
  for (int k = 0; k < 4; ++k) {
    p(1 + k, 0) = p(k, 0) + length_[k] * t.sin_alpha[k];
    p(1 + k, 1) = p(k, 1) + length_[k] * t.cos_alpha[k];
  }
  // Row 1 (the body) hangs from the axle (row 0); rows 2..4 chain from the previous mass.
  return p;
}

}  // namespace twowheel
