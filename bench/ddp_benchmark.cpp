// The DDP stage on analog1_paper over lattice resolutions × threads (issue 4): nodes,
// transitions, ns per transition (per core), time per phase (wall and process CPU), peak heap.
// The load average at the start is printed in the context (the machine is shared: wall times
// and thread scaling taken under load are unreliable; the CPU-time columns much less so).
//   build/release/bench/ddp_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"
#include "memory_counter.hpp"

namespace {

owb::Problem LoadReference(double xy, double heading) {
  owb::Problem p;
  std::string error;
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/scenario.json";
  if (!owb::ReadScenarioFile(path, &p, &error)) {
    std::fprintf(stderr, "ddp_benchmark: %s\n", error.c_str());
    std::abort();
  }
  p.planner.lattice.xy_step = xy;
  p.planner.lattice.heading_step = heading;
  p.planner.rolling_tolerance.reset();  // half a cell of this lattice
  return p;
}

void BM_Ddp(benchmark::State& state, double xy, double heading) {
  const owb::Problem problem = LoadReference(xy, heading);
  const int threads = static_cast<int>(state.range(0));
  owb::DdpOutcome out;
  std::int64_t peak = 0;
  for (auto _ : state) {
    owb::bench::ResetPeak();
    const owb::NodeChecks checks(problem);
    owb::DdpControls controls;
    controls.threads = threads;
    out = owb::SolveDdp(problem, checks, controls);
    peak = std::max(peak, owb::bench::PeakBytesSinceReset());
    if (out.status != owb::PlanStatus::kOptimal) {
      state.SkipWithError(out.message.c_str());
      break;
    }
  }
  const auto& t = out.stats.time_s;
  state.counters["threads"] = threads;
  state.counters["nodes"] = static_cast<double>(out.stats.nodes);
  state.counters["transitions"] = static_cast<double>(out.stats.transitions);
  state.counters["bounded_frac"] = out.stats.transitions > 0
                                       ? static_cast<double>(out.transitions_bounded) /
                                             static_cast<double>(out.stats.transitions)
                                       : 0.0;
  state.counters["ik_s"] = t.ik;
  state.counters["feas_s"] = t.feasibility;
  state.counters["relax_s"] = t.relaxation;
  state.counters["ns_per_trans_core"] =
      out.stats.transitions > 0
          ? t.relaxation * 1e9 * threads / static_cast<double>(out.stats.transitions)
          : 0.0;
  // Process CPU time of the relaxation per transition: ns per transition per core whatever
  // the load (the wall-time column above multiplies wall time by the thread count).
  state.counters["relax_cpu_s"] = out.cpu_s.relaxation;
  state.counters["ns_per_trans_cpu"] =
      out.stats.transitions > 0
          ? out.cpu_s.relaxation * 1e9 / static_cast<double>(out.stats.transitions)
          : 0.0;
  state.counters["ddp_cpu_s"] = out.cpu_s.total;
  // The serial part of the DDP (wall time outside the parallel loops) and its share: at 1
  // thread, 1/(f + (1-f)/2) bounds the 2-thread speed-up whatever the load.
  state.counters["serial_s"] = t.total - out.parallel_wall_s;
  state.counters["serial_frac"] = t.total > 0.0 ? (t.total - out.parallel_wall_s) / t.total : 0.0;
  state.counters["narrow_calls"] = static_cast<double>(out.stats.narrow_phase_calls);
  state.counters["peak_MiB"] = static_cast<double>(peak) / (1024.0 * 1024.0);
  state.counters["cost"] = out.dp_cost;
}

BENCHMARK_CAPTURE(BM_Ddp, lattice_0p2_0p4, 0.2, 0.4)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Ddp, lattice_0p1_0p2, 0.1, 0.2)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Ddp, lattice_0p05_0p1, 0.05, 0.1)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  std::ifstream load("/proc/loadavg");
  std::string one, five, fifteen;
  if (load >> one >> five >> fifteen) {
    benchmark::AddCustomContext("load_average", one + " " + five + " " + fifteen);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
