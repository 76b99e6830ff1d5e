#pragma once
/// \file errors.hpp
/// The project's exception policy, shared by C++ and Python:
/// - a bad argument throws std::invalid_argument (Python: ValueError) whose message names the
///   argument, the expected form and the value received;
/// - a numerical failure during a run throws twowheel::SimulationError
///   (Python: twowheel.SimulationError) naming the step, the time and the signal.

#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace twowheel {

/// A run produced a non-finite or otherwise unusable value.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Formats a double the way error messages show it (shortest round-trip form; nan, inf, -inf).
std::string format_value(double value);

/// Throws std::invalid_argument unless `value` is finite.
void require_finite(double value, const char* name);

/// Throws std::invalid_argument unless `value` is finite and > 0.
void require_positive(double value, const char* name);

/// Throws std::invalid_argument unless `value` is finite and >= 0.
void require_non_negative(double value, const char* name);

/// Throws std::invalid_argument unless every element of `v` is finite; the message gives the
/// first offending index and value.
template <class Derived>
void require_finite(const Eigen::MatrixBase<Derived>& v, const char* name) {
  // x − x is 0 for finite x and NaN otherwise: one vectorizable pass for the common case.
  if ((v.derived().array() - v.derived().array() == 0.0).all()) return;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double x = v.derived().data()[i];
    if (!(x - x == 0.0)) {  // false exactly for nan and ±inf
      throw std::invalid_argument(std::string(name) + " must be finite, got " + format_value(x) +
                                  " at index " + std::to_string(i));
    }
  }
}

/// Throws SimulationError unless every element of `result` is finite: for a computation whose
/// finite inputs overflowed (e.g. velocities of 1e200 rad/s squared).
template <class Derived>
const Derived& require_finite_result(const Eigen::MatrixBase<Derived>& result, const char* what) {
  if ((result.derived().array() - result.derived().array() == 0.0).all()) return result.derived();
  for (Eigen::Index i = 0; i < result.size(); ++i) {
    const double x = result.derived().data()[i];
    if (!(x - x == 0.0)) {
      throw SimulationError(std::string(what) + " overflowed: element " + std::to_string(i) +
                            " is " + format_value(x) + " for finite inputs");
    }
  }
  return result.derived();
}

}  // namespace twowheel
