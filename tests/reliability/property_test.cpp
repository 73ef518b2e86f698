// Property test of issue 8 item 4 over seeded random small scenarios: a straight or curved TCP
// path near the rover on the tiny lattice, random spheres and boxes around it, smoothing on for
// half of them. For every seed: no crash and no NaN, a plan reported optimal passes the
// independent checker (CheckPlanResult), a DDP trajectory meets every constraint at the
// waypoints, a ddp_only result carries the checker's verdict (ExpectSound), and 1 and 2 threads
// give the same result bit for bit.
// The generator is std::mt19937_64 with explicitly computed uniforms (no <random> distributions,
// whose output differs between standard libraries), so a seed names one scenario everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "reliability_support.hpp"

namespace owb::reliability {
namespace {

constexpr int kSeeds = 80;

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }
  bool Coin() { return (engine_() >> 63) != 0; }

 private:
  std::mt19937_64 engine_;
};

nlohmann::json RandomScenario(std::uint64_t seed) {
  Rng rng(seed);
  nlohmann::json j = TinyScenario();
  j["name"] = "property_" + std::to_string(seed);
  const int n = rng.Coin() ? 3 : 4;
  Eigen::Vector3d p(rng.Uniform(0.85, 1.15), rng.Uniform(-0.15, 0.15), rng.Uniform(0.5, 1.0));
  double heading = rng.Uniform(-3.14159, 3.14159);
  const double step = rng.Uniform(0.0, 0.12);  // m per waypoint; 0: a stationary task
  const double turn = rng.Coin() ? 0.0 : rng.Uniform(-0.8, 0.8);  // rad per waypoint: a curve
  const double climb = rng.Uniform(-0.05, 0.05);
  const double q3 = rng.Uniform(-0.3, 0.3);
  double yaw = rng.Uniform(-0.5, 0.5);  // TCP rotation about the vertical, changing along the path
  const double yaw_rate = rng.Uniform(-0.2, 0.2);
  for (int i = 0; i < n; ++i) {
    const Eigen::Quaterniond quat =
        Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())) *
        Eigen::Quaterniond(0.0, 0.0, 1.0, 0.0);
    j["task"]["waypoints"].push_back(WaypointJson(static_cast<double>(i), p, quat, q3));
    p += Eigen::Vector3d(step * std::cos(heading), step * std::sin(heading), climb);
    heading += turn;
    yaw += yaw_rate;
  }
  nlohmann::json obstacles = nlohmann::json::array();
  const int n_obstacles = static_cast<int>(rng.Uniform(0.0, 4.0));
  for (int k = 0; k < n_obstacles; ++k) {
    const Eigen::Vector3d c(rng.Uniform(-0.6, 1.6), rng.Uniform(-0.9, 0.9), rng.Uniform(0.0, 1.2));
    // Appended, not "o" + std::to_string(k): GCC 12 at -O3 warns -Wrestrict about that
    // (a false positive), which breaks the release preset under -Werror.
    std::string id = "o";
    id += std::to_string(k);
    nlohmann::json o = {{"id", id}, {"p", {c.x(), c.y(), c.z()}}};
    if (rng.Coin()) {
      o["shape"] = "sphere";
      o["radius"] = rng.Uniform(0.05, 0.25);
    } else {
      o["shape"] = "box";
      o["size"] = {rng.Uniform(0.05, 0.4), rng.Uniform(0.05, 0.4), rng.Uniform(0.05, 0.4)};
    }
    obstacles.push_back(o);
  }
  if (!obstacles.empty()) j["environment"]["obstacles"] = obstacles;
  j["planner"]["smoothing"]["enabled"] = rng.Coin();
  return j;
}

void ExpectSameTrajectory(const Trajectory& a, const Trajectory& b, const char* which) {
  EXPECT_EQ(a.t, b.t) << which;
  EXPECT_EQ(a.q, b.q) << which;
  EXPECT_EQ(a.qd, b.qd) << which;
  EXPECT_EQ(a.qdd, b.qdd) << which;
}

void ExpectSameCost(const Cost& a, const Cost& b, const char* which) {
  EXPECT_EQ(a.total, b.total) << which;
  EXPECT_EQ(a.tv, b.tv) << which;
  EXPECT_EQ(a.snv, b.snv) << which;
}

TEST(RandomScenarios, SoundAndThreadIndependent) {
  int planned = 0;
  int optimal = 0;
  int ddp_between = 0;  // DDP trajectories whose interpolation breaks a clearance between waypoints
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const nlohmann::json j = RandomScenario(seed);
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + j.dump());
    Problem p;
    std::string error;
    ASSERT_TRUE(ReadScenarioString(j.dump(), "", &p, &error)) << error;
    const PlanResult r1 = Plan(p, Threads(1));
    const PlanResult r2 = Plan(p, Threads(2));
    ExpectSound(p, r1, "1 thread");
    ASSERT_EQ(r1.status, r2.status) << r1.message << " | " << r2.message;
    EXPECT_EQ(r1.message, r2.message);
    EXPECT_EQ(r1.has_ddp, r2.has_ddp);
    EXPECT_EQ(r1.has_smoothed, r2.has_smoothed);
    EXPECT_EQ(r1.check.verdict, r2.check.verdict);
    EXPECT_EQ(r1.stats.nodes, r2.stats.nodes);
    EXPECT_EQ(r1.diagnostics.first_dead_waypoint, r2.diagnostics.first_dead_waypoint);
    if (r1.has_ddp) {
      ExpectSameTrajectory(r1.ddp.trajectory, r2.ddp.trajectory, "ddp");
      EXPECT_EQ(r1.ddp.ik_branch, r2.ddp.ik_branch);
      ExpectSameCost(r1.ddp.cost, r2.ddp.cost, "ddp cost");
      ExpectSameCost(r1.ddp.cost_continuous, r2.ddp.cost_continuous, "ddp continuous cost");
      ++planned;
      ddp_between += DdpFailsBetweenWaypoints(p, r1.ddp.trajectory);
    }
    if (r1.has_smoothed) {
      ExpectSameTrajectory(r1.smoothed.trajectory, r2.smoothed.trajectory, "smoothed");
      ExpectSameCost(r1.smoothed.cost_continuous, r2.smoothed.cost_continuous, "smoothed cost");
    }
    optimal += r1.status == PlanStatus::kOptimal;
  }
  // The generator must exercise both outcomes, or the properties above are vacuous.
  EXPECT_GE(planned, kSeeds / 4) << "too few feasible scenarios";
  EXPECT_LT(planned, kSeeds) << "no infeasible scenario";
  RecordProperty("planned", planned);
  RecordProperty("optimal", optimal);
  RecordProperty("ddp_between_waypoints", ddp_between);
  std::printf(
      "property test: %d seeds, %d planned (%d optimal), %d DDP interpolations breaking "
      "a clearance between waypoints\n",
      kSeeds, planned, optimal, ddp_between);
}

}  // namespace
}  // namespace owb::reliability
