// Fixed-step integrators over a Python state-derivative callable.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>

#include <deque>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "twowheel/model/integrators.hpp"

namespace twowheel::bindings {

namespace {

// Wraps f(t, x) -> array-like as a DerivativeFunction. x is passed as a fresh array each call,
// so f may keep or modify it without touching the integrator's state.
DerivativeFunction wrap_derivative(py::function f) {
  return [f = std::move(f)](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    py::object dx = f(t, Eigen::VectorXd(x));
    return to_vector(dx, "the return value of f", x.size());
  };
}

py::tuple integrate_py(py::function f, const ArrayLike& x0, double dt, long n_steps, double t0,
                       const std::string& method) {
  const IntegrationMethod parsed = parse_integration_method(method);
  const Trajectory trajectory =
      integrate(wrap_derivative(std::move(f)), to_vector(x0, "x0"), dt, n_steps, t0, parsed);
  return py::make_tuple(trajectory.time, trajectory.states);
}

Eigen::VectorXd step_py(py::function f, double t, const ArrayLike& x, double dt,
                        IntegrationMethod method) {
  const Trajectory trajectory =
      integrate(wrap_derivative(std::move(f)), to_vector(x, "x"), dt, 1, t, method);
  return trajectory.states.row(1).transpose();
}

// rk4_step and euler_step differ only in the method and the first words of their docstring.
void def_step(py::module_& m, const char* name, IntegrationMethod method, const char* summary) {
  static const std::string body = R"doc( of ``dx/dt = f(t, x)`` from ``(t, x)`` over ``dt``.

Parameters
----------
f : callable
    ``f(t, x) -> dx`` as in :func:`integrate`.
t : float
    s.
x : array_like, shape (n,)
dt : float
    s, finite and > 0.

Returns
-------
numpy.ndarray, shape (n,)
)doc";
  // Kept for the module's lifetime in a container whose elements never move.
  static std::deque<std::string> docs;
  docs.push_back(std::string(summary) + body);
  m.def(
      name,
      [method](py::function f, double t, const ArrayLike& x, double dt) {
        return step_py(std::move(f), t, x, dt, method);
      },
      py::arg("f"), py::arg("t"), py::arg("x"), py::arg("dt"), docs.back().c_str());
}

}  // namespace

void bind_integrators(py::module_& m) {
  m.def("integrate", &integrate_py, py::arg("f"), py::arg("x0"), py::arg("dt"), py::arg("n_steps"),
        py::kw_only(), py::arg("t0") = 0.0, py::arg("method") = "rk4",
        R"doc(
Integrate ``dx/dt = f(t, x)`` with a fixed step.

Parameters
----------
f : callable
    ``f(t, x) -> dx``: ``t`` float, s; ``x`` ndarray (n,); returns an array-like (n,).
    Exceptions raised by ``f`` propagate unchanged.
x0 : array_like, shape (n,)
    Initial state.
dt : float
    Step, s; finite and > 0.
n_steps : int
    Number of steps, >= 0.
t0 : float, optional
    Initial time, s.
method : {"rk4", "euler"}, optional
    Classical fourth-order Runge-Kutta (default) or explicit Euler.

Returns
-------
time : numpy.ndarray, shape (n_steps + 1,)
    ``t0 + k dt``, s.
states : numpy.ndarray, shape (n_steps + 1, n)
    One row per sample, the first is ``x0``.

Raises
------
ValueError
    Bad arguments, or ``f`` returning the wrong number of values.
SimulationError
    The state became NaN or infinite (the message names the step and time).
)doc");

  def_step(m, "rk4_step", IntegrationMethod::kRk4, "One classical RK4 step");
  def_step(m, "euler_step", IntegrationMethod::kEuler, "One explicit Euler step");
}

}  // namespace twowheel::bindings
