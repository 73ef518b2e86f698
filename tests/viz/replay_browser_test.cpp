// `optiwb replay` on analog1_paper (issue 7), opened in headless Chromium with the network cut
// off: the page must be self-contained, draw with WebGL, and the poses it draws — read back by
// the page from its scene graph into window.owbState, mirrored in <pre id="owb-state"> and read
// here through --dump-dom — must be our FK at t = 0 and t = end, for every trajectory of the
// result. Screenshots at t = 0 and t = end. Label `browser`: needs Chromium (OWB_CHROMIUM or
// /usr/bin/chromium).
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analog1_fixture.hpp"
#include "io/result_writer.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/urdf_chain.hpp"
#include "robot/robot_kinematics.hpp"
#include "viz/arm_frames.hpp"
#include "viz/viz_data.hpp"

namespace owb {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string& WorkDir() { return test::VizWorkDir(); }

std::string FindChromium() {
  if (const char* env = std::getenv("OWB_CHROMIUM"); env != nullptr && *env != '\0') return env;
  for (const char* p :
       {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"}) {
    if (fs::exists(p)) return p;
  }
  return "";
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ReplayAnalog1 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    chromium_ = new std::string(FindChromium());
    problem_ = new Problem;
    result_ = new PlanResult;
    test::LoadAnalog1(problem_, result_);
    if (HasFatalFailure()) return;
    fs::remove_all(WorkDir());
    fs::create_directories(WorkDir());
    ASSERT_EQ(
        test::RunOptiwbOnResult("replay", std::string("--scenario ") + test::kAnalog1Scenario +
                                              " -o " + WorkDir() + "/plan.html"),
        0);
  }
  static void TearDownTestSuite() {
    // Kept for inspection when something failed.
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(WorkDir());
    delete chromium_;
    delete problem_;
    delete result_;
  }

  void SetUp() override {
    ASSERT_FALSE(chromium_->empty())
        << "no Chromium (install Debian's chromium, set OWB_CHROMIUM, or skip the label "
           "browser: ctest -LE browser)";
  }

  // Runs headless Chromium on the page with `query`; the network is unreachable (every host
  // resolves to nothing), so a page that needed it would fail.
  static std::string RunChromium(const std::string& query, const std::string& action) {
    static int run = 0;
    // One profile per run: tests run in parallel processes, Chromium locks its profile.
    const std::string profile =
        WorkDir() + "/profile-" + std::to_string(getpid()) + "-" + std::to_string(run++);
    const std::string cmd =
        "'" + *chromium_ + "' --headless --no-sandbox --disable-dev-shm-usage " +
        "--use-angle=swiftshader --enable-unsafe-swiftshader --ignore-gpu-blocklist " +
        "--host-resolver-rules='MAP * ~NOTFOUND' --no-first-run --window-size=1280,800 " +
        "--virtual-time-budget=3000 --user-data-dir=" + profile + " " + action + " 'file://" +
        WorkDir() + "/plan.html?" + query + "' 2>/dev/null";
    std::string out;
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) return out;
    std::array<char, 65536> buf{};
    std::size_t n = 0;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
    pclose(pipe);
    fs::remove_all(profile);
    return out;
  }

  static Json PageState(const std::string& query) {
    const std::string dom = RunChromium(query, "--dump-dom");
    const std::string open = "<pre id=\"owb-state\" hidden=\"\">";
    const std::size_t a = dom.find(open);
    const std::size_t b = dom.find("</pre>", a);
    if (a == std::string::npos || b == std::string::npos) return Json();
    std::string text = dom.substr(a + open.size(), b - a - open.size());
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""},
                                   {"&lt;", "<"},
                                   {"&gt;", ">"},
                                   {"&amp;", "&"}}) {
      for (std::size_t p = text.find(from); p != std::string::npos; p = text.find(from, p)) {
        text.replace(p, from.size(), to);
        p += to.size();
      }
    }
    return Json::parse(text, nullptr, false);
  }

  static const Trajectory& Drawn(const std::string& name) {
    static const Trajectory ddp = viz::DdpDrawnTrajectory(*problem_, *result_);
    return name == "ddp" ? ddp : result_->smoothed.trajectory;
  }

  static std::vector<std::string> Expected() {
    std::vector<std::string> names = {"ddp"};
    if (viz::HasOwnSmoothed(*result_)) names.emplace_back("smoothed");
    return names;
  }

  static std::string* chromium_;
  static Problem* problem_;
  static PlanResult* result_;
};
std::string* ReplayAnalog1::chromium_ = nullptr;
Problem* ReplayAnalog1::problem_ = nullptr;
PlanResult* ReplayAnalog1::result_ = nullptr;

// A pose [x, y, z, qx, qy, qz, qw] drawn by the page against X.
void ExpectPose(const Json& pose, const Eigen::Isometry3d& X, const std::string& what) {
  ASSERT_EQ(pose.size(), 7u) << what;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(pose[c].get<double>(), X.translation()[c], 1e-6) << what << " p" << c;
  }
  const Eigen::Quaterniond q(pose[6].get<double>(), pose[3].get<double>(), pose[4].get<double>(),
                             pose[5].get<double>());
  EXPECT_LT((q.normalized().toRotationMatrix() - X.linear()).cwiseAbs().maxCoeff(), 1e-6) << what;
}

