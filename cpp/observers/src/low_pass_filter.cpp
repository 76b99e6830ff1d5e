#include "twowheel/observers/low_pass_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void validate_observer_timing(double gain, double sample_time, const char* gain_name) {
  require_positive(gain, gain_name);
  require_positive(sample_time, "sample_time");
  if (gain * sample_time > kMaxGainTimesSampleTime) {
    throw std::invalid_argument(
        std::string(gain_name) +
        " * sample_time must be <= " + format_value(kMaxGainTimesSampleTime) + " (" + gain_name +
        " = " + format_value(gain) + " rad/s, sample_time = " + format_value(sample_time) +
        " s), got " + format_value(gain * sample_time));
  }
}

LowPassFilter::LowPassFilter(double gain, double sample_time)
    : gain_(gain), sample_time_(sample_time), pole_(0.0) {
  validate_observer_timing(gain, sample_time);
  pole_ = std::exp(-gain * sample_time);
}

void LowPassFilter::reset(double output) {
  require_finite(output, "output");
  output_ = output;
}

}  // namespace twowheel
