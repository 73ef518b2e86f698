// The smoothing stage (problem.md §6) on a 40-waypoint task like the paper's (analog1_paper when
// the scenario file is there, else the same kind of task built in code), seeded by the DDP:
// iterations, time per iteration, share of time in evaluations, for the limited-memory and the
// finite-difference Hessian and 1 / 2 evaluation threads.
//   build/release/bench/smoothing_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"
#include "robot/robot_kinematics.hpp"
#include "smoothing/smoothing.hpp"
#include "smoothing/smoothing_nlp.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

/// 40 waypoints over 39 s: TCP from (1, 0, 1) to (4, 1.5, 0.1) on a minimum-jerk time law, the
/// tool turning from forward and 45° down to straight down above a target on the ground; a
/// low sun behind the rover, a forbidden area near the start, a rock beside the path.
owb::Problem PaperLikeTask() {
  owb::Problem p;
  p.name = "paper_like";
  p.robot = owb::MakeAnalog1Iiwa14();
  for (int i = 0; i < 40; ++i) {
    const double u = i / 39.0;
    const double tau = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
    owb::Waypoint w;
    w.t = i;
    w.p = Eigen::Vector3d(1.0 + 3.0 * tau, 1.5 * tau * tau * (3.0 - 2.0 * tau), 1.0 - 0.9 * tau);
    w.quat = Eigen::Quaterniond(
        Eigen::AngleAxisd(0.75 * kPi + 0.25 * kPi * tau, Eigen::Vector3d::UnitY()));
    w.q3 = 0.0;
    p.task.waypoints.push_back(w);
  }
  p.environment.target = Eigen::Vector3d(4.0, 1.5, 0.0);
  owb::Sun sun;
  sun.azimuth = 250.0 * kPi / 180.0;
  sun.elevation = 25.0 * kPi / 180.0;
  p.environment.sun = sun;
  p.environment.forbidden.polygons = {{{-0.2, -1.4}, {0.6, -1.4}, {0.6, -0.9}, {-0.2, -0.9}}};
  owb::Obstacle rock;
  rock.id = "rock";
  rock.shape = owb::ObstacleShape::kSphere;
  rock.radius = 0.3;
  rock.X_WO.translation() = Eigen::Vector3d(2.5, -0.9, 0.0);
  p.environment.obstacles.push_back(rock);
  p.planner.lattice.region = std::array<double, 4>{-1.5, 4.5, -1.5, 2.5};
  return p;
}

owb::Problem Reference(std::string* name) {
  const std::string path = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/scenario.json";
  owb::Problem p;
  std::string error;
  if (std::ifstream(path).good() && owb::ReadScenarioFile(path, &p, &error)) {
    *name = "analog1_paper";
    return p;
  }
  *name = "paper_like (built in code)";
  return PaperLikeTask();
}

struct Seeded {
  owb::Problem problem;
  owb::DdpResult seed;
  bool ok = false;
};

const Seeded& Fixture() {
  static const Seeded s = [] {
    Seeded f;
    std::string name;
    f.problem = Reference(&name);
    const owb::NodeChecks checks(f.problem);
    owb::DdpControls c;
    c.threads = 2;
    const owb::DdpOutcome out = owb::SolveDdp(f.problem, checks, c);
    f.ok = out.status == owb::PlanStatus::kOptimal;
    f.seed = out.result;
    std::fprintf(stderr, "smoothing_benchmark: %s, %zu waypoints, DDP %s\n", name.c_str(),
                 f.problem.task.waypoints.size(), f.ok ? "optimal" : out.message.c_str());
    if (f.ok && std::getenv("OWB_IPOPT_PRINT") != nullptr) {
      // Diagnosis: the seed's worst bound violation per row kind.
      owb::SmoothingGeometry elastic;
      elastic.elastic_tcp = 10.0;
      const owb::SmoothingNlp nlp(f.problem, f.seed, elastic);
      const int m = nlp.ConstraintCount();
      std::vector<double> g(m), gl(m), gu(m), xl(nlp.VariableCount()), xu(nlp.VariableCount());
      nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
      // Ipopt starts from the seed moved inside the variable bounds: evaluate there.
      std::vector<double> x0 = nlp.StartPoint();
      double worst_bound = 0.0;
      int worst_var = -1;
      for (std::size_t v = 0; v < x0.size(); ++v) {
        const double beyond = std::max(xl[v] - x0[v], x0[v] - xu[v]);
        if (beyond > worst_bound) {
          worst_bound = beyond;
          worst_var = static_cast<int>(v);
        }
        x0[v] = std::clamp(x0[v], xl[v], xu[v]);
      }
      std::fprintf(stderr, "  seed outside the variable bounds by %.3g (variable %d of %d)\n",
                   worst_bound, worst_var, nlp.VariableCount());
      nlp.Constraints(x0.data(), g.data());
      std::array<double, owb::kRowKindCount> worst{};
      std::array<int, owb::kRowKindCount> rows{};
      for (int r = 0; r < m; ++r) {
        const double v = std::max(gl[r] - g[r], g[r] - gu[r]);
        auto& w = worst[static_cast<int>(nlp.KindOfRow(r))];
        w = std::max(w, v);
        ++rows[static_cast<int>(nlp.KindOfRow(r))];
      }
      for (int k = 0; k < owb::kRowKindCount; ++k) {
        std::fprintf(stderr, "  seed violation %-16s %.3g (%d rows without geometry)\n",
                     owb::RowKindName(static_cast<owb::RowKind>(k)), worst[k], rows[k]);
      }
    }
    return f;
  }();
  return s;
}

