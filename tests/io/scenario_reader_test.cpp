// The scenario reader (files.md optiwb-scenario/1): every key of a full-featured scenario
// lands in the Problem with its unit, defaults of a minimal scenario, occupancy maps (P5, P2,
// negate, inline), mesh files, robot overrides, and refusals that never crash.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "io/scenario_reader.hpp"

namespace owb {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

const fs::path kFull = fs::path(OWB_SOURCE_DIR) / "tests/io/data/full/scenario.json";

const char* kMinimal = R"({
  "format": "optiwb-scenario/1",
  "task": { "waypoints": [
    { "t": 0, "p": [1.0, 0.0, 0.8], "quat_wxyz": [0, 0, 1, 0] },
    { "t": 1, "p": [1.1, 0.0, 0.8], "quat_wxyz": [0, 0, 1, 0] } ] } })";

Problem ReadOk(const std::string& json, const std::string& dir = "") {
  Problem p;
  std::string error;
  EXPECT_TRUE(ReadScenarioString(json, dir, &p, &error)) << error;
  return p;
}

std::string ReadError(const std::string& json, const std::string& dir = "") {
  Problem p;
  std::string error;
  EXPECT_FALSE(ReadScenarioString(json, dir, &p, &error));
  return error;
}

const Obstacle& ById(const Problem& p, const std::string& id) {
  for (const Obstacle& o : p.environment.obstacles) {
    if (o.id == id) return o;
  }
  ADD_FAILURE() << "no obstacle " << id;
  return p.environment.obstacles.front();
}

TEST(ScenarioReader, MinimalScenarioGetsEveryDefault) {
  const Problem p = ReadOk(kMinimal, "/some/where/my_case");
  EXPECT_EQ(p.name, "my_case");  // default: the scenario's folder name
  EXPECT_EQ(p.robot.id, "analog1_iiwa14");
  ASSERT_EQ(p.task.waypoints.size(), 2u);
  EXPECT_EQ(p.task.waypoints[1].q3, 0.0);
  EXPECT_FALSE(p.task.start_base);
  EXPECT_FALSE(p.task.goal_base);
  EXPECT_TRUE(p.environment.obstacles.empty());
  EXPECT_TRUE(p.environment.forbidden.polygons.empty());
  EXPECT_TRUE(p.environment.forbidden.grids.empty());
  EXPECT_FALSE(p.environment.sun);
  EXPECT_FALSE(p.environment.target);
  const PlannerSettings& s = p.planner;
  EXPECT_EQ(s.lattice.xy_step, 0.1);
  EXPECT_EQ(s.lattice.heading_step, 0.2);
  EXPECT_FALSE(s.lattice.region);
  EXPECT_EQ(s.sigma, 0.95);
  EXPECT_EQ(s.base_motion, BaseMotion::kTurnInPlace);
  EXPECT_TRUE(s.allow_reverse);
  EXPECT_FALSE(s.rolling_tolerance);
  EXPECT_EQ(s.RollingTolerance(), 0.05);
  EXPECT_EQ(s.footprint, Footprint::kPoint);
  EXPECT_EQ(s.collision_margin, 0.02);
  EXPECT_EQ(s.joint_limit_margin, 0.0);
  EXPECT_FALSE(s.shadow_ignore_tool);
  EXPECT_FALSE(s.base_acceleration);
  EXPECT_TRUE(s.constraints.joint_limits && s.constraints.velocity && s.constraints.acceleration &&
              s.constraints.base_limits && s.constraints.rolling && s.constraints.self_collision &&
              s.constraints.environment_collision && s.constraints.forbidden_areas &&
              s.constraints.shadow);
  EXPECT_TRUE(s.smoothing.enabled);
  EXPECT_EQ(s.smoothing.samples_per_interval, 10);
  EXPECT_TRUE(s.smoothing.rest_to_rest);
  EXPECT_EQ(s.smoothing.tcp_tolerance, 0.02);
  EXPECT_EQ(s.smoothing.ipopt.max_iter, 500);
  EXPECT_EQ(s.smoothing.ipopt.tol, 1e-8);
  EXPECT_EQ(s.output_rate_hz, 10.0);
  EXPECT_EQ(s.threads, 0);
  EXPECT_EQ(s.time_limit_s, 60.0);
  EXPECT_EQ(s.memory_budget_mb, 0.0);
  EXPECT_EQ(ReadOk(kMinimal).name, "scenario");
}

