// `optiwb plot` on analog1_paper (issue 7): every figure written as PNG and SVG, and its content
// checked from figures.json — what the plotting script's matplotlib artists hold — against the
// result and the scenario: series lengths, marker counts, axis ranges. Never pixels.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "analog1_fixture.hpp"
#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"
#include "robot/robot_kinematics.hpp"
#include "viz/viz_data.hpp"

namespace owb {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string& WorkDir() { return test::VizWorkDir(); }

constexpr double kDeg = 180.0 / std::numbers::pi;

class PlotAnalog1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new Problem;
    result_ = new PlanResult;
    test::LoadAnalog1(problem_, result_);
    if (HasFatalFailure()) return;
    fs::remove_all(WorkDir());
    ASSERT_EQ(test::RunOptiwbOnResult(
                  "plot", std::string("--scenario ") + test::kAnalog1Scenario + " -o " + WorkDir()),
              0);
    std::ifstream in(WorkDir() + "/figures.json");
    ASSERT_TRUE(in) << "no figures.json";
    figures_ = new Json(Json::parse(in));
  }
  static void TearDownTestSuite() {
    // Kept for inspection when something failed.
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(WorkDir());
    delete problem_;
    delete result_;
    delete figures_;
  }

  static const Json& Figure(const std::string& name) { return (*figures_)["figures"][name]; }
  // Points of the artists with this gid on axes `ax` (0 when there is none).
  static int Points(const Json& ax, const std::string& gid) {
    return ax["artists"].contains(gid) ? ax["artists"][gid]["points"].get<int>() : 0;
  }
  // The axes of a multi-panel figure whose title starts with `name` (panel order is layout).
  static const Json& PanelOf(const Json& figure, const std::string& name) {
    static const Json kNone;
    for (const Json& ax : figure["axes"]) {
      const std::string title = ax["title"];
      if (title == name || title.rfind(name + " ", 0) == 0) return ax;
    }
    ADD_FAILURE() << "no panel " << name;
    return kNone;
  }
  static int Artists(const Json& ax, const std::string& gid) {
    return ax["artists"].contains(gid) ? ax["artists"][gid]["artists"].get<int>() : 0;
  }
  static std::size_t Waypoints() { return problem_->task.waypoints.size(); }
  static std::size_t DrawnDdpSamples() {
    return viz::DdpDrawnTrajectory(*problem_, *result_).t.size();
  }
  static bool Smoothed() { return viz::HasOwnSmoothed(*result_); }

  static Problem* problem_;
  static PlanResult* result_;
  static Json* figures_;
};
Problem* PlotAnalog1::problem_ = nullptr;
PlanResult* PlotAnalog1::result_ = nullptr;
Json* PlotAnalog1::figures_ = nullptr;

void ExpectContains(const Json& lim, double v, const std::string& what) {
  EXPECT_LE(lim[0].get<double>(), v) << what;
  EXPECT_GE(lim[1].get<double>(), v) << what;
}

TEST_F(PlotAnalog1, EveryFigureWrittenAsPngAndSvg) {
  EXPECT_EQ((*figures_)["status"], PlanStatusName(result_->status));
  for (const char* name :
       {"joints", "joint_velocities", "base_path", "task_3d", "image_plane", "cost"}) {
    ASSERT_TRUE((*figures_)["figures"].contains(name)) << name;
    const Json& files = Figure(name)["files"];
    ASSERT_EQ(files.size(), 2u) << name;
    for (const auto& f : files) {
      const fs::path p = fs::path(WorkDir()) / f.get<std::string>();
      ASSERT_TRUE(fs::exists(p)) << p;
      std::ifstream in(p, std::ios::binary);
      std::string head(8, '\0');
      in.read(head.data(), 8);
      if (p.extension() == ".png") {
        EXPECT_EQ(head.substr(1, 3), "PNG") << p;
        EXPECT_GT(fs::file_size(p), 20000u) << p;
      } else {
        std::stringstream s;
        s << std::ifstream(p).rdbuf();
        EXPECT_NE(s.str().find("<svg"), std::string::npos) << p;
      }
    }
  }
  // Stages drawn: DDP always; smoothed exactly when the result has its own.
  const Json& trajs = (*figures_)["trajectories"];
  EXPECT_EQ(trajs[0], "ddp");
  EXPECT_EQ(trajs.size(), Smoothed() ? 2u : 1u);
}

