#include "parallel/executor.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>

namespace owb {

struct Executor::Arena {
  explicit Arena(int n) : arena(n) {}
  oneapi::tbb::task_arena arena;
};

int HardwareThreads() { return std::max(1, oneapi::tbb::info::default_concurrency()); }

Executor::Executor(int threads) {
  threads_ = threads <= 0 ? HardwareThreads() : threads;
  if (threads_ > 1) arena_ = std::make_unique<Arena>(threads_);
}

Executor::~Executor() = default;

double Executor::parallel_seconds() const {
  return static_cast<double>(parallel_ns_.load(std::memory_order_relaxed)) * 1e-9;
}

void Executor::For(int begin, int end, int grain, const Body& body) const {
  if (end <= begin) return;
  grain = std::max(1, grain);
  const auto t0 = std::chrono::steady_clock::now();
  const auto account = [&] {
    const auto ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0);
    parallel_ns_.fetch_add(ns.count(), std::memory_order_relaxed);
  };
  if (!arena_) {
    for (int b = begin; b < end; b += grain) body(b, std::min(end, b + grain), 0);
    account();
    return;
  }
  arena_->arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<int>(begin, end, static_cast<std::size_t>(grain)),
        [&](const oneapi::tbb::blocked_range<int>& r) {
          const int slot = oneapi::tbb::this_task_arena::current_thread_index();
          body(r.begin(), r.end(), std::clamp(slot, 0, threads_ - 1));
        },
        oneapi::tbb::simple_partitioner());
  });
  account();
}

}  // namespace owb
