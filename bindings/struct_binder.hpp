#pragma once
// Binds a plain C++ parameter struct as a Python class with one property per field, a keyword
// constructor that rejects unknown names, to_dict(), repr, equality of dicts, copy and pickle.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <pybind11/numpy.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "conversions.hpp"

namespace twowheel::bindings {

template <class T>
class StructBinder {
 public:
  StructBinder(py::module_& m, const char* name, const char* doc) : cls_(m, name, doc) {}

  py::class_<T>& cls() { return cls_; }

  /// A scalar (double, bool, integer) or a nested bound struct, read/write.
  template <class V>
  StructBinder& field(const char* name, V T::*member, const char* doc) {
    cls_.def_readwrite(name, member, doc);
    names_.push_back(name);
    return *this;
  }

  /// A fixed-size array of doubles, shown as a tuple and set from any array-like.
  template <std::size_t N>
  StructBinder& array(const char* name, std::array<double, N> T::*member, const char* doc) {
    cls_.def_property(
        name,
        [member](const T& self) {
          py::tuple t(N);
          for (std::size_t i = 0; i < N; ++i) t[i] = (self.*member)[i];
          return t;
        },
        [member, name](T& self, const ArrayLike& value) {
          const Eigen::VectorXd v = to_vector(value, name, static_cast<Eigen::Index>(N));
          for (std::size_t i = 0; i < N; ++i) (self.*member)[i] = v[static_cast<Eigen::Index>(i)];
        },
        doc);
    names_.push_back(name);
    return *this;
  }

  /// A fixed-size Eigen vector, returned as a new array and set from any array-like.
  template <int N>
  StructBinder& vector(const char* name, Eigen::Matrix<double, N, 1> T::*member, const char* doc) {
    cls_.def_property(
        name, [member](const T& self) { return Eigen::Matrix<double, N, 1>(self.*member); },
        [member, name](T& self, const ArrayLike& value) {
          self.*member = to_vector(value, name, N);
        },
        doc);
    names_.push_back(name);
    return *this;
  }

  /// Any other read/write property that takes part in the constructor, to_dict and pickle.
  template <class Getter, class Setter>
  StructBinder& property(const char* name, Getter getter, Setter setter, const char* doc) {
    cls_.def_property(name, getter, setter, doc);
    names_.push_back(name);
    return *this;
  }

  /// Adds the keyword constructor, to_dict, __repr__, __eq__, copy and pickle.
  void finish() {
    const std::vector<std::string> names = names_;
    const std::string type_name = py::str(cls_.attr("__name__"));
    const auto from_kwargs = [names, type_name](const py::dict& kwargs) {
      py::object object = py::cast(T{});
      for (const auto& item : kwargs) {
        const std::string key = py::str(item.first);
        if (std::find(names.begin(), names.end(), key) == names.end()) {
          throw py::type_error(type_name + "() got an unexpected keyword argument '" + key + "'");
        }
        object.attr(key.c_str()) = item.second;
      }
      return object.template cast<T>();
    };
    cls_.def(py::init([from_kwargs](const py::kwargs& kwargs) { return from_kwargs(kwargs); }));
    const auto to_dict = [names](const T& self) {
      py::object object = py::cast(self);
      py::dict d;
      for (const std::string& name : names) d[name.c_str()] = object.attr(name.c_str());
      return d;
    };
    cls_.def("to_dict", to_dict, "The fields as a dict (nested structs as objects).");
    cls_.def("__repr__", [to_dict, type_name](const T& self) {
      std::string s = type_name + "(";
      bool first = true;
      for (const auto& item : to_dict(self)) {
        s += (first ? "" : ", ") + std::string(py::str(item.first)) + "=" +
             std::string(py::repr(item.second));
        first = false;
      }
      return s + ")";
    });
    cls_.def("__eq__", [names](const py::object& self, const py::object& other) {
      if (!py::isinstance<T>(other)) return false;
      py::object array_equal = py::module_::import("numpy").attr("array_equal");
      for (const std::string& name : names) {
        py::object a = self.attr(name.c_str()), b = other.attr(name.c_str());
        const bool same = py::isinstance<py::array>(a) ? array_equal(a, b).cast<bool>()
                                                        : a.equal(b);
        if (!same) return false;
      }
      return true;
    });
    cls_.attr("__hash__") = py::none();
    cls_.def("__copy__", [](const T& self) { return T(self); });
    cls_.def("__deepcopy__", [](const T& self, py::dict) { return T(self); }, py::arg("memo"));
    cls_.def(py::pickle([to_dict](const T& self) { return to_dict(self); },
                        [from_kwargs](const py::dict& d) { return from_kwargs(d); }));
  }

 private:
  py::class_<T> cls_;
  std::vector<std::string> names_;
};

}  // namespace twowheel::bindings
