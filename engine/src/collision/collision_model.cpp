// The collision model of problem.md §4 items 3–5: self pairs, environment (obstacles + ground),
// shadow ray; broad phase (per-body AABBs per call, an AABB tree over the static obstacles)
// before the narrow phase of narrow_phase.cpp. Signed distances: collision_distances.cpp.
#include "collision/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "collision/fcl_impl.hpp"

namespace owb {

using collision_detail::Shape;
using collision_detail::ShapeType;

void SkeletonPoints(const kern::ArmSkeleton& skeleton, double tool_length,
                    const Eigen::Isometry3d& X_XM, ArmPoints* out) {
  ArmPoints& p = *out;
  p[static_cast<int>(ArmPoint::kMount)] = X_XM.translation();
  p[static_cast<int>(ArmPoint::kShoulder)] = X_XM * skeleton.p_MS;
  p[static_cast<int>(ArmPoint::kElbow)] = X_XM * skeleton.p_ME;
  p[static_cast<int>(ArmPoint::kWrist)] = X_XM * skeleton.p_MW;
  p[static_cast<int>(ArmPoint::kFlange)] = X_XM * skeleton.p_MF;
  p[static_cast<int>(ArmPoint::kTcp)] =
      X_XM * Eigen::Vector3d(skeleton.p_MF + tool_length * skeleton.R_MF.col(2));
}

CollisionData::CollisionData(const CollisionModel& model) {
  candidates_.resize(model.obstacles_.size() + 1);
  stack_.resize(model.bvh_.size() + 2);
  arm_.resize(model.arm_bodies_.size());
}

namespace {

Shape RoverShapeInB(const Body& b) {
  Shape s;
  switch (b.shape) {
    case ShapeKind::kSphere:
      s.type = ShapeType::kCapsule;
      s.cap = {b.p0_B, b.p0_B, b.radius};
      break;
    case ShapeKind::kCapsule:
      s.type = ShapeType::kCapsule;
      s.cap = {b.p0_B, b.p1_B, b.radius};
      break;
    case ShapeKind::kCylinder:
      s.type = ShapeType::kCylinder;
      s.cyl = {b.p0_B, b.p1_B, b.radius};
      break;
    case ShapeKind::kBox:
      s.type = ShapeType::kBox;
      s.box = {b.p0_B, b.R_B, 0.5 * b.size};
      break;
  }
  collision_detail::ComputeAabb(&s);
  return s;
}

Shape Transformed(const Shape& s, const Eigen::Isometry3d& X) {
  Shape t = s;
  t.cap.p0 = X * s.cap.p0;
  t.cap.p1 = X * s.cap.p1;
  t.cyl.p0 = X * s.cyl.p0;
  t.cyl.p1 = X * s.cyl.p1;
  t.box.centre = X * s.box.centre;
  t.box.R = X.linear() * s.box.R;
  collision_detail::ComputeAabb(&t);
  return t;
}

}  // namespace

CollisionModel::CollisionModel(const RobotModel& robot, const Environment& environment,
                               const PlannerSettings& settings)
    : impl_(std::make_unique<CollisionModelImpl>()) {
  margin_ = settings.collision_margin;
  self_on_ = settings.constraints.self_collision;
  env_on_ = settings.constraints.environment_collision;
  shadow_ignore_tool_ = settings.shadow_ignore_tool;

  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    const Body& b = robot.bodies[i];
    BodyGeom g;
    g.arm = b.attachment == Attachment::kArm;
    g.vs_ground = b.vs_ground;
    g.is_tool = b.is_tool;
    g.radius = b.radius;
    if (g.arm) {
      // Arm bodies are spanned between skeleton points: spheres at `from`, capsules (or, from
      // an override, cylinders) from → to. A box cannot be spanned by two points; it is
      // checked as the capsule of the same points and radius (docs/collision.md).
      g.from = static_cast<int>(b.from);
      g.to = b.shape == ShapeKind::kSphere ? g.from : static_cast<int>(b.to);
      g.cylinder = b.shape == ShapeKind::kCylinder;
      arm_slot_.push_back(static_cast<int>(arm_bodies_.size()));
      arm_bodies_.push_back(static_cast<int>(i));
    } else {
      g.shape_B = RoverShapeInB(b);
      arm_slot_.push_back(-1);
      rover_bodies_.push_back(static_cast<int>(i));
    }
    bodies_.push_back(g);
  }
  self_pairs_ = robot.self_pairs;

