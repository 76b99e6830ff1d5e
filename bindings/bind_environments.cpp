// The environments: the interface (subclassable from Python), the contact state the simulator
// hands them, and the built-in ones with their reprs and pickling.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/simulation/environment.hpp"

namespace twowheel::bindings {

namespace {

// A float as Python writes it (so a repr evaluates back to the same value: 'nan', 'inf').
std::string float_text(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return py::repr(py::float_(value));
}

// The repr both spring-damper obstacles share: `name(stiffness=..., ..., surface=...)`.
std::string obstacle_repr(const char* name, const SpringDamperObstacle& e) {
  return std::string(name) + "(stiffness=" + float_text(e.stiffness()) +
         ", damping=" + float_text(e.damping()) + ", start_time=" + float_text(e.start_time()) +
         ", end_time=" + float_text(e.end_time()) + ", surface=" + float_text(e.surface()) + ")";
}

// The pickled state both share: their constructor's arguments.
py::tuple obstacle_state(const SpringDamperObstacle& e) {
  return py::make_tuple(e.stiffness(), e.damping(), e.start_time(), e.end_time(), e.surface());
}

std::string type_name(py::handle object) {
  return py::str(py::type::handle_of(object).attr("__name__"));
}

void warn_deprecated(const char* message) {
  if (PyErr_WarnEx(PyExc_DeprecationWarning, message, 1) < 0) throw py::error_already_set();
}

// Python subclasses of Environment. Each call into Python takes the GIL (simulate() runs
// without it), so a Python environment costs a GIL round trip per integrator stage.
class PyEnvironment : public Environment, public py::trampoline_self_life_support {
 public:
  // A run calls the Python object itself: twowheel.simulate gives each run its own copy of a
  // Python environment (Python state cannot be copied without the interpreter).
  std::unique_ptr<Environment> clone() const override;
  void reset() override { PYBIND11_OVERRIDE(void, Environment, reset, ); }
  void sample(double time, const Vector5& q, const Vector5& dq,
              const ContactState& contact) override {
    py::gil_scoped_acquire gil;
    const py::function override = py::get_override(static_cast<const Environment*>(this), "sample");
    if (!override) return;
    call(override, time, q, dq, contact);
  }
  double wheel_force(double time, const Vector5& q, const Vector5& dq,
                     const ContactState& contact) const override {
    py::gil_scoped_acquire gil;
    const py::function override =
        py::get_override(static_cast<const Environment*>(this), "wheel_force");
    if (!override) {
      throw py::type_error(type_name(py::cast(this)) +
                           " must define wheel_force(time, q, dq, contact) (Environment subclass)");
    }
    const py::object force = call(override, time, q, dq, contact);
    // A number (float, int, a numpy scalar); an array or a string is the override's mistake.
    if (!py::hasattr(force, "__float__") || py::hasattr(force, "__len__")) {
      throw py::type_error(type_name(py::cast(this)) +
                           ".wheel_force must return a float (N), got " + type_name(force));
    }
    return force.cast<double>();
  }

 private:
  // An override written for the older interface, (time, q, dq), is called without the contact.
  py::object call(const py::function& override, double time, const Vector5& q, const Vector5& dq,
                  const ContactState& contact) const {
    if (takes_contact_ < 0) {
      const py::object signature = py::module_::import("inspect").attr("signature")(override);
      try {
        signature.attr("bind")(time, q, dq, contact);
        takes_contact_ = 1;
      } catch (const py::error_already_set&) {
        takes_contact_ = 0;
      }
    }
    return takes_contact_ ? override(time, q, dq, contact) : override(time, q, dq);
  }
  mutable int takes_contact_ = -1;  // -1 unknown; set once, under the GIL
};

// A run's handle on a Python environment: forwards to the object (kept alive by the caller of
// simulate) rather than copying it.
class ForwardToPython : public Environment {
 public:
  explicit ForwardToPython(Environment& target) : target_(&target) {}
  std::unique_ptr<Environment> clone() const override {
    return std::make_unique<ForwardToPython>(*this);
  }
  void reset() override { target_->reset(); }
  void sample(double time, const Vector5& q, const Vector5& dq,
              const ContactState& contact) override {
    target_->sample(time, q, dq, contact);
  }
  double wheel_force(double time, const Vector5& q, const Vector5& dq,
                     const ContactState& contact) const override {
    return target_->wheel_force(time, q, dq, contact);
  }

