// CollisionModel (problem.md §4 items 3–5, §6) against brute force: independent point signed
// distance functions sampled densely over one body of each pair, on random configurations of
// the built-in robot in an analog1-like environment; self pairs honoured; counters; gradients.
#include "collision/collision_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "robot/robot_kinematics.hpp"

namespace owb {
namespace {

using V3 = Eigen::Vector3d;

/// A body or obstacle for the brute force: a capsule, box or cylinder in W.
struct RefShape {
  int type = 0;  // 0 capsule, 1 box, 2 cylinder
  V3 p0 = V3::Zero(), p1 = V3::Zero();
  double r = 0.0;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  V3 half = V3::Zero();
};

double RefSdf(const RefShape& s, const V3& p) {
  if (s.type == 0) {
    const V3 d = s.p1 - s.p0;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - s.p0).dot(d) / l2, 0.0, 1.0) : 0.0;
    return (p - s.p0 - t * d).norm() - s.r;
  }
  if (s.type == 1) {
    const V3 q = (s.R.transpose() * (p - s.p0)).cwiseAbs() - s.half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  const V3 ax = s.p1 - s.p0;
  const double len = ax.norm();
  const V3 u = ax / len;
  const double t = (p - s.p0).dot(u);
  const double dr = (p - s.p0 - t * u).norm() - s.r;
  const double dz = std::max(-t, t - len);
  if (dr <= 0 && dz <= 0) return std::max(dr, dz);
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
}

/// Dense surface/axis samples of a shape: for capsules the axis (distance = min sdf - r).
std::vector<V3> Samples(const RefShape& s, double* offset) {
  std::vector<V3> out;
  *offset = 0.0;
  if (s.type == 0) {
    *offset = s.r;
    for (int k = 0; k <= 400; ++k) out.push_back(s.p0 + (k / 400.0) * (s.p1 - s.p0));
    return out;
  }
  if (s.type == 1) {
    constexpr int n = 40;
    for (int f = 0; f < 3; ++f) {
      const int a = (f + 1) % 3, b = (f + 2) % 3;
      for (const double sg : {-1.0, 1.0}) {
        for (int i = 0; i <= n; ++i) {
          for (int j = 0; j <= n; ++j) {
            V3 l;
            l[f] = sg * s.half[f];
            l[a] = (2.0 * i / n - 1.0) * s.half[a];
            l[b] = (2.0 * j / n - 1.0) * s.half[b];
            out.push_back(s.p0 + s.R * l);
          }
        }
      }
    }
    return out;
  }
  const V3 u = (s.p1 - s.p0).normalized();
  const V3 e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  constexpr int n = 60;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double th = 2 * M_PI * j / n;
      const V3 rim = s.r * (std::cos(th) * e1 + std::sin(th) * e2);
      out.push_back(s.p0 + (i / static_cast<double>(n)) * (s.p1 - s.p0) + rim);
      for (const V3& e : {s.p0, s.p1}) out.push_back(e + (i / static_cast<double>(n)) * rim);
    }
  }
  return out;
}

/// Brute-force distance between two shapes (sampling the first, sdf of the second), valid
/// when the true distance is positive or when the first is a capsule (axis sampling).
double BruteDistance(const RefShape& a, const RefShape& b) {
  double off = 0.0;
  const std::vector<V3> pts = Samples(a, &off);
  double best = std::numeric_limits<double>::infinity();
  for (const V3& p : pts) best = std::min(best, RefSdf(b, p));
  return best - off;
}

RefShape FromBody(const RobotModel& robot, const Body& b, const ArmPoints& p_W,
                  const Eigen::Isometry3d& X_WB) {
  RefShape s;
  if (b.attachment == Attachment::kArm) {
    s.type = 0;
    s.p0 = p_W[static_cast<int>(b.from)];
    s.p1 = b.shape == ShapeKind::kSphere ? s.p0 : p_W[static_cast<int>(b.to)];
    s.r = b.radius;
    return s;
  }
  (void)robot;
  s.type = b.shape == ShapeKind::kBox ? 1 : (b.shape == ShapeKind::kCylinder ? 2 : 0);
  s.p0 = X_WB * b.p0_B;
  s.p1 = b.shape == ShapeKind::kSphere ? s.p0 : V3(X_WB * b.p1_B);
  s.r = b.radius;
  s.R = X_WB.linear() * b.R_B;
  s.half = 0.5 * b.size;
  return s;
}

