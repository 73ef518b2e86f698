// Forbidden areas (problem.md §4 items 2 and 9, §6): point, boundary, grid, rectangle
// footprint, segment and arc paths, signed distance; against brute-force sampling.
#include "forbidden/forbidden_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "forbidden/planar.hpp"

namespace owb {
namespace {

using V2 = Eigen::Vector2d;

ForbiddenAreas Square(double x0, double y0, double x1, double y1) {
  ForbiddenAreas a;
  a.polygons.push_back({V2(x0, y0), V2(x1, y0), V2(x1, y1), V2(x0, y1)});
  return a;
}

ForbiddenGrid Grid3x2() {
  // Cells of 0.5 m from (-1, -1): forbidden (1, 0) and (2, 1).
  ForbiddenGrid g;
  g.resolution = 0.5;
  g.origin_x = -1.0;
  g.origin_y = -1.0;
  g.width = 3;
  g.height = 2;
  g.forbidden = {0, 1, 0, 0, 0, 1};
  return g;
}

TEST(ForbiddenMap, EmptyForbidsNothing) {
  const ForbiddenMap m;
  EXPECT_TRUE(m.empty());
  EXPECT_FALSE(m.PointForbidden(0, 0));
  EXPECT_FALSE(m.PathForbidden({{0, 0, 0}, {1, 0, 0}, BaseMotion::kTurnInPlace},
                               Footprint::kRectangle, Envelope{}));
}

TEST(ForbiddenMap, PolygonPointAndBoundary) {
  const ForbiddenMap m(Square(1.0, -0.6, 1.6, -0.2));
  EXPECT_TRUE(m.PointForbidden(1.3, -0.4));
  EXPECT_TRUE(m.PointForbidden(1.0, -0.4));          // on an edge
  EXPECT_TRUE(m.PointForbidden(1.6, -0.2));          // a vertex
  EXPECT_TRUE(m.PointForbidden(1.0 - 5e-10, -0.4));  // within 1e-9
  EXPECT_FALSE(m.PointForbidden(1.0 - 2e-9, -0.4));
  EXPECT_FALSE(m.PointForbidden(0.0, 0.0));
  EXPECT_FALSE(m.PointForbidden(1.3, 0.5));
}

TEST(ForbiddenMap, NonConvexPolygonAgainstExactTest) {
  ForbiddenAreas a;
  // A "U": the notch (0.4..0.6, 0.3..1) is free.
  a.polygons.push_back(
      {V2(0, 0), V2(1, 0), V2(1, 1), V2(0.6, 1), V2(0.6, 0.3), V2(0.4, 0.3), V2(0.4, 1), V2(0, 1)});
  const ForbiddenMap m(a);
  EXPECT_FALSE(m.PointForbidden(0.5, 0.6));
  EXPECT_TRUE(m.PointForbidden(0.5, 0.2));
  EXPECT_TRUE(m.PointForbidden(0.4, 0.6));
  std::mt19937_64 gen(8);
  std::uniform_real_distribution<double> u(-0.2, 1.2);
  for (int k = 0; k < 20000; ++k) {
    const V2 p(u(gen), u(gen));
    const bool exact = planar::InsidePolygon(a.polygons[0], p) ||
                       planar::BoundaryDistance(a.polygons[0], p, nullptr) <= 1e-9;
    EXPECT_EQ(m.PointForbidden(p.x(), p.y()), exact) << p.transpose();
  }
}

TEST(ForbiddenMap, GridCellsHalfOpenAndOutsideFree) {
  ForbiddenAreas a;
  a.grids.push_back(Grid3x2());
  const ForbiddenMap m(a);
  EXPECT_TRUE(m.PointForbidden(-0.5, -1.0));  // cell (1, 0) lower-left corner
  EXPECT_TRUE(m.PointForbidden(-0.01, -0.51));
  EXPECT_FALSE(m.PointForbidden(0.0, -0.75));  // x = 0 is cell 2's (free) left edge
  EXPECT_FALSE(m.PointForbidden(-0.75, -0.75));
  EXPECT_TRUE(m.PointForbidden(0.25, -0.25));  // cell (2, 1)
  EXPECT_FALSE(m.PointForbidden(0.25, 0.0));   // y = 0 is outside the 2-row grid
  EXPECT_FALSE(m.PointForbidden(5.0, 5.0));
  EXPECT_FALSE(m.PointForbidden(-1.01, -0.9));
}

TEST(ForbiddenMap, RectangleFootprint) {
  const ForbiddenMap m(Square(1.0, -0.6, 1.6, -0.2));
  const Envelope e;  // x ∈ [-0.65, 0.65], y ∈ [-0.55, 0.55]
  EXPECT_FALSE(m.RectangleForbidden(e, 0.0, 0.0, 0.0));
  EXPECT_TRUE(m.RectangleForbidden(e, 0.35, 0.0, 0.0));  // front edge x = 1.0 touches
  EXPECT_FALSE(m.RectangleForbidden(e, 0.35 - 1e-8, 0.0, 0.0));
  EXPECT_TRUE(m.RectangleForbidden(e, 1.3, -0.4, 1.0));  // area inside the envelope
  // Rotated by 90°: the half-length along x becomes 0.55.
  EXPECT_FALSE(m.RectangleForbidden(e, 0.4, 0.0, M_PI / 2));
  EXPECT_TRUE(m.RectangleForbidden(e, 0.46, 0.0, M_PI / 2));
  EXPECT_TRUE(m.PoseForbidden(Footprint::kRectangle, e, 0.46, 0.0, M_PI / 2));
  EXPECT_FALSE(m.PoseForbidden(Footprint::kPoint, e, 0.46, 0.0, M_PI / 2));
  ForbiddenAreas a;
  a.grids.push_back(Grid3x2());
  const ForbiddenMap g(a);
  // Cell (1, 0) = [-0.5, 0] × [-1, -0.5]; envelope right edge at x + 0.65.
  EXPECT_TRUE(g.RectangleForbidden(e, -1.15, -0.75, 0.0));
  EXPECT_FALSE(g.RectangleForbidden(e, -1.16, -0.75, 0.0));
  // Rotated 45° near cell (2, 1): compare with dense sampling of the rectangle.
  std::mt19937_64 gen(4);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const double x = u(gen), y = u(gen), h = u(gen) * 2;
    bool brute = false;
    for (int i = 0; i <= 60 && !brute; ++i) {
      for (int j = 0; j <= 60 && !brute; ++j) {
        const double lx = e.x_min + (e.x_max - e.x_min) * i / 60.0;
        const double ly = e.y_min + (e.y_max - e.y_min) * j / 60.0;
        brute = g.PointForbidden(x + std::cos(h) * lx - std::sin(h) * ly,
                                 y + std::sin(h) * lx + std::cos(h) * ly);
      }
    }
    // Sampling can miss a corner overlap, never invent one.
    if (brute) {
      EXPECT_TRUE(g.RectangleForbidden(e, x, y, h));
    }
    if (!g.RectangleForbidden(e, x, y, h, 0.0)) {
      EXPECT_FALSE(brute);
    } else {
      ++hits;
    }
    if (!g.RectangleForbidden(e, x, y, h, 0.05)) {
      EXPECT_FALSE(g.RectangleForbidden(e, x, y, h));
    }
  }
  EXPECT_GT(hits, 30);
}

TEST(ForbiddenMap, SegmentsExactForPolygonsAndCellByCellForGrids) {
  const ForbiddenMap m(Square(1.0, -0.6, 1.6, -0.2));
  // Crosses the square with both ends outside.
  EXPECT_TRUE(m.SegmentForbidden(V2(0.5, -0.4), V2(2.0, -0.4)));
  EXPECT_FALSE(m.SegmentForbidden(V2(0.5, 0.0), V2(2.0, 0.0)));
  EXPECT_TRUE(m.SegmentForbidden(V2(0.5, -0.2), V2(2.0, -0.2)));  // along the top edge
  // Cuts the corner (1.0, -0.2) at a distance: diagonal passing 1e-3 outside it.
  const double d = 1e-3 * std::sqrt(2.0);
  EXPECT_FALSE(m.SegmentForbidden(V2(0.5 - d, -0.7 + d), V2(1.5 - d, 0.3 + d)));
  EXPECT_TRUE(m.SegmentForbidden(V2(0.5, -0.7), V2(1.5, 0.3)));
  ForbiddenAreas a;
  a.grids.push_back(Grid3x2());
  const ForbiddenMap g(a);
  // The diagonal through the shared corner (0, -0.5) of cells (1, 0) and (2, 1): touches both.
  EXPECT_TRUE(g.SegmentForbidden(V2(-0.2, -0.3), V2(0.2, -0.7)));
  // Brute force: random segments vs dense sampling (closed cells: a sample on a cell edge of a
  // forbidden cell is forbidden).
  std::mt19937_64 gen(12);
  std::uniform_real_distribution<double> u(-1.5, 1.0);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const V2 p(u(gen), u(gen)), q(u(gen), u(gen));
    bool brute = false;
    for (int i = 0; i <= 4000 && !brute; ++i) {
      const V2 s = p + (i / 4000.0) * (q - p);
      brute = g.PointForbidden(s.x(), s.y());
    }
    if (brute) {
      EXPECT_TRUE(g.SegmentForbidden(p, q)) << k;
    }
    hits += brute;
    if (!brute && g.SegmentForbidden(p, q)) {
      // Only a contact thinner than the sampling: the segment passes within a step of a cell.
      double best = 1e9;
      for (int i = 0; i <= 4000; ++i) {
        const V2 s = p + (i / 4000.0) * (q - p);
        Eigen::Vector2d grad;
        best = std::min(best, g.SignedDistance(s.x(), s.y(), &grad));
      }
      EXPECT_LT(best, (q - p).norm() / 4000.0 + 1e-9) << k;
    }
  }
  EXPECT_GT(hits, 100);
}

