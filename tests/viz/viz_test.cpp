// tools/viz (issue 7): the arm's link frames for meshes and export against the kernel's FK and
// the independent iiwa_stack chain; the camera projection; the viz data against our FK and cost
// on a planned scenario; the URDF parsed back by urdfdom with its FK compared to ours; the
// JointTrajectory YAML read back by a YAML parser.
#include <gtest/gtest.h>

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "cost/trajectory_cost.hpp"
#include "io/scenario_reader.hpp"
#include "kernels/urdf_chain.hpp"
#include "planner/planner.hpp"
#include "robot/robot_kinematics.hpp"
#include "viz/arm_frames.hpp"
#include "viz/ros_export.hpp"
#include "viz/viz_data.hpp"

namespace owb {
namespace {

constexpr double kTol = 1e-12;

Q RandomQ(std::mt19937& rng, const RobotModel& robot) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Q q;
  q[0] = -3.0 + 6.0 * u(rng);
  q[1] = -3.0 + 6.0 * u(rng);
  q[2] = -3.1 + 6.2 * u(rng);
  for (int j = 0; j < 7; ++j) {
    q[3 + j] = robot.joints[j].q_min + (robot.joints[j].q_max - robot.joints[j].q_min) * u(rng);
  }
  return q;
}

double PoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

Eigen::Isometry3d UrdfPose(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

// FK of a parsed URDF: the world pose of every link for joint values by name.
std::map<std::string, Eigen::Isometry3d> UrdfForward(const urdf::ModelInterface& model,
                                                     const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> out;
  std::vector<urdf::LinkConstSharedPtr> stack = {model.getRoot()};
  out[model.getRoot()->name] = Eigen::Isometry3d::Identity();
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (const urdf::JointSharedPtr& j : link->child_joints) {
      Eigen::Isometry3d X = out[link->name] * UrdfPose(j->parent_to_joint_origin_transform);
      const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      const auto it = q.find(j->name);
      const double v = it == q.end() ? 0.0 : it->second;
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        X = X * Eigen::AngleAxisd(v, axis);
      } else if (j->type == urdf::Joint::PRISMATIC) {
        X = X * Eigen::Translation3d(v * axis);
      }
      out[j->child_link_name] = X;
      stack.push_back(model.getLink(j->child_link_name));
    }
  }
  return out;
}

TEST(ArmFrames, ChainOfJointOffsetsAndAxesIsTheKernelFk) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const kern::SrsArm arm = robot.Arm();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Q q = RandomQ(rng, robot);
    viz::ArmFrames f;
    viz::ComputeArmFrames(robot, viz::ArmCoordinates(q), &f);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    for (int k = 1; k <= 7; ++k) {
      X = X * Eigen::Translation3d(viz::JointOffset(arm, k)) *
          Eigen::AngleAxisd(q[2 + k], viz::kJointAxis[k - 1]);
      ASSERT_LT(PoseError(X, f.X_MC[k]), kTol) << "link " << k;
    }
    X = X * Eigen::Translation3d(0, 0, arm.d_wf);
    ASSERT_LT(PoseError(X, f.X_MF), kTol);
    // The flange plus the tool is our TCP.
    const Eigen::Isometry3d X_WE = TcpPose(robot, q);
    const Eigen::Isometry3d X_WM = BasePose(q[0], q[1], q[2]) * robot.X_BM;
    ASSERT_LT(PoseError(X_WM * f.X_MF * Eigen::Translation3d(0, 0, robot.tool_length), X_WE), kTol);
  }
}

TEST(ArmFrames, MeshOffsetsPlaceTheIiwaStackLinkFramesForEveryQ) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const test::UrdfChain chain =
      test::LoadUrdfChain(OWB_SOURCE_DIR "/engine/data/iiwa14/iiwa14.xacro");
  const auto& offsets = viz::IiwaMeshOffsets();
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Q q = RandomQ(rng, robot);
    viz::ArmFrames f;
    viz::ComputeArmFrames(robot, viz::ArmCoordinates(q), &f);
    std::array<Eigen::Isometry3d, 8> links;
    Eigen::Isometry3d ee;
    chain.Frames(viz::ArmCoordinates(q), &links, &ee);
    for (int k = 0; k < 8; ++k) {
      ASSERT_LT(PoseError(f.X_MC[k] * offsets[k], links[k]), 1e-9) << "link " << k;
    }
  }
}