 private:
  Environment* target_;
};

std::unique_ptr<Environment> PyEnvironment::clone() const {
  return std::make_unique<ForwardToPython>(const_cast<PyEnvironment&>(*this));
}

constexpr const char* kSampleDoc = R"doc(
Called at each controller sample with the true state.

Parameters
----------
time : float
    s.
q : numpy.ndarray, shape (5,)
    rad.
dq : numpy.ndarray, shape (5,)
    rad/s.
contact : ContactState
    The wheel as the floor contact has it (axle position and velocity, floor point, R).
)doc";

constexpr const char* kWheelForceDoc = R"doc(
Horizontal force on the wheel centre.

Parameters
----------
time : float
    s.
q : numpy.ndarray, shape (5,)
    rad.
dq : numpy.ndarray, shape (5,)
    rad/s.
contact : ContactState
    The wheel as the floor contact has it at this integrator stage.

Returns
-------
float
    N, +X.
)doc";

void bind_contact_state(py::module_& m) {
  py::class_<ContactState>(m, "ContactState", R"doc(
Where the wheel is, as the simulator's floor contact has it: what an environment acts on.
Read from the contact (right on a floor profile), with the plant's wheel radius.
)doc")
      .def_static("level", &ContactState::level, py::arg("wheel_radius"), py::arg("wheel_angle"),
                  py::arg("wheel_angle_rate"), R"doc(
The level floor at wheel angle φ = θw + θ0.

Parameters
----------
wheel_radius : float
    R, m.
wheel_angle : float
    φ, rad.
wheel_angle_rate : float
    φ̇, rad/s.
)doc")
      .def_property_readonly(
          "axle_position", [](const ContactState& c) { return Vector2(c.axle_position); },
          "(2,) m, the wheel centre's (x, z).")
      .def_property_readonly(
          "axle_velocity", [](const ContactState& c) { return Vector2(c.axle_velocity); },
          "(2,) m/s (zero while wedged).")
      .def_property_readonly(
          "floor_point", [](const ContactState& c) { return Vector2(c.floor_point); },
          "(2,) m, where the wheel touches the floor (wedged: on the stretch before the kink).")
      .def_readonly("wheel_radius", &ContactState::wheel_radius, "R, m (the plant's).")
      .def_readonly("wedged", &ContactState::wedged, "Whether the wheel sits in a kink.")
      .def_readonly("reference_position", &ContactState::reference_position,
                    "x^ref of (53), m: the controller's signal 'wheel_reference_position' at its "
                    "last sample (NaN when it publishes none).")
      .def_readonly("reference_velocity", &ContactState::reference_velocity,
                    "ẋ^ref, m/s: the controller's signal 'wheel_reference_velocity' (NaN when it "
                    "publishes none).")
      .def("__repr__", [](const ContactState& c) {
        return "ContactState(axle_position=(" + float_text(c.axle_position.x()) + ", " +
               float_text(c.axle_position.y()) + "), axle_velocity=(" +
               float_text(c.axle_velocity.x()) + ", " + float_text(c.axle_velocity.y()) +
               "), floor_point=(" + float_text(c.floor_point.x()) + ", " +
               float_text(c.floor_point.y()) + "), wheel_radius=" + float_text(c.wheel_radius) +
               ", wedged=" + (c.wedged ? "True" : "False") +
               ", reference_position=" + float_text(c.reference_position) +
               ", reference_velocity=" + float_text(c.reference_velocity) + ")";
      });
}

}  // namespace

