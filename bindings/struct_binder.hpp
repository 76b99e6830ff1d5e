#pragma once
// Binds a C++ parameter struct as a Python class from its one field list, the struct's
// `visit_fields` (docs/architecture.md, "One field list"): one property per field, a keyword
// constructor that rejects unknown names (and requires the fields marked required()),
// replace(), to_dict(), repr, == (NaN equal to NaN), copy, pickle, `_fields`, the names in
// order, and `_required`.
//
// What a getter returns is either a live view or an immutable value, never a silent copy:
//   - a nested bound struct: a view of the owner's member (writes reach the owner);
//   - a fixed-size Eigen vector: a numpy view of the owner's memory (writable);
//   - std::array<double, N>: a tuple (immutable; assign a whole sequence);
//   - std::array<Struct, N>: a tuple of views of the elements (the storage never moves);
//   - std::vector<Struct>: a tuple of frozen copies (a vector's storage moves when it is
//     reassigned, so a view could dangle); writing to a frozen copy raises AttributeError.
// An object reached through a frozen one is frozen too, and its vectors are read-only arrays.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "conversions.hpp"

namespace twowheel::bindings {

namespace detail {

// A struct with a field list: S::visit_fields accepts a generic visitor.
struct ProbeVisitor {
  template <class M>
  void operator()(const char*, M) const {}
};
template <class S, class = void>
struct is_bound_struct : std::false_type {};
template <class S>
struct is_bound_struct<S, std::void_t<decltype(S::visit_fields(ProbeVisitor{}))>> : std::true_type {
};

template <class Pointer>
struct member_type;
template <class S, class M>
struct member_type<M S::*> {
  using type = M;
};

template <class M>
struct is_std_array : std::false_type {};
template <class E, std::size_t N>
struct is_std_array<std::array<E, N>> : std::true_type {};

template <class M>
struct is_std_vector : std::false_type {};
template <class E>
struct is_std_vector<std::vector<E>> : std::true_type {};

template <class M>
struct is_fixed_vector : std::false_type {};
template <int N>
struct is_fixed_vector<Eigen::Matrix<double, N, 1>> : std::bool_constant<(N > 0)> {};

inline std::string type_name(py::handle obj) {
  return py::str(py::type::handle_of(obj).attr("__name__"));
}

template <class M>
const char* expected_scalar() {
  if constexpr (std::is_same_v<M, bool>)
    return "a bool";
  else if constexpr (std::is_floating_point_v<M>)
    return "a number";
  else if constexpr (std::is_unsigned_v<M>)
    return "an integer >= 0";
  else
    return "an integer";
}

template <class S>
std::string bound_name() {
  return py::str(py::type::of<S>().attr("__name__"));
}

// The dotted name of the first field of `object` that makes `fails` true, found by copying the
// fields of `object` into `candidate` (which must pass) one at a time in the field list's order,
// and inside a nested struct field by field again; "" when `candidate` fails already or nothing
// does. The key path of an error, without reading the error's message.
template <class S>
std::string first_failing_field(const S& object, S candidate,
                                const std::function<bool(const S&)>& fails) {
  if (fails(candidate)) return "";
  std::string found;
  bool done = false;
  S::visit_fields([&](const char* name, auto member) {
    if (done) return;
    using M = typename member_type<decltype(member)>::type;
    const M before = candidate.*member;
    candidate.*member = object.*member;
    if (!fails(candidate)) return;
    done = true;
    found = name;
    if constexpr (is_bound_struct<M>::value) {
      const S base = candidate;
      const std::function<bool(const M&)> member_fails = [&](const M& value) {
        S trial = base;
        trial.*member = value;
        return fails(trial);
      };
      const std::string inner = first_failing_field<M>(object.*member, M(before), member_fails);
      if (!inner.empty()) found += "." + inner;
    }
  });
  return found;
}

}  // namespace detail

/// Objects handed out as read-only copies, each with the weak reference that forgets it when the
/// object dies (the bound classes are unhashable, so a weakref.WeakSet cannot hold them).
/// Used with the GIL held only.
inline std::map<PyObject*, py::object>& frozen_objects() {
  static auto* objects = new std::map<PyObject*, py::object>();  // leaked: outlives Python
  return *objects;
}

inline bool is_frozen(py::handle obj) { return frozen_objects().count(obj.ptr()) != 0; }

/// Marks `obj` read-only and returns it.
inline py::object freeze(py::object obj) {
  PyObject* key = obj.ptr();
  if (!is_frozen(obj)) {
    py::cpp_function forget([key](py::handle) { frozen_objects().erase(key); });
    frozen_objects()[key] = py::weakref(obj, forget);
  }
  return obj;
}

/// A copy of `value` as a new Python object whose writes raise (a value, not a view).
template <class S>
py::object frozen_copy(const S& value) {
  return freeze(py::cast(S(value)));
}

template <class T>
class StructBinder {
 public:
  /// `prototype` is what the keyword constructor starts from (T{} unless the Python defaults
  /// differ from the C++ ones).
  StructBinder(py::module_& m, const char* name, const char* doc, T prototype = T{})
      : cls_(m, name, doc), name_(name), prototype_(std::move(prototype)) {}

