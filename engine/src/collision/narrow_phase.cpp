// Narrow-phase dispatch (problem.md §4 items 3–5, §6): primitive pairs go to the exact kernels
// of kernels/distance.hpp; box/cylinder pairs and convex meshes go to FCL (GJK for distances,
// libccd's EPA for penetration depths in the signed case).
#include "collision/narrow_phase.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <utility>

#include "collision/fcl_impl.hpp"

namespace owb::collision_detail {
namespace {

// The least depth FclWitness reports for shapes in contact when FCL gives none, m.
constexpr double kLeastDepth = 1e-9;

using V3 = Eigen::Vector3d;

/// A shape as an FCL geometry on the stack (no allocation) with its pose in W.
struct FclShape {
  fcl::Sphered sphere{1.0};
  fcl::Capsuled capsule{1.0, 1.0};
  fcl::Boxd box{1.0, 1.0, 1.0};
  fcl::Cylinderd cylinder{1.0, 1.0};
  const fcl::CollisionGeometryd* geom = nullptr;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
};

void AxisPose(const V3& p0, const V3& p1, fcl::Transform3d* tf, double* length) {
  const V3 ax = p1 - p0;
  *length = ax.norm();
  tf->setIdentity();
  tf->translation() = 0.5 * (p0 + p1);
  if (*length > 1e-12) {
    tf->linear() = Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), ax / *length).toRotationMatrix();
  }
}

void MakeFcl(const Shape& s, const CollisionModelImpl& impl, FclShape* f) {
  double length = 0.0;
  switch (s.type) {
    case ShapeType::kCapsule:
      AxisPose(s.cap.p0, s.cap.p1, &f->tf, &length);
      if (length > 1e-12) {
        f->capsule.radius = s.cap.radius;
        f->capsule.lz = length;
        f->geom = &f->capsule;
      } else {
        f->sphere.radius = s.cap.radius;
        f->geom = &f->sphere;
      }
      break;
    case ShapeType::kBox:
      f->box.side = 2.0 * s.box.half;
      f->tf.setIdentity();
      f->tf.linear() = s.box.R;
      f->tf.translation() = s.box.centre;
      f->geom = &f->box;
      break;
    case ShapeType::kCylinder:
      AxisPose(s.cyl.p0, s.cyl.p1, &f->tf, &length);
      f->cylinder.radius = s.cyl.radius;
      f->cylinder.lz = length;
      f->geom = &f->cylinder;
      break;
    case ShapeType::kMesh:
      f->tf.setIdentity();
      f->geom = impl.meshes[static_cast<std::size_t>(s.mesh)].get();
      break;
  }
}

V3 AabbCentre(const Shape& s) { return 0.5 * (s.lo + s.hi); }

// The unit direction from a's bounding-box centre to b's (x when they coincide): the normal
// where the witness points give none.
V3 CentreDirection(const Shape& a, const Shape& b) {
  const V3 c = AabbCentre(b) - AabbCentre(a);
  return c.norm() > 1e-12 ? V3(c.normalized()) : V3::UnitX();
}

// FCL's signed distance (libccd: GJK, EPA in penetration); false when FCL throws. libccd's EPA
// rejects some deep penetrations ("Cannot compute face normal for a degenerate (zero-area)
// triangle", random sweep --wide seed 1133). FCL's own solver (GST_INDEP) is no retry: for a
// penetrating pair other than box–box its EPA reports a negative depth that trips an assert
// compiled into libfcl (an abort, not an exception).
bool TryFclDistance(const FclShape& fa, const FclShape& fb, fcl::DistanceResultd* result) {
  try {
    fcl::DistanceRequestd request(true, true);
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::distance(fa.geom, fa.tf, fb.geom, fb.tf, request, *result);
    return std::isfinite(result->min_distance);
  } catch (const std::exception&) {
    return false;
  }
}

// Two boxes in contact: the exact penetration depth by the separating axis theorem (the least
// overlap of the projections over the 15 candidate axes: both boxes' face normals and the
// cross products of their edges), the normal that axis from a toward b, p_a a's support point
// along it and p_b = p_a + distance·normal.
void BoxBoxPenetration(const kern::Box& a, const kern::Box& b, kern::Witness* w) {
  const V3 d = b.centre - a.centre;
  double best = std::numeric_limits<double>::infinity();
  V3 best_n = V3::UnitX();
  const auto axis = [&](const V3& n) {
    const double ra = (a.R.transpose() * n).cwiseAbs().dot(a.half);
    const double rb = (b.R.transpose() * n).cwiseAbs().dot(b.half);
    const double along = n.dot(d);
    const double overlap = ra + rb - std::abs(along);
    if (overlap < best) {
      best = overlap;
      best_n = along >= 0.0 ? n : V3(-n);
    }
  };
  for (int i = 0; i < 3; ++i) {
    axis(a.R.col(i));
    axis(b.R.col(i));
    for (int j = 0; j < 3; ++j) {
      const V3 x = a.R.col(i).cross(b.R.col(j));
      if (x.norm() > 1e-9) axis(x.normalized());
    }
  }
  const double depth = std::max(best, kLeastDepth);
  V3 p_a = a.centre;
  for (int k = 0; k < 3; ++k) {
    p_a += (best_n.dot(a.R.col(k)) >= 0.0 ? 1.0 : -1.0) * a.half[k] * a.R.col(k);
  }
  w->distance = -depth;
  w->normal = best_n;
  w->p_a = p_a;
  w->p_b = p_a - depth * best_n;  // normal = (p_b - p_a) / distance
  w->s = 0.0;
  w->t = 0.0;
}

