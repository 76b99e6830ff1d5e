#include "twowheel/model/free_plane_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

// The point-mass chain's constants from the parameters (the same as RobotModel keeps).
struct Chain {
  double length[4], mass[4], inertia[4], outboard[4];
  double total_mass, wheel_inertia, gravity;
  explicit Chain(const RobotParams& p) {
    length[0] = p.body_length;
    mass[0] = p.body_mass;
    inertia[0] = p.body_inertia;
    for (int i = 0; i < 3; ++i) {
      length[i + 1] = p.link_lengths[i];
      mass[i + 1] = p.link_masses[i];
      inertia[i + 1] = p.link_inertias[i];
    }
    double carried = 0.0;
    for (int j = 3; j >= 0; --j) outboard[j] = (carried += mass[j]);
    total_mass = p.wheel_mass + carried;
    wheel_inertia = p.wheel_inertia;
    gravity = p.gravity;
  }
};

// Tᵀ v for v in P = (x, z, φ, α0..α3): the generalized force in s.
Vector7 to_free_coordinates(const Vector7& v) {
  Vector7 out;
  out[0] = v[0];
  out[1] = v[1];
  out[6] = v[6];
  out[5] = v[5] + out[6];
  out[4] = v[4] + out[5];
  out[kFreeBody] = v[2] + v[3] + out[4];
  out[kFreeWheel] = v[2];
  return out;
}

// P = T s.
const Matrix7& coordinate_map() {
  static const Matrix7 t = (Matrix7() << 1, 0, 0, 0, 0, 0, 0,  //
                            0, 1, 0, 0, 0, 0, 0,               //
                            0, 0, 1, 1, 0, 0, 0,               //
                            0, 0, 0, 1, 0, 0, 0,               //
                            0, 0, 0, 1, 1, 0, 0,               //
                            0, 0, 0, 1, 1, 1, 0,               //
                            0, 0, 0, 1, 1, 1, 1)
                               .finished();
  return t;
}

void absolute_angles(const Vector7& s, double alpha[4]) {
  double a = 0.0;
  for (int j = 0; j < 4; ++j) alpha[j] = (a += s[kFreeBody + j]);
}

}  // namespace

Vector7 free_plane_coordinates(const RobotModel& model, const Vector5& q) {
  require_finite(q, "q");
  const double r = model.params().wheel_radius;
  Vector7 s;
  s << r * (q[kWheel] + q[kBody]), r, q;
  return s;
}

RollingJacobian rolling_constraint_jacobian(double wheel_radius) {
  RollingJacobian j = RollingJacobian::Zero();
  j(kFreeX, kWheel) = wheel_radius;
  j(kFreeX, kBody) = wheel_radius;
  j.bottomRows<kNumCoordinates>().setIdentity();
  return j;
}

FreePlaneTerms free_plane_terms(const RobotModel& model, const Vector7& s, const Vector7& ds) {
  require_finite(s, "s");
  require_finite(ds, "ds");
  const RobotParams& p = model.params();
  const Chain c(p);
  double alpha[4], sa[4], ca[4], rate[4];
  absolute_angles(s, alpha);
  for (int j = 0; j < 4; ++j) {
    sa[j] = std::sin(alpha[j]);
    ca[j] = std::cos(alpha[j]);
  }
  {
    double r = 0.0;
    for (int j = 0; j < 4; ++j) rate[j] = (r += ds[kFreeBody + j]);
  }
  Matrix7 ma = Matrix7::Zero();
  Vector7 h = Vector7::Zero(), g = Vector7::Zero();
  ma(0, 0) = ma(1, 1) = c.total_mass;
  ma(2, 2) = c.wheel_inertia;
  g[1] = c.total_mass * c.gravity;
  for (int j = 0; j < 4; ++j) {
    const double moment = c.outboard[j] * c.length[j];  // μ_j L_j, kg·m
    const int aj = 3 + j;
    ma(0, aj) = ma(aj, 0) = moment * ca[j];
    ma(1, aj) = ma(aj, 1) = -moment * sa[j];
    h[0] -= moment * sa[j] * rate[j] * rate[j];
    h[1] -= moment * ca[j] * rate[j] * rate[j];
    g[aj] = -c.gravity * moment * sa[j];
    for (int i = 0; i < 4; ++i) {
      const double coupling = c.outboard[std::max(i, j)] * c.length[i] * c.length[j];
      const double cos_ij = ca[i] * ca[j] + sa[i] * sa[j];
      const double sin_ij = sa[i] * ca[j] - ca[i] * sa[j];
      ma(3 + i, aj) = coupling * cos_ij + (i == j ? c.inertia[j] : 0.0);
      h[3 + i] += coupling * sin_ij * rate[j] * rate[j];
    }
  }
  const Matrix7& t = coordinate_map();
  FreePlaneTerms terms;
  terms.mass_matrix = t.transpose() * ma * t;
  terms.mass_matrix(kFreeWheel, kFreeWheel) += p.rotor_inertias[0];
  for (int j = 1; j < 4; ++j)
    terms.mass_matrix(kFreeBody + j, kFreeBody + j) += p.rotor_inertias[j];
  terms.mass_matrix = (0.5 * (terms.mass_matrix + terms.mass_matrix.transpose())).eval();
  terms.bias = to_free_coordinates(h);
  terms.gravity = to_free_coordinates(g);
  require_finite_result(terms.bias, "free-plane Coriolis and centrifugal terms");
  return terms;
}

