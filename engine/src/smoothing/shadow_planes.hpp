// Separating planes that keep the rover's bodies out of the shadow ray at the last waypoint.
//
// The exact distance of a box or cylinder from the ray is not smooth where its closest feature
// changes, and Ipopt did not converge with rows on it (nor on capsules around the bodies). A
// plane does not have that problem: each rover body gets one plane, chosen at the seed's last
// base pose (which the DDP checked), that separates a convex polytope around the body from the
// ray with the largest margin found; its rows keep every vertex of the polytope on the body's
// side. The rows depend on the last base pose only and are smooth in it; the polytope contains
// the body, so rows that hold keep the body itself clear of the ray.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot/robot_model.hpp"

namespace owb {

class CollisionModel;

/// Vertices, in B, of a convex polytope that contains a base body: a box's 8 corners; for a
/// cylinder, a capsule or a sphere, a prism around its axis (extended by the radius for
/// capsules and spheres) with a regular 16-gon circumscribed about the circle at each end:
/// within 2 % of the radius of a cylinder, up to 0.43·r beyond the caps of the others.
std::vector<Eigen::Vector3d> BaseBodyHull(const Body& body);

/// A plane n·p = c (|n| = 1) with the segment a→b on the side n·p ≤ c.
struct ShadowPlane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double c = 0.0;
};

/// The plane with the largest margin min_k n·p_k − c found for points p_k against the segment
/// a→b (a ≠ b), among planes that contain the segment's line (searched over the angle about
/// it) and the planes through a or b normal to it. Returns that margin (< 0: none separates).
double SeparatingPlane(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, ShadowPlane* plane);

/// One row of the rover's shadow constraint: n·(X_WB p_B) − c ≥ the clearance.
struct RoverShadowRow {
  int body = 0;
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();
  ShadowPlane plane;
};

/// The rows of every base body among collision.ShadowBodies() whose hull the best plane
/// separates from the ray by at least `min_margin` at X_WB (the seed's last base pose); a
/// body for which none does gets no rows (and the validation decides). Empty when the shadow
/// constraint is not active.
std::vector<RoverShadowRow> RoverShadowRows(const RobotModel& robot,
                                            const CollisionModel& collision,
                                            const Eigen::Isometry3d& X_WB, double min_margin);

}  // namespace owb
