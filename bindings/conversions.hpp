#pragma once
// Conversions from Python objects to Eigen vectors with the project's error messages:
// "q must have 5 elements, got 4" (ValueError), a non-numeric object (TypeError).

#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "twowheel/core/types.hpp"

namespace twowheel::bindings {

namespace py = pybind11;

/// A Python argument taken as it is and converted by to_vector (so the messages are ours, not
/// pybind11's overload error); shown to type checkers as numpy.typing.ArrayLike.
struct ArrayLike {
  py::object object;
  operator py::handle() const { return object; }
};

/// Any array-like of exactly `size` real numbers, as doubles. Finiteness is checked by the C++
/// functions that receive the vector, so both languages share one message.
Eigen::VectorXd to_vector(py::handle obj, const char* name, Eigen::Index size);

/// Any array-like of one or more real numbers.
Eigen::VectorXd to_vector(py::handle obj, const char* name);

inline Vector5 to_vector5(py::handle obj, const char* name) {
  return to_vector(obj, name, kNumCoordinates);
}

}  // namespace twowheel::bindings

namespace pybind11::detail {
template <>
struct type_caster<twowheel::bindings::ArrayLike> {
  PYBIND11_TYPE_CASTER(twowheel::bindings::ArrayLike, const_name("numpy.typing.ArrayLike"));
  bool load(handle source, bool) {
    value.object = reinterpret_borrow<object>(source);
    return true;
  }
};
}  // namespace pybind11::detail
