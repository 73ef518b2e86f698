// Result files (files.md optiwb-result/1): write → read → write is the identity byte for byte,
// doubles round-trip exactly, keys come in the order of files.md, and the CSV export.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "io/result_writer.hpp"
#include "robot/robot_model.hpp"

namespace owb {
namespace {

Trajectory MakeTrajectory(int n, bool derivatives, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  Trajectory t;
  const RobotModel m = MakeAnalog1Iiwa14();
  t.joint_names.assign(m.joint_names.begin(), m.joint_names.end());
  for (int k = 0; k < n; ++k) {
    t.t.push_back(0.1 * k + 1e-17 * k);
    std::array<double, 10> q{};
    for (double& v : q) v = u(rng);
    t.q.push_back(q);
    if (derivatives) {
      for (double& v : q) v = u(rng) / 3.0;
      t.qd.push_back(q);
      for (double& v : q) v = u(rng) * 1e-7;
      t.qdd.push_back(q);
    }
  }
  return t;
}

PlanResult MakeResult() {
  std::mt19937_64 rng(42);
  PlanResult r;
  r.scenario = "tiny_line";
  r.status = PlanStatus::kDdpOnly;
  r.message = "Ipopt: \"Maximum_Iterations_Exceeded\"\nline two";
  r.has_ddp = true;
  r.ddp.trajectory = MakeTrajectory(4, false, rng);
  r.ddp.ik_branch = {3, 3, 2, 7};
  r.ddp.base_motion = {BaseMotionKind::kStart, BaseMotionKind::kTranslate, BaseMotionKind::kRotate,
                       BaseMotionKind::kStay};
  r.ddp.cost = {1.0 / 3.0, 0.9695, 13.2399};
  r.ddp.cost_continuous = {1.5830000000000002, 2.2250738585072014e-308, -0.0};
  r.has_smoothed = true;
  r.smoothed.trajectory = MakeTrajectory(31, true, rng);
  r.smoothed.cost_continuous = {1.002, std::numeric_limits<double>::quiet_NaN(), 5e-324};
  r.smoothed.solver = {"Maximum_Iterations_Exceeded", 500, "too many iterations"};
  r.check.verdict = "fail";
  r.check.violations = {{"joint_velocity", 1.25, 1.4835298641951802, 1.4835298641951801, "a2"},
                        {"environment_collision", 2.0, -0.003, 0.02, "forearm vs rock"}};
  r.stats.threads = 2;
  r.stats.time_s = {1.5, 0.1, 0.2, 0.3, 0.75, 0.15};
  r.stats.nodes = 123456789012;
  r.stats.transitions = 987654321098;
  r.stats.narrow_phase_calls = 42;
  for (int i = 0; i < 4; ++i) {
    r.diagnostics.layers.push_back({i, 1000 + i, 10, 20, 30, 40, 50, i == 3 ? 60 : 0, 790, 700});
  }
  r.diagnostics.notes = {"note one"};
  return r;
}

TEST(ResultIo, WriteReadWriteIsByteForByte) {
  const PlanResult r = MakeResult();
  const std::string first = ResultToJson(r);
  PlanResult back;
  std::string error;
  ASSERT_TRUE(ReadResultString(first, &back, &error)) << error;
  EXPECT_EQ(ResultToJson(back), first);
  // Doubles are exact, not just close.
  EXPECT_EQ(back.smoothed.trajectory.qdd[7][3], r.smoothed.trajectory.qdd[7][3]);
  EXPECT_EQ(back.ddp.cost.total, 1.0 / 3.0);
  EXPECT_EQ(back.ddp.cost_continuous.tv, 2.2250738585072014e-308);
  EXPECT_TRUE(std::signbit(back.ddp.cost_continuous.snv));
  EXPECT_EQ(back.smoothed.cost_continuous.snv, 5e-324);
  EXPECT_TRUE(std::isnan(back.smoothed.cost_continuous.tv));  // written as null
  EXPECT_EQ(back.stats.nodes, 123456789012);
  EXPECT_EQ(back.message, r.message);
  EXPECT_EQ(back.ddp.base_motion, r.ddp.base_motion);
  EXPECT_EQ(back.check.violations[1].detail, "forearm vs rock");
  EXPECT_EQ(back.diagnostics.layers[3].shadow, 60);
  EXPECT_EQ(back.status, PlanStatus::kDdpOnly);
}

TEST(ResultIo, KeysInTheOrderOfFilesMd) {
  const std::string s = ResultToJson(MakeResult());
  std::size_t last = 0;
  for (const char* key :
       {"\"format\"",      "\"scenario\"",   "\"status\"",          "\"message\"",
        "\"ddp\"",         "\"trajectory\"", "\"joint_names\"",     "\"ik_branch\"",
        "\"base_motion\"", "\"cost\"",       "\"cost_continuous\"", "\"smoothed\"",
        "\"qd\"",          "\"qdd\"",        "\"solver\"",          "\"check\"",
        "\"verdict\"",     "\"violations\"", "\"stats\"",           "\"threads\"",
        "\"time_s\"",      "\"nodes\"",      "\"transitions\"",     "\"diagnostics\"",
        "\"layers\"",      "\"waypoint\"",   "\"candidates\""}) {
    const std::size_t pos = s.find(key, last);
    ASSERT_NE(pos, std::string::npos) << key;
    last = pos;
  }
  EXPECT_EQ(s.rfind("{\n  \"format\": \"optiwb-result/1\",\n", 0), 0u);
}

TEST(ResultIo, InfeasibleResultHasNullTrajectories) {
  PlanResult r;
  r.scenario = "unreachable";
  r.status = PlanStatus::kInfeasible;
  r.diagnostics.first_dead_waypoint = 2;
  r.diagnostics.dead_reason = "no feasible node: 812 no_ik";
  const std::string s = ResultToJson(r);
  EXPECT_NE(s.find("\"ddp\": null"), std::string::npos);
  EXPECT_NE(s.find("\"smoothed\": null"), std::string::npos);
  PlanResult back;
  std::string error;
  ASSERT_TRUE(ReadResultString(s, &back, &error)) << error;
  EXPECT_FALSE(back.has_ddp);
  EXPECT_FALSE(back.has_smoothed);
  EXPECT_EQ(back.diagnostics.first_dead_waypoint, 2);
  EXPECT_EQ(ResultToJson(back), s);
}

TEST(ResultIo, MalformedResultsAreReportedWithTheirPath) {
  std::string s = ResultToJson(MakeResult());
  PlanResult back;
  std::string error;
  const std::size_t pos = s.find("\"status\": \"ddp_only\"");
  ASSERT_NE(pos, std::string::npos);
  std::string bad = s;
  bad.replace(pos, 20, "\"status\": \"great\"");
  EXPECT_FALSE(ReadResultString(bad, &back, &error));
  EXPECT_EQ(error, "status: unknown status");
  bad = s;
  bad.replace(bad.find("\"ik_branch\": [3"), 15, "\"ik_branch\": [\"x\"");
  EXPECT_FALSE(ReadResultString(bad, &back, &error));
  EXPECT_EQ(error, "ddp.ik_branch[0]: must be an integer, not string");
  EXPECT_FALSE(ReadResultString("{", &back, &error));
  EXPECT_FALSE(error.empty());
}

TEST(ResultIo, CsvHasHeaderAndExactRows) {
  std::mt19937_64 rng(1);
  const Trajectory t = MakeTrajectory(3, true, rng);
  const std::string csv = TrajectoryCsv(t, true);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,base_x,base_y,base_heading,a1,", 0), 0u);
  EXPECT_NE(header.find(",qd_a7,qdd_base_x,"), std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 30);
  std::size_t lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 4u);
  // Second row, column qdd_a7, read back exactly.
  std::size_t row_start = csv.find('\n', csv.find('\n') + 1) + 1;
  const std::string row = csv.substr(row_start, csv.find('\n', row_start) - row_start);
  const std::size_t last_comma = row.rfind(',');
  EXPECT_EQ(std::stod(row.substr(last_comma + 1)), t.qdd[1][9]);
  const std::string ddp_csv = TrajectoryCsv(t, false);
  EXPECT_EQ(std::count(ddp_csv.begin(), ddp_csv.begin() + ddp_csv.find('\n'), ','), 10);
}

}  // namespace
}  // namespace owb
