// Forbidden areas: problem.md §4 item 2 (node test, point and rectangle footprints), §4 item 9
// (paths between waypoints: segment / arc), §6 (signed distance for the smoothing stage).
// Rules and exactness in forbidden_map.hpp and docs/collision.md.
#include "forbidden/forbidden_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "forbidden/planar.hpp"

namespace owb {

using V2 = Eigen::Vector2d;
using namespace planar;

namespace {

constexpr double kTol = kBoundaryTolerance;
constexpr int kRasterMax = 256;

}  // namespace

ForbiddenMap::ForbiddenMap(const ForbiddenAreas& areas) {
  for (const auto& poly : areas.polygons) {
    if (poly.empty()) continue;
    Polygon p;
    p.v = poly;
    p.lo = p.hi = poly.front();
    for (const V2& v : poly) {
      p.lo = p.lo.cwiseMin(v);
      p.hi = p.hi.cwiseMax(v);
    }
    polygons_.push_back(std::move(p));
  }
  for (const ForbiddenGrid& fg : areas.grids) {
    Grid g;
    g.res = fg.resolution;
    g.ox = fg.origin_x;
    g.oy = fg.origin_y;
    g.w = fg.width;
    g.h = fg.height;
    g.cell = fg.forbidden;
    g.cell.resize(static_cast<std::size_t>(g.w) * g.h, 0);
    // Padded by one free ring (outside the map nothing is forbidden).
    const int pw = g.w + 2;
    const int ph = g.h + 2;
    std::vector<std::uint8_t> forb(static_cast<std::size_t>(pw) * ph, 0);
    for (int iy = 0; iy < g.h; ++iy) {
      for (int ix = 0; ix < g.w; ++ix) forb[(iy + 1) * pw + ix + 1] = g.cell[iy * g.w + ix];
    }
    std::vector<std::uint8_t> fr(forb.size());
    for (std::size_t k = 0; k < forb.size(); ++k) fr[k] = forb[k] ? 0 : 1;
    FeatureTransform(forb, pw, ph, &g.near_forbidden);
    FeatureTransform(fr, pw, ph, &g.near_free);
    grids_.push_back(std::move(g));
  }
  if (polygons_.empty()) return;
  // Quick-reject raster over the polygons' bounding box (grown by one cell).
  V2 lo = polygons_.front().lo;
  V2 hi = polygons_.front().hi;
  for (const Polygon& p : polygons_) {
    lo = lo.cwiseMin(p.lo);
    hi = hi.cwiseMax(p.hi);
  }
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  raster_.res = std::max(extent / (kRasterMax - 2), 1e-3);
  raster_.ox = lo.x() - raster_.res;
  raster_.oy = lo.y() - raster_.res;
  raster_.w = static_cast<int>(std::ceil((hi.x() - lo.x()) / raster_.res)) + 2;
  raster_.h = static_cast<int>(std::ceil((hi.y() - lo.y()) / raster_.res)) + 2;
  raster_.state.assign(static_cast<std::size_t>(raster_.w) * raster_.h, 0);
  // Boundary cells: an edge passes within (kTol + margin) of the cell.
  const double pad = 4.0 * kTol;
  for (const Polygon& p : polygons_) {
    const std::size_t n = p.v.size();
    for (std::size_t k = 0; k < n; ++k) {
      const V2& a = p.v[k];
      const V2& b = p.v[(k + 1) % n];
      int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
      CellRange(std::min(a.x(), b.x()) - pad, std::max(a.x(), b.x()) + pad, raster_.ox, raster_.res,
                raster_.w, &x0, &x1);
      CellRange(std::min(a.y(), b.y()) - pad, std::max(a.y(), b.y()) + pad, raster_.oy, raster_.res,
                raster_.h, &y0, &y1);
      for (int iy = y0; iy <= y1; ++iy) {
        for (int ix = x0; ix <= x1; ++ix) {
          const V2 clo(raster_.ox + ix * raster_.res - pad, raster_.oy + iy * raster_.res - pad);
          const V2 chi = clo + V2::Constant(raster_.res + 2.0 * pad);
          if (SegmentMeetsBox(a, b, clo, chi)) raster_.state[iy * raster_.w + ix] = 2;
        }
      }
    }
  }
  for (int iy = 0; iy < raster_.h; ++iy) {
    for (int ix = 0; ix < raster_.w; ++ix) {
      std::uint8_t& s = raster_.state[iy * raster_.w + ix];
      if (s == 2) continue;
      const V2 c(raster_.ox + (ix + 0.5) * raster_.res, raster_.oy + (iy + 0.5) * raster_.res);
      for (const Polygon& p : polygons_) {
        if (InsidePolygon(p.v, c)) s = 1;
      }
    }
  }
}

bool ForbiddenMap::PointInPolygons(double x, double y) const {
  if (polygons_.empty()) return false;
  const int ix = static_cast<int>(std::floor((x - raster_.ox) / raster_.res));
  const int iy = static_cast<int>(std::floor((y - raster_.oy) / raster_.res));
  if (ix < 0 || iy < 0 || ix >= raster_.w || iy >= raster_.h) return false;
  const std::uint8_t s = raster_.state[iy * raster_.w + ix];
  if (s != 2) return s == 1;
  const V2 p(x, y);
  for (const Polygon& poly : polygons_) {
    if (x < poly.lo.x() - kTol || x > poly.hi.x() + kTol || y < poly.lo.y() - kTol ||
        y > poly.hi.y() + kTol) {
      continue;
    }
    if (InsidePolygon(poly.v, p) || BoundaryDistance(poly.v, p, nullptr) <= kTol) return true;
  }
  return false;
}

bool ForbiddenMap::PointInGrids(double x, double y) const {
  for (const Grid& g : grids_) {
    const double fx = std::floor((x - g.ox) / g.res);
    const double fy = std::floor((y - g.oy) / g.res);
    if (fx < 0.0 || fy < 0.0 || fx >= g.w || fy >= g.h) continue;
    if (g.cell[static_cast<std::size_t>(fy) * g.w + static_cast<std::size_t>(fx)]) return true;
  }
  return false;
}

bool ForbiddenMap::PointForbidden(double x, double y) const {
  return PointInPolygons(x, y) || PointInGrids(x, y);
}

bool ForbiddenMap::RectangleForbidden(const Envelope& e, double x, double y, double h,
                                      double grow) const {
  if (empty()) return false;
  const Rect r = MakeRect(e, x, y, h, grow);
  for (const Polygon& p : polygons_) {
    if (r.hi.x() < p.lo.x() - kTol || r.lo.x() > p.hi.x() + kTol || r.hi.y() < p.lo.y() - kTol ||
        r.lo.y() > p.hi.y() + kTol) {
      continue;
    }
    if (RectMeetsPolygon(r, p.v, kTol)) return true;
  }
  for (const Grid& g : grids_) {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    CellRange(r.lo.x(), r.hi.x(), g.ox, g.res, g.w, &x0, &x1);
    CellRange(r.lo.y(), r.hi.y(), g.oy, g.res, g.h, &y0, &y1);
    for (int iy = y0; iy <= y1; ++iy) {
      for (int ix = x0; ix <= x1; ++ix) {
        if (!g.cell[iy * g.w + ix]) continue;
        const V2 clo(g.ox + ix * g.res, g.oy + iy * g.res);
        if (RectMeetsBox(r, clo, clo + V2::Constant(g.res))) return true;
      }
    }
  }
  return false;
}

bool ForbiddenMap::SegmentForbidden(const V2& a, const V2& b) const {
  if (empty()) return false;
  if ((b - a).norm() <= 0.0) return PointForbidden(a.x(), a.y());
  if (PointForbidden(a.x(), a.y()) || PointForbidden(b.x(), b.y())) return true;
  for (const Polygon& p : polygons_) {
    const std::size_t n = p.v.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (SegmentSegmentDistance(a, b, p.v[k], p.v[(k + 1) % n]) <= kTol) return true;
    }
  }
  for (const Grid& g : grids_) {
    const V2 lo(g.ox, g.oy);
    if (CurveCellsBlocked(g.cell, g.w, g.h, lo, g.res, Curve::Segment(a, b))) return true;
  }
  return false;
}