void FclWitness(const Shape& a, const Shape& b, const CollisionModelImpl& impl, kern::Witness* w) {
  FclShape fa;
  FclShape fb;
  MakeFcl(a, impl, &fa);
  MakeFcl(b, impl, &fb);
  fcl::DistanceResultd result;
  if (!TryFclDistance(fa, fb, &result)) {
    // No depth from FCL: the shapes are in contact (EPA runs only then).
    if (a.type == ShapeType::kBox && b.type == ShapeType::kBox) {
      BoxBoxPenetration(a.box, b.box, w);
      return;
    }
    // Otherwise an estimate that only steers Ipopt (the verdict "in contact" is exact): the
    // bounding boxes' overlap along its thinnest axis as the depth, the normal between their
    // centres.
    const V3 overlap = a.hi.cwiseMin(b.hi) - a.lo.cwiseMax(b.lo);
    w->distance = -std::max(overlap.cwiseMax(0.0).minCoeff(), kLeastDepth);
    w->normal = CentreDirection(a, b);
    w->p_a = AabbCentre(a);
    w->p_b = w->p_a + w->distance * w->normal;  // the convention normal = (p_b - p_a) / distance
    w->s = 0.0;
    w->t = 0.0;
    if (a.type == ShapeType::kCapsule) {
      kern::PointSegmentDistance(w->p_a, a.cap.p0, a.cap.p1, &w->s);
    }
    return;
  }
  w->distance = result.min_distance;
  w->p_a = result.nearest_points[0];
  w->p_b = result.nearest_points[1];
  const V3 e = w->p_b - w->p_a;
  if (std::abs(w->distance) > 1e-12 && e.norm() > 1e-12) {
    w->normal = e / w->distance;
    w->normal.normalize();
  } else {
    w->normal = CentreDirection(a, b);
  }
  w->s = 0.0;
  w->t = 0.0;
  if (a.type == ShapeType::kCapsule) {
    kern::PointSegmentDistance(w->p_a - a.cap.radius * w->normal, a.cap.p0, a.cap.p1, &w->s);
  }
}

double FclDistance(const Shape& a, const Shape& b, const CollisionModelImpl& impl) {
  FclShape fa;
  FclShape fb;
  MakeFcl(a, impl, &fa);
  MakeFcl(b, impl, &fb);
  fcl::DistanceRequestd request(false, false);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  try {
    const double d = fcl::distance(fa.geom, fa.tf, fb.geom, fb.tf, request, result);
    return d > 0.0 ? d : -1.0;  // in contact: no depth on this path
  } catch (const std::exception&) {
    return -1.0;  // FCL failed: reported as contact, never as clearance
  }
}

}  // namespace

void ComputeAabb(Shape* s) {
  switch (s->type) {
    case ShapeType::kCapsule:
      s->lo = s->cap.p0.cwiseMin(s->cap.p1).array() - s->cap.radius;
      s->hi = s->cap.p0.cwiseMax(s->cap.p1).array() + s->cap.radius;
      break;
    case ShapeType::kBox: {
      const V3 ext = s->box.R.cwiseAbs() * s->box.half;
      s->lo = s->box.centre - ext;
      s->hi = s->box.centre + ext;
      break;
    }
    case ShapeType::kCylinder: {
      const V3 ax = s->cyl.p1 - s->cyl.p0;
      const double len = ax.norm();
      const V3 u = len > 1e-12 ? V3(ax / len) : V3::UnitZ();
      V3 ext;
      for (int i = 0; i < 3; ++i) {
        ext[i] = 0.5 * len * std::abs(u[i]) +
                 s->cyl.radius * std::sqrt(std::max(0.0, 1.0 - u[i] * u[i]));
      }
      const V3 c = 0.5 * (s->cyl.p0 + s->cyl.p1);
      s->lo = c - ext;
      s->hi = c + ext;
      break;
    }
    case ShapeType::kMesh:
      break;
  }
}

