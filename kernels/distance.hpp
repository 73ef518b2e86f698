// Distance kernels between the primitive shapes of problem.md §4 and §6: points, segments,
// spheres and capsules (segments with a radius), boxes with a rotation, finite cylinders and the
// ground plane z = 0, plus the segment (shadow ray) intersection tests of problem.md §4 item 5.
// problem.md §6: "Signed distances for collision constraints (FCL gives none in penetration:
// write the primitive cases)" — every distance here is signed (negative in penetration).
//
// Conventions (docs/collision.md):
// - Body A is always the sphere/capsule/segment (the first argument), body B the other shape.
// - Witness::normal is the unit vector from A toward B; moving B by δ changes the distance by
//   +normal·δ, moving A by δ by -normal·δ (first order; a subgradient at kinks). For A spanned
//   between a0 and a1, the witness lies on the axis at (1-s)·a0 + s·a1, so ∂d/∂a0 = -(1-s)·n,
//   ∂d/∂a1 = -s·n (the envelope theorem: the witness' own motion does not contribute).
// - Separated: distance = Euclidean distance, p_b - p_a = distance·normal (exact).
// - Penetrating: sphere/capsule vs sphere/capsule/plane: distance = -(penetration depth)
//   exactly. Capsule vs box/cylinder: distance = -(depth of the deepest axis point in B) - r_A,
//   which is ≥ -(translational penetration depth) with the same zero crossing (an axis point at
//   depth δ needs a translation ≥ δ to leave B). This measure, unlike the translational depth,
//   keeps the endpoint rule above exact; where the deepest point sits on a tie of two faces
//   (box faces, cylinder side and cap), `normal` is the exact derivative (a convex combination
//   of the two face normals, norm ≤ 1) and p_b - p_a = distance·normal no longer holds.
// - Everything is allocation-free and Eigen-only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace owb::kern {

/// Solid box: centre, orientation R (columns = box axes in the caller's frame), half extents.
struct Box {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

/// Solid finite cylinder: axis from p0 to p1 (flat caps at both ends), radius.
struct Cylinder {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Capsule: the points within `radius` of the segment p0–p1; a sphere when p0 == p1.
struct Capsule {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Signed distance with witness points (see the conventions above).
struct Witness {
  double distance = 0.0;                              ///< signed, m
  Eigen::Vector3d p_a = Eigen::Vector3d::Zero();      ///< witness on A's surface
  Eigen::Vector3d p_b = Eigen::Vector3d::Zero();      ///< witness on B's surface
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< ∂d/∂(translation of B); unit (see above)
  double s = 0.0;                                     ///< A's axis parameter of the witness, [0, 1]
  double t = 0.0;  ///< B's axis parameter when B is a segment/capsule, else 0
};

// ---- unsigned point/segment kernels -------------------------------------------------------

/// Distance from p to segment a–b; *s (may be null) = parameter of the closest point.
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, double* s);

/// Squared distance between segments p0–p1 and q0–q1 with the closest points' parameters
/// (*s on p, *t on q, both may be null). Robust for parallel and degenerate segments.
double SegmentSegmentDistanceSq(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& q0, const Eigen::Vector3d& q1, double* s,
                                double* t);

// ---- signed distances, value only (hot path) ----------------------------------------------

double CapsuleCapsuleDistance(const Capsule& a, const Capsule& b);
double CapsuleBoxDistance(const Capsule& a, const Box& b);
double CapsuleCylinderDistance(const Capsule& a, const Cylinder& b);
/// Ground: the solid half-space z ≤ 0.
double CapsulePlaneZDistance(const Capsule& a);
double BoxPlaneZDistance(const Box& b);
double CylinderPlaneZDistance(const Cylinder& c);

// ---- signed distances with witnesses (smoothing stage, tests) -----------------------------

void CapsuleCapsuleWitness(const Capsule& a, const Capsule& b, Witness* w);
void CapsuleBoxWitness(const Capsule& a, const Box& b, Witness* w);
void CapsuleCylinderWitness(const Capsule& a, const Cylinder& b, Witness* w);
void CapsulePlaneZWitness(const Capsule& a, Witness* w);

// ---- signed distance functions of single shapes (tests, smoothing) ------------------------

/// Signed distance of point p to the box (negative inside); *closest (may be null) = the
/// closest point on the box surface.
double PointBoxSignedDistance(const Eigen::Vector3d& p, const Box& b, Eigen::Vector3d* closest);
double PointCylinderSignedDistance(const Eigen::Vector3d& p, const Cylinder& c,
                                   Eigen::Vector3d* closest);

// ---- segment intersection tests (shadow ray; closed shapes, touching counts) --------------

bool SegmentIntersectsCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Capsule& c);
bool SegmentIntersectsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Box& box);
bool SegmentIntersectsCylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Cylinder& c);

}  // namespace owb::kern