  for (const Obstacle& o : environment.obstacles) {
    Shape s;
    switch (o.shape) {
      case ObstacleShape::kBox:
        s.type = ShapeType::kBox;
        s.box = {o.X_WO.translation(), o.X_WO.linear(), 0.5 * o.size};
        break;
      case ObstacleShape::kSphere:
        s.type = ShapeType::kCapsule;
        s.cap = {o.X_WO.translation(), o.X_WO.translation(), o.radius};
        break;
      case ObstacleShape::kCylinder:
        s.type = ShapeType::kCylinder;
        s.cyl = {o.p0, o.p1, o.radius};
        break;
      case ObstacleShape::kCapsule:
        s.type = ShapeType::kCapsule;
        s.cap = {o.p0, o.p1, o.radius};
        break;
      case ObstacleShape::kMesh: {
        s.type = ShapeType::kMesh;
        s.mesh = static_cast<int>(impl_->meshes.size());
        auto verts =
            std::make_shared<std::vector<fcl::Vector3d>>(o.vertices.begin(), o.vertices.end());
        auto faces = std::make_shared<const std::vector<int>>();
        impl_->meshes.push_back(std::make_shared<const fcl::Convexd>(verts, 0, faces));
        s.lo = s.hi = o.vertices.empty() ? Eigen::Vector3d::Zero() : o.vertices.front();
        for (const Eigen::Vector3d& v : o.vertices) {
          s.lo = s.lo.cwiseMin(v);
          s.hi = s.hi.cwiseMax(v);
        }
        break;
      }
    }
    if (s.type != ShapeType::kMesh) collision_detail::ComputeAabb(&s);
    obstacles_.push_back(s);
  }
  std::vector<int> ids(obstacles_.size());
  std::iota(ids.begin(), ids.end(), 0);
  bvh_.reserve(2 * obstacles_.size() + 1);
  if (!ids.empty()) BuildBvh(&ids, 0, static_cast<int>(ids.size()));

  if (self_on_) {
    for (const auto& [a, b] : self_pairs_) pairs_.push_back({PairKind::kSelf, a, b});
  }
  if (env_on_) {
    for (int i = 0; i < BodyCount(); ++i) {
      for (int o = 0; o < ObstacleCount(); ++o) pairs_.push_back({PairKind::kEnvironment, i, o});
    }
    for (int i = 0; i < BodyCount(); ++i) {
      if (bodies_[i].vs_ground) pairs_.push_back({PairKind::kGround, i, -1});
    }
  }

  if (settings.constraints.shadow && environment.sun && environment.target &&
      environment.sun->elevation > 0.0) {
    shadow_active_ = true;
    ray_a_ = *environment.target;
    ray_b_ = ray_a_ + environment.sun->ray_length * environment.sun->Direction();
    for (int i = 0; i < BodyCount(); ++i) {
      if (!(shadow_ignore_tool_ && bodies_[i].is_tool)) shadow_bodies_.push_back(i);
    }
  }
}

CollisionModel::~CollisionModel() = default;

