// Planar geometry of the forbidden areas (problem.md §4 items 2, 9; §6); see planar.hpp.
#include "forbidden/planar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace owb::planar {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

double PointArcDistance(const Curve& arc, const V2& p) {
  const V2 v = p - arc.c;
  const double n = v.norm();
  if (n > 0.0 && arc.InSweep(std::atan2(v.y(), v.x()))) return std::abs(n - arc.r);
  return std::min((p - arc.a).norm(), (p - arc.b).norm());
}

/// A piece of a curve monotone in x and y, from p to q; y_of(x) evaluates it.
template <typename F>
bool PieceBlocked(const std::vector<std::uint8_t>& cells, int w, int h, const V2& lo, double res,
                  const V2& p, const V2& q, F y_of) {
  const double xmin = std::min(p.x(), q.x());
  const double xmax = std::max(p.x(), q.x());
  int x0 = 0, x1 = 0;
  CellRange(xmin, xmax, lo.x(), res, w, &x0, &x1);
  for (int ix = x0; ix <= x1; ++ix) {
    const double u0 = std::max(xmin, lo.x() + ix * res);
    const double u1 = std::min(xmax, lo.x() + (ix + 1) * res);
    double ya = 0.0;
    double yb = 0.0;
    if (xmax - xmin <= 1e-15) {
      ya = p.y();
      yb = q.y();
    } else {
      ya = y_of(std::min(u0, u1));
      yb = y_of(std::max(u0, u1));
    }
    int y0 = 0, y1 = 0;
    CellRange(std::min(ya, yb), std::max(ya, yb), lo.y(), res, h, &y0, &y1);
    for (int iy = y0; iy <= y1; ++iy) {
      if (cells[static_cast<std::size_t>(iy) * w + ix]) return true;
    }
  }
  return false;
}

/// 1D squared-distance transform with argmin (Felzenszwalb & Huttenlocher 2012).
void Transform1d(const double* f, int n, double* d, int* arg, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    auto cut = [&](int r) {
      return ((f[q] + 1.0 * q * q) - (f[r] + 1.0 * r * r)) / (2.0 * q - 2.0 * r);
    };
    double s = cut(v[k]);
    while (s <= z[k]) {  // z[0] = -inf stops it
      --k;
      s = cut(v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * 1.0 * (q - v[k]) + f[v[k]];
    arg[q] = v[k];
  }
}

double PointBoxDistance(const V2& p, const V2& lo, const V2& hi, V2* closest) {
  *closest = p.cwiseMax(lo).cwiseMin(hi);
  return (p - *closest).norm();
}

}  // namespace

void CellRange(double lo, double hi, double o, double res, int n, int* i0, int* i1) {
  *i0 = std::max(0, static_cast<int>(std::ceil((lo - o) / res - 1.0)));
  *i1 = std::min(n - 1, static_cast<int>(std::floor((hi - o) / res)));
}

double WrapPi(double a) {
  double r = std::remainder(a, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  return r;
}

double PointSegmentDistance(const V2& p, const V2& a, const V2& b, V2* closest) {
  const V2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  const V2 c = a + t * ab;
  if (closest != nullptr) *closest = c;
  return (p - c).norm();
}

double SegmentSegmentDistance(const V2& a, const V2& b, const V2& c, const V2& d) {
  const double o1 = Cross(b - a, c - a);
  const double o2 = Cross(b - a, d - a);
  const double o3 = Cross(d - c, a - c);
  const double o4 = Cross(d - c, b - c);
  if (((o1 < 0 && o2 > 0) || (o1 > 0 && o2 < 0)) && ((o3 < 0 && o4 > 0) || (o3 > 0 && o4 < 0))) {
    return 0.0;
  }
  return std::min({PointSegmentDistance(a, c, d, nullptr), PointSegmentDistance(b, c, d, nullptr),
                   PointSegmentDistance(c, a, b, nullptr), PointSegmentDistance(d, a, b, nullptr)});
}

bool SegmentMeetsBox(const V2& a, const V2& b, const V2& lo, const V2& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  const V2 d = b - a;
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-300) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    double s0 = (lo[i] - a[i]) / d[i];
    double s1 = (hi[i] - a[i]) / d[i];
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0);
    t1 = std::min(t1, s1);
    if (t0 > t1) return false;
  }
  return true;
}