  py::class_<T>& cls() { return cls_; }

  /// The docstring of one field; every field needs one (checked in finish()).
  StructBinder& doc(const char* field, const char* text) {
    docs_[field] = text;
    return *this;
  }

  /// Each write is checked by `validate` on a copy first, so a rejected value leaves the object
  /// as it was; the keyword constructor validates the result.
  StructBinder& validated(std::function<void(const T&)> validate) {
    validate_ = std::move(validate);
    return *this;
  }

  /// Every field read-only: the object is an immutable value (build a new one with replace()).
  StructBinder& read_only() {
    read_only_ = true;
    return *this;
  }

  /// Fields the keyword constructor must be given (a TypeError names the first one missing, as
  /// Python's for a missing argument): the ones with no default worth having, a floor step's
  /// height. `_required` lists them. replace() and the setters are unaffected.
  StructBinder& required(std::vector<std::string> fields) {
    required_ = std::move(fields);
    return *this;
  }

  /// A field the constructor computes from the others when it is not given (or given None).
  StructBinder& derived_default(const char* field, std::function<void(T&)> compute) {
    derived_[field] = std::move(compute);
    return *this;
  }

  /// A field whose Python form the generic rules do not cover (an enum as a str): `get` returns
  /// its value, `set` converts and stores it, raising TypeError/ValueError for a bad value.
  StructBinder& custom(const char* field, std::function<py::object(const T&)> get,
                       std::function<void(T&, py::handle)> set) {
    custom_[field] = Custom{std::move(get), std::move(set)};
    return *this;
  }

