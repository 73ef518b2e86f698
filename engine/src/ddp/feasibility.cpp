// problem.md §4 items 1–5 (node constraints) and §5 (node cost σ·ζ_TV·w_i).
#include "ddp/feasibility.hpp"

#include <algorithm>

#include "cost/trajectory_cost.hpp"
#include "kernels/ik_batch.hpp"
#include "robot/robot_kinematics.hpp"

namespace owb {
namespace {

constexpr int kPoseGrain = 32;

enum Count : int {
  kNoIk = 0,
  kJointLimits,
  kForbidden,
  kSelf,
  kEnvironment,
  kShadow,
  kFeasible,
};

}  // namespace

void SetCandidates(const Problem& problem, const Lattice& lattice, const LayerSpec& spec,
                   LayerScratch* s) {
  const Task& task = problem.task;
  const int n = static_cast<int>(task.waypoints.size());
  const std::optional<BasePose2>& fixed =
      spec.waypoint == 0 ? task.start_base
                         : (spec.waypoint == n - 1 ? task.goal_base : std::nullopt);
  s->candidates.clear();
  s->x.clear();
  s->y.clear();
  s->h.clear();
  if (fixed) {
    s->candidates.push_back({0, 0, -1});
    s->x.push_back(fixed->x);
    s->y.push_back(fixed->y);
    s->h.push_back(kern::WrapAngle(fixed->h));
  } else {
    EnumerateCandidates(problem, lattice, spec.waypoint, &s->candidates);
    for (const LatticePose& p : s->candidates) {
      s->x.push_back(lattice.X(p.k));
      s->y.push_back(lattice.Y(p.l));
      s->h.push_back(lattice.Heading(p.m));
    }
  }
  const std::size_t poses = s->candidates.size();
  const std::size_t slots = poses * kern::kMaxIkBranches;
  for (auto& v : s->q) v.resize(slots);
  s->branch.resize(slots);
  s->feasible.assign(slots, 0);
  s->count.assign(poses, 0);
  s->pose_cost.assign(poses, 0.0);
  s->pose_counts.assign(poses, {});
}

void SolveLayerIk(const Problem& problem, const LayerSpec& spec, const Executor& exec,
                  LayerScratch* s) {
  const RobotModel& robot = problem.robot;
  const kern::SrsArm arm = robot.Arm();
  const Waypoint& wp = problem.task.waypoints[spec.waypoint];
  kern::IkBatchTask task;
  task.R_WF = wp.quat.normalized().toRotationMatrix();
  task.p_WF = wp.p - robot.tool_length * task.R_WF.col(2);
  task.q3 = wp.q3;
  task.R_BM = robot.X_BM.linear();
  task.p_BM = robot.X_BM.translation();
  kern::IkTableView view;
  for (int j = 0; j < kern::kArmDof; ++j) view.q[j] = s->q[j].data();
  view.branch = s->branch.data();
  view.count = s->count.data();
  const double* x = s->x.data();
  const double* y = s->y.data();
  const double* h = s->h.data();
  exec.For(0, static_cast<int>(s->candidates.size()), 4 * kPoseGrain,
           [&](int b, int e, int /*slot*/) {
             kern::SolveIkBatch(arm, task, x, y, h, b, e, view, /*filter_limits=*/false);
           });
}

void CheckLayerNodes(const Problem& problem, const NodeChecks& checks, const LayerSpec& spec,
                     const Executor& exec, LayerScratch* s, Layer* layer, LayerDiagnostics* diag) {
  const RobotModel& robot = problem.robot;
  const kern::SrsArm arm = robot.Arm();
  const ConstraintSwitches& on = problem.planner.constraints;
  const double margin = problem.planner.joint_limit_margin;
  const double sigma = problem.planner.sigma;
  const bool shadow = spec.last && checks.shadow_active();
  const Eigen::Isometry3d X_BM = robot.X_BM;

  exec.For(0, static_cast<int>(s->candidates.size()), kPoseGrain, [&](int b, int e, int slot) {
    NodeCheckData& data = s->check_data[static_cast<std::size_t>(slot)];
    for (int p = b; p < e; ++p) {
      auto& counts = s->pose_counts[static_cast<std::size_t>(p)];
      s->pose_cost[p] =
          sigma * TargetVisibility(robot, problem.environment.target, s->x[p], s->y[p], s->h[p]) *
          spec.weight;
      const int n = s->count[p];
      if (n == 0) {
        counts[kNoIk] = 1;
        continue;
      }
      const int base = p * kern::kMaxIkBranches;
      std::array<bool, kern::kMaxIkBranches> alive{};
      int n_alive = 0;
      for (int k = 0; k < n; ++k) {
        kern::ArmQ q;
        for (int j = 0; j < kern::kArmDof; ++j) q[j] = s->q[j][base + k];
        alive[k] = !on.joint_limits || kern::WithinLimits(arm, q, margin);
        if (alive[k]) {
          ++n_alive;
        } else {
          ++counts[kJointLimits];
        }
      }
      if (n_alive == 0) continue;
      const PoseVerdict pose = checks.CheckPose(s->x[p], s->y[p], s->h[p], spec.last, data);
      if (on.forbidden_areas && pose.forbidden) {
        counts[kForbidden] += n_alive;
        continue;
      }
      const Eigen::Isometry3d X_WB = BasePose(s->x[p], s->y[p], s->h[p]);
      const Eigen::Isometry3d X_WM = X_WB * X_BM;
      for (int k = 0; k < n; ++k) {
        if (!alive[k]) continue;
        kern::ArmQ q;
        for (int j = 0; j < kern::kArmDof; ++j) q[j] = s->q[j][base + k];
        kern::ArmSkeleton sk;
        kern::ForwardSkeleton(arm, q, &sk);
        const Eigen::Vector3d p_MT = sk.p_MF + robot.tool_length * sk.R_MF.col(2);
        const std::array<Eigen::Vector3d, 6> p_M = {
            Eigen::Vector3d::Zero(), sk.p_MS, sk.p_ME, sk.p_MW, sk.p_MF, p_MT};
        std::array<Eigen::Vector3d, 6> p_B;
        std::array<Eigen::Vector3d, 6> p_W;
        for (int a = 0; a < 6; ++a) {
          p_B[a] = X_BM * p_M[a];
          p_W[a] = X_WM * p_M[a];
        }
        if (on.self_collision && checks.SelfCollides(p_B, data)) {
          ++counts[kSelf];
          continue;
        }
        if (on.environment_collision &&
            (pose.environment_hit || checks.ArmEnvironmentCollides(p_W, data))) {
          ++counts[kEnvironment];
          continue;
        }
        if (shadow && (pose.shadow_hit || checks.ArmShadows(p_W, data))) {
          ++counts[kShadow];
          continue;
        }
        s->feasible[base + k] = 1;
        ++counts[kFeasible];
      }
    }
  });

  // Compaction (serial, O(slots)): poses with a feasible node, nodes in (k, l, m, b) order.
  *diag = LayerDiagnostics{};
  diag->waypoint = spec.waypoint;
  int n_nodes = 0;
  int n_poses = 0;
  for (std::size_t p = 0; p < s->candidates.size(); ++p) {
    const auto& c = s->pose_counts[p];
    diag->candidates += c[kNoIk] != 0 ? 1 : s->count[p];
    diag->no_ik += c[kNoIk];
    diag->joint_limits += c[kJointLimits];
    diag->forbidden_area += c[kForbidden];
    diag->self_collision += c[kSelf];
    diag->environment_collision += c[kEnvironment];
    diag->shadow += c[kShadow];
    diag->feasible += c[kFeasible];
    n_nodes += c[kFeasible];
    n_poses += c[kFeasible] > 0 ? 1 : 0;
  }
  layer->waypoint = spec.waypoint;
  layer->Resize(n_nodes);
  LayerPoses& poses = layer->poses;
  poses.lattice.clear();
  poses.x.clear();
  poses.y.clear();
  poses.h.clear();
  poses.first.clear();
  poses.lattice.reserve(n_poses);
  int node = 0;
  for (std::size_t p = 0; p < s->candidates.size(); ++p) {
    if (s->pose_counts[p][kFeasible] == 0) continue;
    const auto pose_index = static_cast<std::int32_t>(poses.lattice.size());
    poses.lattice.push_back(s->candidates[p]);
    poses.x.push_back(s->x[p]);
    poses.y.push_back(s->y[p]);
    poses.h.push_back(s->h[p]);
    poses.first.push_back(node);
    const std::size_t base = p * kern::kMaxIkBranches;
    for (int k = 0; k < s->count[p]; ++k) {
      if (!s->feasible[base + k]) continue;
      layer->pose[node] = pose_index;
      layer->branch[node] = s->branch[base + k];
      for (int j = 0; j < kern::kArmDof; ++j) layer->q[j][node] = s->q[j][base + k];
      layer->node_cost[node] = s->pose_cost[p];
      ++node;
    }
  }
  poses.first.push_back(node);
}

}  // namespace owb