int CollisionModel::BuildBvh(std::vector<int>* ids, int begin, int end) {
  const int index = static_cast<int>(bvh_.size());
  bvh_.emplace_back();
  Eigen::Vector3d lo = obstacles_[(*ids)[begin]].lo;
  Eigen::Vector3d hi = obstacles_[(*ids)[begin]].hi;
  Eigen::Vector3d clo = 0.5 * (lo + hi);
  Eigen::Vector3d chi = clo;
  for (int k = begin; k < end; ++k) {
    const Shape& s = obstacles_[(*ids)[k]];
    lo = lo.cwiseMin(s.lo);
    hi = hi.cwiseMax(s.hi);
    const Eigen::Vector3d c = 0.5 * (s.lo + s.hi);
    clo = clo.cwiseMin(c);
    chi = chi.cwiseMax(c);
  }
  bvh_[index].lo = lo;
  bvh_[index].hi = hi;
  if (end - begin == 1) {
    bvh_[index].obstacle = (*ids)[begin];
    return index;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  std::nth_element(ids->begin() + begin, ids->begin() + mid, ids->begin() + end, [&](int a, int b) {
    const double ca = obstacles_[a].lo[axis] + obstacles_[a].hi[axis];
    const double cb = obstacles_[b].lo[axis] + obstacles_[b].hi[axis];
    return ca < cb || (ca == cb && a < b);
  });
  const int left = BuildBvh(ids, begin, mid);
  const int right = BuildBvh(ids, mid, end);
  bvh_[index].left = left;
  bvh_[index].right = right;
  return index;
}

int CollisionModel::QueryObstacles(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   double grow, CollisionData* data) const {
  if (bvh_.empty()) return 0;
  int count = 0;
  int top = 0;
  data->stack_[top++] = 0;
  while (top > 0) {
    const BvhNode& n = bvh_[data->stack_[--top]];
    if (!((n.lo.array() <= hi.array() + grow).all() && (lo.array() <= n.hi.array() + grow).all())) {
      continue;
    }
    if (n.obstacle >= 0) {
      data->candidates_[count++] = n.obstacle;
    } else {
      data->stack_[top++] = n.left;
      data->stack_[top++] = n.right;
    }
  }
  // Tree order is not obstacle order: sort so that the first colliding obstacle is the same
  // whatever the tree looks like (determinism of the counters).
  std::sort(data->candidates_.begin(), data->candidates_.begin() + count);
  return count;
}

Shape CollisionModel::ArmShape(int body, const ArmPoints& p) const {
  const BodyGeom& g = bodies_[body];
  Shape s;
  if (g.cylinder) {
    s.type = ShapeType::kCylinder;
    s.cyl = {p[g.from], p[g.to], g.radius};
  } else {
    s.type = ShapeType::kCapsule;
    s.cap = {p[g.from], p[g.to], g.radius};
  }
  collision_detail::ComputeAabb(&s);
  return s;
}

Shape CollisionModel::RoverShapeW(int body, const Eigen::Isometry3d& X_WB) const {
  return Transformed(bodies_[body].shape_B, X_WB);
}

Shape CollisionModel::BodyShapeW(int body, const Eigen::Isometry3d& X_WB,
                                 const ArmPoints& p_W) const {
  return bodies_[body].arm ? ArmShape(body, p_W) : RoverShapeW(body, X_WB);
}

void CollisionModel::PlaceArm(const ArmPoints& p, CollisionData* data) const {
  // In place: the hot loop must not build and copy whole Shape objects.
  for (std::size_t k = 0; k < arm_bodies_.size(); ++k) {
    const BodyGeom& g = bodies_[arm_bodies_[k]];
    Shape& s = data->arm_[k];
    if (g.cylinder) {
      s.type = ShapeType::kCylinder;
      s.cyl.p0 = p[g.from];
      s.cyl.p1 = p[g.to];
      s.cyl.radius = g.radius;
    } else {
      s.type = ShapeType::kCapsule;
      s.cap.p0 = p[g.from];
      s.cap.p1 = p[g.to];
      s.cap.radius = g.radius;
    }
    collision_detail::ComputeAabb(&s);
  }
}

bool CollisionModel::SelfCollisionFree(const ArmPoints& p_B, CollisionData* data) const {
  if (!self_on_) return true;
  PlaceArm(p_B, data);
  CollisionCounters& c = data->counters;
  for (const auto& [a, b] : self_pairs_) {
    const Shape& sa = bodies_[a].arm ? data->arm_[arm_slot_[a]] : bodies_[a].shape_B;
    const Shape& sb = bodies_[b].arm ? data->arm_[arm_slot_[b]] : bodies_[b].shape_B;
    if (!collision_detail::AabbNear(sa, sb, margin_) ||
        collision_detail::ProvablyApart(sa, sb, margin_)) {
      ++c.broad_phase_rejections;
      continue;
    }
    ++c.narrow_phase_calls;
    if (collision_detail::ShapeDistance(sa, sb, *impl_, &c.fcl_calls) < margin_) return false;
  }
  return true;
}

bool CollisionModel::ArmEnvironmentFree(const ArmPoints& p_W, CollisionData* data) const {
  if (!env_on_) return true;
  PlaceArm(p_W, data);
  CollisionCounters& c = data->counters;
  const int n_arm = static_cast<int>(arm_bodies_.size());
  for (int k = 0; k < n_arm; ++k) {
    if (bodies_[arm_bodies_[k]].vs_ground &&
        collision_detail::GroundDistance(data->arm_[k]) < margin_) {
      return false;
    }
  }
  if (obstacles_.empty() || n_arm == 0) return true;
  Eigen::Vector3d lo = data->arm_[0].lo;
  Eigen::Vector3d hi = data->arm_[0].hi;
  for (int k = 1; k < n_arm; ++k) {
    lo = lo.cwiseMin(data->arm_[k].lo);
    hi = hi.cwiseMax(data->arm_[k].hi);
  }
  const int n = QueryObstacles(lo, hi, margin_, data);
  c.broad_phase_rejections += static_cast<std::int64_t>(n_arm) * (ObstacleCount() - n);
  for (int j = 0; j < n; ++j) {
    const Shape& ob = obstacles_[data->candidates_[j]];
    for (int k = 0; k < n_arm; ++k) {
      const Shape& s = data->arm_[k];
      if (!collision_detail::AabbNear(s, ob, margin_) ||
          collision_detail::ProvablyApart(s, ob, margin_)) {
        ++c.broad_phase_rejections;
        continue;
      }
      ++c.narrow_phase_calls;
      if (collision_detail::ShapeDistance(s, ob, *impl_, &c.fcl_calls) < margin_) return false;
    }
  }
  return true;
}

bool CollisionModel::RoverEnvironmentFree(const Eigen::Isometry3d& X_WB,
                                          CollisionData* data) const {
  if (!env_on_) return true;
  CollisionCounters& c = data->counters;
  for (const int body : rover_bodies_) {
    const Shape s = RoverShapeW(body, X_WB);
    if (bodies_[body].vs_ground && collision_detail::GroundDistance(s) < margin_) return false;
    if (obstacles_.empty()) continue;
    const int n = QueryObstacles(s.lo, s.hi, margin_, data);
    c.broad_phase_rejections += ObstacleCount() - n;
    for (int j = 0; j < n; ++j) {
      const Shape& ob = obstacles_[data->candidates_[j]];
      ++c.narrow_phase_calls;
      if (collision_detail::ShapeDistance(s, ob, *impl_, &c.fcl_calls) < margin_) return false;
    }
  }
  return true;
}

namespace {

/// The segment misses the shape's AABB (exact slab test): a cheap reject for the shadow ray.
bool RayMissesAabb(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Shape& s) {
  kern::Box box;
  box.centre = 0.5 * (s.lo + s.hi);
  box.half = 0.5 * (s.hi - s.lo);
  return !kern::SegmentIntersectsBox(a, b, box);
}

}  // namespace

bool CollisionModel::ArmShadowFree(const ArmPoints& p_W, CollisionData* data) const {
  if (!shadow_active_) return true;
  PlaceArm(p_W, data);
  CollisionCounters& c = data->counters;
  for (std::size_t k = 0; k < arm_bodies_.size(); ++k) {
    if (shadow_ignore_tool_ && bodies_[arm_bodies_[k]].is_tool) continue;
    const Shape& s = data->arm_[k];
    if (RayMissesAabb(ray_a_, ray_b_, s)) {
      ++c.broad_phase_rejections;
      continue;
    }
    ++c.narrow_phase_calls;
    if (collision_detail::SegmentHits(ray_a_, ray_b_, s)) return false;
  }
  return true;
}

bool CollisionModel::RoverShadowFree(const Eigen::Isometry3d& X_WB, CollisionData* data) const {
  if (!shadow_active_) return true;
  CollisionCounters& c = data->counters;
  for (const int body : rover_bodies_) {
    if (shadow_ignore_tool_ && bodies_[body].is_tool) continue;
    const Shape s = RoverShapeW(body, X_WB);
    if (RayMissesAabb(ray_a_, ray_b_, s)) {
      ++c.broad_phase_rejections;
      continue;
    }
    ++c.narrow_phase_calls;
    if (collision_detail::SegmentHits(ray_a_, ray_b_, s)) return false;
  }
  return true;
}

}  // namespace owb
