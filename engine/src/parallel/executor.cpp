#include "parallel/executor.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>

// ThreadSanitizer: Debian's oneTBB is not instrumented, so TSan cannot see that a parallel_for's
// bodies run after it was called and finish before it returns. Without that, every value a
// worker writes and the caller reads afterwards is a "race" (suppressed by tests/tsan.supp, but
// each one still goes through TSan's report machinery: the reference scenario at 2 threads took
// over 5 minutes, almost all of it in TSan's racy-address search). The two annotations below
// state exactly TBB's guarantee: caller → every body (start), every body → caller (done). Bodies
// get no edge to each other, so races between two chunks are still reported.
#if defined(__SANITIZE_THREAD__)
#define OWB_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define OWB_TSAN 1
#endif
#endif
#ifdef OWB_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace owb {
namespace {

/// Happens-before edges around one parallel loop (no-ops without ThreadSanitizer).
struct LoopSync {
  char start = 0;
  char done = 0;
#ifdef OWB_TSAN
  void CallerBegins() { __tsan_release(&start); }
  void BodyBegins() { __tsan_acquire(&start); }
  void BodyEnds() { __tsan_release(&done); }
  void CallerEnds() { __tsan_acquire(&done); }
#else
  void CallerBegins() {}
  void BodyBegins() {}
  void BodyEnds() {}
  void CallerEnds() {}
#endif
};

}  // namespace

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
  LoopSync sync;
  sync.CallerBegins();
  arena_->arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<int>(begin, end, static_cast<std::size_t>(grain)),
        [&](const oneapi::tbb::blocked_range<int>& r) {
          sync.BodyBegins();
          const int slot = oneapi::tbb::this_task_arena::current_thread_index();
          body(r.begin(), r.end(), std::clamp(slot, 0, threads_ - 1));
          sync.BodyEnds();
        },
        oneapi::tbb::simple_partitioner());
  });
  sync.CallerEnds();
  account();
}

}  // namespace owb
