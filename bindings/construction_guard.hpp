#pragma once
// Objects made without __init__ (`Cls.__new__(Cls)`) hold no C++ value: a method called on one
// would run on uninitialized memory. The guard makes every attribute of such an object raise
// TypeError instead, for every class the module binds (issue 17, item 5).

#include <pybind11/pybind11.h>

namespace twowheel::bindings {

/// Installs the guard on every pybind11 class in `m`, with a __reduce_ex__ that refuses pickle
/// protocols 0 and 1 by name; call it after all classes are bound.
void guard_uninitialized_instances(pybind11::module_& m);

}  // namespace twowheel::bindings