  /// Defines every field and the keyword constructor, replace, to_dict, __repr__, __eq__, copy
  /// and pickle.
  void finish() {
    T::visit_fields([this](const char* name, auto member) { add_field(name, member); });
    for (const auto& item : docs_) {
      if (std::find(names_.begin(), names_.end(), item.first) == names_.end()) {
        throw std::logic_error(name_ + ": a doc for '" + item.first + "', which is no field");
      }
    }
    py::tuple field_names(names_.size());
    for (std::size_t i = 0; i < names_.size(); ++i) field_names[i] = names_[i];
    cls_.attr("_fields") = field_names;
    for (const std::string& field : required_) {
      if (std::find(names_.begin(), names_.end(), field) == names_.end()) {
        throw std::logic_error(name_ + ": '" + field + "' is required but no field");
      }
    }
    py::tuple required_names(required_.size());
    for (std::size_t i = 0; i < required_.size(); ++i) required_names[i] = required_[i];
    cls_.attr("_required") = required_names;

    // One shared state: the lambdas below outlive this binder.
    auto state = std::make_shared<State>(
        State{name_, prototype_, names_, required_, fields_, validate_, derived_});
    cls_.def(py::init([state](const py::args& args, const py::kwargs& kwargs) {
               if (!args.empty()) {
                 throw py::type_error(state->name + "() takes keyword arguments only, got " +
                                      std::to_string(args.size()) + " positional");
               }
               return build(*state, kwargs, state->name + "()");
             }),
             ("Keyword arguments: any of " + joined(names_) + ".").c_str());
    cls_.def(
        "replace",
        [state](const T& self, const py::kwargs& changes) {
          return build(*state, changes, "replace()", &self);
        },
        "A new object with the given fields changed, e.g. ``p.replace(x=1.0)``.");
    cls_.def(
        "to_dict", [state](const T& self) { return to_dict(*state, self); },
        "The fields as a dict of values (owned copies); ``type(self)(**d)`` rebuilds it.");
    cls_.def("__repr__", [state](const T& self) {
      std::string s = state->name + "(";
      bool first = true;
      for (const auto& item : to_dict(*state, self)) {
        s += (first ? "" : ", ") + std::string(py::str(item.first)) + "=" +
             std::string(py::repr(item.second));
        first = false;
      }
      return s + ")";
    });
    cls_.def("__eq__", [state](const py::object& self, const py::object& other) {
      if (!py::isinstance<T>(other)) return false;
      const py::dict a = to_dict(*state, self.cast<const T&>());
      const py::dict b = to_dict(*state, other.cast<const T&>());
      py::object array_equal = py::module_::import("numpy").attr("array_equal");
      for (const auto& item : a) {
        py::object x = py::reinterpret_borrow<py::object>(item.second);
        py::object y = b[item.first];
        // A number compares by value, NaN (a field left unset) equal to NaN.
        const bool both_nan = py::isinstance<py::float_>(x) && py::isinstance<py::float_>(y) &&
                              std::isnan(x.cast<double>()) && std::isnan(y.cast<double>());
        const bool same =
            py::isinstance<py::array>(x) ? array_equal(x, y).cast<bool>() : both_nan || x.equal(y);
        if (!same) return false;
      }
      return true;
    });
    cls_.def(
        "_invalid_field",
        [state](const T& self, const py::function& check,
                const std::optional<T>& base) -> py::object {
          const std::function<bool(const T&)> fails = [&check](const T& candidate) {
            try {
              check(py::cast(candidate));
              return false;
            } catch (py::error_already_set& error) {
              if (error.matches(PyExc_ValueError)) return true;
              throw;
            }
          };
          const std::string field =
              detail::first_failing_field<T>(self, base ? *base : state->prototype, fails);
          return field.empty() ? py::object(py::none()) : py::object(py::str(field));
        },
        py::arg("check"), py::arg("base") = py::none(),
        "The dotted name of the first field that makes ``check(obj)`` raise ValueError, the "
        "fields taken one at a time in order over the defaults (or over ``base``, which must "
        "pass; None if none does): the key an error is reported under, e.g. "
        "``'balance.kpd'``.");
    cls_.attr("__hash__") = py::none();
    cls_.def("__copy__", [](const T& self) { return T(self); });
    cls_.def("__deepcopy__", [](const T& self, py::dict) { return T(self); }, py::arg("memo"));
    cls_.def(py::pickle(
        [state](const T& self) { return to_dict(*state, self); },
        [state](const py::dict& d) { return build(*state, d, state->name + " (unpickling)"); }));
  }

 private:
  struct Field {
    std::function<void(T&, py::handle)> set;    // converts and stores, no validation
    std::function<py::object(const T&)> value;  // an owned value (to_dict, repr, pickle)
  };
  struct Custom {
    std::function<py::object(const T&)> get;
    std::function<void(T&, py::handle)> set;
  };
  struct State {
    std::string name;
    T prototype;
    std::vector<std::string> names;
    std::vector<std::string> required;
    std::map<std::string, Field> fields;
    std::function<void(const T&)> validate;
    std::map<std::string, std::function<void(T&)>> derived;
  };

  static std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  // A new T from keyword arguments over `base` (the prototype by default), validated.
  static T build(const State& state, const py::dict& kwargs, const std::string& caller,
                 const T* base = nullptr) {
    T object = base ? *base : state.prototype;
    if (!base) {
      for (const std::string& field : state.required) {
        if (!kwargs.contains(py::str(field))) {
          throw py::type_error(caller + " missing required keyword argument '" + field + "'");
        }
      }
    }
    for (const auto& item : kwargs) {
      const std::string key = py::str(item.first);
      const auto field = state.fields.find(key);
      if (field == state.fields.end()) {
        throw py::type_error(caller + " got an unexpected keyword argument '" + key + "' (" + key +
                             "=" + std::string(py::repr(item.second)) + ")");
      }
      if (item.second.is_none() && state.derived.count(key)) continue;
      field->second.set(object, item.second);
    }
    for (const auto& item : state.derived) {
      const py::str key(item.first);
      // replace() keeps a derived field unless it is given: only a new object derives it.
      const bool given = kwargs.contains(key) && !kwargs[key].is_none();
      if (!given && !base) item.second(object);
    }
    if (state.validate) state.validate(object);
    return object;
  }

