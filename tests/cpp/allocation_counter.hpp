#pragma once
// Counts heap allocations made by this thread, to prove a hot path allocates nothing.
// Works by interposing malloc (glibc only, and not under AddressSanitizer, which interposes it
// itself); elsewhere `supported()` is false and the tests that need it skip.

#include <cstddef>

namespace twowheel::testing {

class AllocationCounter {
 public:
  AllocationCounter();
  /// Allocations by this thread since construction.
  std::size_t count() const;
  static bool supported();

 private:
  std::size_t start_;
};

}  // namespace twowheel::testing