bool ForbiddenMap::ArcForbidden(const BasePath& path) const {
  const Curve c = Curve::FromPath(path);
  if (c.kind == Curve::kPoint) return PointForbidden(c.a.x(), c.a.y());
  if (c.kind == Curve::kSegment) return SegmentForbidden(c.a, c.b);
  if (PointForbidden(c.a.x(), c.a.y()) || PointForbidden(c.b.x(), c.b.y())) return true;
  for (const Polygon& p : polygons_) {
    const std::size_t n = p.v.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (ArcSegmentDistance(c, p.v[k], p.v[(k + 1) % n]) <= kTol) return true;
    }
  }
  for (const Grid& g : grids_) {
    const V2 lo(g.ox, g.oy);
    if (CurveCellsBlocked(g.cell, g.w, g.h, lo, g.res, c)) return true;
  }
  return false;
}

bool ForbiddenMap::SweepForbidden(const BasePath& path, const Envelope& e) const {
  const Curve c = Curve::FromPath(path);
  const double dh = WrapPi(path.to.h - path.from.h);
  const double g = kSweepInflation;
  const double reach =
      std::max({std::hypot(e.x_min - g, e.y_min - g), std::hypot(e.x_min - g, e.y_max + g),
                std::hypot(e.x_max + g, e.y_min - g), std::hypot(e.x_max + g, e.y_max + g)});
  // Every envelope point moves at most (path length + |Δh|·reach) over the path.
  const double travel = c.Length() + std::abs(dh) * reach;
  const int n = std::max(1, static_cast<int>(std::ceil(travel / (2.0 * g))));
  for (int k = 0; k <= n; ++k) {
    const double tau = static_cast<double>(k) / n;
    const V2 p = c.At(tau);
    const double h = path.from.h + tau * dh;
    if (RectangleForbidden(e, p.x(), p.y(), h, g)) return true;
  }
  return false;
}