TEST_F(PlotAnalog1, JointsDdpAgainstSmoothedWithLimitBands) {
  const Json& axes = Figure("joints")["axes"];
  ASSERT_EQ(axes.size(), 10u);
  const std::size_t n_sm = Smoothed() ? result_->smoothed.trajectory.t.size() : 0;
  for (int j = 0; j < 10; ++j) {
    const std::string name = problem_->robot.joint_names[j];
    const Json& ax = PanelOf(Figure("joints"), name);
    ASSERT_TRUE(ax.is_object()) << name;
    EXPECT_EQ(Points(ax, "ddp:" + name), static_cast<int>(DrawnDdpSamples())) << name;
    EXPECT_EQ(Points(ax, "ddp_waypoints:" + name), static_cast<int>(Waypoints())) << name;
    EXPECT_EQ(Points(ax, "smoothed:" + name), static_cast<int>(n_sm)) << name;
    EXPECT_EQ(Artists(ax, "limit_band"), j >= 3 ? 2 : 0) << name;
    const double scale = j >= 2 ? kDeg : 1.0;
    for (const auto& q : result_->ddp.trajectory.q) {
      ExpectContains(ax["ylim"], q[j] * scale, name + " waypoint value");
    }
    ExpectContains(ax["xlim"], result_->ddp.trajectory.t.front(), name + " t0");
    ExpectContains(ax["xlim"], result_->ddp.trajectory.t.back(), name + " t_end");
  }
}

TEST_F(PlotAnalog1, JointVelocitiesAgainstTheirLimits) {
  ASSERT_EQ(Figure("joint_velocities")["axes"].size(), 10u);
  const Trajectory drawn = viz::DdpDrawnTrajectory(*problem_, *result_);
  for (int j = 0; j < 10; ++j) {
    const std::string name = problem_->robot.joint_names[j];
    const Json& ax = PanelOf(Figure("joint_velocities"), name);
    ASSERT_TRUE(ax.is_object()) << name;
    EXPECT_EQ(Points(ax, "ddp:" + name), static_cast<int>(drawn.t.size())) << name;
    EXPECT_EQ(Artists(ax, "limit_band"), 2) << name;  // every coordinate has a speed limit
    const double scale = j >= 2 ? kDeg : 1.0;
    for (const auto& qd : drawn.qd) ExpectContains(ax["ylim"], qd[j] * scale, name + " qd");
  }
}

TEST_F(PlotAnalog1, BasePathWithHeadingsTurnsAreasAndTarget) {
  const Json& axes = Figure("base_path")["axes"];
  ASSERT_EQ(axes.size(), 1u);
  const Json& ax = axes[0];
  EXPECT_EQ(Points(ax, "heading_arrows"), static_cast<int>(Waypoints()));
  const auto turns = std::count(result_->ddp.base_motion.begin(), result_->ddp.base_motion.end(),
                                BaseMotionKind::kRotate);
  EXPECT_GT(turns, 0) << "analog1_paper turns in place";
  EXPECT_EQ(Points(ax, "turn_in_place"), static_cast<int>(turns));
  EXPECT_EQ(Artists(ax, "forbidden"),
            static_cast<int>(problem_->environment.forbidden.polygons.size()));
  EXPECT_EQ(Artists(ax, "obstacle"), static_cast<int>(problem_->environment.obstacles.size()));
  EXPECT_EQ(Points(ax, "task_xy"), static_cast<int>(Waypoints()));
  EXPECT_EQ(Points(ax, "ddp_base_path"), static_cast<int>(DrawnDdpSamples()));
  EXPECT_EQ(Points(ax, "ddp_tcp_xy"), static_cast<int>(DrawnDdpSamples()));
  EXPECT_EQ(Points(ax, "target"), 1);
  EXPECT_EQ(Artists(ax, "sun"), 1);
  EXPECT_EQ(Artists(ax, "rover_outline"), 2);
  for (const auto& q : result_->ddp.trajectory.q) {
    ExpectContains(ax["xlim"], q[0], "base x");
    ExpectContains(ax["ylim"], q[1], "base y");
  }
  ExpectContains(ax["xlim"], problem_->environment.target->x(), "target x");
  ExpectContains(ax["ylim"], problem_->environment.target->y(), "target y");
  for (const auto& o : problem_->environment.obstacles) {
    if (o.shape == ObstacleShape::kSphere) {
      ExpectContains(ax["xlim"], o.X_WO.translation().x(), o.id);
      ExpectContains(ax["ylim"], o.X_WO.translation().y(), o.id);
    }
  }
}

