// Joint friction, actuators, the disturbance / reaction torque / workspace observers and
// observer-based acceleration control: one object per motor, stepped once per sample.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/operators.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "struct_binder.hpp"
#include "twowheel/control/acceleration_controller.hpp"
#include "twowheel/core/errors.hpp"
#include "twowheel/model/actuator.hpp"
#include "twowheel/observers/disturbance_observer.hpp"
#include "twowheel/observers/pseudo_differentiator.hpp"
#include "twowheel/observers/reaction_torque_observer.hpp"
#include "twowheel/observers/workspace_observer.hpp"

namespace twowheel::bindings {

namespace {

// reset(velocity=None) of the one-motor components: forget the history, optionally taking the
// given velocity (rad/s) as the previous sample.
template <class T>
void def_scalar_reset(py::class_<T>& cls, const char* doc) {
  cls.def(
      "reset",
      [](T& self, std::optional<double> velocity) {
        velocity ? self.reset(*velocity) : self.reset();
      },
      py::arg("velocity") = py::none(), doc);
}

template <class T>
void def_copy(py::class_<T>& cls) {
  cls.def("__copy__", [](const T& self) { return T(self); });
  cls.def("__deepcopy__", [](const T& self, py::dict) { return T(self); }, py::arg("memo"));
}

void bind_friction(py::module_& m) {
  StructBinder<JointFriction> binder(m, "JointFriction", R"doc(
Coulomb + viscous joint friction with separate values per direction.

The friction torque (a load, N·m, positive for positive velocity) is
``coulomb_pos·s(v) + viscous_pos·v`` for v > 0 and ``coulomb_neg·s(v) + viscous_neg·v``
for v < 0, with the sign smoothed as ``s(v) = tanh(v / velocity_band)``: continuous through
zero, so fixed-step integration keeps its order; below about ``velocity_band`` the Coulomb part
fades (a regularized model, not a sticking one). Immutable: ``replace()`` gives a changed copy.

Parameters
----------
coulomb_pos, coulomb_neg : float
    Coulomb friction magnitudes F⁺, F⁻, N·m, >= 0.
viscous_pos, viscous_neg : float
    Viscous coefficients D⁺, D⁻, N·m·s/rad, >= 0.
velocity_band : float
    Width of the smoothed sign, rad/s, > 0.
)doc");
  binder.doc("coulomb_pos", "F⁺, N·m.")
      .doc("coulomb_neg", "F⁻, N·m.")
      .doc("viscous_pos", "D⁺, N·m·s/rad.")
      .doc("viscous_neg", "D⁻, N·m·s/rad.")
      .doc("velocity_band", "rad/s.")
      .read_only()
      .validated([](const JointFriction& f) { f.validate(); })
      .finish();
  auto& cls = binder.cls();
  cls.def_static("symmetric", &JointFriction::symmetric, py::arg("coulomb"), py::arg("viscous"),
                 py::arg("velocity_band") = 0.01, R"doc(
The same Coulomb and viscous values in both directions.

Parameters
----------
coulomb : float
    N·m.
viscous : float
    N·m·s/rad.
velocity_band : float, optional
    rad/s.
)doc");
  cls.def(
      "torque",
      [](const JointFriction& self,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& velocity)
          -> py::object {
        const double* v = velocity.data();
        for (py::ssize_t i = 0; i < velocity.size(); ++i) {
          if (!std::isfinite(v[i])) {
            throw py::value_error("velocity must be finite, got " + format_value(v[i]) +
                                  (velocity.ndim() ? " at index " + std::to_string(i) : ""));
          }
        }
        return py::vectorize([self](double x) { return self.torque(x); })(velocity);
      },
      py::arg("velocity"), R"doc(
Friction torque at ``velocity``.

Parameters
----------
velocity : float or array_like
    rad/s.

Returns
-------
float or numpy.ndarray
    N·m, the shape of ``velocity``.
)doc");
}

void bind_actuator(py::module_& m) {
  ActuatorParams defaults;
  defaults.current_limit = INFINITY;  // Python shows "no limit" as inf, not C++'s 1e300
  StructBinder<ActuatorParams> binder(m, "ActuatorParams", R"doc(
A motor of the plant: ideal current driver (eq. (38)), torque constant, current limit, friction.

Parameters
----------
torque_constant : float
    Kt, N·m/A at the joint (gear ratio included), > 0.
current_limit : float
    A, > 0 (``inf``: no limit); the torque limit is ``torque_constant * current_limit``.
friction : JointFriction, optional
    The joint's true friction (none by default).

Every field is validated when set (``ValueError`` names the field and the value).
)doc",
                                      defaults);
  binder.doc("torque_constant", "Kt, N·m/A.")
      .doc("current_limit", "A.")
      .doc("friction", "The true JointFriction (immutable; assign a new one).")
      .validated([](const ActuatorParams& a) { a.validate(); })
      .finish();
  auto& cls = binder.cls();
  cls.def(
      "motor_torque",
      [](const ActuatorParams& self, double current_reference) {
        require_finite(current_reference, "current_reference");
        return self.motor_torque(current_reference);
      },
      py::arg("current_reference"), R"doc(
Torque the motor applies, ``Kt * clip(current_reference)``, N·m.

Parameters
----------
current_reference : float
    A.
)doc");
  cls.def(
      "joint_torque",
      [](const ActuatorParams& self, double current_reference, double velocity) {
        require_finite(current_reference, "current_reference");
        require_finite(velocity, "velocity");
        return self.joint_torque(current_reference, velocity);
      },
      py::arg("current_reference"), py::arg("velocity"), R"doc(
Torque on the joint, motor torque minus friction, N·m.

Parameters
----------
current_reference : float
    A.
velocity : float
    rad/s.
)doc");
}

void bind_disturbance_observer(py::module_& m) {
  py::class_<DisturbanceObserver> cls(m, "DisturbanceObserver", R"doc(
Disturbance observer of one motor (paper eq. (46)-(47), Fig. 8).

Estimates ``τ_dis = Ktn·I − Mn·q̈``, everything the nominal motor model does not explain,
low-passed by ``g/(s + g)``. Discrete-time: the current is held over each sample and the
acceleration is the backward difference of the velocity, so the raw estimate
``Ktn·I[k−1] − Mn·(q̇[k] − q̇[k−1])/Ts`` is exact for the nominal plant; the low-pass uses its
exact pole ``exp(−g·Ts)``. A step load is estimated as ``1 − exp(−g t)`` at the samples.

Parameters
----------
gain : float
    g_ob, rad/s (paper: 30). ``gain * sample_time`` must be in (0, 0.5].
nominal_inertia : float
    Mn, kg·m².
nominal_torque_constant : float
    Ktn, N·m/A.
sample_time : float
    Ts, s.
)doc");
  cls.def(py::init<double, double, double, double>(), py::arg("gain"), py::arg("nominal_inertia"),
          py::arg("nominal_torque_constant"), py::arg("sample_time"));
  cls.def("update", &DisturbanceObserver::update, py::arg("current"), py::arg("velocity"), R"doc(
Advance one sample.

Parameters
----------
current : float
    A, the current that drove the motor over the interval ending now.
velocity : float
    rad/s, measured now.

Returns
-------
float
    The disturbance estimate, N·m. The first update after ``reset()`` only records the
    velocity.
)doc");
  cls.def_property_readonly("estimate", &DisturbanceObserver::estimate, "τ̂_dis, N·m.");
  cls.def_property_readonly("raw_estimate", &DisturbanceObserver::raw_estimate,
                            "The unfiltered estimate of the last update, N·m.");
  def_scalar_reset(cls, R"doc(
Forget the history (estimate 0).

Parameters
----------
velocity : float, optional
    rad/s, taken as the previous sample so that the next update already differentiates.
)doc");
  cls.def_property_readonly("gain", &DisturbanceObserver::gain, "rad/s.");
  cls.def_property_readonly("nominal_inertia", &DisturbanceObserver::nominal_inertia, "kg·m².");
  cls.def_property_readonly("nominal_torque_constant",
                            &DisturbanceObserver::nominal_torque_constant, "N·m/A.");
  cls.def_property_readonly("sample_time", &DisturbanceObserver::sample_time, "s.");
  def_copy(cls);
}

void bind_reaction_torque_observer(py::module_& m) {
  py::class_<ReactionTorqueObserver> cls(m, "ReactionTorqueObserver", R"doc(
Reaction torque observer of one motor (paper eq. (48)-(49), Fig. 9).

``τ_reac = τ_dis − τ_int − (F + D·q̇)``: the disturbance minus the known interactive torque
(from the model, see :meth:`RobotModel.interactive_torque`) and the identified friction,
low-passed by ``g/(s + g)``, discretized as :class:`DisturbanceObserver`. For a horizontal
force F on the wheel it estimates ``−R·F``; ``environment_force(R)`` is the paper's
``F_env = τ_reac / R`` (eq. (23)), the force the wheel exerts on the environment.

Parameters
----------
gain : float
    g_reac, rad/s (paper: 30); ``gain * sample_time`` in (0, 0.5].
nominal_inertia : float
    Mn, kg·m².
nominal_torque_constant : float
    Ktn, N·m/A.
sample_time : float
    Ts, s.
friction : JointFriction, optional
    The identified friction to remove (none by default).
)doc");
  cls.def(py::init([](double gain, double inertia, double kt, double ts,
                      const std::optional<JointFriction>& friction) {
            return ReactionTorqueObserver(gain, inertia, kt, ts,
                                          friction.value_or(JointFriction{}));
          }),
          py::arg("gain"), py::arg("nominal_inertia"), py::arg("nominal_torque_constant"),
          py::arg("sample_time"), py::arg("friction") = py::none());
  cls.def("update", &ReactionTorqueObserver::update, py::arg("current"), py::arg("velocity"),
          py::arg("interactive_torque") = 0.0, R"doc(
Advance one sample.

Parameters
----------
current : float
    A, over the interval ending now.
velocity : float
    rad/s, measured now.
interactive_torque : float, optional
    τ_int over the interval, N·m (0: not compensated).

Returns
-------
float
    τ̂_reac, N·m.
)doc");
  cls.def_property_readonly("estimate", &ReactionTorqueObserver::estimate, "τ̂_reac, N·m.");
  cls.def_property_readonly(
      "raw_estimate", [](const ReactionTorqueObserver& self) { return self.raw_estimate(); },
      "The unfiltered estimate of the last update, N·m.");
  cls.def("environment_force", &ReactionTorqueObserver::environment_force, py::arg("lever_arm"),
          R"doc(
``F_env = τ̂_reac / lever_arm`` (eq. (23)), N.

Parameters
----------
lever_arm : float
    m; the wheel radius R for the wheel motor.
)doc");
  def_scalar_reset(cls, R"doc(
Forget the history (estimate 0).

Parameters
----------
velocity : float, optional
    rad/s, taken as the previous sample.
)doc");
  cls.def_property_readonly("friction", &ReactionTorqueObserver::friction,
                            "The JointFriction it removes.");
  cls.def_property_readonly(
      "gain", [](const ReactionTorqueObserver& self) { return self.gain(); }, "rad/s.");
  cls.def_property_readonly(
      "nominal_inertia", [](const ReactionTorqueObserver& self) { return self.nominal_inertia(); },
      "kg·m².");
  cls.def_property_readonly(
      "nominal_torque_constant",
      [](const ReactionTorqueObserver& self) { return self.nominal_torque_constant(); }, "N·m/A.");
  cls.def_property_readonly(
      "sample_time", [](const ReactionTorqueObserver& self) { return self.sample_time(); }, "s.");
  def_copy(cls);
}

void bind_workspace_observer(py::module_& m) {
  py::class_<WorkspaceObserver> cls(m, "WorkspaceObserver", R"doc(
Workspace observer of the arm's COG task (paper Fig. 7).

Per axis, ``ẍ_err = g/(s + g)(ẍ_ref − ẍ)`` with ẍ from pseudo-differentiation of the measured
workspace velocity: the acceleration the task fell short of its reference. Add it to the next
workspace reference. Discretized as :class:`DisturbanceObserver`.

Parameters
----------
gain : float
    g_w, rad/s (paper: 60); ``gain * sample_time`` in (0, 0.5].
sample_time : float
    Ts, s.
)doc");
  cls.def(py::init<double, double>(), py::arg("gain"), py::arg("sample_time"));
  cls.def(
      "update",
      [](WorkspaceObserver& self, const ArrayLike& acceleration_reference,
         const ArrayLike& velocity) {
        return self.update(to_vector(acceleration_reference, "acceleration_reference", 2),
                           to_vector(velocity, "velocity", 2));
      },
      py::arg("acceleration_reference"), py::arg("velocity"), R"doc(
Advance one sample.

Parameters
----------
acceleration_reference : array_like, shape (2,)
    m/s², the reference applied over the interval ending now.
velocity : array_like, shape (2,)
    m/s, the workspace velocity measured now.

Returns
-------
numpy.ndarray, shape (2,)
    ẍ_err, m/s².
)doc");
  cls.def_property_readonly("estimate", &WorkspaceObserver::estimate, "ẍ_err (2,), m/s².");
  cls.def(
      "reset",
      [](WorkspaceObserver& self, const std::optional<ArrayLike>& velocity) {
        velocity ? self.reset(to_vector(*velocity, "velocity", 2)) : self.reset();
      },
      py::arg("velocity") = py::none(), R"doc(
Forget the history (estimate 0).

Parameters
----------
velocity : array_like, shape (2,), optional
    m/s, taken as the previous sample.
)doc");
  cls.def_property_readonly("gain", &WorkspaceObserver::gain, "rad/s.");
  cls.def_property_readonly("sample_time", &WorkspaceObserver::sample_time, "s.");
  def_copy(cls);
}

void bind_acceleration_controller(py::module_& m) {
  py::class_<AccelerationController> cls(m, "AccelerationController", R"doc(
Observer-based acceleration control of one motor (paper Fig. 5, 8).

``I_ref = (Mn·q̈_ref + τ̂_dis) / Ktn``, saturated to ±``current_limit``, with Mn, Ktn and
τ̂_dis from its disturbance observer (which is always updated, and told the saturated
current). With ``compensate=False`` the estimate is not fed back.

Parameters
----------
observer : DisturbanceObserver
    Copied; its history is kept.
current_limit : float, optional
    A, > 0 (``inf``: none).
compensate : bool, optional
    Feed the disturbance estimate back.
)doc");
  cls.def(py::init<const DisturbanceObserver&, double, bool>(), py::arg("observer"),
          py::arg("current_limit") = py::float_(INFINITY), py::arg("compensate") = true);
  cls.def("update", &AccelerationController::update, py::arg("acceleration_reference"),
          py::arg("velocity"), R"doc(
Advance one sample.

Parameters
----------
acceleration_reference : float
    q̈_ref, rad/s².
velocity : float
    q̇ measured now, rad/s.

Returns
-------
float
    I_ref, A, to hold until the next sample.
)doc");
  cls.def_property_readonly("current", &AccelerationController::current,
                            "The current of the last update, A.");
  cls.def_property_readonly("saturated", &AccelerationController::saturated,
                            "Whether the last update hit the limit.");
  cls.def_property_readonly(
      "observer", [](const AccelerationController& self) { return self.observer(); },
      "A copy of the disturbance observer.");
  cls.def_property_readonly("current_limit", &AccelerationController::current_limit, "A.");
  cls.def_property("compensate", &AccelerationController::compensate,
                   &AccelerationController::set_compensate, "Whether τ̂_dis is fed back.");
  cls.def("__repr__", [](const AccelerationController& self) {
    const auto number = [](double x) { return py::repr(py::float_(x)).cast<std::string>(); };
    const DisturbanceObserver& dob = self.observer();
    return "AccelerationController(gain=" + number(dob.gain()) +
           ", nominal_inertia=" + number(dob.nominal_inertia()) +
           ", nominal_torque_constant=" + number(dob.nominal_torque_constant()) +
           ", sample_time=" + number(dob.sample_time()) +
           ", current_limit=" + number(self.current_limit()) +
           ", compensate=" + (self.compensate() ? "True" : "False") + ")";
  });
  def_scalar_reset(cls, R"doc(
Forget the history (current 0, estimate 0).

Parameters
----------
velocity : float, optional
    rad/s, taken as the observer's previous sample.
)doc");
  def_copy(cls);
}

void bind_pseudo_differentiator(py::module_& m) {
  py::class_<PseudoDifferentiator> cls(m, "PseudoDifferentiator", R"doc(
The paper's pseudo-differentiator s·g/(s + g) of a sampled signal, discretized as the DOB:
``y[k] = a y[k-1] + (1 - a) (u[k] - u[k-1]) / Ts``, ``a = exp(-g Ts)``. A ramp ``c t`` from
rest gives ``c (1 - exp(-g t))`` at the samples.

Parameters
----------
cutoff : float
    g, rad/s, below the Nyquist rate π / sample_time.
sample_time : float
    Ts, s.
)doc");
  cls.def(py::init<double, double>(), py::arg("cutoff"), py::arg("sample_time"));
  cls.def(
      "update",
      [](PseudoDifferentiator& self, double input) {
        require_finite(input, "input");
        return self.update(input);
      },
      py::arg("input"), R"doc(
Advance one sample.

Parameters
----------
input : float
    The signal now.

Returns
-------
float
    Its derivative estimate, the signal's unit per s.
)doc");
  cls.def("reset", &PseudoDifferentiator::reset, py::arg("input"), py::arg("derivative") = 0.0,
          R"doc(
Take ``input`` as the previous sample and ``derivative`` as the current estimate.

Parameters
----------
input : float
derivative : float, optional
)doc");
  cls.def_property_readonly("output", &PseudoDifferentiator::output, "The last estimate.");
  cls.def_property_readonly("cutoff", &PseudoDifferentiator::cutoff, "g, rad/s.");
  cls.def_property_readonly("sample_time", &PseudoDifferentiator::sample_time, "Ts, s.");
  cls.def_property_readonly("pole", &PseudoDifferentiator::pole, "exp(-g Ts).");
  def_copy(cls);
}

}  // namespace

void bind_observers(py::module_& m) {
  bind_friction(m);
  bind_actuator(m);
  bind_disturbance_observer(m);
  bind_reaction_torque_observer(m);
  bind_workspace_observer(m);
  bind_pseudo_differentiator(m);
  bind_acceleration_controller(m);
}

}  // namespace twowheel::bindings