void BM_Smoothing(benchmark::State& state) {
  const Seeded& f = Fixture();
  if (!f.ok) {
    state.SkipWithError("the DDP found no seed");
    return;
  }
  owb::SmoothingControls c;
  c.hessian = state.range(0) == 0 ? owb::SmoothingHessian::kLimitedMemory
                                  : owb::SmoothingHessian::kFiniteDifference;
  c.threads = static_cast<int>(state.range(1));
  if (const char* e = std::getenv("OWB_IPOPT_PRINT")) c.print_level = std::atoi(e);  // diagnosis
  // range(2) = 0: the same problem and seed with the shadow constraint off in the smoothing
  // (analog1_paper's shadow binds at the last waypoint: this shows what the rest costs).
  owb::Problem problem = f.problem;
  problem.planner.constraints.shadow = state.range(2) != 0;
  owb::SmoothingOutcome out;
  for (auto _ : state) out = owb::SmoothTrajectory(problem, f.seed, c);
  if (std::getenv("OWB_IPOPT_PRINT") != nullptr) {
    std::map<std::string, std::pair<int, const owb::Violation*>> worst;
    for (const owb::Violation& v : out.violations) {
      auto& w = worst[v.constraint];
      ++w.first;
      if (w.second == nullptr ||
          std::abs(v.value - v.limit) > std::abs(w.second->value - w.second->limit)) {
        w.second = &v;
      }
    }
    for (const auto& [name, w] : worst) {
      const owb::Violation& v = *w.second;
      std::fprintf(stderr, "  violation %s x%d, worst t=%.3f %s: %.6g vs %.6g\n", name.c_str(),
                   w.first, v.t, v.detail.c_str(), v.value, v.limit);
    }
  }
  if (std::getenv("OWB_IPOPT_PRINT") != nullptr && !out.smoothed.trajectory.q.empty()) {
    const owb::Q* qs[2] = {&f.seed.trajectory.q.back(), &out.smoothed.trajectory.q.back()};
    for (const owb::Q* q : qs) {
      std::fprintf(stderr, "  last q:");
      for (double v : *q) std::fprintf(stderr, " %.4f", v);
      std::fprintf(stderr, "\n");
    }
  }
  const owb::SmoothingStats& s = out.stats;
  state.SetLabel(out.smoothed.solver.status +
                 (out.success ? " ok" : " FAILED: " + out.smoothed.solver.message));
  state.counters["threads"] = c.threads;
  state.counters["iterations"] = s.iterations;
  state.counters["rounds"] = s.rounds;
  state.counters["ms_per_iter"] = 1e3 * s.time_per_iteration_s;
  state.counters["eval_share"] = s.time_solver_s > 0 ? s.time_evaluations_s / s.time_solver_s : 0.0;
  state.counters["total_s"] = s.time_total_s;
  state.counters["vars"] = s.variables;
  state.counters["rows"] = s.constraints;
  state.counters["jac_nnz"] = s.jacobian_nonzeros;
  state.counters["cost_seed"] = out.seed_cost.total;
  state.counters["cost"] = out.smoothed.cost_continuous.total;
  state.counters["tv"] = out.smoothed.cost_continuous.tv;
  state.counters["snv"] = out.smoothed.cost_continuous.snv;
  state.counters["tv_seed"] = out.seed_cost.tv;
  state.counters["snv_seed"] = out.seed_cost.snv;
}

// range(0): 0 limited-memory, 1 finite-difference Hessian; range(1): evaluation threads;
// range(2): shadow constraint on (1) or off (0).
BENCHMARK(BM_Smoothing)
    ->ArgNames({"fd_hessian", "threads", "shadow"})
    ->Args({0, 1, 1})
    ->Args({0, 2, 1})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
