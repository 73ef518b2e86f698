// Narrow phase of the collision model (problem.md §4 items 3–5, §6): one shape type for every
// robot body and obstacle, and the dispatch to the primitive kernels (kernels/distance.hpp) or,
// for pairs the kernels do not cover (box/cylinder vs box/cylinder, anything vs a convex mesh),
// to FCL's GJK/EPA. Internal to engine/src/collision/.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "kernels/distance.hpp"

namespace owb {

struct CollisionModelImpl;

namespace collision_detail {

enum class ShapeType : std::uint8_t { kCapsule, kBox, kCylinder, kMesh };

/// A placed shape (capsules include spheres) with its axis-aligned bounding box.
struct Shape {
  ShapeType type = ShapeType::kCapsule;
  kern::Capsule cap;
  kern::Box box;
  kern::Cylinder cyl;
  int mesh = -1;  ///< index into CollisionModelImpl::meshes
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

/// Sets lo/hi from the geometry (meshes: set by the caller from the vertices).
void ComputeAabb(Shape* s);

/// AABBs closer than `margin` (overlap test of the boxes grown by margin).
inline bool AabbNear(const Shape& a, const Shape& b, double margin) {
  return (a.lo.array() <= b.hi.array() + margin).all() &&
         (b.lo.array() <= a.hi.array() + margin).all();
}

/// Euclidean distance between the two AABBs: a lower bound of the shapes' distance.
double AabbDistance(const Shape& a, const Shape& b);

/// True when a bound cheaper than the narrow phase proves ShapeDistance(a, b) ≥ margin; false
/// when it cannot tell. Capsule vs cylinder: the capsule of the cylinder's axis and radius
/// contains the cylinder, so its distance bounds the cylinder's from below (the exact kernel's
/// golden-section search returns the minimum or more), with kApartSlack for rounding. The same
/// verdict as the narrow phase, for a segment distance instead of ~56 point evaluations.
bool ProvablyApart(const Shape& a, const Shape& b, double margin);
inline constexpr double kApartSlack = 1e-6;  ///< m

/// Signed distance value for the DP. Exact for primitive pairs; FCL pairs: the GJK distance
/// when separated, a negative number when in contact (no depth).
double ShapeDistance(const Shape& a, const Shape& b, const CollisionModelImpl& impl,
                     std::int64_t* fcl_calls);

/// Signed distance with witness points (kern::Witness conventions: A = a, B = b); FCL pairs
/// use libccd's EPA in penetration.
/// Whether ShapeWitness (and ShapeDistance) measure a and b with FCL's GJK rather than with an
/// exact kernel: exact for a capsule against a capsule, box or cylinder, FCL otherwise.
[[nodiscard]] inline bool WitnessUsesFcl(ShapeType a, ShapeType b) {
  const bool exact = (a == ShapeType::kCapsule && b != ShapeType::kMesh) ||
                     (b == ShapeType::kCapsule && a != ShapeType::kMesh);
  return !exact;
}
void ShapeWitness(const Shape& a, const Shape& b, const CollisionModelImpl& impl,
                  std::int64_t* fcl_calls, kern::Witness* w);

/// The ground (half-space z ≤ 0) vs a robot body shape (capsule, box, cylinder).
double GroundDistance(const Shape& a);
void GroundWitness(const Shape& a, kern::Witness* w);

/// The closed segment p–q touches the robot body shape (capsule, box, cylinder).
bool SegmentHits(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const Shape& s);

}  // namespace collision_detail
}  // namespace owb
