// Planar forbidden-area geometry of the checker (problem.md §4 item 2; docs/checker.md).
#include "check/check_planar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace owb::check {
namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double PointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool OnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

int Orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = Cross(b - a, c - a);
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}

bool SegmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                       const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const int o1 = Orientation(p1, p2, q1);
  const int o2 = Orientation(p1, p2, q2);
  const int o3 = Orientation(q1, q2, p1);
  const int o4 = Orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && OnSegment(q1, p1, p2)) || (o2 == 0 && OnSegment(q2, p1, p2)) ||
         (o3 == 0 && OnSegment(p1, q1, q2)) || (o4 == 0 && OnSegment(p2, q1, q2));
}

double SegmentSegmentDistance(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                              const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  if (SegmentsIntersect(p1, p2, q1, q2)) return 0.0;
  return std::min({PointSegmentDistance(p1, q1, q2), PointSegmentDistance(p2, q1, q2),
                   PointSegmentDistance(q1, p1, p2), PointSegmentDistance(q2, p1, p2)});
}

// Crossing-number rule; boundary points are handled by the distance, not here.
bool InsidePolygon(const Polygon2& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

template <class Points>
double BoundaryDistance(const Points& poly, std::size_t n, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    d = std::min(d, PointSegmentDistance(p, poly[j], poly[i]));
  }
  return d;
}

// The half-open interval of u ∈ [0, 1] where lo ≤ x0 + u·dx < hi; false when empty.
struct Interval {
  double lo = 0.0;
  bool lo_closed = true;
  double hi = 1.0;
  bool hi_closed = true;
};

bool ClipHalfOpen(double x0, double dx, double lo, double hi, Interval* iv) {
  if (dx == 0.0) return lo <= x0 && x0 < hi;
  double u_lo = (lo - x0) / dx;  // where x = lo (closed side)
  double u_hi = (hi - x0) / dx;  // where x = hi (open side)
  bool lo_closed = true;
  bool hi_closed = false;
  if (dx < 0.0) {
    std::swap(u_lo, u_hi);
    std::swap(lo_closed, hi_closed);
  }
  if (u_lo > iv->lo || (u_lo == iv->lo && !lo_closed)) {
    iv->lo = u_lo;
    iv->lo_closed = lo_closed;
  }
  if (u_hi < iv->hi || (u_hi == iv->hi && !hi_closed)) {
    iv->hi = u_hi;
    iv->hi_closed = hi_closed;
  }
  return iv->lo < iv->hi || (iv->lo == iv->hi && iv->lo_closed && iv->hi_closed);
}

void CellRange(const ForbiddenGrid& g, double x_min, double x_max, double y_min, double y_max,
               int* ix0, int* ix1, int* iy0, int* iy1) {
  const auto cell = [&](double v, double origin, int count) {
    const double c = std::floor((v - origin) / g.resolution);
    return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(count)));
  };
  *ix0 = std::max(0, cell(x_min, g.origin_x, g.width) - 1);
  *ix1 = std::min(g.width - 1, cell(x_max, g.origin_x, g.width) + 1);
  *iy0 = std::max(0, cell(y_min, g.origin_y, g.height) - 1);
  *iy1 = std::min(g.height - 1, cell(y_max, g.origin_y, g.height) + 1);
}

bool Forbidden(const ForbiddenGrid& g, int ix, int iy) {
  return g.forbidden[static_cast<std::size_t>(iy) * static_cast<std::size_t>(g.width) +
                     static_cast<std::size_t>(ix)] != 0;
}

// Separating-axis test of two convex polygons with strictly positive overlap on every axis.
template <class A, class B>
bool ConvexOverlapOpen(const A& a, const B& b) {
  const auto axes_of = [](const auto& poly, std::vector<Eigen::Vector2d>* axes) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d e = poly[i] - poly[j];
      axes->emplace_back(-e.y(), e.x());
    }
  };
  std::vector<Eigen::Vector2d> axes;
  axes_of(a, &axes);
  axes_of(b, &axes);
  for (const Eigen::Vector2d& axis : axes) {
    if (axis.squaredNorm() == 0.0) continue;
    double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
    for (const auto& p : a) {
      a_min = std::min(a_min, axis.dot(p));
      a_max = std::max(a_max, axis.dot(p));
    }
    for (const auto& p : b) {
      b_min = std::min(b_min, axis.dot(p));
      b_max = std::max(b_max, axis.dot(p));
    }
    if (a_max <= b_min || b_max <= a_min) return false;
  }
  return true;
}

}  // namespace