TEST(Projection, PinholeSignsAndBehindTheCamera) {
  const CameraModel cam = MakeAnalog1Iiwa14().camera;
  double u = 1, v = 1;
  ASSERT_TRUE(viz::ProjectToImage(cam, {2.0, 0.0, 0.0}, &u, &v));
  EXPECT_EQ(u, 0.0);
  EXPECT_EQ(v, 0.0);
  ASSERT_TRUE(viz::ProjectToImage(cam, {2.0, 0.5, 0.25}, &u, &v));  // left of and above the axis
  EXPECT_DOUBLE_EQ(u, -cam.focal_length * 0.25);
  EXPECT_DOUBLE_EQ(v, cam.focal_length * 0.125);
  EXPECT_FALSE(viz::ProjectToImage(cam, {-1.0, 0.0, 0.0}, &u, &v));
  EXPECT_FALSE(viz::ProjectToImage(cam, {0.0, 1.0, 0.0}, &u, &v));
}

class VizData : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    problem_ = new Problem;
    ASSERT_TRUE(
        ReadScenarioFile(OWB_SOURCE_DIR "/scenarios/straight_line/scenario.json", problem_, &error))
        << error;
    PlanControls controls;
    controls.threads = 1;
    result_ = new PlanResult(Plan(*problem_, controls));
    ASSERT_TRUE(result_->has_ddp) << result_->message;
  }
  static void TearDownTestSuite() {
    delete problem_;
    delete result_;
  }
  static Problem* problem_;
  static PlanResult* result_;
};
Problem* VizData::problem_ = nullptr;
PlanResult* VizData::result_ = nullptr;

void ExpectPoseData(const Problem& p, const Trajectory& traj, const nlohmann::json& d) {
  const RobotModel& robot = p.robot;
  ASSERT_EQ(d["t"].size(), traj.t.size());
  ASSERT_EQ(d["tcp"]["p"].size(), traj.t.size());
  ASSERT_EQ(d["links"].size(), traj.t.size());
  const test::UrdfChain chain =
      test::LoadUrdfChain(OWB_SOURCE_DIR "/engine/data/iiwa14/iiwa14.xacro");
  for (std::size_t k = 0; k < traj.t.size(); ++k) {
    Q q;
    std::copy(traj.q[k].begin(), traj.q[k].end(), q.begin());
    const Eigen::Isometry3d X_WE = TcpPose(robot, q);
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(d["tcp"]["p"][k][c].get<double>(), X_WE.translation()[c], kTol);
      for (int r = 0; r < 3; ++r) {
        ASSERT_NEAR(d["tcp"]["R"][k][3 * r + c].get<double>(), X_WE.linear()(r, c), kTol);
      }
    }
    const Eigen::Isometry3d X_WC = CameraPose(robot, q[0], q[1], q[2]);
    for (int c = 0; c < 3; ++c) {
      ASSERT_NEAR(d["camera"]["p"][k][c].get<double>(), X_WC.translation()[c], kTol);
    }
    // Link frames of the meshes: the independent iiwa_stack chain on our base and mount.
    std::array<Eigen::Isometry3d, 8> links;
    Eigen::Isometry3d ee;
    chain.Frames(viz::ArmCoordinates(traj.q[k]), &links, &ee);
    const Eigen::Isometry3d X_WM = BasePose(q[0], q[1], q[2]) * robot.X_BM;
    for (int i = 0; i < 8; ++i) {
      const auto& l = d["links"][k][i];
      const Eigen::Isometry3d X = X_WM * links[i];
      const Eigen::Quaterniond quat(l[6].get<double>(), l[3].get<double>(), l[4].get<double>(),
                                    l[5].get<double>());
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(l[c].get<double>(), X.translation()[c], 1e-9);
      ASSERT_LT((quat.toRotationMatrix() - X.linear()).cwiseAbs().maxCoeff(), 1e-9);
    }
    // Cost integrand ζ_TV and the image point agree with the camera pose.
    const double tv = TargetVisibility(robot, p.environment.target, q[0], q[1], q[2]);
    ASSERT_NEAR(d["integrand"]["tv"][k].get<double>(), tv, kTol);
    if (p.environment.target) {
      const Eigen::Vector3d p_C = X_WC.inverse() * *p.environment.target;
      if (p_C.x() > 0) {
        ASSERT_NEAR(d["image"]["u"][k].get<double>(),
                    -robot.camera.focal_length * p_C.y() / p_C.x(), kTol);
      } else {
        ASSERT_TRUE(d["image"]["u"][k].is_null());
      }
    }
  }
}