bool ForbiddenMap::PathForbidden(const BasePath& path, Footprint footprint,
                                 const Envelope& envelope) const {
  if (empty()) return false;
  if (footprint == Footprint::kRectangle) return SweepForbidden(path, envelope);
  if (path.motion == BaseMotion::kArc) return ArcForbidden(path);
  return SegmentForbidden(V2(path.from.x, path.from.y), V2(path.to.x, path.to.y));
}

double ForbiddenMap::ClearRadius(double x, double y) const {
  // Chebyshev gap to each box: a disc of radius r meets the box's bounding square only if
  // r ≥ the gap, and the box itself only then too.
  double clear = std::numeric_limits<double>::infinity();
  const auto gap = [&](double lo_x, double lo_y, double hi_x, double hi_y) {
    clear = std::min(clear, std::max(std::max(lo_x - x, x - hi_x), std::max(lo_y - y, y - hi_y)));
  };
  for (const Polygon& p : polygons_) gap(p.lo.x(), p.lo.y(), p.hi.x(), p.hi.y());
  for (const Grid& g : grids_) gap(g.ox, g.oy, g.ox + g.w * g.res, g.oy + g.h * g.res);
  return clear - kTol;
}

double ForbiddenMap::SignedDistance(double x, double y, V2* gradient) const {
  const V2 p(x, y);
  double best = std::numeric_limits<double>::infinity();
  V2 grad = V2::Zero();
  for (const Polygon& poly : polygons_) {
    V2 c;
    const double d = BoundaryDistance(poly.v, p, &c);
    const bool inside = InsidePolygon(poly.v, p);
    const double sd = inside ? -d : d;
    if (sd < best) {
      best = sd;
      grad = d > 0.0 ? V2((inside ? c - p : p - c) / d) : V2::Zero();
    }
  }
  for (const Grid& g : grids_) {
    V2 gg;
    const double sd = GridSignedDistance(g.cell, g.w, g.h, V2(g.ox, g.oy), g.res, g.near_forbidden,
                                         g.near_free, p, &gg);
    if (sd < best) {
      best = sd;
      grad = gg;
    }
  }
  if (gradient != nullptr) *gradient = std::isfinite(best) ? grad : V2::Zero();
  return best;
}

}  // namespace owb