RefShape FromObstacle(const Obstacle& o) {
  RefShape s;
  switch (o.shape) {
    case ObstacleShape::kSphere:
      s.p0 = s.p1 = o.X_WO.translation();
      s.r = o.radius;
      break;
    case ObstacleShape::kCapsule:
      s.p0 = o.p0, s.p1 = o.p1, s.r = o.radius;
      break;
    case ObstacleShape::kCylinder:
      s.type = 2, s.p0 = o.p0, s.p1 = o.p1, s.r = o.radius;
      break;
    default:
      s.type = 1, s.p0 = o.X_WO.translation(), s.R = o.X_WO.linear(), s.half = 0.5 * o.size;
      break;
  }
  return s;
}

Obstacle MakeBox(const V3& c, const V3& size, double yaw) {
  Obstacle o;
  o.shape = ObstacleShape::kBox;
  o.X_WO.translation() = c;
  o.X_WO.linear() = Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix();
  o.size = size;
  return o;
}

/// analog1-like: a few obstacles around the rover's working area.
Environment MakeEnvironment() {
  Environment env;
  Obstacle rock;
  rock.shape = ObstacleShape::kSphere;
  rock.X_WO.translation() = V3(1.3, -0.6, 0.1);
  rock.radius = 0.3;
  env.obstacles.push_back(rock);
  env.obstacles.push_back(MakeBox(V3(1.2, 0.7, 0.3), V3(0.4, 0.4, 0.6), 0.4));
  Obstacle post;
  post.shape = ObstacleShape::kCylinder;
  post.p0 = V3(1.6, 0.0, 0.0);
  post.p1 = V3(1.6, 0.0, 1.0);
  post.radius = 0.1;
  env.obstacles.push_back(post);
  Obstacle pipe;
  pipe.shape = ObstacleShape::kCapsule;
  pipe.p0 = V3(0.4, 1.0, 0.8);
  pipe.p1 = V3(1.8, 0.3, 0.7);
  pipe.radius = 0.05;
  env.obstacles.push_back(pipe);
  Sun sun;
  sun.azimuth = 270.0 * M_PI / 180.0;
  sun.elevation = 25.0 * M_PI / 180.0;
  env.sun = sun;
  env.target = V3(1.1, -0.2, 0.0);
  return env;
}

struct Config {
  Eigen::Isometry3d X_WB;
  ArmPoints p_B, p_W;
};

Config RandomConfig(const RobotModel& robot, std::mt19937_64* gen) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Config c;
  c.X_WB = BasePose(0.4 * u(*gen) - 0.2, 0.4 * u(*gen) - 0.2, 2 * M_PI * u(*gen) - M_PI);
  kern::ArmQ q;
  for (int j = 0; j < kern::kArmDof; ++j) {
    q[j] = robot.joints[j].q_min + u(*gen) * (robot.joints[j].q_max - robot.joints[j].q_min);
  }
  kern::ArmSkeleton s;
  kern::ForwardSkeleton(robot.Arm(), q, &s);
  SkeletonPoints(s, robot.tool_length, robot.X_BM, &c.p_B);
  SkeletonPoints(s, robot.tool_length, c.X_WB * robot.X_BM, &c.p_W);
  return c;
}

TEST(CollisionModel, SkeletonPointsMatchRobotForward) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Q q{};
  for (double& v : q) v = u(gen);
  RobotPoints rp;
  RobotForward(robot, q, &rp);
  kern::ArmQ qa;
  std::copy(q.begin() + 3, q.end(), qa.begin());
  kern::ArmSkeleton s;
  kern::ForwardSkeleton(robot.Arm(), qa, &s);
  ArmPoints p;
  SkeletonPoints(s, robot.tool_length, rp.X_WB * robot.X_BM, &p);
  for (int k = 0; k < kArmPointCount; ++k) EXPECT_LT((p[k] - rp.p_W[k]).norm(), 1e-12) << k;
}

