#include "twowheel/model/free_plane_dynamics.hpp"

#include <algorithm>
#include <cmath>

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
  for (int j = 1; j < 4; ++j) terms.mass_matrix(kFreeBody + j, kFreeBody + j) += p.rotor_inertias[j];
  terms.mass_matrix = (0.5 * (terms.mass_matrix + terms.mass_matrix.transpose())).eval();
  terms.bias = to_free_coordinates(h);
  terms.gravity = to_free_coordinates(g);
  require_finite_result(terms.bias, "free-plane Coriolis and centrifugal terms");
  return terms;
}

Vector7 free_plane_acceleration(const RobotModel& model, const Vector7& s, const Vector7& ds,
                                const Vector7& generalized_force) {
  require_finite(generalized_force, "generalized_force");
  const FreePlaneTerms terms = free_plane_terms(model, s, ds);
  const Vector7 acceleration =
      terms.mass_matrix.llt().solve(generalized_force - terms.bias - terms.gravity);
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
