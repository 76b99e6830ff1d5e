#include "construction_guard.hpp"

#include <cstddef>
#include <cstring>
#include <string>

namespace twowheel::bindings {

namespace py = pybind11;

namespace {

// True when `obj` owns a C++ value it never constructed: its __init__ never ran. (A view that
// pybind11 made of another object's member owns nothing and has no holder of its own.)
bool uninitialized(PyObject* obj) {
  auto* instance = reinterpret_cast<py::detail::instance*>(obj);
  if (!instance->owned) return false;
  for (const auto& value_and_holder : py::detail::values_and_holders(instance)) {
    if (!value_and_holder.holder_constructed()) return true;
  }
  return false;
}

// pybind11 allocates (and never constructs) the value of an object without one the first time
// C++ is handed it, e.g. through `==` or repr(), which Python calls through type slots rather
// than attribute lookup. Refusing that allocation turns every such use into a TypeError.
void* refuse_unconstructed_value(std::size_t) {
  throw py::type_error(
      "this object was made by __new__ without __init__ and holds no C++ value; create it with "
      "its constructor");
}

// What an uninitialized object may still be asked: its type, and what pickling and pybind11's
// own construction call on a fresh object before it holds a value.
bool allowed_before_init(const char* name) {
  static const char* const kAllowed[] = {"__class__", "__init__", "__setstate__", "__new__",
                                         "__dict__"};
  for (const char* allowed : kAllowed) {
    if (std::strcmp(name, allowed) == 0) return true;
  }
  return false;
}

PyObject* guarded_getattro(PyObject* obj, PyObject* name) {
  if (uninitialized(obj)) {
    const char* attribute = PyUnicode_Check(name) ? PyUnicode_AsUTF8(name) : nullptr;
    if (attribute == nullptr) return nullptr;  // the encoding error is set
    if (!allowed_before_init(attribute)) {
      PyErr_Format(PyExc_TypeError,
                   "this %s was made without calling its constructor (%s.__new__ alone); "
                   "create it with %s(...) before using .%s",
                   Py_TYPE(obj)->tp_name, Py_TYPE(obj)->tp_name, Py_TYPE(obj)->tp_name, attribute);
      return nullptr;
    }
  }
  return PyObject_GenericGetAttr(obj, name);
}

// pickle's protocols 0 and 1 go through copyreg, which cannot rebuild a pybind11 object (it
// aborted the interpreter); protocol 2 and up use __newobj__ and the class's own state.
py::object reduce_ex(const py::object& self, int protocol) {
  if (protocol < 2) {
    throw py::type_error(
        std::string(Py_TYPE(self.ptr())->tp_name) + " cannot be pickled with protocol " +
        std::to_string(protocol) + "; use protocol 2 or higher (the default is " +
        std::to_string(py::module_::import("pickle").attr("DEFAULT_PROTOCOL").cast<int>()) + ")");
  }
  return py::module_::import("builtins").attr("object").attr("__reduce_ex__")(self, protocol);
}

}  // namespace

void guard_uninitialized_instances(py::module_& m) {
  for (const auto& item : m.attr("__dict__").cast<py::dict>()) {
    if (!PyType_Check(item.second.ptr())) continue;
    auto* type = reinterpret_cast<PyTypeObject*>(item.second.ptr());
    if (py::detail::get_type_info(type) == nullptr) continue;  // not a bound C++ class
    // pybind11 classes look attributes up generically; a class that does otherwise keeps its
    // own lookup (none does today).
    if (type->tp_getattro != PyObject_GenericGetAttr) continue;
    py::object cls = py::reinterpret_borrow<py::object>(item.second);
    cls.attr("__reduce_ex__") = py::cpp_function(reduce_ex, py::name("__reduce_ex__"),
                                                 py::is_method(cls), py::arg("protocol"));
    py::detail::get_type_info(type)->operator_new = refuse_unconstructed_value;
    type->tp_getattro = guarded_getattro;
    PyType_Modified(type);
  }
}

}  // namespace twowheel::bindings
