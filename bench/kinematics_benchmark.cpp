// Kinematics kernels: FK, IK per pose (all branches), batched IK for one paper-lattice layer.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "kernels/arm_kinematics.hpp"
#include "kernels/ik_batch.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"

namespace {

using owb::kern::ArmQ;

std::vector<ArmQ> RandomConfigurations(const owb::kern::SrsArm& arm, int n) {
  std::mt19937_64 rng(1);
  std::vector<ArmQ> out(n);
  for (ArmQ& q : out) {
    for (int j = 0; j < 7; ++j) {
      q[j] = std::uniform_real_distribution<double>(arm.q_min[j], arm.q_max[j])(rng);
    }
  }
  return out;
}

void BM_ForwardSkeleton(benchmark::State& state) {
  const owb::kern::SrsArm arm = owb::MakeAnalog1Iiwa14().Arm();
  const auto qs = RandomConfigurations(arm, 1024);
  owb::kern::ArmSkeleton sk;
  std::size_t i = 0;
  for (auto _ : state) {
    owb::kern::ForwardSkeleton(arm, qs[i++ & 1023], &sk);
    benchmark::DoNotOptimize(sk);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ForwardSkeleton);

void BM_IkAllBranches(benchmark::State& state) {
  const owb::kern::SrsArm arm = owb::MakeAnalog1Iiwa14().Arm();
  const auto qs = RandomConfigurations(arm, 1024);
  std::vector<owb::kern::ArmSkeleton> poses(qs.size());
  for (std::size_t k = 0; k < qs.size(); ++k) owb::kern::ForwardSkeleton(arm, qs[k], &poses[k]);
  owb::kern::IkSolutions sol;
  std::size_t i = 0;
  std::int64_t solutions = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    solutions += owb::kern::SolveIkFixedQ3(arm, poses[k].R_MF, poses[k].p_MF, qs[k][2],
                                           state.range(0) != 0, &sol);
    benchmark::DoNotOptimize(sol);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions_per_pose"] =
      static_cast<double>(solutions) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_IkAllBranches)->Arg(0)->Arg(1)->ArgName("filter_limits");

// One layer of the paper lattice (0.1 m / 31 headings) around one waypoint: every lattice pose
// in a 3.4 m square, i.e. more than the reach annulus the DP enumerates.
void BM_IkBatchPaperLayer(benchmark::State& state) {
  const owb::RobotModel m = owb::MakeAnalog1Iiwa14();
  const owb::kern::SrsArm arm = m.Arm();
  std::vector<double> x, y, h;
  for (int k = -17; k <= 17; ++k) {
    for (int l = -17; l <= 17; ++l) {
      for (int mh = 0; mh < 31; ++mh) {
        x.push_back(1.0 + 0.1 * k);
        y.push_back(0.1 * l);
        h.push_back(owb::kern::WrapAngle(mh * 2.0 * std::numbers::pi / 31.0));
      }
    }
  }
  const int n = static_cast<int>(x.size());
  std::vector<std::vector<double>> q(7, std::vector<double>(static_cast<std::size_t>(n) * 8));
  std::vector<std::uint8_t> branch(static_cast<std::size_t>(n) * 8), count(n);
  owb::kern::IkTableView view;
  for (int j = 0; j < 7; ++j) view.q[j] = q[j].data();
  view.branch = branch.data();
  view.count = count.data();
  owb::kern::IkBatchTask task;
  task.R_WF = Eigen::AngleAxisd(std::numbers::pi * 0.75, Eigen::Vector3d::UnitY()).matrix();
  task.p_WF = Eigen::Vector3d(1.6, 0.0, 0.9);
  task.R_BM = m.X_BM.linear();
  task.p_BM = m.X_BM.translation();
  int solutions = 0;
  for (auto _ : state) {
    solutions = owb::kern::SolveIkBatch(arm, task, x.data(), y.data(), h.data(), 0, n, view);
    benchmark::DoNotOptimize(solutions);
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["poses"] = n;
  state.counters["solutions"] = solutions;
}
BENCHMARK(BM_IkBatchPaperLayer)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
