// The checker's planar geometry for forbidden areas (problem.md §4 item 2 and the paths
// between samples of item 9; files.md occupancy maps). Polygons: signed distances to the
// region (positive outside); a point or path is forbidden when that distance is ≤ 1e-9 m.
// Grids: the forbidden cells a point, segment or rectangle meets, cells half-open as in
// ForbiddenGrid ([x0, x1) × [y0, y1)).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "problem/problem.hpp"

namespace owb::check {

inline constexpr double kForbiddenBoundary = 1e-9;  ///< m, problem.md §4 item 2

using Polygon2 = std::vector<Eigen::Vector2d>;
using Quad2 = std::array<Eigen::Vector2d, 4>;  ///< a convex quadrilateral, in order

/// Signed distance of p to the region of the simple polygon (positive outside).
double PolygonSignedDistance(const Polygon2& poly, const Eigen::Vector2d& p);

/// Signed distance of the segment p0→p1 to the polygon region: the Euclidean distance when
/// apart, 0 when it crosses the boundary, the deepest end's (negative) distance when an end is
/// inside.
double SegmentPolygonDistance(const Polygon2& poly, const Eigen::Vector2d& p0,
                              const Eigen::Vector2d& p1);

/// Distance between a convex quadrilateral and a polygon region; ≤ 0 when they overlap
/// (negative: minus the depth of the deepest vertex of one inside the other).
double QuadPolygonDistance(const Quad2& quad, const Polygon2& poly);

/// Number of forbidden cells of the grid that the segment p0→p1 meets (p0 == p1: a point).
int SegmentForbiddenCells(const ForbiddenGrid& grid, const Eigen::Vector2d& p0,
                          const Eigen::Vector2d& p1);

/// Number of forbidden cells of the grid that overlap the convex quadrilateral (open sets:
/// touching along an edge does not count).
int QuadForbiddenCells(const ForbiddenGrid& grid, const Quad2& quad);

}  // namespace owb::check