bool InsidePolygon(const std::vector<V2>& poly, const V2& p) {
  bool in = false;
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const V2& a = poly[i];
    const V2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

double BoundaryDistance(const std::vector<V2>& poly, const V2& p, V2* closest) {
  double best = kInf;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    V2 c;
    const double d = PointSegmentDistance(p, poly[k], poly[(k + 1) % n], &c);
    if (d < best) {
      best = d;
      if (closest != nullptr) *closest = c;
    }
  }
  return best;
}

Rect MakeRect(const Envelope& e, double x, double y, double h, double grow) {
  Rect r;
  r.u = V2(std::cos(h), std::sin(h));
  r.v = V2(-r.u.y(), r.u.x());
  const V2 cl(0.5 * (e.x_min + e.x_max), 0.5 * (e.y_min + e.y_max));
  r.half = V2(0.5 * (e.x_max - e.x_min) + grow, 0.5 * (e.y_max - e.y_min) + grow);
  r.centre = V2(x, y) + cl.x() * r.u + cl.y() * r.v;
  const double sx[4] = {-1, 1, 1, -1};
  const double sy[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k)
    r.corner[k] = r.centre + sx[k] * r.half.x() * r.u + sy[k] * r.half.y() * r.v;
  r.lo = r.hi = r.corner[0];
  for (const V2& c : r.corner) {
    r.lo = r.lo.cwiseMin(c);
    r.hi = r.hi.cwiseMax(c);
  }
  return r;
}

bool RectMeetsBox(const Rect& r, const V2& lo, const V2& hi) {
  if (r.hi.x() < lo.x() || r.lo.x() > hi.x() || r.hi.y() < lo.y() || r.lo.y() > hi.y())
    return false;
  const V2 bc = 0.5 * (lo + hi);
  const V2 bh = 0.5 * (hi - lo);
  for (const V2& axis : {r.u, r.v}) {
    const double extent = bh.x() * std::abs(axis.x()) + bh.y() * std::abs(axis.y());
    const double own = axis == r.u ? r.half.x() : r.half.y();
    if (std::abs((bc - r.centre).dot(axis)) > extent + own) return false;
  }
  return true;
}

bool RectMeetsPolygon(const Rect& r, const std::vector<V2>& poly, double tol) {
  for (const V2& c : r.corner) {
    if (InsidePolygon(poly, c) || BoundaryDistance(poly, c, nullptr) <= tol) return true;
  }
  for (const V2& p : poly) {
    const V2 d = p - r.centre;
    if (std::abs(d.dot(r.u)) <= r.half.x() + tol && std::abs(d.dot(r.v)) <= r.half.y() + tol) {
      return true;
    }
  }
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    for (int e = 0; e < 4; ++e) {
      if (SegmentSegmentDistance(r.corner[e], r.corner[(e + 1) % 4], poly[k], poly[(k + 1) % n]) <=
          tol) {
        return true;
      }
    }
  }
  return false;
}

Curve Curve::Segment(const V2& a, const V2& b) {
  Curve c;
  c.kind = (b - a).norm() > 0.0 ? kSegment : kPoint;
  c.a = a;
  c.b = b;
  return c;
}

Curve Curve::FromPath(const BasePath& path) {
  const V2 a(path.from.x, path.from.y);
  const V2 b(path.to.x, path.to.y);
  Curve c = Segment(a, b);
  if (path.motion != BaseMotion::kArc || c.kind == kPoint) return c;
  const double delta = 0.5 * WrapPi(path.to.h - path.from.h);
  if (std::abs(delta) <= 1e-12) return c;
  // The chord subtends the central angle 2δ; the centre lies left of the travel direction
  // when the heading turns counter-clockwise (δ > 0).
  const V2 v = b - a;
  const double len = v.norm();
  const V2 u = v / len;
  const V2 left(-u.y(), u.x());
  c.kind = kArc;
  c.c = 0.5 * (a + b) + (0.5 * len / std::tan(delta)) * left;
  c.r = 0.5 * len / std::abs(std::sin(delta));
  c.th0 = std::atan2(a.y() - c.c.y(), a.x() - c.c.x());
  c.phi = 2.0 * delta;
  return c;
}