double AabbDistance(const Shape& a, const Shape& b) {
  const V3 gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi).cwiseMax(0.0);
  return gap.norm();
}

bool ProvablyApart(const Shape& a, const Shape& b, double margin) {
  const Shape* pa = &a;
  const Shape* pb = &b;
  if (pa->type == ShapeType::kCylinder) std::swap(pa, pb);
  if (pa->type != ShapeType::kCapsule || pb->type != ShapeType::kCylinder) return false;
  const kern::Capsule hull{pb->cyl.p0, pb->cyl.p1, pb->cyl.radius};
  return kern::CapsuleCapsuleDistance(pa->cap, hull) >= margin + kApartSlack;
}

double ShapeDistance(const Shape& a, const Shape& b, const CollisionModelImpl& impl,
                     std::int64_t* fcl_calls) {
  const Shape* pa = &a;
  const Shape* pb = &b;
  if (pa->type != ShapeType::kCapsule && pb->type == ShapeType::kCapsule) std::swap(pa, pb);
  if (pa->type == ShapeType::kCapsule) {
    switch (pb->type) {
      case ShapeType::kCapsule:
        return kern::CapsuleCapsuleDistance(pa->cap, pb->cap);
      case ShapeType::kBox:
        return kern::CapsuleBoxDistance(pa->cap, pb->box);
      case ShapeType::kCylinder:
        return kern::CapsuleCylinderDistance(pa->cap, pb->cyl);
      case ShapeType::kMesh:
        break;
    }
  }
  ++*fcl_calls;
  return FclDistance(a, b, impl);
}

void ShapeWitness(const Shape& a, const Shape& b, const CollisionModelImpl& impl,
                  std::int64_t* fcl_calls, kern::Witness* w) {
  if (a.type != ShapeType::kCapsule && b.type == ShapeType::kCapsule &&
      a.type != ShapeType::kMesh) {
    ShapeWitness(b, a, impl, fcl_calls, w);
    std::swap(w->p_a, w->p_b);
    std::swap(w->s, w->t);
    w->normal = -w->normal;
    return;
  }
  if (a.type == ShapeType::kCapsule) {
    switch (b.type) {
      case ShapeType::kCapsule:
        kern::CapsuleCapsuleWitness(a.cap, b.cap, w);
        return;
      case ShapeType::kBox:
        kern::CapsuleBoxWitness(a.cap, b.box, w);
        return;
      case ShapeType::kCylinder:
        kern::CapsuleCylinderWitness(a.cap, b.cyl, w);
        return;
      case ShapeType::kMesh:
        break;
    }
  }
  ++*fcl_calls;
  FclWitness(a, b, impl, w);
}

double GroundDistance(const Shape& a) {
  switch (a.type) {
    case ShapeType::kCapsule:
      return kern::CapsulePlaneZDistance(a.cap);
    case ShapeType::kBox:
      return kern::BoxPlaneZDistance(a.box);
    case ShapeType::kCylinder:
      return kern::CylinderPlaneZDistance(a.cyl);
    case ShapeType::kMesh:
      break;
  }
  return a.lo.z();
}

void GroundWitness(const Shape& a, kern::Witness* w) {
  if (a.type == ShapeType::kCapsule) {
    kern::CapsulePlaneZWitness(a.cap, w);
    return;
  }
  V3 low = V3::Zero();
  if (a.type == ShapeType::kBox) {
    low = a.box.centre;
    for (int i = 0; i < 3; ++i) {
      low -= (a.box.R(2, i) >= 0.0 ? 1.0 : -1.0) * a.box.half[i] * a.box.R.col(i);
    }
  } else {
    const V3 ax = a.cyl.p1 - a.cyl.p0;
    const V3 bottom = ax.z() <= 0.0 ? a.cyl.p1 : a.cyl.p0;
    const double len = ax.norm();
    V3 down = -V3::UnitZ();
    if (len > 1e-12) down -= down.dot(ax / len) * (ax / len);
    const double dn = down.norm();
    low = bottom + (dn > 1e-12 ? V3(down / dn * a.cyl.radius) : V3::Zero());
  }
  w->normal = -V3::UnitZ();
  w->distance = low.z();
  w->p_a = low;
  w->p_b = V3(low.x(), low.y(), 0.0);
  w->s = 0.0;
  w->t = 0.0;
}

bool SegmentHits(const V3& p, const V3& q, const Shape& s) {
  switch (s.type) {
    case ShapeType::kCapsule:
      return kern::SegmentIntersectsCapsule(p, q, s.cap);
    case ShapeType::kBox:
      return kern::SegmentIntersectsBox(p, q, s.box);
    case ShapeType::kCylinder:
      return kern::SegmentIntersectsCylinder(p, q, s.cyl);
    case ShapeType::kMesh:
      break;
  }
  return false;
}

}  // namespace owb::collision_detail