TEST(ForbiddenMap, ArcBulgesWhereTheChordDoesNot) {
  // A small square just left of the chord (0,0)→(2,0): the arc turning right (h 0.6 → -0.6)
  // bulges to the left of the chord (+y), through the square; the straight segment misses it.
  // Sagitta of the arc: R(1 - cos δ) = (1/sin 0.6)(1 - cos 0.6) = 0.309 m.
  const ForbiddenMap m(Square(0.9, 0.25, 1.1, 0.35));
  const BasePath arc{{0, 0, 0.6}, {2, 0, -0.6}, BaseMotion::kArc};
  const BasePath straight{{0, 0, 0.6}, {2, 0, -0.6}, BaseMotion::kTurnInPlace};
  EXPECT_TRUE(m.PathForbidden(arc, Footprint::kPoint, Envelope{}));
  EXPECT_FALSE(m.PathForbidden(straight, Footprint::kPoint, Envelope{}));
  // The arc's geometry: through both points, tangent to h0 and h1 (the chord bisects them).
  const planar::Curve c = planar::Curve::FromPath(arc);
  ASSERT_EQ(c.kind, planar::Curve::kArc);
  EXPECT_LT((c.At(0.0) - V2(0, 0)).norm(), 1e-12);
  EXPECT_LT((c.At(1.0 - 1e-12) - V2(2, 0)).norm(), 1e-9);
  const V2 t0 = (c.At(1e-7) - c.At(0.0)).normalized();
  EXPECT_NEAR(std::atan2(t0.y(), t0.x()), 0.6, 1e-5);
  const V2 t1 = (c.At(1.0 - 1e-12) - c.At(1.0 - 1e-7)).normalized();
  EXPECT_NEAR(std::atan2(t1.y(), t1.x()), -0.6, 1e-5);
  EXPECT_NEAR(c.Length(), 2.0 * 0.6 / std::sin(0.6), 1e-12);  // |d|·δ/sin δ of problem.md
  // The same arc driven in reverse (heading opposite to the chord) is the same curve.
  const BasePath rev{{0, 0, 0.6 + M_PI}, {2, 0, -0.6 + M_PI}, BaseMotion::kArc};
  EXPECT_TRUE(m.PathForbidden(rev, Footprint::kPoint, Envelope{}));
}

