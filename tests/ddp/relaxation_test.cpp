// The fast relaxation (stencil, grid, path tests hoisted per target pose, the acceleration test
// skipped where the velocity limits imply it; 1 and 2 threads) equals its serial reference
// RelaxReference (every pose pair through EvaluateMove, the full scalar pair test) bit for bit:
// best cost, predecessor, arm velocity, base speed and rate of every node, and the transition
// count, on every interval of the layers built from a scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>

#include "ddp/feasibility.hpp"
#include "ddp/lattice.hpp"
#include "ddp/layer.hpp"
#include "ddp/relaxation.hpp"
#include "parallel/executor.hpp"
#include "parallel/stop_token.hpp"
#include "tiny_problems.hpp"

namespace owb {
namespace {

// analog1_paper on the 0.2 m / 0.4 rad lattice (forbidden path, every limit).
Problem Analog1Coarse() {
  Problem p = test::LoadScenario("analog1_paper");
  p.planner.lattice.xy_step = 0.2;
  p.planner.lattice.heading_step = 0.4;
  p.planner.rolling_tolerance.reset();
  return p;
}

void ExpectSameNodes(const Layer& a, const Layer& b, int waypoint) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.best, b.best) << "waypoint " << waypoint;
  EXPECT_EQ(a.pred, b.pred) << "waypoint " << waypoint;
  for (int j = 0; j < kern::kArmDof; ++j) EXPECT_EQ(a.qd[j], b.qd[j]) << "waypoint " << waypoint;
  EXPECT_EQ(a.base_speed, b.base_speed) << "waypoint " << waypoint;
  EXPECT_EQ(a.base_rate, b.base_rate) << "waypoint " << waypoint;
}

// Builds the layers of `p` one after the other; relaxes each with Relax at 1 and 2 threads and
// with RelaxReference, and compares. Returns the reachable nodes of the last layer; `bounded`
// gets the pairs Relax decided by its cost bound (the reference has none).
int ExpectRelaxEqualsReference(const Problem& p, int max_waypoints = 1000,
                               std::int64_t* bounded = nullptr) {
  const NodeChecks checks(p);
  const Lattice lattice = MakeLattice(p);
  const BaseRules base_rules = MakeBaseRules(p);
  const Executor serial(1);
  const Executor parallel(2);
  const StopToken stop(nullptr, std::nullopt);
  LayerScratch scratch;
  scratch.check_data.push_back(checks.MakeData());
  RelaxScratch relax_scratch;
  std::map<double, Stencil> stencils;
  PoseGrid grid;
  const int n = std::min(max_waypoints, static_cast<int>(p.task.waypoints.size()));
  Layer prev;
  int reachable = 0;
  for (int i = 0; i < n; ++i) {
    LayerSpec spec;
    spec.waypoint = i;
    spec.last = i == static_cast<int>(p.task.waypoints.size()) - 1;
    spec.weight = 1.0;
    SetCandidates(p, lattice, spec, &scratch);
    SolveLayerIk(p, spec, serial, &scratch);
    Layer layer;
    LayerDiagnostics diag;
    CheckLayerNodes(p, checks, spec, serial, &scratch, &layer, &diag);
    if (i == 0) {
      for (int k = 0; k < layer.size(); ++k) layer.best[k] = layer.node_cost[k];
    } else {
      const IntervalRules rules = MakeIntervalRules(p, i);
      auto it = stencils.find(rules.dt);
      if (it == stencils.end()) {
        it = stencils.emplace(rules.dt, BuildStencil(lattice, base_rules, rules.dt)).first;
      }
      grid.Build(prev.poses, lattice.n_headings);
      Layer reference = layer;
      Layer two = layer;
      const RelaxStats rs = RelaxReference(rules, prev, checks, &reference);
      const RelaxStats s1 =
          Relax(rules, it->second, prev, grid, checks, serial, stop, &relax_scratch, &layer);
      const RelaxStats s2 =
          Relax(rules, it->second, prev, grid, checks, parallel, stop, &relax_scratch, &two);
      EXPECT_EQ(s1.transitions, rs.transitions) << "waypoint " << i;
      EXPECT_EQ(s2.transitions, rs.transitions) << "waypoint " << i;
      EXPECT_EQ(rs.bounded, 0) << "waypoint " << i;
      EXPECT_EQ(s2.bounded, s1.bounded) << "waypoint " << i;
      EXPECT_LE(s1.bounded, s1.transitions) << "waypoint " << i;
      if (bounded != nullptr) *bounded += s1.bounded;
      ExpectSameNodes(layer, reference, i);
      ExpectSameNodes(two, reference, i);
    }
    reachable = 0;
    for (int k = 0; k < layer.size(); ++k) reachable += layer.best[k] < kUnreachable ? 1 : 0;
    if (reachable == 0) break;
    prev = std::move(layer);
  }
  return reachable;
}

