#include "twowheel/core/errors.hpp"

#include <charconv>
#include <cmath>

namespace twowheel {

std::string format_value(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  // Shortest text that reads back to the same double ("-30", "0.001", "1e+300").
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void throw_not_finite(double value, const char* name) {
  throw std::invalid_argument(std::string(name) + " must be finite, got " + format_value(value));
}

void require_positive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a finite number > 0, got " +
                                format_value(value));
  }
}

void require_non_negative(double value, const char* name) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw std::invalid_argument(std::string(name) + " must be a finite number >= 0, got " +
                                format_value(value));
  }
}

}  // namespace twowheel