TEST_F(VizData, PosesCostAndImagePointsAreOursPerSample) {
  nlohmann::ordered_json data;
  std::string error;
  ASSERT_TRUE(viz::MakeVizData(*problem_, *result_, {}, &data, &error)) << error;
  const nlohmann::json j = nlohmann::json::parse(data.dump());
  EXPECT_EQ(j["format"], "optiwb-viz/1");
  ASSERT_TRUE(j["trajectories"].contains("ddp"));
  const Trajectory drawn = viz::DdpDrawnTrajectory(*problem_, *result_);
  ExpectPoseData(*problem_, drawn, j["trajectories"]["ddp"]);
  // The DDP running cost ends at the result's continuous DDP cost.
  const auto& cum = j["trajectories"]["ddp"]["cumulative"];
  ASSERT_EQ(cum["total"].size(), problem_->task.waypoints.size());
  EXPECT_NEAR(cum["total"].back().get<double>(), result_->ddp.cost_continuous.total,
              1e-9 * (1 + std::abs(result_->ddp.cost_continuous.total)));
  EXPECT_EQ(j["trajectories"]["ddp"]["waypoints"]["base_motion"].size(),
            problem_->task.waypoints.size());
  EXPECT_EQ(j["trajectories"].contains("smoothed"), viz::HasOwnSmoothed(*result_));
  if (viz::HasOwnSmoothed(*result_)) {
    ExpectPoseData(*problem_, result_->smoothed.trajectory, j["trajectories"]["smoothed"]);
    // Trapezoid on the samples vs the smoothing stage's own quadrature: close, not equal.
    EXPECT_NEAR(j["trajectories"]["smoothed"]["cumulative"]["total"].back().get<double>(),
                result_->smoothed.cost_continuous.total,
                0.05 * (1 + std::abs(result_->smoothed.cost_continuous.total)));
  } else {
    EXPECT_FALSE(j["smoothed_note"].get<std::string>().empty());
  }
}

TEST_F(VizData, DdpOnlyResultDrawsNoSmoothedTrajectory) {
  PlanResult r = *result_;
  r.status = PlanStatus::kDdpOnly;
  r.has_smoothed = true;
  r.smoothed.trajectory = viz::DdpDrawnTrajectory(*problem_, *result_);
  nlohmann::ordered_json data;
  std::string error;
  ASSERT_TRUE(viz::MakeVizData(*problem_, r, {}, &data, &error)) << error;
  EXPECT_FALSE(data["trajectories"].contains("smoothed"));
  EXPECT_TRUE(data["trajectories"].contains("ddp"));
  EXPECT_NE(data["smoothed_note"].get<std::string>().find("ddp_only"), std::string::npos);
}

TEST_F(VizData, RejectsAResultOfAnotherScenario) {
  PlanResult r = *result_;
  r.ddp.trajectory.t.pop_back();
  r.ddp.trajectory.q.pop_back();
  nlohmann::ordered_json data;
  std::string error;
  EXPECT_FALSE(viz::MakeVizData(*problem_, r, {}, &data, &error));
  EXPECT_NE(error.find("not a result of this scenario"), std::string::npos) << error;
}