TEST(RelaxMatchesReference, Analog1CoarseWithAcceleration) {
  std::int64_t bounded = 0;
  EXPECT_GT(ExpectRelaxEqualsReference(Analog1Coarse(), 14, &bounded), 0);
  EXPECT_GT(bounded, 0);  // the comparison covers the cost bound
}

// Acceleration limits of 2 rad/s², below a5–a7's velocity limits (2.27–2.36 rad/s over the
// 1 s steps): the velocity limits never imply them, so the pair test always runs the full
// acceleration test (with the analog1 limits above it always takes the shortcut).
TEST(RelaxMatchesReference, Analog1CoarseWithTightAcceleration) {
  Problem p = Analog1Coarse();
  for (auto& joint : p.robot.joints) joint.a_max = 2.0;
  EXPECT_GT(ExpectRelaxEqualsReference(p, 14), 0);
}

TEST(RelaxMatchesReference, Analog1CoarseWithoutAcceleration) {
  Problem p = Analog1Coarse();
  p.planner.constraints.acceleration = false;
  std::int64_t bounded = 0;
  EXPECT_GT(ExpectRelaxEqualsReference(p, 14, &bounded), 0);
  EXPECT_GT(bounded, 0);
}

TEST(RelaxMatchesReference, Analog1CoarseArcWithBaseAcceleration) {
  Problem p = Analog1Coarse();
  p.planner.base_motion = BaseMotion::kArc;
  p.planner.base_acceleration = true;
  EXPECT_GT(ExpectRelaxEqualsReference(p, 14), 0);
}

TEST(RelaxMatchesReference, WithoutVelocityLimits) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0, 3.0});
  p.planner.lattice.xy_step = 0.1;
  p.planner.constraints.velocity = false;
  EXPECT_GT(ExpectRelaxEqualsReference(p), 0);
}

TEST(RelaxMatchesReference, OffLatticeStart) {
  EXPECT_GT(ExpectRelaxEqualsReference(test::LoadScenario("straight_line")), 0);
}

TEST(RelaxMatchesReference, DenseWithoutBaseLimits) {
  Problem p = test::TinyLine({0.0, 1.0, 2.0});
  p.planner.constraints.base_limits = false;
  p.planner.constraints.acceleration = true;
  EXPECT_GT(ExpectRelaxEqualsReference(p), 0);
}

// An exact tie between two source nodes where the higher-index one has the lower bound, so the
// bounded visit meets it first: the tie must still go to the lower index, as in the reference.
// Hand-made layers on TinyLine's lattice (Δx = 0.2 m, σ = 0.5 so that 1 − σ is exact, Δt = 1 s):
// target pose T = (1, 0, 0) with one node at q = 0; source node 0 at (0, 0, 0), q = 0, best 1,
// reaches T by a translation (cost 1 + ½·snv, which is also its bound); source node 1 at T itself
// (a stay, snv = 0), q₀ = 0.5, best chosen so that its cost ½·0.25 higher lands on the same bits.
// A bound test that skipped ties (>= instead of >) would return node 1.
TEST(RelaxBound, ExactTieGoesToTheLowerSourceNodeWhateverTheVisitOrder) {
  Problem p = test::TinyLine({0.0, 1.0});
  p.planner.sigma = 0.5;
  const Lattice lattice = MakeLattice(p);
  const IntervalRules rules = MakeIntervalRules(p, 1);
  ASSERT_EQ(rules.dt, 1.0);
  const Stencil stencil = BuildStencil(lattice, MakeBaseRules(p), rules.dt);
  double snv = -1.0;
  for (const StencilEntry& en : stencil.into[0]) {
    if (en.dk == 1 && en.dl == 0 && en.m_src == 0) snv = en.snv;
  }
  ASSERT_GT(snv, 0.0) << "no translation (1, 0) into heading 0 in the stencil";
  ASSERT_GE(rules.v_lim[0], 0.5);

  const auto make_poses = [&](const std::vector<LatticePose>& poses, Layer* layer) {
    for (const LatticePose& lp : poses) {
      layer->poses.lattice.push_back(lp);
      layer->poses.x.push_back(lattice.X(lp.k));
      layer->poses.y.push_back(lattice.Y(lp.l));
      layer->poses.h.push_back(lattice.Heading(lp.m));
      layer->poses.first.push_back(static_cast<std::int32_t>(layer->poses.first.size()));
    }
    layer->poses.first.push_back(static_cast<std::int32_t>(poses.size()));  // one node per pose
    layer->Resize(static_cast<int>(poses.size()));
    for (int n = 0; n < layer->size(); ++n) {
      layer->pose[n] = n;
      layer->branch[n] = 0;
      for (int j = 0; j < kern::kArmDof; ++j) layer->q[j][n] = 0.0;
      layer->node_cost[n] = 0.0;
    }
  };
  Layer src;
  src.waypoint = 0;
  make_poses({{0, 0, 0}, {1, 0, 0}}, &src);
  src.q[0][1] = 0.5;
  const double w = 1.0 - p.planner.sigma;
  const double c0 = 1.0 + w * (0.0 * 1.0 + snv);  // the pair cost of node 0, as Relax adds it
  src.best[0] = 1.0;
  src.best[1] = c0 - w * 0.25;
  ASSERT_EQ(src.best[1] + w * (0.25 * 1.0 + 0.0), c0) << "the construction must tie exactly";
  ASSERT_LT(src.best[1], c0) << "node 1's bound must be the lower one";

  Layer dst;
  dst.waypoint = 1;
  make_poses({{1, 0, 0}}, &dst);
  Layer reference = dst;

  PoseGrid grid;
  grid.Build(src.poses, lattice.n_headings);
  const NodeChecks checks(p);
  const Executor serial(1);
  const StopToken stop(nullptr, std::nullopt);
  RelaxScratch scratch;
  const RelaxStats st = Relax(rules, stencil, src, grid, checks, serial, stop, &scratch, &dst);
  const RelaxStats rs = RelaxReference(rules, src, checks, &reference);
  EXPECT_EQ(st.transitions, 2);
  EXPECT_EQ(rs.transitions, 2);
  EXPECT_EQ(reference.pred[0], 0);
  EXPECT_EQ(dst.pred[0], 0);
  EXPECT_EQ(dst.best[0], c0);
  ExpectSameNodes(dst, reference, 1);
}

