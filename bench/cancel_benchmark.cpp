// Reaction to cancellation and to the time limit (issue 8 item 3; problem.md §7: "honoured
// within 100 ms"), on analog1_paper: the time from the cancel request (the flag set from another
// thread) or from the deadline to the return of the stage, at `cuts` points spread evenly over an
// uncut run of the same stage measured first. Reported per benchmark: the median and the maximum
// reaction in wall time (ms) and in process CPU time (ms, all threads: the work done after the
// request, which the machine's load does not inflate), the cuts that landed (`cut`) and the runs
// that finished first (`finished`), and per phase where the cut was seen (DDP: ik, feasibility,
// relaxation) the count and the maximum wall reaction.
//   build/release/bench/cancel_benchmark --benchmark_counters_tabular=true
// Stages: SolveDdp (the scenario's paper lattice 0.1/0.2, and 0.05/0.1), SmoothTrajectory (seeded
// by the scenario's DDP plan, shadow off: one converging round, as smoothing_scenario_test), and
// Plan() end to end with the shadow off (what an API user sees, including the checker that runs
// after a cut smoothing).
// Args: {threads, cuts}. The load average at the start is in the context.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"
#include "planner/planner.hpp"
#include "smoothing/smoothing.hpp"

namespace {

using Clock = std::chrono::steady_clock;

/// analog1_paper as it is (the paper lattice), or on another lattice (`xy`, `heading` > 0).
owb::Problem Analog1(double xy = 0.0, double heading = 0.0) {
  owb::Problem p;
  std::string error;
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/scenario.json";
  if (!owb::ReadScenarioFile(path, &p, &error)) {
    std::fprintf(stderr, "cancel_benchmark: %s\n", error.c_str());
    std::abort();
  }
  if (xy > 0.0) {
    p.planner.lattice.xy_step = xy;
    p.planner.lattice.heading_step = heading;
    p.planner.rolling_tolerance.reset();  // half a cell of this lattice
  }
  return p;
}

/// The same with the shadow off: the smoothing converges in one round (1.5 s, docs/smoothing.md;
/// with the shadow on, a second round of 500 iterations follows).
owb::Problem WithoutShadow(owb::Problem p) {
  p.planner.constraints.shadow = false;
  return p;
}

double Ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

/// One run of a stage: cut by `cancel` (when not null) or by `deadline` (when set). Returns the
/// name of what the run was cut in ("" when it was not cut).
using Stage = std::function<std::string(const std::atomic<bool>* cancel,
                                        std::optional<Clock::time_point> deadline)>;

struct Reactions {
  std::vector<double> ms;                            ///< wall, one per cut that landed
  std::vector<double> cpu_ms;                        ///< process CPU time (all threads), same
  std::map<std::string, std::vector<double>> where;  ///< wall, by what was cut
  int finished = 0;                                  ///< runs that ended before the cut
};

double CpuMs() { return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Cuts `stage` at `cuts` offsets (k + 0.5)/cuts of its uncut duration, by the flag or by the
/// deadline. A watcher thread wakes at the offset, sets the flag (or just notes the deadline),
/// and takes the wall and process CPU time there; the reaction is the time from there to the
/// stage's return. The CPU figure is what the machine's load cannot inflate: the work done
/// after the request.
Reactions Measure(const Stage& stage, int cuts, bool by_deadline) {
  const auto t_full = Clock::now();
  if (!stage(nullptr, std::nullopt).empty()) std::abort();  // an uncut run is never cut
  const Clock::duration full = Clock::now() - t_full;
  Reactions r;
  for (int k = 0; k < cuts; ++k) {
    const auto offset = std::chrono::duration_cast<Clock::duration>(full * (k + 0.5) / cuts);
    std::atomic<bool> cancel{false};
    Clock::time_point t_cut;
    double cpu_cut = 0.0;
    const Clock::time_point t0 = Clock::now();
    std::thread watcher([&] {
      std::this_thread::sleep_until(t0 + offset);
      if (!by_deadline) cancel.store(true);
      t_cut = Clock::now();
      cpu_cut = CpuMs();
    });
    const std::string cut_in =
        by_deadline ? stage(nullptr, t0 + offset) : stage(&cancel, std::nullopt);
    const Clock::time_point t_return = Clock::now();
    const double cpu_return = CpuMs();
    watcher.join();
    if (cut_in.empty()) {
      ++r.finished;
      continue;
    }
    // The stage can see the flag (or the deadline) before the watcher takes its time: then ≈ 0.
    const double ms = std::max(0.0, Ms(t_return - t_cut));
    r.ms.push_back(ms);
    r.cpu_ms.push_back(std::max(0.0, cpu_return - cpu_cut));
    r.where[cut_in].push_back(ms);
  }
  return r;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Max(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

void Report(benchmark::State& state, const Reactions& r) {
  state.counters["threads"] = static_cast<double>(state.range(0));
  state.counters["cut"] = static_cast<double>(r.ms.size());
  state.counters["finished"] = r.finished;
  state.counters["median_ms"] = Median(r.ms);
  state.counters["max_ms"] = Max(r.ms);
  state.counters["median_cpu_ms"] = Median(r.cpu_ms);
  state.counters["max_cpu_ms"] = Max(r.cpu_ms);
  for (const auto& [what, v] : r.where) {
    state.counters["n_" + what] = static_cast<double>(v.size());
    state.counters["max_" + what + "_ms"] = Max(v);
  }
}

// The phase in "... during the DDP at waypoint 12 (feasibility)".
std::string DdpPhase(const std::string& message) {
  const std::size_t open = message.rfind('(');
  const std::size_t close = message.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return "ddp";
  return message.substr(open + 1, close - open - 1);
}

void BM_DdpReaction(benchmark::State& state, double xy, double heading, bool by_deadline) {
  const owb::Problem problem = Analog1(xy, heading);  // 0, 0: the paper lattice
  const owb::NodeChecks checks(problem);
  const Stage stage = [&](const std::atomic<bool>* cancel,
                          std::optional<Clock::time_point> deadline) -> std::string {
    owb::DdpControls c;
    c.threads = static_cast<int>(state.range(0));
    c.cancel = cancel;
    c.deadline = deadline;
    const owb::DdpOutcome out = owb::SolveDdp(problem, checks, c);
    if (out.status == owb::PlanStatus::kOptimal) return "";
    if (out.status != owb::PlanStatus::kCancelled && out.status != owb::PlanStatus::kTimeLimit) {
      std::fprintf(stderr, "cancel_benchmark: unexpected DDP outcome: %s\n", out.message.c_str());
      std::abort();
    }
    return DdpPhase(out.message);
  };
  for (auto _ : state) Report(state, Measure(stage, static_cast<int>(state.range(1)), by_deadline));
}

owb::DdpResult PaperSeed(const owb::Problem& problem) {
  const owb::NodeChecks checks(problem);
  owb::DdpControls c;
  c.threads = 2;
  owb::DdpOutcome out = owb::SolveDdp(problem, checks, c);
  if (out.status != owb::PlanStatus::kOptimal) std::abort();
  return std::move(out.result);
}

void BM_SmoothingReaction(benchmark::State& state, bool by_deadline) {
  // Seeded as in smoothing_scenario_test: the DDP plan of the scenario, smoothed without shadow.
  const owb::DdpResult seed = PaperSeed(Analog1());
  const owb::Problem problem = WithoutShadow(Analog1());
  const Stage stage = [&](const std::atomic<bool>* cancel,
                          std::optional<Clock::time_point> deadline) -> std::string {
    owb::SmoothingControls c;
    c.threads = static_cast<int>(state.range(0));
    c.cancel = cancel;
    c.time_limit_s =
        deadline ? std::chrono::duration<double>(*deadline - Clock::now()).count() : 1e9;
    const owb::SmoothingOutcome out = owb::SmoothTrajectory(problem, seed, c);
    if (out.cancelled || out.time_limit) return "smoothing";
    if (!out.success) std::abort();  // the uncut stage converges on this problem
    return "";
  };
  for (auto _ : state) Report(state, Measure(stage, static_cast<int>(state.range(1)), by_deadline));
}

void BM_PlanReaction(benchmark::State& state, bool by_deadline) {
  const owb::Problem problem = WithoutShadow(Analog1());
  const Stage stage = [&](const std::atomic<bool>* cancel,
                          std::optional<Clock::time_point> deadline) -> std::string {
    owb::PlanControls c;
    c.threads = static_cast<int>(state.range(0));
    c.cancel = cancel;
    c.time_limit_s =
        deadline ? std::max(1e-9, std::chrono::duration<double>(*deadline - Clock::now()).count())
                 : 0.0;
    const owb::PlanResult r = owb::Plan(problem, c);
    const auto has = [&](const char* part) { return r.message.find(part) != std::string::npos; };
    if (has("during the DDP")) return "ddp";
    if (has("cancelled during smoothing") || has("time limit reached during smoothing")) {
      return "smoothing";
    }
    return "";  // not cut (optimal, or ddp_only for another reason)
  };
  for (auto _ : state) Report(state, Measure(stage, static_cast<int>(state.range(1)), by_deadline));
}

void Options(benchmark::internal::Benchmark* b, int cuts, bool one_thread = true) {
  if (one_thread) b->Args({1, cuts});
  b->Args({2, cuts})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_DdpReaction, paper_cancel, 0.0, 0.0, false)->Apply([](auto* b) {
  Options(b, 12);
});
BENCHMARK_CAPTURE(BM_DdpReaction, paper_deadline, 0.0, 0.0, true)->Apply([](auto* b) {
  Options(b, 12);
});
BENCHMARK_CAPTURE(BM_DdpReaction, fine_cancel, 0.05, 0.1, false)->Apply([](auto* b) {
  Options(b, 4, false);
});
BENCHMARK_CAPTURE(BM_DdpReaction, fine_deadline, 0.05, 0.1, true)->Apply([](auto* b) {
  Options(b, 4, false);
});
BENCHMARK_CAPTURE(BM_SmoothingReaction, cancel, false)->Apply([](auto* b) { Options(b, 12); });
BENCHMARK_CAPTURE(BM_SmoothingReaction, deadline, true)->Apply([](auto* b) { Options(b, 12); });
BENCHMARK_CAPTURE(BM_PlanReaction, cancel, false)->Apply([](auto* b) { Options(b, 12); });
BENCHMARK_CAPTURE(BM_PlanReaction, deadline, true)->Apply([](auto* b) { Options(b, 12); });

}  // namespace

BENCHMARK_MAIN();
