// require_finite(double), inline with its throw out of line (throw_not_finite): it passes every
// finite double and throws, for each non-finite one, the message the out-of-line check threw.

#include "twowheel/core/errors.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "expect_invalid_argument.hpp"

namespace twowheel {
namespace {

TEST(RequireFinite, PassesEveryKindOfFiniteDouble) {
  using limits = std::numeric_limits<double>;
  for (const double value : {0.0, -0.0, 1.0, -30.0, limits::max(), limits::lowest(), limits::min(),
                             limits::denorm_min(), -limits::denorm_min()}) {
    EXPECT_NO_THROW(require_finite(value, "value")) << value;
  }
}

TEST(RequireFinite, NamesTheArgumentAndTheNonFiniteValue) {
  using limits = std::numeric_limits<double>;
  EXPECT_INVALID_ARGUMENT(require_finite(limits::quiet_NaN(), "wheel_force"),
                          "wheel_force must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(require_finite(-limits::quiet_NaN(), "wheel_force"),
                          "wheel_force must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(require_finite(limits::infinity(), "t"), "t must be finite, got inf");
  EXPECT_INVALID_ARGUMENT(require_finite(-limits::infinity(), "t"), "t must be finite, got -inf");
  EXPECT_INVALID_ARGUMENT(throw_not_finite(limits::infinity(), "h"), "h must be finite, got inf");
}

}  // namespace
}  // namespace twowheel