  static py::dict to_dict(const State& state, const T& self) {
    py::dict d;
    for (const std::string& name : state.names) d[name.c_str()] = state.fields.at(name).value(self);
    return d;
  }

  // The Python setter: refuses frozen objects, converts, and validates a copy before storing.
  void def_field(const char* name, std::function<py::object(const py::object&)> get,
                 std::function<void(T&, py::handle)> set) {
    const auto doc = docs_.find(name);
    if (doc == docs_.end()) throw std::logic_error(name_ + "." + name + " has no doc");
    py::cpp_function getter(get, py::is_method(cls_));
    if (read_only_) {
      cls_.def_property_readonly(name, getter, doc->second.c_str());
      return;
    }
    const std::string qualified = name_ + "." + name;
    const auto validate = validate_;
    py::cpp_function setter(
        [set, validate, qualified](const py::object& self, const py::object& value) {
          if (is_frozen(self)) {
            throw py::attribute_error(qualified + " cannot be set: this " +
                                      detail::type_name(self) +
                                      " is a read-only copy (assign a whole new value to the "
                                      "field of its owner instead)");
          }
          T& target = self.cast<T&>();
          if (!validate) {
            set(target, value);
            return;
          }
          T candidate = target;
          set(candidate, value);
          validate(candidate);
          target = candidate;
        },
        py::is_method(cls_));
    cls_.def_property(name, getter, setter, doc->second.c_str());
  }

  template <class M>
  void add_field(const char* name, M T::* member) {
    names_.push_back(name);
    Field field;
    const auto custom = custom_.find(name);
    if (custom != custom_.end()) {
      field = Field{custom->second.set, custom->second.get};
      const auto get = custom->second.get;
      def_field(
          name, [get](const py::object& self) { return get(self.cast<const T&>()); }, field.set);
      fields_[name] = field;
      return;
    }
    const std::string field_name = name;
    const std::string qualified = name_ + "." + name;  // for type errors, which name the struct
    if constexpr (std::is_arithmetic_v<M>) {
      field.set = [member, qualified](T& t, py::handle value) {
        t.*member = convert_scalar<M>(value, qualified);
      };
      field.value = [member](const T& t) { return py::cast(t.*member); };
      def_field(
          name,
          [member](const py::object& self) { return py::cast(self.cast<const T&>().*member); },
          field.set);
    } else if constexpr (detail::is_fixed_vector<M>::value) {
      constexpr int N = M::RowsAtCompileTime;
      field.set = [member, field_name](T& t, py::handle value) {
        t.*member = to_vector(value, field_name.c_str(), N);
      };
      field.value = [member](const T& t) { return py::cast(M(t.*member)); };
      def_field(
          name,
          [member](const py::object& self) -> py::object {
            M& v = self.cast<T&>().*member;
            py::array_t<double> view({static_cast<py::ssize_t>(N)},
                                     {static_cast<py::ssize_t>(sizeof(double))}, v.data(), self);
            if (is_frozen(self)) view.attr("setflags")(py::arg("write") = false);
            return std::move(view);
          },
          field.set);
    } else if constexpr (detail::is_std_array<M>::value) {
      using E = typename M::value_type;
      constexpr std::size_t N = std::tuple_size<M>::value;
      if constexpr (std::is_same_v<E, double>) {
        field.set = [member, field_name](T& t, py::handle value) {
          const Eigen::VectorXd v =
              to_vector(value, field_name.c_str(), static_cast<Eigen::Index>(N));
          for (std::size_t i = 0; i < N; ++i) (t.*member)[i] = v[static_cast<Eigen::Index>(i)];
        };
        field.value = [member](const T& t) {
          py::tuple out(N);
          for (std::size_t i = 0; i < N; ++i) out[i] = (t.*member)[i];
          return py::object(out);
        };
        const auto value = field.value;
        def_field(
            name, [value](const py::object& self) { return value(self.cast<const T&>()); },
            field.set);
      } else {
        static_assert(detail::is_bound_struct<E>::value, "an array of structs with fields");
        field.set = [member, field_name](T& t, py::handle value) {
          const std::vector<E> items = convert_structs<E>(value, field_name, N);
          for (std::size_t i = 0; i < N; ++i) (t.*member)[i] = items[i];
        };
        field.value = [member](const T& t) {
          py::tuple out(N);
          for (std::size_t i = 0; i < N; ++i) out[i] = py::cast(E((t.*member)[i]));
          return py::object(out);
        };
        def_field(
            name,
            [member](const py::object& self) -> py::object {
              M& items = self.cast<T&>().*member;
              const bool frozen = is_frozen(self);
              py::tuple out(N);
              for (std::size_t i = 0; i < N; ++i) {
                py::object view =
                    py::cast(&items[i], py::return_value_policy::reference_internal, self);
                out[i] = frozen ? freeze(view) : view;
              }
              return std::move(out);
            },
            field.set);
      }
    } else if constexpr (detail::is_std_vector<M>::value) {
      using E = typename M::value_type;
      static_assert(detail::is_bound_struct<E>::value, "a vector of structs with fields");
      field.set = [member, field_name](T& t, py::handle value) {
        t.*member = convert_structs<E>(value, field_name, 0);
      };
      field.value = [member](const T& t) {
        py::tuple out((t.*member).size());
        for (std::size_t i = 0; i < (t.*member).size(); ++i) out[i] = py::cast(E((t.*member)[i]));
        return py::object(out);
      };
      def_field(
          name,
          [member](const py::object& self) -> py::object {
            const M& items = self.cast<const T&>().*member;
            py::tuple out(items.size());
            for (std::size_t i = 0; i < items.size(); ++i) out[i] = frozen_copy(items[i]);
            return std::move(out);
          },
          field.set);
    } else if constexpr (detail::is_bound_struct<M>::value) {
      field.set = [member, qualified](T& t, py::handle value) {
        if (!py::isinstance<M>(value)) {
          throw py::type_error(qualified + " must be a " + detail::bound_name<M>() + ", got " +
                               detail::type_name(value) + " " + std::string(py::repr(value)));
        }
        t.*member = value.cast<const M&>();
      };
      field.value = [member](const T& t) { return py::cast(M(t.*member)); };
      def_field(
          name,
          [member](const py::object& self) -> py::object {
            py::object view = py::cast(&(self.cast<T&>().*member),
                                       py::return_value_policy::reference_internal, self);
            return is_frozen(self) ? freeze(view) : view;
          },
          field.set);
    } else {
      // An enum or another type without a rule; custom() covers it (checked above).
      throw std::logic_error(name_ + "." + name + ": no rule for its type; bind it with custom()");
    }
    fields_[name] = field;
  }