TEST(ForbiddenMap, ArcsAgainstDenseSampling) {
  ForbiddenAreas a = Square(0.3, 0.2, 0.8, 0.5);
  a.polygons.push_back({V2(-1.0, -1.0), V2(-0.4, -0.9), V2(-0.7, -0.3)});
  a.grids.push_back(Grid3x2());
  const ForbiddenMap m(a);
  std::mt19937_64 gen(21);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_real_distribution<double> uh(-3.1, 3.1);
  int hits = 0, arcs = 0;
  for (int k = 0; k < 400; ++k) {
    const BasePath p{{u(gen), u(gen), uh(gen)}, {u(gen), u(gen), uh(gen)}, BaseMotion::kArc};
    const planar::Curve c = planar::Curve::FromPath(p);
    arcs += c.kind == planar::Curve::kArc;
    bool brute = false;
    double best = 1e9;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const V2 s = c.At(static_cast<double>(i) / n);
      Eigen::Vector2d grad;
      best = std::min(best, m.SignedDistance(s.x(), s.y(), &grad));
      brute = brute || m.PointForbidden(s.x(), s.y());
    }
    const bool got = m.PathForbidden(p, Footprint::kPoint, Envelope{});
    if (brute) {
      EXPECT_TRUE(got) << k;
    }
    if (got && !brute) {
      EXPECT_LT(best, c.Length() / n + 1e-9) << k;
    }
    hits += brute;
  }
  EXPECT_GT(arcs, 380);
  EXPECT_GT(hits, 50);
}