TEST_F(VizData, MeshesDecodeToTheStlVertexCounts) {
  viz::VizOptions opt;
  opt.mesh_dir = OWB_SOURCE_DIR "/engine/data/iiwa14/visual";
  nlohmann::ordered_json data;
  std::string error;
  ASSERT_TRUE(viz::MakeVizData(*problem_, *result_, opt, &data, &error)) << error;
  ASSERT_EQ(data["iiwa_meshes"].size(), 8u);
  for (const auto& m : data["iiwa_meshes"]) {
    const std::size_t nv = m["vertex_count"], nt = m["triangle_count"];
    EXPECT_GT(nt, 1000u);
    EXPECT_EQ(m["positions_f32_base64"].get<std::string>().size(), (nv * 12 + 2) / 3 * 4);
    EXPECT_EQ(m["indices_u32_base64"].get<std::string>().size(), (nt * 12 + 2) / 3 * 4);
  }
  opt.mesh_dir = "/nonexistent";
  EXPECT_FALSE(viz::MakeVizData(*problem_, *result_, opt, &data, &error));
}

TEST(ScriptElement, JsonCannotCloseTheScript) {
  const nlohmann::ordered_json j = {{"message", "a </script> b"}};
  const std::string s = viz::JsonForScriptElement(j);
  EXPECT_EQ(s.find("</"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(s)["message"], "a </script> b");
}

TEST(Urdf, ParsedBackItsFkIsOurs) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  viz::UrdfOptions opt;
  opt.mesh_uri = "package://iiwa_description/meshes/iiwa14/visual";
  const std::string text = viz::MakeUrdf(robot, opt);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  ASSERT_TRUE(model) << text.substr(0, 400);
  EXPECT_EQ(model->getRoot()->name, "odom");
  // Ten movable joints named as in the result files.
  for (const std::string& name : robot.joint_names) {
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    ASSERT_TRUE(j) << name;
    EXPECT_NE(j->type, urdf::Joint::FIXED) << name;
  }
  for (int k = 0; k < 7; ++k) {
    const urdf::JointConstSharedPtr j = model->getJoint(robot.joint_names[3 + k]);
    EXPECT_DOUBLE_EQ(j->limits->lower, robot.joints[k].q_min);
    EXPECT_DOUBLE_EQ(j->limits->upper, robot.joints[k].q_max);
    EXPECT_DOUBLE_EQ(j->limits->velocity, robot.joints[k].v_max);
  }
  const test::UrdfChain chain =
      test::LoadUrdfChain(OWB_SOURCE_DIR "/engine/data/iiwa14/iiwa14.xacro");
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Q q = RandomQ(rng, robot);
    std::map<std::string, double> values;
    for (int i = 0; i < 10; ++i) values[robot.joint_names[i]] = q[i];
    const auto X = UrdfForward(*model, values);
    ASSERT_LT(PoseError(X.at("tcp"), TcpPose(robot, q)), 1e-9);
    ASSERT_LT(PoseError(X.at("camera_link"), CameraPose(robot, q[0], q[1], q[2])), 1e-9);
    ASSERT_LT(PoseError(X.at("base_link"), BasePose(q[0], q[1], q[2])), 1e-12);
    // Visual meshes land on the iiwa_stack link frames.
    std::array<Eigen::Isometry3d, 8> links;
    Eigen::Isometry3d ee;
    chain.Frames(viz::ArmCoordinates(q), &links, &ee);
    const Eigen::Isometry3d X_WM = BasePose(q[0], q[1], q[2]) * robot.X_BM;
    for (int k = 0; k < 8; ++k) {
      const urdf::LinkConstSharedPtr link = model->getLink("iiwa_link_" + std::to_string(k));
      ASSERT_TRUE(link && link->visual);
      const auto* mesh = dynamic_cast<const urdf::Mesh*>(link->visual->geometry.get());
      ASSERT_TRUE(mesh);
      EXPECT_EQ(mesh->filename, opt.mesh_uri + "/link_" + std::to_string(k) + ".stl");
      ASSERT_LT(PoseError(X.at(link->name) * UrdfPose(link->visual->origin), X_WM * links[k]), 1e-9)
          << link->name;
    }
    // Collision bodies: every arm sphere and capsule end sits on our skeleton points.
    RobotPoints pts;
    RobotForward(robot, q, &pts);
    for (const Body& b : robot.bodies) {
      if (b.attachment != Attachment::kArm) continue;
      bool found = false;
      for (int k = 0; k < 8 && !found; ++k) {
        const urdf::LinkConstSharedPtr link = model->getLink("iiwa_link_" + std::to_string(k));
        for (const urdf::CollisionSharedPtr& c : link->collision_array) {
          if (c->name != (b.shape == ShapeKind::kSphere ? b.name : b.name + "_end1")) continue;
          const auto* s = dynamic_cast<const urdf::Sphere*>(c->geometry.get());
          ASSERT_TRUE(s) << c->name;
          EXPECT_DOUBLE_EQ(s->radius, b.radius);
          const Eigen::Vector3d p = (X.at(link->name) * UrdfPose(c->origin)).translation();
          const ArmPoint end = b.shape == ShapeKind::kSphere ? b.from : b.to;
          ASSERT_LT((p - pts.p_W[static_cast<int>(end)]).norm(), 1e-9) << b.name;
          found = true;
        }
      }
      ASSERT_TRUE(found) << b.name;
    }
  }
  // Rover bodies are on base_link: chassis, four wheels, mast, camera head.
  const urdf::LinkConstSharedPtr base = model->getLink("base_link");
  std::set<std::string> names;
  for (const urdf::CollisionSharedPtr& c : base->collision_array) names.insert(c->name);
  for (const Body& b : robot.bodies) {
    if (b.attachment == Attachment::kBase) {
      EXPECT_TRUE(names.count(b.name)) << b.name;
    }
  }
}