double Curve::Length() const {
  if (kind == kArc) return r * std::abs(phi);
  return (b - a).norm();
}

V2 Curve::At(double tau) const {
  if (kind == kPoint) return a;
  if (tau >= 1.0) return b;
  if (kind == kSegment) return a + tau * (b - a);
  const double t = th0 + tau * phi;
  return c + r * V2(std::cos(t), std::sin(t));
}

bool Curve::InSweep(double angle) const {
  double d = (angle - th0) * (phi >= 0.0 ? 1.0 : -1.0);
  d = std::fmod(d, 2.0 * kPi);
  if (d < 0.0) d += 2.0 * kPi;
  return d <= std::abs(phi) + 1e-12 || d >= 2.0 * kPi - 1e-12;
}

double ArcSegmentDistance(const Curve& arc, const V2& s0, const V2& s1) {
  const V2 d = s1 - s0;
  const V2 f = s0 - arc.c;
  const double qa = d.squaredNorm();
  if (qa > 0.0) {
    const double qb = 2.0 * f.dot(d);
    const double qc = f.squaredNorm() - arc.r * arc.r;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc >= 0.0) {
      const double sq = std::sqrt(disc);
      for (const double t : {(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)}) {
        if (t < 0.0 || t > 1.0) continue;
        const V2 p = s0 + t * d - arc.c;
        if (arc.InSweep(std::atan2(p.y(), p.x()))) return 0.0;
      }
    }
  }
  double best = std::min({PointSegmentDistance(arc.a, s0, s1, nullptr),
                          PointSegmentDistance(arc.b, s0, s1, nullptr), PointArcDistance(arc, s0),
                          PointArcDistance(arc, s1)});
  if (qa > 0.0) {
    const V2 n = V2(-d.y(), d.x()) / std::sqrt(qa);
    for (const double sg : {-1.0, 1.0}) {
      const V2 q = arc.c + sg * arc.r * n;
      if (arc.InSweep(std::atan2(sg * n.y(), sg * n.x()))) {
        best = std::min(best, PointSegmentDistance(q, s0, s1, nullptr));
      }
    }
  }
  return best;
}

bool CurveCellsBlocked(const std::vector<std::uint8_t>& cells, int w, int h, const V2& lo,
                       double res, const Curve& curve) {
  if (curve.kind != Curve::kArc) {
    const V2 a = curve.a;
    const V2 b = curve.kind == Curve::kPoint ? curve.a : curve.b;
    const double dx = b.x() - a.x();
    return PieceBlocked(cells, w, h, lo, res, a, b,
                        [&](double x) { return a.y() + (x - a.x()) * (b.y() - a.y()) / dx; });
  }
  // Split the arc at the axis-extreme angles (multiples of π/2): each piece is monotone.
  const double sg = curve.phi >= 0.0 ? 1.0 : -1.0;
  const double end = std::abs(curve.phi);
  double t = 0.0;
  while (t < end) {
    const double ang = curve.th0 + sg * t;
    // Next multiple of π/2 strictly ahead in the travel direction.
    const double k = sg > 0 ? std::floor(ang / (kPi / 2) + 1e-12) + 1.0
                            : std::ceil(ang / (kPi / 2) - 1e-12) - 1.0;
    const double next = std::min(end, std::abs(k * (kPi / 2) - curve.th0));
    const double t1 = next > t + 1e-15 ? next : end;
    const double a0 = curve.th0 + sg * t;
    const double a1 = curve.th0 + sg * t1;
    const V2 p = curve.c + curve.r * V2(std::cos(a0), std::sin(a0));
    const V2 q = t1 >= end ? curve.b : V2(curve.c + curve.r * V2(std::cos(a1), std::sin(a1)));
    const double upper = std::sin(0.5 * (a0 + a1)) >= 0.0 ? 1.0 : -1.0;
    const V2 c = curve.c;
    const double r2 = curve.r * curve.r;
    if (PieceBlocked(cells, w, h, lo, res, p, q, [&](double x) {
          return c.y() + upper * std::sqrt(std::max(0.0, r2 - (x - c.x()) * (x - c.x())));
        })) {
      return true;
    }
    t = t1;
  }
  return false;
}

