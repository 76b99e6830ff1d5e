// twowheel._core: the compiled module. Only calls the per-area binders.

#include <pybind11/pybind11.h>

#include "construction_guard.hpp"
#include "twowheel/core/errors.hpp"

namespace twowheel::bindings {
namespace py = pybind11;
void bind_params(py::module_& m);
void bind_model(py::module_& m);
void bind_terrain(py::module_& m);
void bind_integrators(py::module_& m);
void bind_observers(py::module_& m);
void bind_simulation(py::module_& m);
void bind_controllers_parts(py::module_& m);
}  // namespace twowheel::bindings

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "Compiled core of twowheel; import from the twowheel package instead.";
  m.attr("__version__") = TWOWHEEL_VERSION;
  py::register_exception<twowheel::SimulationError>(m, "SimulationError", PyExc_RuntimeError)
      .attr("__doc__") =
      "A run produced a non-finite or otherwise unusable value; the message names the step, "
      "the time and the signal.";
  twowheel::bindings::bind_params(m);
  twowheel::bindings::bind_model(m);
  twowheel::bindings::bind_terrain(m);
  twowheel::bindings::bind_integrators(m);
  twowheel::bindings::bind_observers(m);
  twowheel::bindings::bind_simulation(m);
  twowheel::bindings::bind_controllers_parts(m);
  twowheel::bindings::guard_uninitialized_instances(m);  // last: it covers every class
}