Vector7 free_plane_acceleration(const RobotModel& model, const Vector7& s, const Vector7& ds,
                                const Vector7& generalized_force) {
  require_finite(generalized_force, "generalized_force");
  require_finite(s, "s");
  require_finite(ds, "ds");
  return free_plane_acceleration(model, model.kinematics(s.tail<kNumCoordinates>()), ds,
                                 generalized_force);
}

[[gnu::flatten]] Vector7 free_plane_acceleration(const RobotModel& model,
                                                 const LinkKinematics& angles, const Vector7& ds,
                                                 const Vector7& generalized_force) {
  require_finite(generalized_force, "generalized_force");
  require_finite(ds, "ds");
  const RobotParams& p = model.params();
  const Chain c(p);
  const double* sa = angles.sin_alpha;
  const double* ca = angles.cos_alpha;
  const Vector7& force = generalized_force;
  double rate_sq[4];
  {
    double r = 0.0;
    for (int j = 0; j < 4; ++j) {
      r += ds[kFreeBody + j];
      rate_sq[j] = r * r;
    }
  }
  // In absolute coordinates P = (x, z, φ, α0..α3): the x and z couplings μ_j L_j (cos α_j,
  // −sin α_j), the α block, and the velocity and gravity forces (φ has none of either).
  double moment[4], links[4][4], link_force[4];
  double h_x = 0.0, h_z = 0.0;
  for (int j = 0; j < 4; ++j) {
    moment[j] = c.outboard[j] * c.length[j];
    h_x -= moment[j] * sa[j] * rate_sq[j];
    h_z -= moment[j] * ca[j] * rate_sq[j];
    link_force[j] = -c.gravity * moment[j] * sa[j];  // g_αj, then plus h_αj
    links[j][j] = c.outboard[j] * c.length[j] * c.length[j] + c.inertia[j];
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double coupling = c.outboard[j] * c.length[i] * c.length[j];  // μ_max(i,j) L_i L_j
      links[i][j] = links[j][i] = coupling * (ca[i] * ca[j] + sa[i] * sa[j]);
      const double sine = coupling * (sa[i] * ca[j] - ca[i] * sa[j]);  // sin(α_i − α_j)
      link_force[i] += sine * rate_sq[j];
      link_force[j] -= sine * rate_sq[i];
    }
  }
  // To s = (x, z, θw, θ0..θ3): θk (k = 0..3) moves α_k..α3 (θ0 also φ), so each column is a
  // tail sum over the absolute angles: C_x[k], C_z[k], the force tails and
  // corner[k][l] = Σ_{a>=k, b>=l} Ma(α_a, α_b).
  double coupling_x[4], coupling_z[4], force_tail[4], row_tail[4][4], corner[4][4];
  {
    double sx = 0.0, sz = 0.0, sf = 0.0;
    for (int k = 3; k >= 0; --k) {
      coupling_x[k] = sx += moment[k] * ca[k];
      coupling_z[k] = sz -= moment[k] * sa[k];
      force_tail[k] = sf += link_force[k];
    }
  }
  for (int a = 0; a < 4; ++a) {
    double sum = 0.0;
    for (int l = 3; l >= 0; --l) row_tail[a][l] = sum += links[a][l];
  }
  for (int l = 0; l < 4; ++l) {
    double sum = 0.0;
    for (int k = 3; k >= 0; --k) corner[k][l] = sum += row_tail[k][l];
  }
  // The right-hand side Q − bias − gravity in s.
  const double m = c.total_mass;
  const double b_x = force[kFreeX] - h_x;
  const double b_z = force[kFreeZ] - h_z - m * c.gravity;
  const double b_w = force[kFreeWheel];
  const double wheel = c.wheel_inertia;                       // M(θw, θ0)
  const double wheel_diagonal = wheel + p.rotor_inertias[0];  // M(θw, θw)
  // The Schur complement of the x, z and θw rows in the θ0..θ3 block, and its right-hand side.
  double schur[4][4], rhs[4];
  const double inverse_mass = 1.0 / m;
  const double wheel_share = wheel / wheel_diagonal;
  for (int k = 0; k < 4; ++k) {
    rhs[k] = force[kFreeBody + k] - force_tail[k] -
             inverse_mass * (coupling_x[k] * b_x + coupling_z[k] * b_z);
    for (int l = 0; l <= k; ++l) {
      schur[k][l] = corner[k][l] -
                    inverse_mass * (coupling_x[k] * coupling_x[l] + coupling_z[k] * coupling_z[l]);
    }
  }
  schur[0][0] += wheel - wheel_share * wheel;
  rhs[0] -= wheel_share * b_w;
  for (int k = 1; k < 4; ++k) schur[k][k] += p.rotor_inertias[k];
  // LDLᵀ of the 4×4 (lower triangle), written out; a pivot not > 0 gives NaN, which the
  // result check reports.
  double unit[4][4], scaled[4][4], inverse_pivot[4];