void FeatureTransform(const std::vector<std::uint8_t>& sites, int w, int h,
                      std::vector<std::int32_t>* nearest) {
  constexpr double kBig = 1e20;
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> arg(n), v(n);
  std::vector<double> row_d(static_cast<std::size_t>(w) * h);
  std::vector<int> row_x(static_cast<std::size_t>(w) * h);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) f[ix] = sites[iy * w + ix] ? 0.0 : kBig;
    Transform1d(f.data(), w, d.data(), arg.data(), v.data(), z.data());
    for (int ix = 0; ix < w; ++ix) {
      row_d[iy * w + ix] = d[ix];
      row_x[iy * w + ix] = arg[ix];
    }
  }
  nearest->assign(static_cast<std::size_t>(w) * h, -1);
  for (int ix = 0; ix < w; ++ix) {
    for (int iy = 0; iy < h; ++iy) f[iy] = row_d[iy * w + ix];
    Transform1d(f.data(), h, d.data(), arg.data(), v.data(), z.data());
    for (int iy = 0; iy < h; ++iy) {
      if (d[iy] >= kBig * 0.5) continue;
      const int sy = arg[iy];
      (*nearest)[iy * w + ix] = sy * w + row_x[sy * w + ix];
    }
  }
}

double GridSignedDistance(const std::vector<std::uint8_t>& cells, int w, int h, const V2& lo,
                          double res, const std::vector<std::int32_t>& near_forbidden,
                          const std::vector<std::int32_t>& near_free, const V2& p, V2* grad) {
  const int pw = w + 2;
  const int ph = h + 2;
  const double fx = std::floor((p.x() - lo.x()) / res);
  const double fy = std::floor((p.y() - lo.y()) / res);
  const bool inside = fx >= 0 && fy >= 0 && fx < w && fy < h &&
                      cells[static_cast<std::size_t>(fy) * w + static_cast<std::size_t>(fx)];
  const int px = static_cast<int>(std::clamp(fx + 1.0, 0.0, pw - 1.0));
  const int py = static_cast<int>(std::clamp(fy + 1.0, 0.0, ph - 1.0));
  const std::vector<std::int32_t>& feat = inside ? near_free : near_forbidden;
  double best = kInf;
  V2 best_c = p;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int qx = px + dx;
      const int qy = py + dy;
      if (qx < 0 || qy < 0 || qx >= pw || qy >= ph) continue;
      const std::int32_t s = feat[qy * pw + qx];
      if (s < 0) continue;
      const int sx = s % pw - 1;
      const int sy = s / pw - 1;
      const V2 clo(lo.x() + sx * res, lo.y() + sy * res);
      V2 c;
      const double dist = PointBoxDistance(p, clo, clo + V2::Constant(res), &c);
      if (dist < best) {
        best = dist;
        best_c = c;
      }
    }
  }
  if (!inside && !(best <= 2.0 * res)) {
    // Far from every forbidden cell (or outside the map): the 3×3 feature answers may miss
    // the nearest cell; scan the forbidden cells that border free space (exact).
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        if (!cells[static_cast<std::size_t>(iy) * w + ix]) continue;
        const bool border = ix == 0 || iy == 0 || ix == w - 1 || iy == h - 1 ||
                            !cells[iy * w + ix - 1] || !cells[iy * w + ix + 1] ||
                            !cells[(iy - 1) * w + ix] || !cells[(iy + 1) * w + ix];
        if (!border) continue;
        const V2 clo(lo.x() + ix * res, lo.y() + iy * res);
        V2 c;
        const double dist = PointBoxDistance(p, clo, clo + V2::Constant(res), &c);
        if (dist < best) {
          best = dist;
          best_c = c;
        }
      }
    }
  }
  if (!std::isfinite(best)) {
    *grad = V2::Zero();
    return kInf;
  }
  if (best > 0.0) {
    *grad = inside ? V2((best_c - p) / best) : V2((p - best_c) / best);
  } else {
    *grad = V2::Zero();
  }
  return inside ? -best : best;
}

}  // namespace owb::planar