TEST(ScenarioReader, FullScenarioTaskAndPlanner) {
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kFull.string(), &p, &error)) << error;
  EXPECT_EQ(p.name, "full");
  ASSERT_EQ(p.task.waypoints.size(), 3u);
  EXPECT_EQ(p.task.waypoints[0].q3, 0.1);
  EXPECT_EQ(p.task.waypoints[1].q3, 0.0);
  EXPECT_EQ(p.task.waypoints[2].t, 3.5);
  // 1 + 1e-7 is within the tolerance and normalised.
  EXPECT_NEAR(p.task.waypoints[1].quat.norm(), 1.0, 1e-15);
  ASSERT_TRUE(p.task.goal_base);
  EXPECT_EQ(p.task.goal_base->h, 0.3);
  const PlannerSettings& s = p.planner;
  ASSERT_TRUE(s.lattice.region);
  EXPECT_EQ(*s.lattice.region, (std::array<double, 4>{-1.0, 2.0, -1.0, 1.5}));
  EXPECT_EQ(s.sigma, 0.9);
  EXPECT_EQ(s.base_motion, BaseMotion::kArc);
  EXPECT_FALSE(s.allow_reverse);
  EXPECT_EQ(s.RollingTolerance(), 0.03);
  EXPECT_EQ(s.footprint, Footprint::kRectangle);
  EXPECT_EQ(s.collision_margin, 0.03);
  EXPECT_EQ(s.joint_limit_margin, 0.01);
  EXPECT_TRUE(s.shadow_ignore_tool);
  EXPECT_TRUE(s.base_acceleration);
  EXPECT_FALSE(s.constraints.velocity);
  EXPECT_FALSE(s.constraints.self_collision);
  EXPECT_FALSE(s.constraints.shadow);
  EXPECT_TRUE(s.constraints.rolling);
  EXPECT_FALSE(s.smoothing.enabled);
  EXPECT_EQ(s.smoothing.samples_per_interval, 12);
  EXPECT_FALSE(s.smoothing.rest_to_rest);
  EXPECT_EQ(s.smoothing.tcp_tolerance, 0.01);
  EXPECT_EQ(s.smoothing.ipopt.max_iter, 200);
  EXPECT_EQ(s.smoothing.ipopt.tol, 1e-7);
  EXPECT_EQ(s.output_rate_hz, 20.0);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.time_limit_s, 30.0);
  EXPECT_EQ(s.memory_budget_mb, 2048.0);
}

