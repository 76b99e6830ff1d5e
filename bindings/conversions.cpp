#include "conversions.hpp"

#include <pybind11/numpy.h>

#include <string>

namespace twowheel::bindings {

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string type_name(py::handle obj) { return py::str(py::type::handle_of(obj).attr("__name__")); }

DoubleArray as_double_array(py::handle obj, const char* name, const char* expected) {
  const auto error = [&] {
    return py::type_error(std::string(name) + " must be " + expected + ", got " + type_name(obj));
  };
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj))
    throw error();
  // Complex or object arrays would be silently truncated or fail obscurely by forcecast.
  py::array probe = py::isinstance<py::array>(obj)
                        ? py::reinterpret_borrow<py::array>(obj)
                        : py::array(py::module_::import("numpy").attr("asarray")(obj));
  const char kind = probe.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b') throw error();
  DoubleArray array = DoubleArray::ensure(probe);
  if (!array) throw error();
  return array;
}

Eigen::VectorXd copy_1d(const DoubleArray& array) {
  Eigen::VectorXd v(array.size());
  for (py::ssize_t i = 0; i < array.size(); ++i) v[i] = array.data()[i];
  return v;
}

std::string shape_of(const DoubleArray& array) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) {
    s += std::to_string(array.shape(d));
    s += (array.ndim() == 1 || d + 1 < array.ndim()) ? "," : "";
    if (d + 1 < array.ndim()) s += " ";
  }
  return s + ")";
}

}  // namespace

Eigen::VectorXd to_vector(py::handle obj, const char* name, Eigen::Index size) {
  const std::string expected = "an array-like of " + std::to_string(size) + " numbers";
  const DoubleArray array = as_double_array(obj, name, expected.c_str());
  if (array.ndim() != 1) {
    throw py::value_error(std::string(name) + " must be 1-D with " + std::to_string(size) +
                          " elements, got shape " + shape_of(array));
  }
  if (array.size() != size) {
    throw py::value_error(std::string(name) + " must have " + std::to_string(size) +
                          " elements, got " + std::to_string(array.size()));
  }
  return copy_1d(array);
}

Eigen::VectorXd to_vector(py::handle obj, const char* name) {
  const DoubleArray array = as_double_array(obj, name, "an array-like of numbers");
  if (array.ndim() != 1 || array.size() == 0) {
    throw py::value_error(std::string(name) + " must be 1-D with at least 1 element, got shape " +
                          shape_of(array));
  }
  return copy_1d(array);
}

}  // namespace twowheel::bindings
