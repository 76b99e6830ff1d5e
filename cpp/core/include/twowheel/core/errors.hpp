#pragma once
/// \file errors.hpp
/// The project's exception policy, shared by C++ and Python:
/// - a bad argument throws std::invalid_argument (Python: ValueError) whose message names the
///   argument, the expected form and the value received;
/// - a numerical failure during a run throws twowheel::SimulationError
///   (Python: twowheel.SimulationError) naming the step, the time and the signal;
/// - a run asked to stop throws twowheel::RunCancelled (Python: twowheel.RunCancelled; SIGINT
///   in Python's main thread raises KeyboardInterrupt instead).

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace twowheel {

/// A run produced a non-finite or otherwise unusable value.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped before its end because it was asked to (simulate()'s interrupt check, e.g. a
/// CancelToken set from another thread). Not a failure of the run: nothing of it is returned.
class RunCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats a double the way error messages show it (shortest round-trip form; nan, inf, -inf).
std::string format_value(double value);

/// Throws std::invalid_argument naming `name` and `value` (a non-finite value): the cold path
/// of require_finite(double), out of line so that the check itself inlines.
[[noreturn]] void throw_not_finite(double value, const char* name);

/// Throws std::invalid_argument unless `value` is finite. Inline: it guards several values of
/// every RK4 stage, where the out-of-line call was about 2 % of a paper-scenario run (callgrind).
inline void require_finite(double value, const char* name) {
  if (!std::isfinite(value)) throw_not_finite(value, name);
}

/// Throws std::invalid_argument unless `value` is finite and > 0.
void require_positive(double value, const char* name);

/// Throws std::invalid_argument unless `value` is finite and >= 0.
void require_non_negative(double value, const char* name);

/// True if every element of `v` is finite. x − x is 0 for finite x and NaN otherwise, and a
/// NaN survives the sum: one pass without branches (the check runs on every dynamics call).
template <class Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& v) {
  return (v.derived() - v.derived()).sum() == 0.0;
}

/// Element i of `v` counted in its storage order (the index error messages give).
template <class Derived>
double element_in_storage_order(const Eigen::MatrixBase<Derived>& v, Eigen::Index i) {
  if (Derived::IsRowMajor) return v.coeff(i / v.cols(), i % v.cols());
  return v.coeff(i % v.rows(), i / v.rows());
}

/// Index (storage order) of the first non-finite element of `v`; the last index if all are
/// finite (callers ask only after all_finite failed).
template <class Derived>
Eigen::Index first_non_finite(const Eigen::MatrixBase<Derived>& v) {
  Eigen::Index i = 0;
  while (i + 1 < v.size() &&
         element_in_storage_order(v, i) - element_in_storage_order(v, i) == 0.0) {
    ++i;
  }
  return i;
}

/// Throws std::invalid_argument naming the first non-finite element of `v`.
template <class Derived>
[[noreturn]] void throw_not_finite(const Eigen::MatrixBase<Derived>& v, const char* name) {
  const Eigen::Index i = first_non_finite(v);
  throw std::invalid_argument(std::string(name) + " must be finite, got " +
                              format_value(element_in_storage_order(v, i)) + " at index " +
                              std::to_string(i));
}

/// Throws std::invalid_argument unless every element of `v` is finite; the message gives the
/// first offending index and value.
template <class Derived>
inline void require_finite(const Eigen::MatrixBase<Derived>& v, const char* name) {
  if (!all_finite(v)) throw_not_finite(v, name);
}

/// Throws SimulationError naming the first non-finite element of `result`.
template <class Derived>
[[noreturn]] void throw_overflowed(const Eigen::MatrixBase<Derived>& result, const char* what) {
  const Eigen::Index i = first_non_finite(result);
  throw SimulationError(std::string(what) + " overflowed: element " + std::to_string(i) + " is " +
                        format_value(element_in_storage_order(result, i)) + " for finite inputs");
}

/// Throws SimulationError unless every element of `result` is finite: for a computation whose
/// finite inputs overflowed (e.g. velocities of 1e200 rad/s squared).
template <class Derived>
inline const Derived& require_finite_result(const Eigen::MatrixBase<Derived>& result,
                                            const char* what) {
  if (!all_finite(result)) throw_overflowed(result, what);
  return result.derived();
}

}  // namespace twowheel