TEST(ForbiddenMap, RectangleSweepIsConservative) {
  const ForbiddenMap m(Square(0.8, 0.7, 1.0, 0.9));
  const Envelope e;
  // Turning in place at the origin by 90°: the corner (0.65, 0.55) sweeps radius 0.851 and
  // passes through the square at 45° (0.60, 0.60)? no: the swept corner reaches (0.60, 0.60)
  // … a brute-force sampling of the sweep decides.
  std::mt19937_64 gen(2);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::uniform_real_distribution<double> uh(-3.1, 3.1);
  int hits = 0;
  for (int k = 0; k < 300; ++k) {
    const BasePose2 a{u(gen), u(gen), uh(gen)};
    BasePose2 b = a;
    const BaseMotion motion = (k % 3 == 0) ? BaseMotion::kArc : BaseMotion::kTurnInPlace;
    if (k % 2 == 0) {
      b.h = uh(gen);  // turn in place (or an arc with a move below)
    } else {
      b.x += 0.3 * std::cos(a.h);
      b.y += 0.3 * std::sin(a.h);
    }
    if (motion == BaseMotion::kArc) {
      b.x = a.x + 0.3 * std::cos(0.5 * (a.h + b.h));
      b.y = a.y + 0.3 * std::sin(0.5 * (a.h + b.h));
    }
    const BasePath path{a, b, motion};
    const planar::Curve c = planar::Curve::FromPath(path);
    const double dh = planar::WrapPi(b.h - a.h);
    bool brute = false;
    for (int i = 0; i <= 400 && !brute; ++i) {
      const double tau = i / 400.0;
      const V2 p = c.At(tau);
      brute = m.RectangleForbidden(e, p.x(), p.y(), a.h + tau * dh);
    }
    if (brute) {
      EXPECT_TRUE(m.PathForbidden(path, Footprint::kRectangle, e)) << k;
      ++hits;
    }
  }
  EXPECT_GT(hits, 20);
  // Clear of everything by far more than the inflation: accepted.
  EXPECT_FALSE(m.PathForbidden({{-1, -1, 0}, {-1, -1, 1.5}, BaseMotion::kTurnInPlace},
                               Footprint::kRectangle, e));
}