TEST(CollisionModel, DecisionsAndDistancesMatchBruteForce) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const Environment env = MakeEnvironment();
  PlannerSettings settings;
  const CollisionModel model(robot, env, settings);
  CollisionData data(model);
  const double margin = settings.collision_margin;
  std::mt19937_64 gen(42);
  std::vector<PairDistance> dist(model.Pairs().size());
  int self_hits = 0, env_hits = 0, shadow_hits = 0, compared = 0;
  for (int it = 0; it < 200; ++it) {
    const Config c = RandomConfig(robot, &gen);
    bool self_free = true, env_free = true, ambiguous_self = false, ambiguous_env = false;
    model.SignedDistances(c.X_WB, c.p_W, std::numeric_limits<double>::infinity(), &data, dist);
    for (std::size_t k = 0; k < model.Pairs().size(); ++k) {
      const CollisionPair& pr = model.Pairs()[k];
      const RefShape a = FromBody(robot, robot.bodies[pr.a], c.p_W, c.X_WB);
      double brute = 0.0;
      if (pr.kind == PairKind::kGround) {
        double off = 0.0;
        double low = 1e300;
        for (const V3& p : Samples(a, &off)) low = std::min(low, p.z());
        brute = low - off;
      } else {
        const RefShape b = pr.kind == PairKind::kSelf
                               ? FromBody(robot, robot.bodies[pr.b], c.p_W, c.X_WB)
                               : FromObstacle(env.obstacles[pr.b]);
        brute = (a.type != 0 && b.type == 0) ? BruteDistance(b, a) : BruteDistance(a, b);
        // Box-box and the like are FCL's (EPA in penetration): compare separated values only.
        if (a.type != 0 && b.type != 0 && brute < 0.01) brute = std::nan("");
      }
      const bool near = std::abs(dist[k].distance - margin) < 0.01;
      const bool fails = dist[k].distance < margin;
      if (pr.kind == PairKind::kSelf) {
        self_free = self_free && !fails;
        ambiguous_self = ambiguous_self || near;
      } else {
        env_free = env_free && !fails;
        ambiguous_env = ambiguous_env || near;
      }
      if (std::isnan(brute)) continue;
      ++compared;
      // Sampling error: ≤ 0.05 m spacing on box faces / cylinders; the kernels are exact.
      const double tol = a.type == 0 ? 2e-3 : 0.03;
      // FCL's GJK (box/cylinder pairs) converges to ~1e-6 relative.
      EXPECT_LE(dist[k].distance, brute + 1e-4) << "pair " << k << " it " << it;
      EXPECT_GE(dist[k].distance, brute - tol) << "pair " << k << " it " << it;
      if (std::abs(dist[k].normal_W.norm() - 1.0) < 1e-9) {
        EXPECT_LT((dist[k].p_b_W - dist[k].p_a_W - dist[k].distance * dist[k].normal_W).norm(),
                  1e-4);
      }
    }
    if (!ambiguous_self) {
      EXPECT_EQ(model.SelfCollisionFree(c.p_B, &data), self_free) << it;
    }
    if (!ambiguous_env) {
      EXPECT_EQ(model.ArmEnvironmentFree(c.p_W, &data) && model.RoverEnvironmentFree(c.X_WB, &data),
                env_free)
          << it;
    }
    self_hits += !self_free;
    env_hits += !env_free;
    // Shadow: brute force over the ray against every body (no margin).
    bool shadow_free = true;
    bool ambiguous_shadow = false;
    const RefShape ray{0, model.ShadowRayStart(), model.ShadowRayEnd(), 0.0};
    for (const Body& b : robot.bodies) {
      const RefShape s = FromBody(robot, b, c.p_W, c.X_WB);
      double best = 1e300;
      for (int k = 0; k <= 50000; ++k) {
        best = std::min(best, RefSdf(s, ray.p0 + (k / 50000.0) * (ray.p1 - ray.p0)));
      }
      shadow_free = shadow_free && best > 0;
      ambiguous_shadow = ambiguous_shadow || std::abs(best) < 1e-3;
    }
    const bool model_shadow =
        model.ArmShadowFree(c.p_W, &data) && model.RoverShadowFree(c.X_WB, &data);
    if (!ambiguous_shadow) {
      EXPECT_EQ(model_shadow, shadow_free) << it;
    }
    shadow_hits += !shadow_free;
  }
  EXPECT_GT(compared, 1000);
  // The random set must exercise both outcomes of every check.
  EXPECT_GT(self_hits, 5);
  EXPECT_LT(self_hits, 195);
  EXPECT_GT(env_hits, 2);
  EXPECT_LT(env_hits, 195);
  EXPECT_GT(shadow_hits, 0);
}

