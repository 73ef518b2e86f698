// `optiwb export RESULT --urdf robot.urdf --joint-trajectory traj.yaml`: the model as a URDF and
// the plan as a trajectory_msgs/JointTrajectory message (viz/ros_export.hpp).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "planner/linear_sampling.hpp"
#include "viz/assets.hpp"
#include "viz/ros_export.hpp"
#include "viz/viz_data.hpp"
#include "viz_commands.hpp"

namespace owb::cli {
namespace {

struct ExportCliOptions {
  std::string result;
  std::string scenario;
  std::string urdf;
  std::string trajectory_yaml;
  std::string which = "auto";
  std::string mesh_uri;
  bool ros1 = false;
};

bool WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

int RunExport(const ExportCliOptions& opt) {
  if (opt.urdf.empty() && opt.trajectory_yaml.empty()) {
    std::fprintf(stderr, "optiwb export: nothing to do: give --urdf and/or --joint-trajectory\n");
    return 2;
  }
  Problem problem;
  PlanResult result;
  if (!ReadVizInputs("export", opt.scenario, opt.result, &problem, &result)) return 2;
  if (!opt.urdf.empty()) {
    viz::UrdfOptions urdf;
    urdf.mesh_uri = opt.mesh_uri.empty()
                        ? "file://" + std::filesystem::absolute(viz::IiwaVisualMeshDir()).string()
                        : opt.mesh_uri;
    if (opt.mesh_uri == "none") urdf.mesh_uri.clear();
    if (!WriteText(opt.urdf, viz::MakeUrdf(problem.robot, urdf))) {
      std::fprintf(stderr, "optiwb export: %s: cannot write\n", opt.urdf.c_str());
      return 2;
    }
  }
  if (!opt.trajectory_yaml.empty()) {
    std::string which = opt.which;
    if (which == "auto") which = viz::HasOwnSmoothed(result) ? "smoothed" : "ddp";
    Trajectory traj;
    if (which == "smoothed") {
      if (!viz::HasOwnSmoothed(result)) {
        std::fprintf(stderr, "optiwb export: %s: status %s, no smoothed trajectory\n",
                     opt.result.c_str(), PlanStatusName(result.status));
        return 2;
      }
      traj = result.smoothed.trajectory;
    } else if (which == "ddp") {
      if (!result.has_ddp) {
        std::fprintf(stderr, "optiwb export: %s: status %s, no DDP trajectory\n",
                     opt.result.c_str(), PlanStatusName(result.status));
        return 2;
      }
      // The DDP plan's continuous form, sampled like a result trajectory (with velocities).
      traj = SampleLinear(result.ddp.trajectory, problem.planner.output_rate_hz);
    } else {
      std::fprintf(stderr, "optiwb export: --trajectory must be auto, smoothed or ddp\n");
      return 2;
    }
    const std::string comment = "optiwb plan of " + result.scenario + ", " + which +
                                " trajectory, status " + PlanStatusName(result.status);
    if (!WriteText(
            opt.trajectory_yaml,
            viz::MakeJointTrajectoryYaml(
                traj, opt.ros1 ? viz::RosVersion::kRos1 : viz::RosVersion::kRos2, comment))) {
      std::fprintf(stderr, "optiwb export: %s: cannot write\n", opt.trajectory_yaml.c_str());
      return 2;
    }
  }
  return 0;
}

}  // namespace

void AddExportCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<ExportCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "ROS files: the robot as URDF, the plan as a JointTrajectory YAML message");
  cmd->add_option("result", opt->result, "result file (optiwb-result/1)")->required();
  cmd->add_option("--urdf", opt->urdf, "URDF file to write");
  cmd->add_option("--joint-trajectory", opt->trajectory_yaml,
                  "trajectory_msgs/JointTrajectory YAML file to write");
  cmd->add_option("--scenario", opt->scenario,
                  "scenario file: its robot overrides and output rate (default: built-in model)");
  cmd->add_option("--trajectory", opt->which,
                  "auto (smoothed when the result has its own, else ddp), smoothed or ddp");
  cmd->add_option("--mesh-uri", opt->mesh_uri,
                  "prefix of the arm's visual meshes in the URDF, e.g. "
                  "package://iiwa_description/meshes/iiwa14/visual (default: file:// path of "
                  "engine/data/iiwa14/visual; 'none' leaves them out)");
  cmd->add_flag("--ros1", opt->ros1, "ROS 1 time fields (secs/nsecs) instead of ROS 2");
  cmd->callback([opt, exit_code] { *exit_code = RunExport(*opt); });
}

}  // namespace owb::cli