TEST_F(PlotAnalog1, TaskIn3dWithTcpFrames) {
  const Json& ax = Figure("task_3d")["axes"][0];
  // A 3D quiver arrow is three line segments (shaft and two head strokes): one per waypoint.
  for (const char* f : {"tcp_frame_x", "tcp_frame_y", "tcp_frame_z"}) {
    EXPECT_EQ(Points(ax, f), 3 * static_cast<int>(Waypoints())) << f;
  }
  EXPECT_EQ(Points(ax, "task"), static_cast<int>(Waypoints()));
  EXPECT_EQ(Points(ax, "ddp_tcp"), static_cast<int>(DrawnDdpSamples()));
  for (const Waypoint& w : problem_->task.waypoints) {
    ExpectContains(ax["xlim"], w.p.x(), "x");
    ExpectContains(ax["ylim"], w.p.y(), "y");
    ExpectContains(ax["zlim"], w.p.z(), "z");
  }
}

TEST_F(PlotAnalog1, TargetOnTheImagePlane) {
  const Json& ax = Figure("image_plane")["axes"][0];
  const Trajectory drawn = viz::DdpDrawnTrajectory(*problem_, *result_);
  int in_front = 0;
  for (const auto& q : drawn.q) {
    const Eigen::Isometry3d X_WC = CameraPose(problem_->robot, q[0], q[1], q[2]);
    if ((X_WC.inverse() * *problem_->environment.target).x() > 0) ++in_front;
  }
  EXPECT_GT(in_front, 0);
  EXPECT_EQ(Points(ax, "ddp_uv"), in_front);
  EXPECT_EQ(Points(ax, "ddp_uv_start"), 1);
  EXPECT_EQ(Points(ax, "ddp_uv_end"), 1);
  EXPECT_EQ(Artists(ax, "sensor"), 1);
  const CameraModel& cam = problem_->robot.camera;
  ExpectContains(ax["xlim"], -cam.sensor_width / 2, "sensor left");
  ExpectContains(ax["xlim"], cam.sensor_width / 2, "sensor right");
  ExpectContains(ax["ylim"], cam.sensor_height / 2, "sensor top");
  EXPECT_LE(ax["xlim"][1].get<double>(), 3.0 * cam.sensor_width + 1e-12);  // metres, not mm
}

TEST_F(PlotAnalog1, CostTermsAlongTimeForBothStages) {
  const Json& axes = Figure("cost")["axes"];
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(Points(axes[0], "ddp_tv"), static_cast<int>(DrawnDdpSamples()));
  EXPECT_EQ(Points(axes[1], "ddp_snv"), static_cast<int>(DrawnDdpSamples()));
  EXPECT_EQ(Points(axes[2], "ddp_cumulative"), static_cast<int>(Waypoints()));
  const int n_sm = Smoothed() ? static_cast<int>(result_->smoothed.trajectory.t.size()) : 0;
  EXPECT_EQ(Points(axes[0], "smoothed_tv"), n_sm);
  EXPECT_EQ(Points(axes[2], "smoothed_cumulative"), n_sm);
  // The running cost reaches the result's continuous DDP cost: it lies inside the y range.
  ExpectContains(axes[2]["ylim"], result_->ddp.cost_continuous.total, "DDP cost");
  ExpectContains(axes[2]["xlim"], result_->ddp.trajectory.t.back(), "t_end");
}

}  // namespace
}  // namespace owb