// ClearRadius (the relaxation's quick reject of the path test) is conservative: no forbidden
// point within it, so no segment confined to that disc meets an area; and it is not vacuous
// (about the bounding boxes' Chebyshev gap).
TEST(ForbiddenMap, ClearRadiusIsConservative) {
  EXPECT_EQ(ForbiddenMap().ClearRadius(0.0, 0.0), std::numeric_limits<double>::infinity());
  ForbiddenAreas a = Square(1.0, -0.6, 1.6, -0.2);
  a.grids.push_back(Grid3x2());
  const ForbiddenMap m(a);
  EXPECT_NEAR(m.ClearRadius(3.0, -0.4), 1.4, 1e-6);  // 1.4 m right of the square's box
  EXPECT_LE(m.ClearRadius(1.3, -0.4), 0.0);          // inside it
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> u(-3.0, 4.0);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int tested = 0;
  for (int k = 0; k < 4000; ++k) {
    const V2 p(u(gen), u(gen));
    const double r = m.ClearRadius(p.x(), p.y());
    if (!(r > 0.0)) continue;
    ++tested;
    EXPECT_GE(m.SignedDistance(p.x(), p.y(), nullptr), r) << p.transpose();
    // A segment between two points of the disc of radius r.
    V2 e0(unit(gen), unit(gen));
    V2 e1(unit(gen), unit(gen));
    e0 *= 0.999 * r / std::max(1.0, e0.norm());
    e1 *= 0.999 * r / std::max(1.0, e1.norm());
    EXPECT_FALSE(m.SegmentForbidden(p + e0, p + e1)) << p.transpose();
  }
  EXPECT_GT(tested, 1000);
}

TEST(ForbiddenMap, SignedDistanceAndGradient) {
  ForbiddenAreas a = Square(1.0, -0.6, 1.6, -0.2);
  a.grids.push_back(Grid3x2());
  const ForbiddenMap m(a);
  V2 g;
  EXPECT_NEAR(m.SignedDistance(0.8, -0.4, &g), 0.2, 1e-12);
  EXPECT_LT((g - V2(-1, 0)).norm(), 1e-12);
  EXPECT_NEAR(m.SignedDistance(1.1, -0.4, &g), -0.1, 1e-12);
  EXPECT_LT((g - V2(-1, 0)).norm(), 1e-12);
  // Grid cell (2, 1) = [0, 0.5] × [-0.5, 0] is 0.25 from (-0.25, -0.2) (cell (1, 0): 0.3).
  EXPECT_NEAR(m.SignedDistance(-0.25, -0.2, &g), 0.25, 1e-12);
  EXPECT_LT((g - V2(-1, 0)).norm(), 1e-12);
  // Inside cell (1, 0), 0.1 from its left (free) edge.
  EXPECT_NEAR(m.SignedDistance(-0.4, -0.75, &g), -0.1, 1e-12);
  // Brute force over random points; finite-difference gradients.
  std::mt19937_64 gen(6);
  std::uniform_real_distribution<double> u(-2.0, 2.5);
  for (int k = 0; k < 3000; ++k) {
    const V2 p(u(gen), u(gen));
    const double d = m.SignedDistance(p.x(), p.y(), &g);
    double best = 1e9;
    const auto& poly = a.polygons[0];
    best = std::min(best, (planar::InsidePolygon(poly, p) ? -1 : 1) *
                              planar::BoundaryDistance(poly, p, nullptr));
    const ForbiddenGrid& fg = a.grids[0];
    for (int iy = 0; iy < fg.height; ++iy) {
      for (int ix = 0; ix < fg.width; ++ix) {
        if (!fg.forbidden[iy * fg.width + ix]) continue;
        const V2 lo(fg.origin_x + ix * fg.resolution, fg.origin_y + iy * fg.resolution);
        const V2 hi = lo + V2::Constant(fg.resolution);
        const V2 q = (p - lo).cwiseAbs().cwiseMin((p - hi).cwiseAbs());
        const bool in = (p.array() >= lo.array()).all() && (p.array() < hi.array()).all();
        best = std::min(best, in ? -q.minCoeff() : (p - p.cwiseMax(lo).cwiseMin(hi)).norm());
      }
    }
    EXPECT_NEAR(d, best, 1e-9) << p.transpose();
    const double eps = 1e-7;
    V2 tmp;
    const double dx =
        (m.SignedDistance(p.x() + eps, p.y(), &tmp) - m.SignedDistance(p.x() - eps, p.y(), &tmp)) /
        (2 * eps);
    const double dy =
        (m.SignedDistance(p.x(), p.y() + eps, &tmp) - m.SignedDistance(p.x(), p.y() - eps, &tmp)) /
        (2 * eps);
    if (std::abs(std::hypot(dx, dy) - 1.0) < 1e-4) {
      EXPECT_NEAR(g.x(), dx, 1e-4) << p.transpose();
      EXPECT_NEAR(g.y(), dy, 1e-4) << p.transpose();
    }
  }
}

}  // namespace
}  // namespace owb