double PolygonSignedDistance(const Polygon2& poly, const Eigen::Vector2d& p) {
  if (poly.size() < 3) return std::numeric_limits<double>::infinity();
  const double d = BoundaryDistance(poly, poly.size(), p);
  return InsidePolygon(poly, p) ? -d : d;
}

double SegmentPolygonDistance(const Polygon2& poly, const Eigen::Vector2d& p0,
                              const Eigen::Vector2d& p1) {
  if (poly.size() < 3) return std::numeric_limits<double>::infinity();
  const double s0 = PolygonSignedDistance(poly, p0);
  const double s1 = PolygonSignedDistance(poly, p1);
  if (s0 <= 0.0 || s1 <= 0.0) return std::min(s0, s1);
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    d = std::min(d, SegmentSegmentDistance(p0, p1, poly[j], poly[i]));
  }
  return d;
}

double QuadPolygonDistance(const Quad2& quad, const Polygon2& poly) {
  if (poly.size() < 3) return std::numeric_limits<double>::infinity();
  double depth = -INFINITY;  // the deepest vertex of one inside the other (as a negative)
  bool overlap = false;
  for (const Eigen::Vector2d& c : quad) {
    const double s = PolygonSignedDistance(poly, c);
    if (s <= 0.0) {
      overlap = true;
      depth = std::max(depth, -s);
    }
  }
  const Polygon2 quad_poly(quad.begin(), quad.end());
  for (const Eigen::Vector2d& v : poly) {
    const double s = PolygonSignedDistance(quad_poly, v);
    if (s <= 0.0) {
      overlap = true;
      depth = std::max(depth, -s);
    }
  }
  if (overlap) return -depth;
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    for (std::size_t k = 0, l = 3; k < 4; l = k++) {
      d = std::min(d, SegmentSegmentDistance(quad[l], quad[k], poly[j], poly[i]));
    }
  }
  return d;
}

namespace {

// Counts the forbidden cells of the grid within the box [x_min, x_max] × [y_min, y_max]
// (grown by a cell) for which meets(x_lo, y_lo) holds, (x_lo, y_lo) the cell's lower corner.
template <class Meets>
int CountForbiddenCells(const ForbiddenGrid& grid, const std::array<double, 4>& box,
                        const Meets& meets) {
  if (grid.width <= 0 || grid.height <= 0 || !(grid.resolution > 0.0)) return 0;
  int ix0, ix1, iy0, iy1;
  CellRange(grid, box[0], box[1], box[2], box[3], &ix0, &ix1, &iy0, &iy1);
  int count = 0;
  for (int iy = iy0; iy <= iy1; ++iy) {
    for (int ix = ix0; ix <= ix1; ++ix) {
      if (Forbidden(grid, ix, iy) &&
          meets(grid.origin_x + ix * grid.resolution, grid.origin_y + iy * grid.resolution)) {
        ++count;
      }
    }
  }
  return count;
}

}  // namespace

int SegmentForbiddenCells(const ForbiddenGrid& grid, const Eigen::Vector2d& p0,
                          const Eigen::Vector2d& p1) {
  const Eigen::Vector2d d = p1 - p0;
  const double r = grid.resolution;
  return CountForbiddenCells(grid,
                             {std::min(p0.x(), p1.x()), std::max(p0.x(), p1.x()),
                              std::min(p0.y(), p1.y()), std::max(p0.y(), p1.y())},
                             [&](double x_lo, double y_lo) {
                               Interval iv;
                               return ClipHalfOpen(p0.x(), d.x(), x_lo, x_lo + r, &iv) &&
                                      ClipHalfOpen(p0.y(), d.y(), y_lo, y_lo + r, &iv);
                             });
}

int QuadForbiddenCells(const ForbiddenGrid& grid, const Quad2& quad) {
  std::array<double, 4> box = {INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Eigen::Vector2d& c : quad) {
    box = {std::min(box[0], c.x()), std::max(box[1], c.x()), std::min(box[2], c.y()),
           std::max(box[3], c.y())};
  }
  const double r = grid.resolution;
  return CountForbiddenCells(grid, box, [&](double x_lo, double y_lo) {
    const Quad2 cell = {Eigen::Vector2d(x_lo, y_lo), Eigen::Vector2d(x_lo + r, y_lo),
                        Eigen::Vector2d(x_lo + r, y_lo + r), Eigen::Vector2d(x_lo, y_lo + r)};
    return ConvexOverlapOpen(quad, cell);
  });
}

}  // namespace owb::check
