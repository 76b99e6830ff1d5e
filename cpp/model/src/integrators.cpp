#include "twowheel/model/integrators.hpp"

#include <cmath>

namespace twowheel {

IntegrationMethod parse_integration_method(const std::string& name) {
  if (name == "rk4") return IntegrationMethod::kRk4;
  if (name == "euler") return IntegrationMethod::kEuler;
  throw std::invalid_argument("method must be 'rk4' or 'euler', got '" + name + "'");
}

Trajectory integrate(const DerivativeFunction& f, const Eigen::VectorXd& x0, double dt,
                     long n_steps, double t0, IntegrationMethod method) {
  require_positive(dt, "dt");
  if (n_steps < 0) {
    throw std::invalid_argument("n_steps must be >= 0, got " + std::to_string(n_steps));
  }
  require_finite(t0, "t0");
  require_finite(x0, "x0");
  if (x0.size() == 0) throw std::invalid_argument("x0 must have at least 1 element, got 0");

  const Eigen::Index n = x0.size();
  // The whole trajectory is kept in memory: refuse sizes that cannot be (8 GiB cap).
  constexpr double kMaxTrajectoryBytes = 8.0 * 1024 * 1024 * 1024;
  if ((static_cast<double>(n_steps) + 1.0) * static_cast<double>(n + 1) * 8.0 >
      kMaxTrajectoryBytes) {
    throw std::invalid_argument("n_steps too large for a stored trajectory of " +
                                std::to_string(n) + " states, got " + std::to_string(n_steps));
  }
  // Checks f's output size at every call, so a wrong-size return never reaches Eigen's
  // arithmetic (where it would be undefined behaviour in a release build).
  const auto checked = [&f, n](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Eigen::VectorXd dx = f(t, x);
    if (dx.size() != n) {
      throw std::invalid_argument("f must return " + std::to_string(n) +
                                  " values (the size of x0), got " + std::to_string(dx.size()));
    }
    return dx;
  };

  Trajectory out;
  out.time.resize(n_steps + 1);
  out.states.resize(n_steps + 1, n);
  Eigen::VectorXd x = x0;
  out.time[0] = t0;
  out.states.row(0) = x.transpose();
  for (long k = 0; k < n_steps; ++k) {
    const double t = t0 + static_cast<double>(k) * dt;  // no accumulated round-off in t
    x = method == IntegrationMethod::kRk4 ? rk4_step(checked, t, x, dt)
                                          : euler_step(checked, t, x, dt);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!std::isfinite(x[i])) {
        throw SimulationError("integrate: state component " + std::to_string(i) + " became " +
                              format_value(x[i]) + " at step " + std::to_string(k + 1) + " (t = " +
                              format_value(t0 + static_cast<double>(k + 1) * dt) + " s)");
      }
    }
    out.time[k + 1] = t0 + static_cast<double>(k + 1) * dt;
    out.states.row(k + 1) = x.transpose();
  }
  return out;
}

}  // namespace twowheel