// The candidate enumeration (headings marked per cell, read out in order) equals the plain
// one: every heading's annulus cells, sorted by (k, l, m).
TEST(EnumerateCandidates, EqualsSortedPerHeadingAnnuli) {
  for (const double xy : {0.05, 0.1, 0.2}) {
    Problem p = test::LoadScenario("analog1_paper");
    p.planner.lattice.xy_step = xy;
    p.planner.lattice.heading_step = 2.0 * xy;
    const Lattice lattice = MakeLattice(p);
    const kern::SrsArm arm = p.robot.Arm();
    for (int i = 0; i < static_cast<int>(p.task.waypoints.size()); i += 13) {
      std::vector<LatticePose> got;
      EnumerateCandidates(p, lattice, i, &got);
      // Reference: the reach annulus test of every region pose (lattice.cpp's rule).
      const Waypoint& wp = p.task.waypoints[i];
      const Eigen::Vector3d p_WW = wp.p - (p.robot.tool_length + arm.d_wf) *
                                              (wp.quat.normalized().toRotationMatrix().col(2));
      const Eigen::Vector3d c_B =
          p.robot.X_BM.translation() + p.robot.X_BM.linear() * Eigen::Vector3d(0.0, 0.0, arm.d_bs);
      const double q4 = std::max(std::abs(arm.q_min[3]), std::abs(arm.q_max[3]));
      const double r_lo = std::sqrt(arm.d_se * arm.d_se + arm.d_ew * arm.d_ew +
                                    2.0 * arm.d_se * arm.d_ew * std::cos(q4));
      const double r_hi = arm.d_se + arm.d_ew;
      const double dz = p_WW.z() - c_B.z();
      const double hi2 = (r_hi + 1e-6) * (r_hi + 1e-6) - dz * dz;
      const double lo = std::max(0.0, r_lo - 1e-6);
      const double lo2 = lo * lo - dz * dz;
      std::vector<LatticePose> want;
      for (std::int32_t k = lattice.k_min; k <= lattice.k_max; ++k) {
        for (std::int32_t l = lattice.l_min; l <= lattice.l_max; ++l) {
          for (std::int32_t m = 0; m < lattice.n_headings; ++m) {
            const double h = lattice.Heading(m);
            const double cx = p_WW.x() - (std::cos(h) * c_B.x() - std::sin(h) * c_B.y());
            const double cy = p_WW.y() - (std::sin(h) * c_B.x() + std::cos(h) * c_B.y());
            const double ex = lattice.X(k) - cx;
            const double ey = lattice.Y(l) - cy;
            const double r2 = ex * ex + ey * ey;
            if (r2 <= hi2 && r2 >= lo2) want.push_back({k, l, m});
          }
        }
      }
      ASSERT_EQ(got.size(), want.size()) << "xy " << xy << " waypoint " << i;
      for (std::size_t n = 0; n < got.size(); ++n) {
        ASSERT_TRUE(got[n].k == want[n].k && got[n].l == want[n].l && got[n].m == want[n].m)
            << "xy " << xy << " waypoint " << i << " candidate " << n;
      }
    }
  }
}

}  // namespace
}  // namespace owb
