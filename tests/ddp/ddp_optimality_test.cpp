// The DP is optimal on its lattice: on tiny lattices with acceleration limits off, an
// exhaustive search over every feasible node sequence finds the same optimal cost as the DP,
// and nothing cheaper. The exhaustive search uses only the layers' feasible nodes and its own
// transition test (EvaluateMove + arm velocity limits), none of the stencil/grid/relaxation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "cost/trajectory_cost.hpp"
#include "ddp/ddp_solver.hpp"
#include "ddp/feasibility.hpp"
#include "ddp/lattice.hpp"
#include "ddp/node_checks.hpp"
#include "parallel/executor.hpp"
#include "tiny_problems.hpp"

namespace owb {
namespace {

struct Node {
  double x, y, h;
  kern::ArmQ q;
};

std::vector<std::vector<Node>> FeasibleLayers(const Problem& problem, const NodeChecks& checks) {
  const Lattice lattice = MakeLattice(problem);
  const Executor exec(1);
  LayerScratch scratch;
  scratch.check_data.push_back(checks.MakeData());
  std::vector<std::vector<Node>> layers;
  const int n = static_cast<int>(problem.task.waypoints.size());
  for (int i = 0; i < n; ++i) {
    LayerSpec spec;
    spec.waypoint = i;
    spec.last = i == n - 1;
    spec.weight = 1.0;
    SetCandidates(problem, lattice, spec, &scratch);
    SolveLayerIk(problem, spec, exec, &scratch);
    Layer layer;
    LayerDiagnostics diag;
    CheckLayerNodes(problem, checks, spec, exec, &scratch, &layer, &diag);
    std::vector<Node> nodes;
    for (int k = 0; k < layer.size(); ++k) {
      const int p = layer.pose[k];
      Node nd{layer.poses.x[p], layer.poses.y[p], layer.poses.h[p], {}};
      for (int j = 0; j < 7; ++j) nd.q[j] = layer.q[j][k];
      nodes.push_back(nd);
    }
    layers.push_back(std::move(nodes));
  }
  return layers;
}

bool TransitionOk(const Problem& problem, const BaseRules& rules, const Node& a, const Node& b,
                  double dt) {
  if (!EvaluateMove(rules, a.x, a.y, a.h, b.x, b.y, b.h, dt).admissible) return false;
  if (!problem.planner.constraints.velocity) return true;
  for (int j = 0; j < 7; ++j) {
    const double lim = problem.robot.joints[j].v_max * dt;
    if (std::abs(b.q[j] - a.q[j]) > lim * (1 + 1e-9) + 1e-12) return false;
  }
  return true;
}

struct Exhaustive {
  double best = INFINITY;
  std::int64_t sequences = 0;
};

Exhaustive SearchAll(const Problem& problem, const std::vector<std::vector<Node>>& layers) {
  const BaseRules rules = MakeBaseRules(problem);
  Exhaustive ex;
  const int n = static_cast<int>(layers.size());
  std::vector<const Node*> seq(n);
  Trajectory traj;
  traj.t.resize(n);
  traj.q.resize(n);
  for (int i = 0; i < n; ++i) traj.t[i] = problem.task.waypoints[i].t;
  std::function<void(int)> dfs = [&](int i) {
    if (i == n) {
      for (int k = 0; k < n; ++k) {
        traj.q[k] = {seq[k]->x,    seq[k]->y,    seq[k]->h,    seq[k]->q[0], seq[k]->q[1],
                     seq[k]->q[2], seq[k]->q[3], seq[k]->q[4], seq[k]->q[5], seq[k]->q[6]};
      }
      ex.best = std::min(ex.best, DiscreteCost(problem, traj).total);
      ++ex.sequences;
      return;
    }
    for (const Node& nd : layers[i]) {
      if (i > 0 && !TransitionOk(problem, rules, *seq[i - 1], nd, traj.t[i] - traj.t[i - 1])) {
        continue;
      }
      seq[i] = &nd;
      dfs(i + 1);
    }
  };
  dfs(0);
  return ex;
}

void ExpectDpOptimal(const Problem& problem, std::int64_t min_sequences = 100) {
  const NodeChecks checks(problem);
  const auto layers = FeasibleLayers(problem, checks);
  const Exhaustive ex = SearchAll(problem, layers);
  std::string sizes;
  for (const auto& l : layers) sizes += std::to_string(l.size()) + " ";
  ASSERT_GE(ex.sequences, min_sequences)
      << "the test case must have a real choice; layer sizes " << sizes;
  std::printf("exhaustive: %lld feasible sequences, optimum %.12f\n",
              static_cast<long long>(ex.sequences), ex.best);
  for (int threads : {1, 2}) {
    DdpControls controls;
    controls.threads = threads;
    const DdpOutcome out = SolveDdp(problem, checks, controls);
    ASSERT_EQ(out.status, PlanStatus::kOptimal) << out.message;
    EXPECT_NEAR(out.dp_cost, ex.best, 1e-12 * std::max(1.0, ex.best))
        << "exhaustive over " << ex.sequences << " sequences";
    // The returned trajectory's recomputed discrete cost equals the DP's accumulated value.
    EXPECT_NEAR(out.result.cost.total, out.dp_cost, 1e-9 * out.dp_cost);
  }
}

TEST(DdpOptimality, TurnInPlaceUniformTimes) {
  ExpectDpOptimal(test::TinyLine({0.0, 1.0, 2.0, 3.0}));
}

TEST(DdpOptimality, TurnInPlaceUnevenTimesAndLowSigma) {
  Problem p = test::TinyLine({0.0, 1.0, 2.5, 3.0});
  p.planner.sigma = 0.3;
  ExpectDpOptimal(p);
}

TEST(DdpOptimality, ArcModelWithoutReverse) {
  Problem p = test::TinyLine({0.0, 1.5, 3.0, 4.5}, 0.15);
  p.planner.base_motion = BaseMotion::kArc;
  p.planner.allow_reverse = false;
  ExpectDpOptimal(p);
}

TEST(DdpOptimality, StartBaseOffLattice) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0, 3.0});
  // Off the lattice in position, on a lattice heading (turn_in_place can only leave an
  // off-lattice position by translating along its heading).
  p.task.start_base = BasePose2{-0.17, 0.07, 0.0};
  ExpectDpOptimal(p, 5);
}

