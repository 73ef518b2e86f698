// Cancellation and time limits as the parallel bodies see them: a cheap check made at least
// once per chunk of work, so that a request is honoured within milliseconds.
#pragma once

#include <atomic>
#include <chrono>
#include <optional>

namespace owb {

enum class StopReason : int { kNone = 0, kCancelled = 1, kTimeLimit = 2 };

class StopToken {
 public:
  StopToken(const std::atomic<bool>* cancel,
            std::optional<std::chrono::steady_clock::time_point> deadline)
      : cancel_(cancel), deadline_(deadline) {}

  /// True once cancellation was requested or the deadline passed (sticky).
  bool StopRequested() const {
    if (reason_.load(std::memory_order_relaxed) != 0) return true;
    if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
      Trip(StopReason::kCancelled);
      return true;
    }
    if (deadline_ && std::chrono::steady_clock::now() >= *deadline_) {
      Trip(StopReason::kTimeLimit);
      return true;
    }
    return false;
  }
  /// Requests a stop from the caller's side (e.g. a progress callback that returned false).
  void Cancel() const { Trip(StopReason::kCancelled); }
  StopReason reason() const { return static_cast<StopReason>(reason_.load()); }

 private:
  void Trip(StopReason r) const {
    int expected = 0;
    reason_.compare_exchange_strong(expected, static_cast<int>(r));
  }
  const std::atomic<bool>* cancel_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  mutable std::atomic<int> reason_{0};
};

}  // namespace owb
