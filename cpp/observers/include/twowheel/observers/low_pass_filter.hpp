#pragma once
/// \file low_pass_filter.hpp
/// The discrete first-order low-pass g/(s + g) shared by the observers.

namespace twowheel {

/// Largest gain·sample_time the observers accept. Within it the observers' magnitude response
/// follows g/(s + g) to 0.02 % up to ω = g, and a DOB-based acceleration loop on a rigid joint
/// stays stable for any nominal-to-true inertia ratio below 2 / (1 − e^{−g·Ts}) (above 5 here,
/// 68 at the paper's g = 30 rad/s, Ts = 1 ms). See docs/observers.md.
inline constexpr double kMaxGainTimesSampleTime = 0.5;

/// Throws std::invalid_argument unless gain > 0, sample_time > 0, both finite, and
/// gain·sample_time ≤ kMaxGainTimesSampleTime; the message names the offending parameter.
void validate_observer_timing(double gain, double sample_time, const char* gain_name = "gain");

/// y' = g (u − y), discretized exactly for an input held constant over each sample
/// (zero-order hold): y[k] = a y[k−1] + (1 − a) u[k], a = exp(−g·Ts). A constant input is
/// reached with the continuous filter's time constant 1/g, sampled without error.
class LowPassFilter {
 public:
  /// \param gain g, rad/s  \param sample_time Ts, s (checked by validate_observer_timing)
  LowPassFilter(double gain, double sample_time);

  /// Advances one sample with input `input` (held over the sample); returns the new output.
  /// Unchecked, inline: the per-sample path of every observer, whose callers check their inputs.
  double update(double input) {
    output_ = pole_ * output_ + (1.0 - pole_) * input;
    return output_;
  }
  double output() const { return output_; }
  /// Sets the output (the filter's state); finite, std::invalid_argument otherwise.
  void reset(double output = 0.0);

  double gain() const { return gain_; }
  double sample_time() const { return sample_time_; }
  /// a = exp(−g·Ts), the discrete pole.
  double pole() const { return pole_; }

 private:
  double gain_;
  double sample_time_;
  double pole_;
  double output_ = 0.0;
};

}  // namespace twowheel
