// Planar geometry for the forbidden areas (problem.md §4 items 2 and 9, §6): polygons,
// rectangles, segments and circular arcs in the ground plane, grid cell traversal and the grid
// feature transform. Internal to engine/src/forbidden/.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "forbidden/forbidden_map.hpp"

namespace owb::planar {

using V2 = Eigen::Vector2d;

/// Closed index range [*i0, *i1] of the cells [o + i·res, o + (i+1)·res], i ∈ [0, n), that
/// meet [lo, hi] (empty when *i0 > *i1).
void CellRange(double lo, double hi, double o, double res, int n, int* i0, int* i1);

/// Angle wrapped to (-π, π].
double WrapPi(double a);

double PointSegmentDistance(const V2& p, const V2& a, const V2& b, V2* closest);
double SegmentSegmentDistance(const V2& a, const V2& b, const V2& c, const V2& d);
/// The closed segment meets the closed axis-aligned box [lo, hi].
bool SegmentMeetsBox(const V2& a, const V2& b, const V2& lo, const V2& hi);

/// Even-odd rule (the boundary itself is decided by BoundaryDistance).
bool InsidePolygon(const std::vector<V2>& poly, const V2& p);
/// Distance to the polygon's boundary; *closest (may be null) the closest boundary point.
double BoundaryDistance(const std::vector<V2>& poly, const V2& p, V2* closest);

/// An oriented rectangle in W.
struct Rect {
  V2 centre, u, v, half;  // axes u (heading), v (left), half extents along them
  V2 corner[4];
  V2 lo, hi;  // AABB
};
Rect MakeRect(const Envelope& e, double x, double y, double h, double grow);
bool RectMeetsBox(const Rect& r, const V2& lo, const V2& hi);
bool RectMeetsPolygon(const Rect& r, const std::vector<V2>& poly, double tol);

/// A point, a segment or a circular arc (centre c, radius r, start angle th0, signed sweep phi).
struct Curve {
  enum Kind { kPoint, kSegment, kArc };
  Kind kind = kPoint;
  V2 a = V2::Zero();
  V2 b = V2::Zero();
  V2 c = V2::Zero();
  double r = 0.0;
  double th0 = 0.0;
  double phi = 0.0;
  static Curve Segment(const V2& a, const V2& b);
  /// The base point's path of problem.md §4 item 9 (see BasePath).
  static Curve FromPath(const BasePath& path);
  [[nodiscard]] double Length() const;
  [[nodiscard]] V2 At(double tau) const;  ///< tau ∈ [0, 1]
  [[nodiscard]] bool InSweep(double angle) const;
};

/// Exact distance between an arc and a segment.
double ArcSegmentDistance(const Curve& arc, const V2& s0, const V2& s1);

/// The curve touches a forbidden cell, cells taken closed (cell (ix, iy) = [lo + i·res, ...]).
bool CurveCellsBlocked(const std::vector<std::uint8_t>& cells, int w, int h, const V2& lo,
                       double res, const Curve& curve);

/// Exact Euclidean feature transform of the cell centres: per cell, the flat index of the
/// nearest site cell (sites[k] != 0), -1 when there is none. Felzenszwalb–Huttenlocher.
void FeatureTransform(const std::vector<std::uint8_t>& sites, int w, int h,
                      std::vector<std::int32_t>* nearest);

/// Signed distance of p to the grid's forbidden cells (closed squares), from the feature
/// transforms of the grid padded by one free ring; *grad the unit gradient.
double GridSignedDistance(const std::vector<std::uint8_t>& cells, int w, int h, const V2& lo,
                          double res, const std::vector<std::int32_t>& near_forbidden,
                          const std::vector<std::int32_t>& near_free, const V2& p, V2* grad);

}  // namespace owb::planar