namespace owb {
namespace {

// `optiwb export` on the same result: the URDF parses (urdfdom) and the YAML message holds the
// drawn trajectory sample for sample, bit for bit.
TEST(ExportAnalog1, UrdfAndJointTrajectoryOfTheResult) {
  Problem problem;
  PlanResult result;
  test::LoadAnalog1(&problem, &result);
  ASSERT_FALSE(HasFatalFailure());
  const fs::path dir = WorkDir() + "-export";
  fs::create_directories(dir);
  const std::string urdf = (dir / "robot.urdf").string();
  const std::string yaml = (dir / "traj.yaml").string();
  ASSERT_EQ(
      test::RunOptiwbOnResult("export", std::string("--scenario ") + test::kAnalog1Scenario +
                                            " --urdf " + urdf + " --joint-trajectory " + yaml),
      0);
  std::stringstream text;
  text << std::ifstream(urdf).rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  ASSERT_TRUE(model);
  for (const std::string& name : problem.robot.joint_names) EXPECT_TRUE(model->getJoint(name));
  const std::string json = (dir / "traj.json").string();
  const std::string conv =
      "/usr/bin/python3 -c 'import json, sys, yaml; "
      "json.dump(yaml.safe_load(open(sys.argv[1])), open(sys.argv[2], \"w\"))' " +
      yaml + " " + json;
  ASSERT_EQ(std::system(conv.c_str()), 0);
  std::ifstream in(json);
  const Json msg = Json::parse(in);
  const Trajectory expected = viz::HasOwnSmoothed(result)
                                  ? result.smoothed.trajectory
                                  : viz::DdpDrawnTrajectory(problem, result);
  ASSERT_EQ(msg["points"].size(), expected.t.size());
  EXPECT_EQ(msg["joint_names"].get<std::vector<std::string>>(), expected.joint_names);
  for (std::size_t k = 0; k < expected.t.size(); ++k) {
    for (int j = 0; j < 10; ++j) {
      ASSERT_EQ(msg["points"][k]["positions"][j].get<double>(), expected.q[k][j]);
      ASSERT_EQ(msg["points"][k]["velocities"][j].get<double>(), expected.qd[k][j]);
    }
  }
  // A smoothed trajectory the result does not have is refused.
  if (!viz::HasOwnSmoothed(result)) {
    EXPECT_EQ(test::RunOptiwbOnResult(
                  "export", "--trajectory smoothed --joint-trajectory " + yaml + " 2>/dev/null"),
              2);
  }
  fs::remove_all(dir);
}

TEST(PlotCli, AResultOfAnotherScenarioIsBadInput) {
  EXPECT_EQ(test::RunOptiwbOnResult("plot", "--scenario " OWB_SOURCE_DIR
                                            "/scenarios/straight_line/scenario.json -o " +
                                                WorkDir() + "-other 2>/dev/null"),
            2);
  EXPECT_FALSE(fs::exists(WorkDir() + "-other/figures.json"));
}

}  // namespace
}  // namespace owb

namespace owb {
namespace {

// Both stages drawn: straight_line plans `optimal` (smoothed trajectory of its own).
TEST(PlotStraightLine, SmoothedSeriesBesideTheDdp) {
  const std::string dir = WorkDir() + "-straight_line";
  const std::string scenario = OWB_SOURCE_DIR "/scenarios/straight_line/scenario.json";
  const std::string result_path = dir + "/result.json";
  fs::create_directories(dir);
  const std::string plan =
      std::string(OWB_OPTIWB) + " plan " + scenario + " -o " + result_path + " -q";
  const int plan_rc = WEXITSTATUS(std::system(plan.c_str()));
  ASSERT_TRUE(plan_rc == 0 || plan_rc == 4) << plan;
  Problem problem;
  PlanResult result;
  std::string error;
  ASSERT_TRUE(ReadScenarioFile(scenario, &problem, &error)) << error;
  ASSERT_TRUE(ReadResultFile(result_path, &result, &error)) << error;
  if (!viz::HasOwnSmoothed(result))
    GTEST_SKIP() << "straight_line did not smooth: " << result.message;
  const std::string plot = std::string(OWB_OPTIWB) + " plot " + result_path + " --scenario " +
                           scenario + " -o " + dir + " --formats png";
  ASSERT_EQ(std::system(plot.c_str()), 0) << plot;
  std::ifstream in(dir + "/figures.json");
  const Json figures = Json::parse(in);
  EXPECT_EQ(figures["trajectories"], Json::array({"ddp", "smoothed"}));
  const int n = static_cast<int>(result.smoothed.trajectory.t.size());
  for (const Json& ax : figures["figures"]["joints"]["axes"]) {
    const std::string name =
        ax["title"].get<std::string>().substr(0, ax["title"].get<std::string>().find(' '));
    ASSERT_TRUE(ax["artists"].contains("smoothed:" + name)) << name;
    EXPECT_EQ(ax["artists"]["smoothed:" + name]["points"], n) << name;
  }
  const Json& cost = figures["figures"]["cost"]["axes"];
  EXPECT_EQ(cost[0]["artists"]["smoothed_tv"]["points"], n);
  EXPECT_EQ(cost[2]["artists"]["smoothed_cumulative"]["points"], n);
  EXPECT_EQ(figures["figures"]["task_3d"]["axes"][0]["artists"]["smoothed_tcp"]["points"], n);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace owb
