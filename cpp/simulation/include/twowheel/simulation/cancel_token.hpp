#pragma once
/// \file cancel_token.hpp
/// A flag that stops runs from another thread: simulate()'s interrupt check polls it.

#include <atomic>
#include <memory>

#include "twowheel/core/errors.hpp"

namespace twowheel {

/// Set once from any thread, seen by every run it was given (copies share the flag). Polling
/// is one relaxed atomic load, cheap enough for simulate()'s check every kInterruptInterval
/// plant steps: `simulate(..., progress, [&token] { token.throw_if_cancelled(); })`.
class CancelToken {
 public:
  void cancel() noexcept { flag_->store(true, std::memory_order_relaxed); }
  bool cancelled() const noexcept { return flag_->load(std::memory_order_relaxed); }
  /// Throws RunCancelled once cancel() has been called.
  void throw_if_cancelled() const {
    if (cancelled()) throw RunCancelled("the run was cancelled");
  }

 private:
  std::shared_ptr<std::atomic<bool>> flag_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace twowheel
