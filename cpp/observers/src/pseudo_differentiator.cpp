#include "twowheel/observers/pseudo_differentiator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void validate_differentiator_cutoff(double cutoff, double sample_time, const char* cutoff_name) {
  require_positive(cutoff, cutoff_name);
  require_positive(sample_time, "sample_time");
  const double nyquist = M_PI / sample_time;
  if (!(cutoff < nyquist)) {
    throw std::invalid_argument(
        std::string(cutoff_name) + " must be below the Nyquist rate pi / sample_time = " +
        format_value(nyquist) + " rad/s (sample_time = " + format_value(sample_time) + " s), got " +
        format_value(cutoff) + " rad/s");
  }
}

PseudoDifferentiator::PseudoDifferentiator(double cutoff, double sample_time)
    : cutoff_(cutoff), sample_time_(sample_time), pole_(0.0) {
  validate_differentiator_cutoff(cutoff, sample_time);
  pole_ = std::exp(-cutoff * sample_time);
}

void PseudoDifferentiator::reset(double input, double derivative) {
  require_finite(input, "input");
  require_finite(derivative, "derivative");
  previous_ = input;
  output_ = derivative;
}

}  // namespace twowheel