TEST_F(ReplayAnalog1, PageIsOneSelfContainedFile) {
  const std::string page = ReadAll(fs::path(WorkDir()) / "plan.html");
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link "), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_NE(page.find("iiwa_meshes"), std::string::npos);
  EXPECT_NE(page.find("three"), std::string::npos);  // three.js licence comment, kept
  EXPECT_LT(page.size(), 30u << 20);
}

TEST_F(ReplayAnalog1, DrawsOurFkAtStartAndEndOfEveryTrajectory) {
  const test::UrdfChain chain =
      test::LoadUrdfChain(OWB_SOURCE_DIR "/engine/data/iiwa14/iiwa14.xacro");
  const RobotModel& robot = problem_->robot;
  for (const std::string& name : Expected()) {
    const Trajectory& traj = Drawn(name);
    for (const bool at_end : {false, true}) {
      SCOPED_TRACE(name + (at_end ? " t=end" : " t=0"));
      const Json s = PageState(std::string("traj=") + name + (at_end ? "&t=end" : "&t=0"));
      ASSERT_TRUE(s.is_object()) << "no owb-state in the page's DOM";
      ASSERT_TRUE(s["ready"].get<bool>());
      EXPECT_EQ(s["error"], "");
      EXPECT_TRUE(s["webgl"].get<bool>());
      EXPECT_EQ(s["trajectory"], name);
      EXPECT_EQ(s["trajectories"].get<std::vector<std::string>>(), Expected());
      EXPECT_EQ(s["link_meshes"], 8);
      EXPECT_GT(s["render"]["triangles"].get<long>(), 100000) << "the iiwa meshes are drawn";
      const std::size_t k = at_end ? traj.t.size() - 1 : 0;
      EXPECT_EQ(s["sample"].get<std::size_t>(), k);
      EXPECT_FALSE(s["between_samples"].get<bool>());
      EXPECT_DOUBLE_EQ(s["t"].get<double>(), traj.t[k]);
      Q q;
      std::copy(traj.q[k].begin(), traj.q[k].end(), q.begin());
      const Eigen::Isometry3d X_WB = BasePose(q[0], q[1], q[2]);
      ExpectPose(s["rover"], X_WB, "rover");
      ExpectPose(s["tcp"], TcpPose(robot, q), "tcp");
      ExpectPose(s["camera"], CameraPose(robot, q[0], q[1], q[2]), "camera");
      std::array<Eigen::Isometry3d, 8> links;
      Eigen::Isometry3d ee;
      chain.Frames(viz::ArmCoordinates(traj.q[k]), &links, &ee);
      for (int i = 0; i < 8; ++i) {
        ExpectPose(s["links"][i], X_WB * robot.X_BM * links[i], "iiwa link " + std::to_string(i));
      }
    }
  }
}

TEST_F(ReplayAnalog1, DrawsTheWholeScene) {
  const Json s = PageState("t=0");
  ASSERT_TRUE(s.is_object());
  const Json& scene = s["scene"];
  const Environment& env = problem_->environment;
  EXPECT_EQ(scene["obstacles"], env.obstacles.size());
  EXPECT_EQ(scene["forbidden_areas"], env.forbidden.polygons.size() + env.forbidden.grids.size());
  EXPECT_EQ(scene["target"], env.target.has_value());
  EXPECT_EQ(scene["sun_ray"], env.sun.has_value() && env.sun->elevation > 0);
  EXPECT_EQ(scene["paths"], Expected().size());  // TCP and base path of every trajectory
  EXPECT_TRUE(scene["camera_view"].get<bool>());
  int base = 0, arm = 0;
  for (const Body& b : problem_->robot.bodies) (b.attachment == Attachment::kBase ? base : arm)++;
  EXPECT_EQ(scene["rover_bodies"], base);
  EXPECT_EQ(scene["arm_bodies"], arm);
}

TEST_F(ReplayAnalog1, BetweenSamplesThePoseIsInterpolated) {
  const Trajectory& traj = Drawn("ddp");
  const double t = 0.5 * (traj.t[5] + traj.t[6]);
  const Json s = PageState("traj=ddp&t=" + std::to_string(t));
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(s["sample"], 5);
  EXPECT_TRUE(s["between_samples"].get<bool>());
  const double x = s["rover"][0].get<double>();
  EXPECT_NEAR(x, 0.5 * (traj.q[5][0] + traj.q[6][0]), 1e-9);
}

TEST_F(ReplayAnalog1, ScreenshotsAtStartAndEnd) {
  std::array<std::string, 2> shots;
  for (int i = 0; i < 2; ++i) {
    // Beside the work folders, so they stay for a look after the test.
    const fs::path png = fs::path(OWB_VIZ_WORK) / (i == 0 ? "replay_t0.png" : "replay_tend.png");
    RunChromium(i == 0 ? "t=0" : "t=end", "--screenshot=" + png.string());
    ASSERT_TRUE(fs::exists(png)) << png;
    shots[i] = ReadAll(png);
    EXPECT_EQ(shots[i].substr(1, 3), "PNG");
    EXPECT_GT(shots[i].size(), 30000u) << "a drawn scene, not a blank page";
  }
  EXPECT_NE(shots[0], shots[1]) << "the robot moved between t = 0 and t = end";
}

}  // namespace
}  // namespace owb
