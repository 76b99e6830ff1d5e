#pragma once
/// \file integrators.hpp
/// Fixed-step explicit integrators of ẋ = f(t, x) over any state type with vector arithmetic
/// (fixed-size or dynamic Eigen vectors). Header-only templates for the hot path, and
/// type-erased `integrate` for callers with a std::function (the Python bindings).

#include <functional>
#include <string>

#include <Eigen/Core>

#include "twowheel/core/errors.hpp"

namespace twowheel {

/// Which fixed-step scheme `integrate` uses.
enum class IntegrationMethod {
  kEuler,  ///< explicit Euler, first order: one f evaluation a step
  kRk4,    ///< classical Runge–Kutta, fourth order: four f evaluations a step
};

/// One classical RK4 step from (t, x) over dt, its first stage k1 = f(t, x) given (by a caller
/// that has it already); f(t, x) returns ẋ of the same size as x.
template <class State, class Derivative>
State rk4_step(const Derivative& f, double t, const State& x, double dt, const State& k1) {
  const double half = 0.5 * dt;
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + dt, State(x + dt * k3));
  return x + (dt / 6.0) * (k1 + 2.0 * (k2 + k3) + k4);
}

/// One classical RK4 step from (t, x) over dt; f(t, x) returns ẋ of the same size as x.
template <class State, class Derivative>
State rk4_step(const Derivative& f, double t, const State& x, double dt) {
  return rk4_step(f, t, x, dt, State(f(t, x)));
}

/// One explicit Euler step from (t, x) over dt.
template <class State, class Derivative>
State euler_step(const Derivative& f, double t, const State& x, double dt) {
  return x + dt * f(t, x);
}

/// State derivative for the type-erased interface: (t, x) -> ẋ, with ẋ the size of x.
using DerivativeFunction = std::function<Eigen::VectorXd(double, const Eigen::VectorXd&)>;

/// Result of `integrate`: time (n_steps + 1,) s and states (n_steps + 1, n), one row a sample.
struct Trajectory {
  Eigen::VectorXd time;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> states;
};

/// Integrates ẋ = f(t, x) from (t0, x0) for n_steps fixed steps of dt.
/// Throws std::invalid_argument for dt not finite and > 0, negative n_steps, a non-finite t0 or
/// x0, or f returning a vector of another size; twowheel::SimulationError if the state becomes
/// non-finite (naming the step, the time and the component).
Trajectory integrate(const DerivativeFunction& f, const Eigen::VectorXd& x0, double dt,
                     long n_steps, double t0 = 0.0,
                     IntegrationMethod method = IntegrationMethod::kRk4);

/// Parses "rk4" or "euler" (std::invalid_argument otherwise).
IntegrationMethod parse_integration_method(const std::string& name);

}  // namespace twowheel
