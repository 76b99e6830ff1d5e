// twowheel._core: the compiled module. Only calls the per-area binders, in the order
// bindings.hpp gives (each after those whose types it uses).

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "construction_guard.hpp"
#include "twowheel/core/errors.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  namespace b = twowheel::bindings;
  m.doc() = "Compiled core of twowheel; import from the twowheel package instead.";
  m.attr("__version__") = TWOWHEEL_VERSION;
  py::register_exception<twowheel::SimulationError>(m, "SimulationError", PyExc_RuntimeError)
      .attr("__doc__") =
      "A run produced a non-finite or otherwise unusable value; the message names the step, "
      "the time and the signal.";
  py::register_exception<twowheel::RunCancelled>(m, "RunCancelled", PyExc_RuntimeError)
      .attr("__doc__") =
      "A run stopped before its end because its CancelToken was set; nothing of it is returned.";
  b::bind_params(m);
  b::bind_model(m);
  b::bind_terrain(m);
  b::bind_contact(m);
  b::bind_integrators(m);
  b::bind_observers(m);
  b::bind_controller_parts(m);  // the gains, before the configuration that holds them
  b::bind_environments(m);
  b::bind_simulation(m);
  b::bind_lqr_controller(m);
  b::guard_uninitialized_instances(m);  // last: it covers every class
}
