// The task arena and the parallel-for with its serial twin: the only code that includes TBB.
// Bodies receive index ranges and the worker's slot (0..threads-1) to pick per-thread scratch
// that was allocated before the loop; they write only to outputs owned by their range, so the
// result does not depend on the thread count or on scheduling.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace owb {

class Executor {
 public:
  /// threads: 0 = all cores; 1 = the serial twin (a plain loop, no TBB at all).
  explicit Executor(int threads);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  [[nodiscard]] int threads() const { return threads_; }

  using Body = std::function<void(int begin, int end, int slot)>;
  /// Calls body on disjoint sub-ranges covering [begin, end), each at most `grain` long.
  void For(int begin, int end, int grain, const Body& body) const;

  /// Wall time spent inside For so far, s: what a run spent outside it is serial (Amdahl).
  [[nodiscard]] double parallel_seconds() const;

 private:
  struct Arena;
  int threads_ = 1;
  std::unique_ptr<Arena> arena_;
  mutable std::atomic<std::int64_t> parallel_ns_{0};
};

/// Number of hardware threads.
int HardwareThreads();

}  // namespace owb
