// The JSON Schema of optiwb-scenario/1 (engine/schema) against every scenario in scenarios/:
// each validates against the schema and loads with the reader; the schema also rejects
// typical mistakes (so the check can fail).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/json_schema_check.hpp"
#include "io/scenario_reader.hpp"

namespace owb {
namespace {

namespace fs = std::filesystem;

nlohmann::json LoadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

test::SchemaChecker Checker() {
  return test::SchemaChecker(
      LoadJson(fs::path(OWB_SOURCE_DIR) / "engine/schema/optiwb-scenario-1.schema.json"));
}

std::vector<fs::path> ScenarioFiles() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(OWB_SOURCE_DIR) / "scenarios")) {
    if (fs::exists(e.path() / "scenario.json")) files.push_back(e.path() / "scenario.json");
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Schema, EveryScenarioValidatesAndLoads) {
  const test::SchemaChecker checker = Checker();
  const std::vector<fs::path> files = ScenarioFiles();
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const std::vector<std::string> errors = checker.Validate(LoadJson(f));
    for (const std::string& e : errors) ADD_FAILURE() << e;
    Problem p;
    std::string error;
    EXPECT_TRUE(ReadScenarioFile(f.string(), &p, &error)) << error;
    EXPECT_TRUE(fs::exists(f.parent_path() / "README.md"));
  }
}

TEST(Schema, RejectsTypicalMistakes) {
  const test::SchemaChecker checker = Checker();
  const nlohmann::json good = LoadJson(ScenarioFiles().front());
  ASSERT_TRUE(checker.Validate(good).empty());
  auto broken = [&](const char* pointer, const nlohmann::json& value) {
    nlohmann::json d = good;
    d[nlohmann::json::json_pointer(pointer)] = value;
    return checker.Validate(d);
  };
  EXPECT_FALSE(broken("/format", "optiwb-scenario/2").empty());
  EXPECT_FALSE(broken("/planer", nlohmann::json::object()).empty());
  EXPECT_FALSE(broken("/planner/sigma", 1.5).empty());
  EXPECT_FALSE(broken("/planner/lattice/xy_step", 0.0).empty());
  EXPECT_FALSE(broken("/planner/threads", 1.5).empty());
  EXPECT_FALSE(broken("/task/waypoints/0/quat_wxyz", nlohmann::json::array({1, 0, 0})).empty());
  EXPECT_FALSE(broken("/task/waypoints/0/p/0", "x").empty());
  EXPECT_FALSE(broken("/environment/obstacles",
                      nlohmann::json::parse(R"([{"shape": "sphere", "p": [0, 0, 0]}])"))
                   .empty());
  EXPECT_FALSE(
      broken("/environment/obstacles", nlohmann::json::parse(R"([{"shape": "cube", "radius": 1}])"))
          .empty());
  EXPECT_TRUE(
      broken("/environment/obstacles", nlohmann::json::parse(R"([{"shape": "capsule", "radius": 0.1,
                                                "p0": [0, 0, 0], "p1": [1, 0, 0]}])"))
          .empty());
}

// Every key the reader accepts is in the schema: a scenario using all of them validates.
TEST(Schema, FullFeaturedScenarioValidates) {
  const fs::path f = fs::path(OWB_SOURCE_DIR) / "tests/io/data/full/scenario.json";
  const std::vector<std::string> errors = Checker().Validate(LoadJson(f));
  for (const std::string& e : errors) ADD_FAILURE() << e;
  Problem p;
  std::string error;
  EXPECT_TRUE(ReadScenarioFile(f.string(), &p, &error)) << error;
}

}  // namespace
}  // namespace owb