  template <class M>
  static M convert_scalar(py::handle value, const std::string& name) {
    py::detail::make_caster<M> caster;
    // A bool is an int to Python; a number field given True is almost surely a mistake.
    const bool bool_for_number = !std::is_same_v<M, bool> && py::isinstance<py::bool_>(value);
    if (bool_for_number || !caster.load(value, true)) {
      throw py::type_error(name + " must be " + detail::expected_scalar<M>() + ", got " +
                           detail::type_name(value) + " " + std::string(py::repr(value)));
    }
    return py::detail::cast_op<M>(caster);
  }

  // A sequence of bound structs E; `size` 0 means any length.
  template <class E>
  static std::vector<E> convert_structs(py::handle value, const std::string& name,
                                        std::size_t size) {
    const std::string type = detail::bound_name<E>();
    if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value)) {
      throw py::type_error(name + " must be a sequence of " + type + ", got " +
                           detail::type_name(value));
    }
    const auto items = py::reinterpret_borrow<py::sequence>(value);
    if (size != 0 && items.size() != size) {
      throw py::value_error(name + " must have " + std::to_string(size) + " elements, got " +
                            std::to_string(items.size()));
    }
    std::vector<E> out;
    for (std::size_t i = 0; i < items.size(); ++i) {
      py::object item = items[i];
      if (!py::isinstance<E>(item)) {
        throw py::type_error(name + "[" + std::to_string(i) + "] must be a " + type + ", got " +
                             detail::type_name(item));
      }
      out.push_back(item.cast<const E&>());
    }
    return out;
  }

  py::class_<T> cls_;
  std::string name_;
  T prototype_;
  bool read_only_ = false;
  std::vector<std::string> names_;
  std::vector<std::string> required_;
  std::map<std::string, std::string> docs_;
  std::map<std::string, Field> fields_;
  std::map<std::string, Custom> custom_;
  std::map<std::string, std::function<void(T&)>> derived_;
  std::function<void(const T&)> validate_;
};

}  // namespace twowheel::bindings