void bind_environments(py::module_& m) {
  bind_contact_state(m);

  py::classh<Environment, PyEnvironment>(m, "Environment", R"doc(
What the world does to the wheel, as parameters: :func:`twowheel.simulate` runs a copy of the
environment, so one instance serves any number of runs (also at once) and is never written.
Subclass it and define ``wheel_force(time, q, dq, contact)`` (N, +X, called at every
integrator stage, so it must depend only on its arguments and on state set in ``sample``);
optionally ``sample(time, q, dq, contact)`` (once per controller sample) and ``reset()``.
``contact`` is a :class:`ContactState` (an override of the older ``(time, q, dq)`` form is
called without it). A Python subclass is copied for each run (``copy.deepcopy`` of its
attributes, or its own ``__deepcopy__``). Switch a force on or off in ``sample``, not by
``time`` in ``wheel_force``: the last stage of the interval before a switch at a sample instant
lands on it, or just past it, and the force would leak into that interval (a first-order error
in the plant step).
)doc")
      .def(py::init<>())
      .def("reset", &Environment::reset, "Called before a run.")
      .def("sample", &Environment::sample, py::arg("time"), py::arg("q"), py::arg("dq"),
           py::arg("contact"), kSampleDoc)
      .def("wheel_force", &Environment::wheel_force, py::arg("time"), py::arg("q"), py::arg("dq"),
           py::arg("contact"), kWheelForceDoc);

  py::classh<FreeFloor, Environment>(m, "FreeFloor",
                                     "No environment force: the wheel meets only the floor (the "
                                     "scenario's FloorProfile, flat by default).")
      .def(py::init<>())
      .def("__repr__", [](const FreeFloor&) { return std::string("FreeFloor()"); })
      .def(py::pickle([](const FreeFloor&) { return py::tuple(); },
                      [](const py::tuple&) { return FreeFloor(); }));

  py::classh<ConstantWheelForce, Environment>(m, "ConstantWheelForce", R"doc(
A known horizontal force on the wheel over the sample intervals that start in
``[start_time, end_time)``: switched in ``sample``, so ``wheel_force`` ignores its ``time`` and
gives what the last ``sample`` switched on (no force before the first; a window holding no
sample instant never acts).

Parameters
----------
force : float
    N, +X.
start_time : float
    s.
end_time : float, optional
    s (inf by default).
)doc")
      .def(py::init<double, double, double>(), py::arg("force"), py::arg("start_time"),
           py::arg("end_time") = py::float_(INFINITY))
      .def_property_readonly("force", &ConstantWheelForce::force, "N.")
      .def_property_readonly("start_time", &ConstantWheelForce::start_time, "s.")
      .def_property_readonly("end_time", &ConstantWheelForce::end_time, "s.")
      .def("__repr__",
           [](const ConstantWheelForce& e) {
             return "ConstantWheelForce(force=" + float_text(e.force()) +
                    ", start_time=" + float_text(e.start_time()) +
                    ", end_time=" + float_text(e.end_time()) + ")";
           })
      .def(py::pickle(
          [](const ConstantWheelForce& e) {
            return py::make_tuple(e.force(), e.start_time(), e.end_time());
          },
          [](const py::tuple& t) {
            return ConstantWheelForce(t[0].cast<double>(), t[1].cast<double>(),
                                      t[2].cast<double>());
          }));

  py::classh<SpringDamperObstacle, Environment>(m, "SpringDamperObstacle", R"doc(
The spring-damper law (52) and the window the paper's obstacle has in both readings of (53),
the base of :class:`SpringDamperContact` (the penetration measured from the wheel) and
:class:`ReferenceSpringDamperContact` (from the controller's reference): with p (m) the
penetration of the surface and ṗ (m/s) its rate, ``F = −(K_e p + D_e·min(1, p/1 mm)·ṗ)`` while
``p > 0``, clipped to push only (N, +X); the contact exists over the sample intervals that start
in ``[start_time, end_time)``, the surface placed, unless given, when the window opens. Not
constructed itself.
)doc")
      .def("law", &SpringDamperObstacle::law, py::arg("penetration"), py::arg("rate"), R"doc(
(52): the force for a penetration and its rate.

Parameters
----------
penetration : float
    p, m (≤ 0: apart).
rate : float
    ṗ, m/s.

Returns
-------
float
    N, +X (≤ 0: it pushes, never pulls).
)doc")
      .def_property_readonly("stiffness", &SpringDamperObstacle::stiffness, "K_e, N/m.")
      .def_property_readonly("damping", &SpringDamperObstacle::damping, "D_e, N·s/m.")
      .def_property_readonly("start_time", &SpringDamperObstacle::start_time, "s.")
      .def_property_readonly("end_time", &SpringDamperObstacle::end_time, "s.")
      .def_property_readonly("surface", &SpringDamperObstacle::surface,
                             "Surface position as configured, m (NaN: placed at start_time).")
      .def_property_readonly("placed_surface", &SpringDamperObstacle::placed_surface,
                             "The surface this instance's own sample() calls placed, m (NaN "
                             "until placed; a simulation places it in its copy, never here).");

  py::classh<SpringDamperContact, SpringDamperObstacle>(m, "SpringDamperContact", R"doc(
Spring-damper obstacle (52) acting on the wheel's actual position (errata 9), a physical wall:
the named variant of the paper's obstacle (:class:`ReferenceSpringDamperContact` is (53) as
printed, and the paper scenario's); the wheel rebounds off it. While the wheel's
front (the contact state's axle x plus the plant's wheel radius) passes the surface by p > 0,
``F = −(K_e p + D_e ṗ)``, clipped to push only.

Parameters
----------
stiffness : float
    K_e, N/m (Table 5: 6000).
damping : float
    D_e, N·s/m (Table 5: 600).
start_time, end_time : float
    The contact exists over the sample intervals that start in ``[start_time, end_time)``, s
    (switched in ``sample``; ``wheel_force`` ignores its ``time``). Keyword-only unless the
    deprecated ``radius`` is given.
surface : float, optional
    Surface position, m; by default where the wheel's front is at the first sample at or after
    ``start_time``.
radius : float, optional
    Deprecated and ignored (DeprecationWarning): the contact uses the plant's wheel radius.
    The older positional form ``(stiffness, damping, radius, start_time, end_time[, surface])``
    still works.
)doc")
      .def(py::init([](double stiffness, double damping, double radius, double start_time,
                       double end_time, double surface) {
             require_positive(radius, "radius");
             warn_deprecated(
                 "SpringDamperContact's radius is ignored: the contact uses the plant's wheel "
                 "radius; call SpringDamperContact(stiffness, damping, start_time=..., "
                 "end_time=..., surface=...)");
             return SpringDamperContact(stiffness, damping, start_time, end_time, surface);
           }),
           py::arg("stiffness"), py::arg("damping"), py::arg("radius"), py::arg("start_time"),
           py::arg("end_time"), py::arg("surface") = py::float_(NAN))
      .def(py::init<double, double, double, double, double>(), py::arg("stiffness"),
           py::arg("damping"), py::kw_only(), py::arg("start_time"), py::arg("end_time"),
           py::arg("surface") = py::float_(NAN))
      .def_static(
          "paper_injection",
          [](const py::object& radius) {
            if (!radius.is_none()) {
              require_positive(radius.cast<double>(), "radius");
              warn_deprecated(
                  "paper_injection's radius is ignored: the contact uses the plant's wheel "
                  "radius; call paper_injection()");
            }
            return SpringDamperContact::paper_injection();
          },
          py::arg("radius") = py::none(), R"doc(
The paper's force injection: Table 5's obstacle, contact from 4.5 s to 5.0 s, the surface where
the wheel's front is at 4.5 s.

Parameters
----------
radius : float, optional
    Deprecated and ignored (DeprecationWarning): the plant's wheel radius is used.
)doc")
      .def("__repr__",
           [](const SpringDamperContact& e) { return obstacle_repr("SpringDamperContact", e); })
      .def(py::pickle(
          [](const SpringDamperContact& e) { return obstacle_state(e); },
          [](const py::tuple& t) {
            // A 6-tuple is the older pickle with the radius third: it is dropped.
            const std::size_t shift = t.size() == 6 ? 1 : 0;
            if (t.size() != 5 + shift) {
              throw py::value_error("SpringDamperContact state must have 5 items, got " +
                                    std::to_string(t.size()));
            }
            return SpringDamperContact(t[0].cast<double>(), t[1].cast<double>(),
                                       t[2 + shift].cast<double>(), t[3 + shift].cast<double>(),
                                       t[4 + shift].cast<double>());
          }));

  py::classh<ReferenceSpringDamperContact, SpringDamperObstacle>(m, "ReferenceSpringDamperContact",
                                                                 R"doc(
The paper's obstacle as (52)-(53) print it: ``Δx = x_env − x^ref`` is measured from the
controller's position reference x^ref (``contact.reference_position``: the controller's signal
``wheel_reference_position``, m, and ``wheel_reference_velocity``, m/s), not from the wheel. With
``p = x^ref + R − surface`` and ``ṗ = ẋ^ref``, ``F = −(K_e p + D_e·min(1, p/1 mm)·ṗ)`` while
``p > 0``, clipped to push only (N, +X): SpringDamperContact's law, only Δx's origin differs. The
reference that keeps moving into the object keeps the force on through the window; the
compliance, moving the reference back, yields to it. The force is decided in ``sample`` from the
reference published at that sample and held over the interval. The paper scenario's environment
(:func:`twowheel.paper_scenario`).

Parameters
----------
stiffness : float
    K_e, N/m (Table 5: 6000).
damping : float
    D_e, N·s/m (Table 5: 600).
start_time, end_time : float
    The contact exists over the sample intervals that start in ``[start_time, end_time)``, s.
surface : float, optional
    Surface position, m; by default where the reference's front (x^ref + R) is at the first
    sample at or after ``start_time``.

Raises
------
ValueError
    From the run, at the first sample in the window whose reference is not finite: the
    controller publishes no ``wheel_reference_position`` / ``wheel_reference_velocity``.
)doc")
      .def(py::init<double, double, double, double, double>(), py::arg("stiffness"),
           py::arg("damping"), py::kw_only(), py::arg("start_time"), py::arg("end_time"),
           py::arg("surface") = py::float_(NAN))
      .def_static("paper_injection", &ReferenceSpringDamperContact::paper_injection, R"doc(
The paper's force injection (§6A): Table 5's obstacle, contact from 4.5 s to 5.0 s, the surface
where the reference's front is at 4.5 s.
)doc")
      .def("force", &ReferenceSpringDamperContact::force, py::arg("reference_position"),
           py::arg("reference_velocity"), py::arg("wheel_radius"), py::arg("surface"), R"doc(
F of (52)-(53): the closed form ``sample`` evaluates.

Parameters
----------
reference_position : float
    x^ref, m.
reference_velocity : float
    ẋ^ref, m/s.
wheel_radius : float
    R, m.
surface : float
    x_s, m.

Returns
-------
float
    N, +X (≤ 0: it pushes, never pulls).
)doc")
      .def("__repr__",
           [](const ReferenceSpringDamperContact& e) {
             return obstacle_repr("ReferenceSpringDamperContact", e);
           })
      .def(py::pickle(
          [](const ReferenceSpringDamperContact& e) { return obstacle_state(e); },
          [](const py::tuple& t) {
            if (t.size() != 5) {
              throw py::value_error("ReferenceSpringDamperContact state must have 5 items, got " +
                                    std::to_string(t.size()));
            }
            return ReferenceSpringDamperContact(t[0].cast<double>(), t[1].cast<double>(),
                                                t[2].cast<double>(), t[3].cast<double>(),
                                                t[4].cast<double>());
          }));
}

}  // namespace twowheel::bindings