TEST(CollisionModel, OnlyTheListedSelfPairsAreChecked) {
  RobotModel robot = MakeAnalog1Iiwa14();
  PlannerSettings settings;
  std::mt19937_64 gen(3);
  const Config c = RandomConfig(robot, &gen);
  robot.self_pairs.clear();
  {
    const CollisionModel model(robot, Environment{}, settings);
    CollisionData data(model);
    EXPECT_TRUE(model.SelfCollisionFree(c.p_B, &data));
    EXPECT_EQ(data.counters.narrow_phase_calls, 0);
  }
  // upper_arm and elbow always overlap (consecutive bodies): listed, they always collide.
  robot.self_pairs = {{robot.BodyIndex("upper_arm"), robot.BodyIndex("elbow")}};
  const CollisionModel model(robot, Environment{}, settings);
  CollisionData data(model);
  for (int it = 0; it < 50; ++it) {
    EXPECT_FALSE(model.SelfCollisionFree(RandomConfig(robot, &gen).p_B, &data));
  }
  int self = 0;
  for (const CollisionPair& pr : model.Pairs()) self += pr.kind == PairKind::kSelf;
  EXPECT_EQ(self, 1);
  EXPECT_EQ(model.Pairs()[0].kind, PairKind::kSelf);
}

TEST(CollisionModel, BroadPhaseRejectsFarObstaclesWithoutNarrowPhase) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  Environment env;
  for (int k = 0; k < 20; ++k)
    env.obstacles.push_back(MakeBox(V3(20.0 + k, 5.0, 0.3), V3(0.3, 0.3, 0.6), 0.1 * k));
  const CollisionModel model(robot, env, PlannerSettings{});
  CollisionData data(model);
  std::mt19937_64 gen(5);
  const Config c = RandomConfig(robot, &gen);
  EXPECT_TRUE(model.RoverEnvironmentFree(c.X_WB, &data));
  const bool arm_free = model.ArmEnvironmentFree(c.p_W, &data);
  (void)arm_free;  // the ground may or may not be hit; obstacles are far
  EXPECT_EQ(data.counters.narrow_phase_calls, 0);
  EXPECT_GT(data.counters.broad_phase_rejections, 0);
  EXPECT_EQ(data.counters.fcl_calls, 0);
}

