// Per-node collision cost of the DP (problem.md §4 items 3–5) on an analog1-like setup: the
// built-in robot, a few obstacles near the work area, the sun; random arm configurations.
// Reports ns per node check and narrow-phase calls per node (counters).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "collision/collision_model.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb {
namespace {

Environment AnalogLike(bool with_mesh) {
  Environment env;
  Obstacle rock;
  rock.shape = ObstacleShape::kSphere;
  rock.X_WO.translation() = Eigen::Vector3d(2.0, -0.8, 0.0);
  rock.radius = 0.3;
  env.obstacles.push_back(rock);
  Obstacle crate;
  crate.shape = ObstacleShape::kBox;
  crate.X_WO.translation() = Eigen::Vector3d(2.5, 1.0, 0.3);
  crate.size = Eigen::Vector3d(0.4, 0.4, 0.6);
  env.obstacles.push_back(crate);
  Obstacle post;
  post.shape = ObstacleShape::kCylinder;
  post.p0 = Eigen::Vector3d(3.0, 0.0, 0.0);
  post.p1 = Eigen::Vector3d(3.0, 0.0, 1.0);
  post.radius = 0.1;
  env.obstacles.push_back(post);
  if (with_mesh) {
    Obstacle slab;
    slab.shape = ObstacleShape::kMesh;
    slab.vertices = {{1.5, 0.3, 0}, {2.5, 0.3, 0}, {1.5, 1.3, 0}, {1.5, 0.3, 0.4}};
    env.obstacles.push_back(slab);
  }
  Sun sun;
  sun.azimuth = 4.71238898;
  sun.elevation = 0.436332313;
  env.sun = sun;
  env.target = Eigen::Vector3d(2.2, 0.0, 0.0);
  return env;
}

struct Nodes {
  std::vector<Eigen::Isometry3d> X_WB;
  std::vector<ArmPoints> p_B, p_W;
};

Nodes MakeNodes(const RobotModel& robot, int n) {
  Nodes nodes;
  std::mt19937_64 gen(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d X_WB = BasePose(1.0 + u(gen), -0.5 + u(gen), 6.283 * u(gen));
    kern::ArmQ q;
    for (int j = 0; j < kern::kArmDof; ++j) {
      q[j] = robot.joints[j].q_min + u(gen) * (robot.joints[j].q_max - robot.joints[j].q_min);
    }
    kern::ArmSkeleton s;
    kern::ForwardSkeleton(robot.Arm(), q, &s);
    ArmPoints pb, pw;
    SkeletonPoints(s, robot.tool_length, robot.X_BM, &pb);
    SkeletonPoints(s, robot.tool_length, X_WB * robot.X_BM, &pw);
    nodes.X_WB.push_back(X_WB);
    nodes.p_B.push_back(pb);
    nodes.p_W.push_back(pw);
  }
  return nodes;
}

/// range(0): 0 self, 1 arm environment, 2 arm shadow, 3 rover environment (per pose),
/// 4 all node checks in the DP's order; range(1): 1 with a mesh obstacle.
void BM_NodeCheck(benchmark::State& state) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const CollisionModel model(robot, AnalogLike(state.range(1) != 0), PlannerSettings{});
  CollisionData data(model);
  const Nodes nodes = MakeNodes(robot, 4096);
  std::size_t i = 0;
  std::int64_t checks = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 4095;
    bool ok = true;
    switch (state.range(0)) {
      case 0:
        ok = model.SelfCollisionFree(nodes.p_B[k], &data);
        break;
      case 1:
        ok = model.ArmEnvironmentFree(nodes.p_W[k], &data);
        break;
      case 2:
        ok = model.ArmShadowFree(nodes.p_W[k], &data);
        break;
      case 3:
        ok = model.RoverEnvironmentFree(nodes.X_WB[k], &data);
        break;
      default:
        ok = model.SelfCollisionFree(nodes.p_B[k], &data) &&
             model.ArmEnvironmentFree(nodes.p_W[k], &data) &&
             model.ArmShadowFree(nodes.p_W[k], &data);
    }
    benchmark::DoNotOptimize(ok);
    ++checks;
  }
  state.counters["narrow_per_node"] =
      static_cast<double>(data.counters.narrow_phase_calls) / static_cast<double>(checks);
  state.counters["fcl_per_node"] =
      static_cast<double>(data.counters.fcl_calls) / static_cast<double>(checks);
  state.counters["rejected_per_node"] =
      static_cast<double>(data.counters.broad_phase_rejections) / static_cast<double>(checks);
}
BENCHMARK(BM_NodeCheck)->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1}})->ArgNames({"check", "mesh"});

}  // namespace
}  // namespace owb

BENCHMARK_MAIN();
