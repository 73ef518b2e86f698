// Golden costs of analog1_paper (scenarios.md): the DDP's status exactly and its costs within a
// stated tolerance, the same for 1 and 2 threads. golden.json sits in the scenario folder and
// is re-recorded (with the reason in the commit) whenever the scenario or the cost changes.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "ddp/ddp_solver.hpp"
#include "ddp/node_checks.hpp"
#include "io/scenario_reader.hpp"

namespace owb {
namespace {

// Relative tolerance of the golden costs: summation order and libm differences only.
constexpr double kGoldenTolerance = 1e-9;

class Analog1Golden : public testing::TestWithParam<int> {};

TEST_P(Analog1Golden, DdpCostsMatchTheRecordedValues) {
  const std::string dir = std::string(OWB_SOURCE_DIR) + "/scenarios/analog1_paper/";
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(dir + "scenario.json", &p, &error)) << error;
  std::ifstream in(dir + "golden.json");
  ASSERT_TRUE(in.good()) << "missing " << dir << "golden.json";
  const nlohmann::json golden = nlohmann::json::parse(in);

  const NodeChecks checks(p);
  DdpControls c;
  c.threads = GetParam();
  const DdpOutcome out = SolveDdp(p, checks, c);
  ASSERT_EQ(std::string(PlanStatusName(out.status)), golden["ddp"]["status"].get<std::string>())
      << out.message;
  const auto near = [](double got, double want) {
    return std::abs(got - want) <= kGoldenTolerance * std::max(1.0, std::abs(want));
  };
  const auto& g = golden["ddp"];
  EXPECT_TRUE(near(out.result.cost.total, g["cost"]["total"])) << out.result.cost.total;
  EXPECT_TRUE(near(out.result.cost.tv, g["cost"]["tv"])) << out.result.cost.tv;
  EXPECT_TRUE(near(out.result.cost.snv, g["cost"]["snv"])) << out.result.cost.snv;
  EXPECT_TRUE(near(out.result.cost_continuous.total, g["cost_continuous"]["total"]))
      << out.result.cost_continuous.total;
  EXPECT_TRUE(near(out.dp_cost, g["cost"]["total"])) << "the DP's accumulated value";
  EXPECT_EQ(out.stats.nodes, g["nodes"].get<std::int64_t>());
}

INSTANTIATE_TEST_SUITE_P(Threads, Analog1Golden, testing::Values(1, 2),
                         [](const testing::TestParamInfo<int>& i) {
                           return std::to_string(i.param) + "_threads";
                         });

}  // namespace
}  // namespace owb
