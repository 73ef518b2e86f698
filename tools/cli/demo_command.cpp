#include "demo_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace owb::cli {
namespace {

struct DemoOptions {
  std::vector<double> q = {0.0, 0.0, 0.0, 0.3, 0.5, 0.0, -1.2, 0.4, 0.8, 0.2};
};

int RunDemo(const DemoOptions& opt) {
  const RobotModel model = MakeAnalog1Iiwa14();
  Q q{};
  for (int i = 0; i < kDof; ++i) q[i] = opt.q[i];
  const Eigen::Isometry3d X_WE = TcpPose(model, q);
  const Eigen::Quaterniond quat(X_WE.linear());
  std::printf("model %s\nq      =", model.id.c_str());
  for (double v : q) std::printf(" % .6f", v);
  std::printf("\nTCP p  = [% .9f, % .9f, % .9f] m\n", X_WE.translation().x(),
              X_WE.translation().y(), X_WE.translation().z());
  std::printf("TCP q  = [% .9f, % .9f, % .9f, % .9f] (w x y z)\n", quat.w(), quat.x(), quat.y(),
              quat.z());
  const Eigen::Isometry3d X_WC = CameraPose(model, q[0], q[1], q[2]);
  std::printf("camera = [% .4f, % .4f, % .4f] m, optical axis [% .4f, % .4f, % .4f]\n",
              X_WC.translation().x(), X_WC.translation().y(), X_WC.translation().z(),
              X_WC.linear()(0, 0), X_WC.linear()(1, 0), X_WC.linear()(2, 0));

  kern::IkSolutions sol;
  const auto t0 = std::chrono::steady_clock::now();
  const int n = SolveTaskIk(model, X_WE, q[5], q[0], q[1], q[2], &sol);
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("IK with a3 = %.3f fixed: %d branches within limits (%.2f us)\n", q[5], n,
              std::chrono::duration<double, std::micro>(t1 - t0).count());
  for (int k = 0; k < n; ++k) {
    Q qk = q;
    for (int j = 0; j < kern::kArmDof; ++j) qk[3 + j] = sol.q[k][j];
    const Eigen::Isometry3d X = TcpPose(model, qk);
    const double err_p = (X.translation() - X_WE.translation()).norm();
    const double err_r = Eigen::AngleAxisd(X.linear().transpose() * X_WE.linear()).angle();
    std::printf("  branch %d:", sol.branch[k]);
    for (int j = 0; j < kern::kArmDof; ++j) std::printf(" % .6f", sol.q[k][j]);
    std::printf("   |dp| %.1e m, |dR| %.1e rad\n", err_p, err_r);
  }
  return 0;
}

}  // namespace

void AddDemoCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand("demo", "FK and IK of a sample pose of the built-in robot");
  cmd->add_option("--q", opt->q, "configuration: base_x base_y base_heading a1..a7 (m, rad)")
      ->expected(10);
  cmd->callback([opt, exit_code] { *exit_code = RunDemo(*opt); });
}

}  // namespace owb::cli