TEST(ScenarioReader, RobotOverrides) {
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kFull.string(), &p, &error)) << error;
  const RobotModel& r = p.robot;
  EXPECT_EQ(r.base.v_max, 0.4);
  EXPECT_EQ(r.base.omega_max, 0.7);
  EXPECT_EQ(r.base.a_max, 0.5);
  EXPECT_EQ(r.base.alpha_max, 0.8);
  EXPECT_EQ(r.envelope.x_min, -0.7);
  EXPECT_EQ(r.envelope.y_max, 0.6);
  EXPECT_EQ(r.joints[1].q_min, -1.5);
  EXPECT_EQ(r.joints[1].q_max, 1.6);
  EXPECT_EQ(r.joints[1].v_max, 1.2);
  EXPECT_EQ(r.joints[1].a_max, 7.0);
  const RobotModel builtin = MakeAnalog1Iiwa14();
  EXPECT_EQ(r.joints[0].q_max, builtin.joints[0].q_max);  // untouched joints keep theirs
  EXPECT_EQ(r.dh[2].d, 0.43);
  EXPECT_EQ(r.dh[0].d, 0.36);
  EXPECT_TRUE(r.X_BM.translation().isApprox(Eigen::Vector3d(0.45, -0.1, 0.5)));
  EXPECT_EQ(r.tool_length, 0.2);
  EXPECT_EQ(r.bodies[r.BodyIndex("tool")].radius, 0.04);
  EXPECT_TRUE(r.camera.X_BC.translation().isApprox(Eigen::Vector3d(0.4, 0.25, 1.25)));
  EXPECT_TRUE(r.camera.X_BC.linear().isIdentity(1e-15));
  EXPECT_EQ(r.camera.focal_length, 0.01);
  EXPECT_EQ(r.camera.sensor_width, 0.008);
  EXPECT_EQ(r.camera.sensor_height, 0.006);
  EXPECT_EQ(r.bodies[r.BodyIndex("elbow")].radius, 0.13);
  EXPECT_FALSE(r.bodies[r.BodyIndex("elbow")].vs_ground);
  const Body& chassis = r.bodies[r.BodyIndex("chassis")];
  EXPECT_TRUE(chassis.p0_B.isApprox(Eigen::Vector3d(0, 0, 0.36)));
  EXPECT_TRUE(chassis.size.isApprox(Eigen::Vector3d(1.2, 0.8, 0.42)));
  const Body& mast = r.bodies[r.BodyIndex("mast")];
  EXPECT_TRUE(mast.p1_B.isApprox(Eigen::Vector3d(0.4, 0.25, 1.2)));
  EXPECT_EQ(mast.radius, 0.05);
  EXPECT_EQ(r.Validate(), "");
}

TEST(ScenarioReader, ObstacleShapes) {
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kFull.string(), &p, &error)) << error;
  ASSERT_EQ(p.environment.obstacles.size(), 8u);
  const Obstacle& rock = ById(p, "rock");
  EXPECT_EQ(rock.shape, ObstacleShape::kSphere);
  EXPECT_EQ(rock.radius, 0.3);
  EXPECT_TRUE(rock.X_WO.translation().isApprox(Eigen::Vector3d(2.0, -0.8, 0.0)));
  const Obstacle& crate = ById(p, "crate");
  EXPECT_EQ(crate.shape, ObstacleShape::kBox);
  EXPECT_TRUE(crate.size.isApprox(Eigen::Vector3d(0.4, 0.4, 0.6)));
  // 90° about z: the box's x axis is W's y axis.
  EXPECT_TRUE((crate.X_WO.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  const Obstacle& post = ById(p, "post");  // p + length, identity: axis along z
  EXPECT_EQ(post.shape, ObstacleShape::kCylinder);
  EXPECT_TRUE(post.p0.isApprox(Eigen::Vector3d(3, 0, 0)));
  EXPECT_TRUE(post.p1.isApprox(Eigen::Vector3d(3, 0, 1)));
  const Obstacle& bar = ById(p, "bar");  // p0/p1
  EXPECT_TRUE(bar.X_WO.translation().isApprox(Eigen::Vector3d(3, 1.5, 0.5)));
  EXPECT_TRUE((bar.X_WO.linear().col(2)).isApprox(Eigen::Vector3d::UnitY()));
  const Obstacle& pipe = ById(p, "pipe");
  EXPECT_EQ(pipe.shape, ObstacleShape::kCapsule);
  EXPECT_EQ(pipe.radius, 0.05);
  EXPECT_TRUE(pipe.p1.isApprox(Eigen::Vector3d(2, 2, 0.2)));
  const Obstacle& log = ById(p, "log");  // 90° about y: axis along x, length 2 about (1, -2)
  EXPECT_LT((log.p0 - Eigen::Vector3d(0, -2, 0.1)).norm(), 1e-12);
  EXPECT_LT((log.p1 - Eigen::Vector3d(2, -2, 0.1)).norm(), 1e-12);
  const Obstacle& boulder = ById(p, "boulder");  // STL tetrahedron, turned 90° about z, at x 4
  EXPECT_EQ(boulder.shape, ObstacleShape::kMesh);
  ASSERT_EQ(boulder.vertices.size(), 4u);
  bool found = false;
  for (const Eigen::Vector3d& v : boulder.vertices) {
    found = found || (v - Eigen::Vector3d(4, 1, 0)).norm() < 1e-12;  // (1, 0, 0) → (0, 1, 0)
  }
  EXPECT_TRUE(found);
  const Obstacle& slab = ById(p, "slab");
  ASSERT_EQ(slab.vertices.size(), 4u);
  EXPECT_TRUE(slab.vertices[3].isApprox(Eigen::Vector3d(5, 5, 0.2)));
}

TEST(ScenarioReader, SunTargetPolygons) {
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kFull.string(), &p, &error)) << error;
  ASSERT_TRUE(p.environment.sun);
  EXPECT_DOUBLE_EQ(p.environment.sun->azimuth, 270.0 * kDeg);
  EXPECT_DOUBLE_EQ(p.environment.sun->elevation, 25.0 * kDeg);
  EXPECT_EQ(p.environment.sun->ray_length, 40.0);
  // Azimuth 270° (west): the sun direction points to -x.
  EXPECT_NEAR(p.environment.sun->Direction().x(), -std::cos(25.0 * kDeg), 1e-12);
  ASSERT_TRUE(p.environment.target);
  EXPECT_TRUE(p.environment.target->isApprox(Eigen::Vector3d(4.0, 1.5, 0.0)));
  ASSERT_EQ(p.environment.forbidden.polygons.size(), 2u);
  EXPECT_EQ(p.environment.forbidden.polygons[1].size(), 3u);
  EXPECT_EQ(p.environment.forbidden.polygons[0][2], Eigen::Vector2d(1.6, -0.2));
}

