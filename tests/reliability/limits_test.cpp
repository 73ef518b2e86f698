// Resource limits of issue 8 item 3 that a scenario can push to the extreme: the base-move
// stencil (BuildStencil converted floor(v_max·Δt/Δx) to int32 unclamped: a huge base speed or
// interval, or a tiny step, was undefined behaviour and an unbounded loop), the stencils in the
// memory estimate, and a lattice step so small that the estimate itself must not enumerate it.
// Plan() is called on problems that bypass the reader where the reader would refuse first.
#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

#include "ddp/lattice.hpp"
#include "ddp/lattice_estimate.hpp"
#include "reliability_support.hpp"

namespace owb::reliability {
namespace {

Problem Line(const std::vector<double>& times) {
  Problem p;
  Read(LineScenario(times), &p);
  return p;
}

TEST(StencilRadius, ClampedToTheRegionSpanBeforeTheIntConversion) {
  Problem p = Line({0.0, 1.0, 2.0});
  const Lattice lat = MakeLattice(p);
  const std::int32_t span = std::max(lat.k_max - lat.k_min, lat.l_max - lat.l_min);
  ASSERT_GT(span, 0);
  BaseRules rules = MakeBaseRules(p);
  rules.v_max = 0.3;
  EXPECT_EQ(StencilRadius(lat, rules, 1.0), 1);  // floor(0.3 / 0.2)
  EXPECT_EQ(StencilRadius(lat, rules, 0.5), 0);
  for (const double v : {1e3, 1e12, 1e300, std::numeric_limits<double>::infinity()}) {
    rules.v_max = v;
    EXPECT_EQ(StencilRadius(lat, rules, 1.0), span) << "v_max " << v;
    EXPECT_EQ(StencilRadius(lat, rules, 1e9), span) << "v_max " << v << ", dt 1e9 s";
  }
  rules.v_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(StencilRadius(lat, rules, 1.0), 0);
}

TEST(StencilRadius, HugeSpeedBuildsTheStencilOfAnUnboundedSpeed) {
  // Every displacement inside the region is reachable both at 1e3 m/s and at 1e12 m/s: the
  // stencils must be the same (before the clamp, 1e12·1/0.2 became INT32_MIN: one move).
  Problem p = Line({0.0, 1.0, 2.0});
  const Lattice lat = MakeLattice(p);
  BaseRules rules = MakeBaseRules(p);
  rules.v_max = 1e3;
  const Stencil fast = BuildStencil(lat, rules, 1.0);
  rules.v_max = 1e12;
  const Stencil huge = BuildStencil(lat, rules, 1.0);
  ASSERT_EQ(fast.into.size(), huge.into.size());
  std::size_t entries = 0;
  for (std::size_t m = 0; m < fast.into.size(); ++m) {
    ASSERT_EQ(fast.into[m].size(), huge.into[m].size()) << "heading " << m;
    for (std::size_t e = 0; e < fast.into[m].size(); ++e) {
      EXPECT_EQ(fast.into[m][e].dk, huge.into[m][e].dk);
      EXPECT_EQ(fast.into[m][e].dl, huge.into[m][e].dl);
      EXPECT_EQ(fast.into[m][e].m_src, huge.into[m][e].m_src);
    }
    entries += huge.into[m].size();
  }
  // The bound of the memory estimate holds.
  EXPECT_LE(static_cast<std::int64_t>(entries), StencilEntriesBound(lat, rules, 1.0));
  EXPECT_GT(entries, 0u);
}

TEST(StencilRadius, HugeSpeedPlansAsAnUnboundedBase) {
  Problem fast = Line({0.0, 1.0, 2.0, 3.0});
  Problem huge = fast;
  fast.robot.base.v_max = 1e3;
  huge.robot.base.v_max = 1e12;
  const PlanResult a = Plan(fast, Threads(1));
  const PlanResult b = Plan(huge, Threads(1));
  ASSERT_EQ(a.status, PlanStatus::kDdpOnly) << a.message;
  ASSERT_EQ(b.status, a.status) << b.message;
  EXPECT_EQ(b.ddp.cost.total, a.ddp.cost.total);
  ASSERT_EQ(b.ddp.trajectory.q.size(), a.ddp.trajectory.q.size());
  for (std::size_t i = 0; i < a.ddp.trajectory.q.size(); ++i) {
    EXPECT_EQ(b.ddp.trajectory.q[i], a.ddp.trajectory.q[i]) << "waypoint " << i;
  }
  ExpectSound(huge, b, "v_max 1e12 m/s");
}

TEST(MemoryBudget, CountsTheStencils) {
  // A base speed that reaches across the region makes the stencil the largest part of the
  // estimate; a budget between the layers' share and the total refuses it with the stencil
  // named, a budget above the total plans.
  nlohmann::json j = LineScenario({0.0, 1.0, 2.0});
  j["planner"]["lattice"]["region"] = {{"x", {-5.0, 5.0}}, {"y", {-5.0, 5.0}}};  // 50 cells
  Problem p;
  Read(j, &p);
  p.robot.base.v_max = 1e3;
  const LatticeEstimate e = EstimateLattice(p);
  ASSERT_TRUE(e.enumerated);
  const std::int64_t stencil_bytes =
      e.stencil_entries * static_cast<std::int64_t>(sizeof(StencilEntry));
  ASSERT_GT(stencil_bytes, e.peak_bytes / 2) << "the stencil must dominate this estimate";
  const double mib = 1024.0 * 1024.0;
  p.planner.memory_budget_mb =
      (static_cast<double>(e.peak_bytes) - 0.5 * static_cast<double>(stencil_bytes)) / mib;
  const PlanResult refused = Plan(p, Threads(1));
  EXPECT_EQ(refused.status, PlanStatus::kInvalidInput);
  EXPECT_NE(refused.message.find("base-move stencils of up to " +
                                 std::to_string(e.stencil_entries) + " moves"),
            std::string::npos)
      << refused.message;
  EXPECT_FALSE(refused.has_ddp);
  p.planner.memory_budget_mb = static_cast<double>(e.peak_bytes) / mib + 1.0;
  const PlanResult planned = Plan(p, Threads(1));
  EXPECT_EQ(planned.status, PlanStatus::kDdpOnly) << planned.message;
}

TEST(MemoryBudget, TinyStepIsRefusedWithoutEnumeratingTheLattice) {
  // The reader refuses such a step itself; Plan() on a Problem built in code must too, without
  // first enumerating ~1e13 candidate poses (which allocated their marks and never ended).
  Problem p = Line({0.0, 1.0, 2.0});
  p.planner.lattice.xy_step = 1e-6;
  const LatticeEstimate e = EstimateLattice(p);
  EXPECT_FALSE(e.enumerated);
  EXPECT_EQ(e.peak_bytes, std::numeric_limits<std::int64_t>::max());
  const PlanResult r = Plan(p, Threads(1));
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("far beyond the memory budget"), std::string::npos) << r.message;
  // The same step through the reader: its own message.
  nlohmann::json j = LineScenario({0.0, 1.0, 2.0});
  j["planner"]["lattice"]["xy_step"] = 1e-6;
  Problem q;
  std::string error;
  EXPECT_FALSE(ReadScenarioString(j.dump(), "", &q, &error));
  EXPECT_EQ(error.rfind("planner.lattice: lattice too large", 0), 0u) << error;
}

}  // namespace
}  // namespace owb::reliability