TEST(CollisionModel, MeshObstacleEqualsItsBoxAndUsesFcl) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  Environment box_env, mesh_env;
  const Obstacle box = MakeBox(V3(1.0, 0.2, 0.5), V3(0.5, 0.3, 0.8), 0.3);
  box_env.obstacles.push_back(box);
  Obstacle mesh;
  mesh.shape = ObstacleShape::kMesh;
  for (int k = 0; k < 8; ++k) {
    const V3 s((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
    mesh.vertices.push_back(box.X_WO * V3(s.cwiseProduct(box.size)));
  }
  mesh_env.obstacles.push_back(mesh);
  const CollisionModel mb(robot, box_env, PlannerSettings{});
  const CollisionModel mm(robot, mesh_env, PlannerSettings{});
  CollisionData db(mb), dm(mm);
  std::mt19937_64 gen(11);
  std::vector<PairDistance> rb(mb.Pairs().size()), rm(mm.Pairs().size());
  int checked = 0;
  for (int it = 0; it < 100; ++it) {
    const Config c = RandomConfig(robot, &gen);
    mb.SignedDistances(c.X_WB, c.p_W, std::numeric_limits<double>::infinity(), &db, rb);
    mm.SignedDistances(c.X_WB, c.p_W, std::numeric_limits<double>::infinity(), &dm, rm);
    for (std::size_t k = 0; k < rb.size(); ++k) {
      if (mb.Pairs()[k].kind != PairKind::kEnvironment) continue;
      if (robot.bodies[mb.Pairs()[k].a].attachment != Attachment::kArm) continue;
      if (rb[k].distance > 0.005) {
        EXPECT_NEAR(rm[k].distance, rb[k].distance, 1e-4) << it << " pair " << k;
        ++checked;
      } else {
        EXPECT_LT(rm[k].distance, 0.005 + 1e-4);
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(dm.counters.fcl_calls, 0);
}

TEST(CollisionModel, GradientFollowsTheHeaderContract) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  const Environment env = MakeEnvironment();
  const CollisionModel model(robot, env, PlannerSettings{});
  CollisionData data(model);
  std::mt19937_64 gen(99);
  std::vector<PairDistance> d0(model.Pairs().size()), dp(model.Pairs().size()),
      dm(model.Pairs().size());
  int checked = 0;
  for (int it = 0; it < 40; ++it) {
    const Config c = RandomConfig(robot, &gen);
    model.SignedDistances(c.X_WB, c.p_W, 1e9, &data, d0);
    for (int point = 1; point < kArmPointCount; ++point) {
      for (int axis = 0; axis < 3; ++axis) {
        const double eps = 1e-6;
        ArmPoints pp = c.p_W, pm = c.p_W;
        pp[point][axis] += eps;
        pm[point][axis] -= eps;
        model.SignedDistances(c.X_WB, pp, 1e9, &data, dp);
        model.SignedDistances(c.X_WB, pm, 1e9, &data, dm);
        for (std::size_t k = 0; k < d0.size(); ++k) {
          const CollisionPair& pr = model.Pairs()[k];
          double g = 0.0;
          const Body& a = robot.bodies[pr.a];
          if (a.attachment == Attachment::kArm) {
            const int from = static_cast<int>(a.from);
            const int to = a.shape == ShapeKind::kSphere ? from : static_cast<int>(a.to);
            if (from == point) g += -(1.0 - d0[k].s_a) * d0[k].normal_W[axis];
            if (to == point) g += -d0[k].s_a * d0[k].normal_W[axis];
          }
          if (pr.kind == PairKind::kSelf && robot.bodies[pr.b].attachment == Attachment::kArm) {
            const Body& b = robot.bodies[pr.b];
            const int from = static_cast<int>(b.from);
            const int to = b.shape == ShapeKind::kSphere ? from : static_cast<int>(b.to);
            if (from == point) g += (1.0 - d0[k].s_b) * d0[k].normal_W[axis];
            if (to == point) g += d0[k].s_b * d0[k].normal_W[axis];
          }
          const double fp = (dp[k].distance - d0[k].distance) / eps;
          const double fm = (d0[k].distance - dm[k].distance) / eps;
          if (std::abs(fp - fm) > 1e-4) continue;  // a kink
          EXPECT_NEAR(0.5 * (fp + fm), g, 2e-4) << "pair " << k << " point " << point;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(CollisionModel, SwitchedOffConstraintsHoldAndShadowNeedsSun) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  Environment env = MakeEnvironment();
  PlannerSettings s;
  s.constraints.self_collision = false;
  s.constraints.environment_collision = false;
  s.constraints.shadow = false;
  const CollisionModel off(robot, env, s);
  CollisionData d(off);
  std::mt19937_64 gen(1);
  for (int it = 0; it < 20; ++it) {
    const Config c = RandomConfig(robot, &gen);
    EXPECT_TRUE(off.SelfCollisionFree(c.p_B, &d));
    EXPECT_TRUE(off.ArmEnvironmentFree(c.p_W, &d));
    EXPECT_TRUE(off.RoverEnvironmentFree(c.X_WB, &d));
    EXPECT_TRUE(off.ArmShadowFree(c.p_W, &d));
  }
  EXPECT_TRUE(off.Pairs().empty());
  env.sun->elevation = -0.1;
  EXPECT_FALSE(CollisionModel(robot, env, PlannerSettings{}).ShadowActive());
}

}  // namespace
}  // namespace owb

namespace owb {
namespace {

// Random sweep --wide seed 1133: the chassis (a box, so FCL's libccd EPA) deep inside a box
// obstacle at an Ipopt iterate of the smoothing; EPA threw "Cannot compute face normal for a
// degenerate (zero-area) triangle" and the plan ended with an internal error. The pose is the
// one FCL printed (its transforms to 19 digits). The pair now gets the exact separating-axis
// depth, with a unit normal and witness points that follow the convention.
TEST(CollisionModel, BoxBoxPenetrationThatDefeatsEpaStillGivesADepth) {
  const RobotModel robot = MakeAnalog1Iiwa14();
  Environment env;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  X_WO.linear() << 0.91282852744025688718, 0.40834309041693378495, 0, -0.40834309041693378495,
      0.91282852744025688718, 0, 0, 0, 1;
  X_WO.translation() = V3(1.161000000000000032, -0.61099999999999998757, 0.23000000000000000999);
  Obstacle box = MakeBox(V3::Zero(), V3(0.532, 0.757, 0.46), 0.0);
  box.X_WO = X_WO;
  env.obstacles.push_back(box);
  const CollisionModel model(robot, env, PlannerSettings{});
  CollisionData data(model);
  Config c;
  c.X_WB.setIdentity();
  c.X_WB.linear() << -0.18055019478351264084, 0.98356577165110603556, 0, -0.98356577165110603556,
      -0.18055019478351264084, 0, 0, 0, 1;
  c.X_WB.translation() = V3(0.6103438957288493949, -1.1650319505120723118, 0.0);
  kern::ArmQ q{};
  kern::ArmSkeleton s;
  kern::ForwardSkeleton(robot.Arm(), q, &s);
  SkeletonPoints(s, robot.tool_length, c.X_WB * robot.X_BM, &c.p_W);
  std::vector<PairDistance> d(model.Pairs().size());
  ASSERT_NO_THROW(
      model.SignedDistances(c.X_WB, c.p_W, std::numeric_limits<double>::infinity(), &data, d));
  int chassis = -1;
  for (std::size_t k = 0; k < model.Pairs().size(); ++k) {
    const auto& p = model.Pairs()[k];
    if (p.kind == PairKind::kEnvironment && robot.bodies[p.a].name == "chassis")
      chassis = static_cast<int>(k);
  }
  ASSERT_GE(chassis, 0);
  // The depth by the separating axis theorem: the smallest overlap of the two boxes' projections
  // over their 15 candidate axes (face normals, edge cross products) is the exact depth.
  const Eigen::Matrix3d Ra = c.X_WB.linear();
  const V3 ca = c.X_WB * V3(0.0, 0.0, 0.35);
  const V3 ha(0.6, 0.4, 0.2);
  const Eigen::Matrix3d Rb = X_WO.linear();
  const V3 hb = 0.5 * V3(0.532, 0.757, 0.46);
  std::vector<V3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(Ra.col(i));
    axes.push_back(Rb.col(i));
    for (int j = 0; j < 3; ++j) {
      const V3 x = Ra.col(i).cross(Rb.col(j));
      if (x.norm() > 1e-9) axes.push_back(x.normalized());
    }
  }
  double depth = std::numeric_limits<double>::infinity();
  for (const V3& n : axes) {
    const double ra = (Ra.transpose() * n).cwiseAbs().dot(ha);
    const double rb = (Rb.transpose() * n).cwiseAbs().dot(hb);
    depth = std::min(depth, ra + rb - std::abs(n.dot(X_WO.translation() - ca)));
  }
  ASSERT_GT(depth, 0.0);
  EXPECT_NEAR(d[chassis].distance, -depth, 1e-12);
  EXPECT_NEAR(d[chassis].normal_W.norm(), 1.0, 1e-12);
  // The normal points from the chassis toward the obstacle.
  EXPECT_GT(d[chassis].normal_W.dot(X_WO.translation() - ca), 0.0);
}

}  // namespace
}  // namespace owb
