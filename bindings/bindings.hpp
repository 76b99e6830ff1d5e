#pragma once
// The binders of twowheel._core, one per area; module.cpp calls them in the order listed.
// The order matters: pybind11 writes a type's Python name into a signature (and the stub) only
// if the type is registered when the function using it is bound, and a default argument of a
// bound type needs its class. Each binder therefore comes after those whose types it uses.

#include <pybind11/pybind11.h>

namespace twowheel::bindings {

namespace py = pybind11;

/// RobotParams (bind_params.cpp).
void bind_params(py::module_& m);
/// RobotModel, the CentrePathPoint and FloorReaction it takes and returns, and its overloads
/// on a floor profile (bind_model.cpp); uses RobotParams.
void bind_model(py::module_& m);
/// Floor profile and centre path (bind_terrain.cpp); its CentrePath.at returns the
/// CentrePathPoint of bind_model.
void bind_terrain(py::module_& m);
/// ContactParams, CompliantContact and the free-plane dynamics (after terrain, before simulation).
void bind_contact(py::module_& m);
/// The integrators (bind_integrators.cpp).
void bind_integrators(py::module_& m);
/// Friction, actuators, DOB, RTOB, workspace observer, acceleration control (bind_observers.cpp).
void bind_observers(py::module_& m);
/// The gains and the controller's parts beside them: balance, compliant wheel, arm COG task,
/// motion profile, virtual pendulum (bind_controllers.cpp); uses RobotParams and RobotModel.
void bind_controller_parts(py::module_& m);
/// Environment, its trampoline, ContactState and the built-in environments
/// (bind_environments.cpp).
void bind_environments(py::module_& m);
/// PaperControllerConfig, Controller, PaperController, plant, simulate (bind_simulation.cpp);
/// the configuration holds the gains of bind_controller_parts, simulate takes an Environment.
void bind_simulation(py::module_& m);
/// LqrControllerConfig and LqrController (bind_controllers.cpp, its last block); after
/// bind_simulation, which binds the Controller base.
void bind_lqr_controller(py::module_& m);

}  // namespace twowheel::bindings