std::vector<int> ForbiddenIndices(const ForbiddenGrid& g) {
  std::vector<int> out;
  for (std::size_t i = 0; i < g.forbidden.size(); ++i) {
    if (g.forbidden[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

TEST(ScenarioReader, OccupancyMaps) {
  Problem p;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(kFull.string(), &p, &error)) << error;
  ASSERT_EQ(p.environment.forbidden.grids.size(), 3u);
  // P5 4x3: black top-left, grey 205 (p = 0.196, unknown) in the middle row, black bottom-right.
  const ForbiddenGrid& p5 = p.environment.forbidden.grids[0];
  EXPECT_EQ(p5.width, 4);
  EXPECT_EQ(p5.height, 3);
  EXPECT_EQ(p5.resolution, 0.5);
  EXPECT_EQ(p5.origin_x, 2.0);
  EXPECT_EQ(p5.origin_y, -1.0);
  // Row 0 of the image is the top: cell (0, 2) is index 8; (1, 1) is 5; (3, 0) is 3.
  EXPECT_EQ(ForbiddenIndices(p5), (std::vector<int>{3, 5, 8}));
  // P2 3x2, maxval 100, negate: p = v/100; top row [100 0 0], bottom row [0 50 0].
  const ForbiddenGrid& p2 = p.environment.forbidden.grids[1];
  EXPECT_EQ(p2.width, 3);
  EXPECT_EQ(p2.height, 2);
  EXPECT_EQ(p2.resolution, 0.25);
  EXPECT_EQ(p2.origin_x, -3.0);
  EXPECT_EQ(ForbiddenIndices(p2), (std::vector<int>{1, 3}));
  // Inline, row-major from the bottom row, thresholds 0.6 / 0.2: [0 100 -1 50 10 0].
  const ForbiddenGrid& in = p.environment.forbidden.grids[2];
  EXPECT_EQ(in.source, "inline");
  EXPECT_EQ(ForbiddenIndices(in), (std::vector<int>{1, 2, 3}));
}

TEST(ScenarioReader, NegateFlipsTheMeaningOfGrey) {
  const fs::path dir = fs::temp_directory_path() / "owb_negate_test";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "m.pgm", std::ios::binary) << "P5 2 1 255\n" << '\xff' << '\x00';
    std::ofstream(dir / "a.yaml") << "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n";
    std::ofstream(dir / "b.yaml") << "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n";
  }
  auto grid = [&](const char* yaml) {
    const std::string json = std::string(R"({"format": "optiwb-scenario/1",
      "task": {"waypoints": [{"t": 0, "p": [1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0]},
                             {"t": 1, "p": [1.1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0]}]},
      "environment": {"forbidden_areas": {"occupancy_map": {"yaml": ")") +
                             yaml + "\"}}}}";
    return ReadOk(json, dir.string()).environment.forbidden.grids.at(0).forbidden;
  };
  EXPECT_EQ(grid("a.yaml"), (std::vector<std::uint8_t>{0, 1}));  // white free, black occupied
  EXPECT_EQ(grid("b.yaml"), (std::vector<std::uint8_t>{1, 0}));
  fs::remove_all(dir);
}

TEST(ScenarioReader, QuaternionTolerance) {
  auto with_quat = [](const char* q) {
    return std::string(R"({"format": "optiwb-scenario/1", "task": {"waypoints": [
      {"t": 0, "p": [1, 0, 0.8], "quat_wxyz": )") +
           q + R"(},
      {"t": 1, "p": [1.1, 0, 0.8], "quat_wxyz": [0, 0, 1, 0]}]}})";
  };
  const Problem p = ReadOk(with_quat("[0, 0, 1.0000009, 0]"));
  EXPECT_EQ(p.task.waypoints[0].quat.norm(), 1.0);
  EXPECT_EQ(ReadError(with_quat("[0, 0, 1.000002, 0]")),
            "task.waypoints[0].quat_wxyz: not a unit quaternion (norm 1.000002, tolerance 1e-06)");
  EXPECT_EQ(ReadError(with_quat("[0, 0, 0, 0]")),
            "task.waypoints[0].quat_wxyz: not a unit quaternion (norm 0, tolerance 1e-06)");
}

TEST(ScenarioReader, LatticeOverTheMemoryBudgetIsRefusedWithTheEstimate) {
  std::string json = kMinimal;
  json.insert(json.rfind('}'), R"(, "planner": {"memory_budget_mb": 0.5})");
  const std::string error = ReadError(json);
  EXPECT_EQ(error.rfind("planner.lattice: lattice too large: estimated peak memory ", 0), 0u)
      << error;
  EXPECT_NE(error.find("exceeds the memory budget of 0.5 MiB"), std::string::npos) << error;
}

TEST(ScenarioReader, MissingFileNamesIt) {
  Problem p;
  std::string error;
  EXPECT_FALSE(ReadScenarioFile("/nonexistent/scenario.json", &p, &error));
  EXPECT_EQ(error, "/nonexistent/scenario.json: cannot open the scenario file");
}

TEST(ScenarioReader, ADirectoryIsAnErrorNotAnException) {
  // A directory opens as a stream and threw from the first read (found with `optiwb check`).
  const std::string dir = testing::TempDir() + "owb_dir_as_scenario.json";
  std::filesystem::create_directories(dir);
  Problem p;
  std::string error;
  EXPECT_FALSE(ReadScenarioFile(dir, &p, &error));
  EXPECT_EQ(error, dir + ": cannot open the scenario file");
}

// Random byte edits of a valid scenario: every outcome is a clean success or a message.
TEST(ScenarioReader, RandomCorruptionNeverCrashes) {
  std::ifstream in(kFull);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::mt19937 rng(7);
  const std::string alphabet = "{}[]\",:0123456789.-eE tfnx";
  int failures = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string s = text;
    const int edits = 1 + trial % 4;
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % s.size();
      s[pos] = alphabet[rng() % alphabet.size()];
    }
    Problem p;
    std::string error;
    if (!ReadScenarioString(s, kFull.parent_path().string(), &p, &error)) {
      ++failures;
      EXPECT_FALSE(error.empty());
    }
  }
  EXPECT_GT(failures, 100);
}

}  // namespace
}  // namespace owb
