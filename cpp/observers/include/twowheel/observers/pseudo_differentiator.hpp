#pragma once
/// \file pseudo_differentiator.hpp
/// The paper's pseudo-differentiator, s·g/(s + g), for the derivative of a sampled signal.

namespace twowheel {

/// Throws std::invalid_argument unless cutoff > 0, sample_time > 0, both finite, and the
/// cut-off is below the Nyquist rate π / sample_time; the message names `cutoff_name` and the
/// value.
void validate_differentiator_cutoff(double cutoff, double sample_time,
                                    const char* cutoff_name = "cutoff");

/// The derivative of a sampled signal u through the first-order low-pass g/(s + g), discretized
/// exactly as the paper's DOB (47) is (docs/observers.md): the backward difference
/// (u[k] − u[k−1]) / Ts is the exact mean slope over the interval, and it passes through the
/// low-pass with its exact pole a = exp(−g·Ts):
///   y[k] = a y[k−1] + (1 − a) (u[k] − u[k−1]) / Ts.
/// A ramp u = c·t from rest is differentiated as c (1 − e^{−g t}) at the sample instants; a
/// quantization or noise step of size δ in u gives a kick of δ (1 − a) / Ts ≈ δ g instead of the
/// raw difference's δ / Ts. Supported: 0 < g < π / Ts (the Nyquist rate).
class PseudoDifferentiator {
 public:
  /// \param cutoff g, rad/s \param sample_time Ts, s (checked by validate_differentiator_cutoff)
  PseudoDifferentiator(double cutoff, double sample_time);

  /// Advances one sample with the signal's value `input` now; returns the derivative estimate
  /// (input's unit per s). The first update after reset(input) differentiates against that input.
  double update(double input) {
    output_ = pole_ * output_ + (1.0 - pole_) * (input - previous_) / sample_time_;
    previous_ = input;
    return output_;
  }
  double output() const { return output_; }
  /// Takes `input` as the previous sample and `derivative` as the current estimate; both finite
  /// (std::invalid_argument naming them otherwise).
  void reset(double input, double derivative = 0.0);

  /// g, rad/s.
  double cutoff() const { return cutoff_; }
  /// Ts, s.
  double sample_time() const { return sample_time_; }
  /// a = exp(−g·Ts), the discrete pole.
  double pole() const { return pole_; }

 private:
  double cutoff_;
  double sample_time_;
  double pole_;
  double previous_ = 0.0;
  double output_ = 0.0;
};

}  // namespace twowheel
