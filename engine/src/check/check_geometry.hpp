// The checker's own 3D geometry (docs/checker.md, "Collision distances"): signed distances
// between the convex bodies of problem.md §4 items 3–5, written apart from the planner's
// collision code so that the two can disagree. Every shape is a convex *core* given by its
// support function, swept by a ball of radius `radius` (a sphere is a point core, a capsule a
// segment core; boxes, cylinders and convex meshes have radius 0). Distances between cores
// come from GJK; the radii are subtracted afterwards, which keeps the value exact in shallow
// penetration. Only when the cores themselves overlap is the depth estimated (minimum of the
// support function of the Minkowski difference over directions).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace owb::check {

enum class CoreKind : unsigned char { kPoint, kSegment, kBox, kCylinder, kPolytope };

/// A convex shape in W: a core and a sweeping radius.
struct Convex {
  CoreKind kind = CoreKind::kPoint;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< point; segment/cylinder axis start; box centre
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  ///< segment/cylinder axis end
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();         ///< box orientation in W
  Eigen::Vector3d half = Eigen::Vector3d::Zero();          ///< box half extents
  double cylinder_radius = 0.0;                            ///< cylinder only (part of the core)
  const std::vector<Eigen::Vector3d>* vertices = nullptr;  ///< polytope only (in W, not owned)
  double radius = 0.0;                                     ///< sweeping radius (sphere, capsule), m

  static Convex Point(const Eigen::Vector3d& p, double r);
  static Convex Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r);
  static Convex Box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R_W,
                    const Eigen::Vector3d& size);
  static Convex Cylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r);
  static Convex Polytope(const std::vector<Eigen::Vector3d>* vertices_W);

  /// A point of the core farthest along d (d need not be unit).
  [[nodiscard]] Eigen::Vector3d CoreSupport(const Eigen::Vector3d& d) const;
};

/// Euclidean distance between the cores of A and B (0 when they touch or overlap).
double CoreDistance(const Convex& A, const Convex& B);

/// Signed distance between A and B: the Euclidean distance when apart, minus the penetration
/// depth when they overlap (exact while the cores are apart, an estimate otherwise).
double SignedDistance(const Convex& A, const Convex& B);

/// Signed distance of A above the ground plane z = 0 (its lowest point's z), exact.
double GroundDistance(const Convex& A);

}  // namespace owb::check