TEST(JointTrajectoryYaml, ReadBackByAYamlParser) {
  Trajectory traj;
  traj.joint_names = {"base_x", "base_y", "base_heading", "a1", "a2", "a3", "a4", "a5", "a6", "a7"};
  for (int k = 0; k < 4; ++k) {
    traj.t.push_back(0.5 + 0.35 * k);
    std::array<double, 10> q{}, qd{}, qdd{};
    for (int j = 0; j < 10; ++j) {
      q[j] = 0.1 * j + k * 1e-3 + 1.0 / 3.0;
      qd[j] = -0.01 * j;
      qdd[j] = 1e-17 * j;
    }
    traj.q.push_back(q);
    traj.qd.push_back(qd);
    traj.qdd.push_back(qdd);
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "owb_viz_yaml";
  std::filesystem::create_directories(dir);
  for (const bool ros2 : {true, false}) {
    const std::string yaml = (dir / "traj.yaml").string();
    const std::string json = (dir / "traj.json").string();
    std::ofstream(yaml) << viz::MakeJointTrajectoryYaml(
        traj, ros2 ? viz::RosVersion::kRos2 : viz::RosVersion::kRos1, "test: a, b");
    std::string cmd =
        "/usr/bin/python3 -c 'import json, sys, yaml; "
        "json.dump(yaml.safe_load(open(sys.argv[1])), open(sys.argv[2], \"w\"))' ";
    cmd += yaml;
    cmd += ' ';
    cmd += json;
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "python3-yaml (Debian) is needed";
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["header"]["frame_id"], "odom");
    ASSERT_EQ(j["joint_names"].size(), 10u);
    EXPECT_EQ(j["joint_names"][2], "base_heading");
    ASSERT_EQ(j["points"].size(), traj.t.size());
    const char* sec = ros2 ? "sec" : "secs";
    const char* nsec = ros2 ? "nanosec" : "nsecs";
    for (std::size_t k = 0; k < traj.t.size(); ++k) {
      const auto& p = j["points"][k];
      for (int c = 0; c < 10; ++c) {
        EXPECT_EQ(p["positions"][c].get<double>(), traj.q[k][c]);  // round trip, bit for bit
        EXPECT_EQ(p["velocities"][c].get<double>(), traj.qd[k][c]);
        EXPECT_EQ(p["accelerations"][c].get<double>(), traj.qdd[k][c]);
      }
      const double t =
          p["time_from_start"][sec].get<double>() + 1e-9 * p["time_from_start"][nsec].get<double>();
      EXPECT_NEAR(t, traj.t[k] - traj.t[0], 1e-9);
      EXPECT_LT(p["time_from_start"][nsec].get<long long>(), 1000000000LL);
    }
  }
}

}  // namespace
}  // namespace owb