TEST(DdpOptimality, HolonomicWithoutRollingAndBaseLimits) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0});
  p.planner.constraints.rolling = false;
  p.planner.constraints.base_limits = false;
  ExpectDpOptimal(p);
}

TEST(DdpOptimality, FinerLatticeFiveWaypoints) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0, 3.0, 4.0});
  p.planner.lattice.xy_step = 0.1;
  ExpectDpOptimal(p);
}

TEST(DdpDeterminism, SameBitsForOneAndTwoThreads) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0, 3.0, 4.0, 5.0});
  p.planner.lattice.xy_step = 0.1;
  p.planner.lattice.heading_step = 0.4;
  p.planner.constraints.acceleration = true;
  const NodeChecks checks(p);
  DdpControls c1;
  c1.threads = 1;
  DdpControls c2;
  c2.threads = 2;
  const DdpOutcome a = SolveDdp(p, checks, c1);
  const DdpOutcome b = SolveDdp(p, checks, c2);
  ASSERT_EQ(a.status, PlanStatus::kOptimal) << a.message;
  ASSERT_EQ(b.status, PlanStatus::kOptimal);
  EXPECT_EQ(a.dp_cost, b.dp_cost);
  EXPECT_EQ(a.result.trajectory.q, b.result.trajectory.q);
  EXPECT_EQ(a.result.ik_branch, b.result.ik_branch);
  EXPECT_EQ(a.stats.transitions, b.stats.transitions);
  EXPECT_EQ(a.stats.nodes, b.stats.nodes);
}

}  // namespace
}  // namespace owb