#pragma GCC unroll 4
  for (int j = 0; j < 4; ++j) {
    double d = schur[j][j];
#pragma GCC unroll 4
    for (int k = 0; k < j; ++k) d -= scaled[j][k] * unit[j][k];
    inverse_pivot[j] = d > 0.0 ? 1.0 / d : std::numeric_limits<double>::quiet_NaN();
#pragma GCC unroll 4
    for (int i = j + 1; i < 4; ++i) {
      double v = schur[i][j];
#pragma GCC unroll 4
      for (int k = 0; k < j; ++k) v -= scaled[i][k] * unit[j][k];
      scaled[i][j] = v;
      unit[i][j] = v * inverse_pivot[j];
    }
  }
#pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
#pragma GCC unroll 4
    for (int k = 0; k < i; ++k) rhs[i] -= unit[i][k] * rhs[k];
  }
#pragma GCC unroll 4
  for (int i = 3; i >= 0; --i) {
    rhs[i] *= inverse_pivot[i];
#pragma GCC unroll 4
    for (int k = i + 1; k < 4; ++k) rhs[i] -= unit[k][i] * rhs[k];
  }
  Vector7 acceleration;
  double along_x = 0.0, along_z = 0.0;
  for (int k = 0; k < 4; ++k) {
    acceleration[kFreeBody + k] = rhs[k];
    along_x += coupling_x[k] * rhs[k];
    along_z += coupling_z[k] * rhs[k];
  }
  acceleration[kFreeX] = inverse_mass * (b_x - along_x);
  acceleration[kFreeZ] = inverse_mass * (b_z - along_z);
  acceleration[kFreeWheel] = (b_w - wheel * rhs[0]) / wheel_diagonal;
  return require_finite_result(acceleration, "free-plane acceleration");
}

double free_plane_kinetic_energy(const RobotModel& model, const Vector7& s, const Vector7& ds) {
  const FreePlaneTerms terms = free_plane_terms(model, s, Vector7::Zero());
  return 0.5 * ds.dot(terms.mass_matrix * ds);
}

double free_plane_potential_energy(const RobotModel& model, const Vector7& s) {
  require_finite(s, "s");
  const Chain c(model.params());
  double alpha[4];
  absolute_angles(s, alpha);
  double u = c.total_mass * s[kFreeZ];
  for (int j = 0; j < 4; ++j) u += c.outboard[j] * c.length[j] * std::cos(alpha[j]);
  return c.gravity * u;
}

MassPositions free_plane_mass_positions(const RobotModel& model, const Vector7& s) {
  require_finite(s, "s");
  const Chain c(model.params());
  double alpha[4];
  absolute_angles(s, alpha);
  MassPositions out;
  Vector2 point(s[kFreeX], s[kFreeZ]);
  out.row(0) = point.transpose();
  for (int j = 0; j < 4; ++j) {
    point += c.length[j] * Vector2(std::sin(alpha[j]), std::cos(alpha[j]));
    out.row(j + 1) = point.transpose();
  }
  return out;
}

}  // namespace twowheel
