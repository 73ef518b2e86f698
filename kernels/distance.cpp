// Primitive distance kernels (problem.md §4 items 3–5, §6 signed distances); conventions in
// distance.hpp and docs/collision.md.
//
// Segment vs box: the box's signed distance function f along the segment is convex. Outside the
// box f² is piecewise quadratic in the segment parameter with breakpoints where a coordinate
// crosses a face plane, so the minimum is found exactly on each piece; inside, f is the maximum
// of six linear functions, minimal at an end of the inside interval or at a crossing of two of
// them. Segment vs cylinder: the same convex function has no such closed form; a golden-section
// search over the parameter finds its minimum to 1e-11 of the segment length.
#include "kernels/distance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace owb::kern {
namespace {

using V3 = Eigen::Vector3d;

constexpr double kTiny = 1e-15;

/// A unit vector perpendicular to v (v ≠ 0), or e_x.
V3 AnyPerpendicular(const V3& v) {
  const V3 c = std::abs(v.x()) < 0.9 ? V3(1, 0, 0).cross(v) : V3(0, 1, 0).cross(v);
  const double n = c.norm();
  return n > kTiny ? V3(c / n) : V3(1, 0, 0);
}

// ---- box ---------------------------------------------------------------------------------

/// Entry/exit parameters of the line a + s·d (box-local) through the closed box, clipped to
/// [0, 1]. False when the segment misses the box.
bool ClipToBox(const V3& a, const V3& d, const V3& h, double* s_in, double* s_out) {
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < kTiny) {
      if (a[i] < -h[i] || a[i] > h[i]) return false;
      continue;
    }
    double t0 = (-h[i] - a[i]) / d[i];
    double t1 = (h[i] - a[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  *s_in = lo;
  *s_out = hi;
  return true;
}

double OutsideSq(const V3& x, const V3& h) {
  double f = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = std::abs(x[i]) - h[i];
    if (e > 0.0) f += e * e;
  }
  return f;
}

/// Minimum over s ∈ [0, 1] of the squared distance from a + s·d to the box (local frame).
double MinOutsideSq(const V3& a, const V3& d, const V3& h, double* s_best) {
  double brk[8];
  int n = 0;
  brk[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < kTiny) continue;
    for (const double c : {-h[i], h[i]}) {
      const double s = (c - a[i]) / d[i];
      if (s > 0.0 && s < 1.0) brk[n++] = s;
    }
  }
  brk[n++] = 1.0;
  for (int i = 1; i < n; ++i) {  // insertion sort: at most 8 values
    for (int j = i; j > 0 && brk[j] < brk[j - 1]; --j) std::swap(brk[j], brk[j - 1]);
  }
  double best = OutsideSq(a, h);
  *s_best = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double s0 = brk[k];
    const double s1 = brk[k + 1];
    if (s1 - s0 <= 0.0) continue;
    const V3 mid = a + 0.5 * (s0 + s1) * d;
    // Active faces on this piece: f = Σ (a_i + s d_i - c_i)² over the clamped coordinates.
    double qa = 0.0;
    double qb = 0.0;
    for (int i = 0; i < 3; ++i) {
      double c = 0.0;
      if (mid[i] > h[i]) {
        c = h[i];
      } else if (mid[i] < -h[i]) {
        c = -h[i];
      } else {
        continue;
      }
      qa += d[i] * d[i];
      qb += 2.0 * d[i] * (a[i] - c);
    }
    double s = s1;
    if (qa > kTiny) s = std::clamp(-qb / (2.0 * qa), s0, s1);
    for (const double cand : {s, s1}) {
      const double f = OutsideSq(a + cand * d, h);
      if (f < best) {
        best = f;
        *s_best = cand;
      }
    }
  }
  return best;
}

/// max_i(|x_i| - h_i): the (non-positive) signed distance of an inside point.
double InsideValue(const V3& x, const V3& h) {
  return std::max({std::abs(x[0]) - h[0], std::abs(x[1]) - h[1], std::abs(x[2]) - h[2]});
}

/// Minimum of the inside value over [s_in, s_out] (the segment inside the box).
double MinInside(const V3& a, const V3& d, const V3& h, double s_in, double s_out, double* s_best,
                 int* line_k, int* line_l) {
  // The six lines l_k(s) = σ·(a_i + s d_i) - h_i, k = 2i + (σ < 0).
  double m[6];
  double c[6];
  for (std::ptrdiff_t i = 0; i < 3; ++i) {
    m[2 * i] = d[i];
    c[2 * i] = a[i] - h[i];
    m[2 * i + 1] = -d[i];
    c[2 * i + 1] = -a[i] - h[i];
  }
  double best = InsideValue(a + s_in * d, h);
  *s_best = s_in;
  *line_k = *line_l = -1;
  auto consider = [&](double s, int k, int l) {
    const double v = InsideValue(a + s * d, h);
    if (v < best) {
      best = v;
      *s_best = s;
      *line_k = k;
      *line_l = l;
    }
  };
  consider(s_out, -1, -1);
  for (int k = 0; k < 6; ++k) {
    for (int l = k + 1; l < 6; ++l) {
      const double dm = m[k] - m[l];
      if (std::abs(dm) < kTiny) continue;
      const double s = (c[l] - c[k]) / dm;
      if (s > s_in && s < s_out) consider(s, k, l);
    }
  }
  return best;
}

/// Signed distance from the segment's axis to the box and the axis parameter (local frame).
/// *kink = the two face lines (k = 2i + [σ < 0]) crossing at the minimum inside, else -1.
double SegmentBoxLocal(const V3& a, const V3& d, const V3& h, double* s, int* kink_k, int* kink_l) {
  double s_in = 0.0;
  double s_out = 0.0;
  *kink_k = *kink_l = -1;
  if (ClipToBox(a, d, h, &s_in, &s_out)) return MinInside(a, d, h, s_in, s_out, s, kink_k, kink_l);
  return std::sqrt(MinOutsideSq(a, d, h, s));
}

/// Signed distance of a local point to the box; *y = closest surface point, *m = outward
/// normal there.
double PointBoxLocal(const V3& x, const V3& h, V3* y, V3* m) {
  const V3 q = x.cwiseAbs() - h;
  if (q.maxCoeff() > 0.0) {
    *y = x.cwiseMax(-h).cwiseMin(h);
    const V3 e = x - *y;
    const double n = e.norm();
    if (n > kTiny) {
      *m = e / n;
    } else {
      int i = 0;
      q.maxCoeff(&i);
      *m = V3::Zero();
      (*m)[i] = x[i] >= 0.0 ? 1.0 : -1.0;
    }
    return n;
  }
  int i = 0;
  const double v = q.maxCoeff(&i);
  *y = x;
  const double sg = x[i] >= 0.0 ? 1.0 : -1.0;
  (*y)[i] = sg * h[i];
  *m = V3::Zero();
  (*m)[i] = sg;
  return v;
}

// ---- cylinder ----------------------------------------------------------------------------

struct CylFrame {
  V3 centre;
  V3 u;  // unit axis
  double half = 0.0;
  double r = 0.0;
};

CylFrame MakeCylFrame(const Cylinder& c) {
  CylFrame f;
  f.centre = 0.5 * (c.p0 + c.p1);
  const V3 ax = c.p1 - c.p0;
  const double len = ax.norm();
  f.u = len > kTiny ? V3(ax / len) : V3(0, 0, 1);
  f.half = 0.5 * len;
  f.r = c.radius;
  return f;
}

double PointCylSdf(const CylFrame& f, const V3& x) {
  const V3 v = x - f.centre;
  const double z = v.dot(f.u);
  const double rho = (v - z * f.u).norm();
  const double qx = rho - f.r;
  const double qy = std::abs(z) - f.half;
  const double ox = std::max(qx, 0.0);
  const double oy = std::max(qy, 0.0);
  return std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0);
}

double PointCylClosest(const CylFrame& f, const V3& x, V3* y, V3* m) {
  const V3 v = x - f.centre;
  const double z = v.dot(f.u);
  const V3 radial = v - z * f.u;
  const double rho = radial.norm();
  const V3 rh = rho > kTiny ? V3(radial / rho) : AnyPerpendicular(f.u);
  const double qx = rho - f.r;
  const double qy = std::abs(z) - f.half;
  const double sz = z >= 0.0 ? 1.0 : -1.0;
  if (qx > 0.0 || qy > 0.0) {
    const double rc = std::min(rho, f.r);
    const double zc = std::clamp(z, -f.half, f.half);
    *y = f.centre + zc * f.u + rc * rh;
    const V3 e = x - *y;
    const double n = e.norm();
    if (n > kTiny) {
      *m = e / n;
    } else {
      *m = qx >= qy ? rh : V3(sz * f.u);
    }
    return n;
  }
  if (qx > qy) {
    *y = f.centre + z * f.u + f.r * rh;
    *m = rh;
    return qx;
  }
  *y = f.centre + sz * f.half * f.u + radial;
  *m = sz * f.u;
  return qy;
}

/// Minimum over the segment of the cylinder's signed distance (golden-section search on a
/// convex function of the parameter).
double SegmentCylMin(const CylFrame& f, const V3& a0, const V3& a1, double* s_best) {
  const V3 d = a1 - a0;
  if (d.squaredNorm() < kTiny * kTiny) {
    *s_best = 0.0;
    return PointCylSdf(f, a0);
  }
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo);
  double x2 = lo + kInvPhi * (hi - lo);
  double f1 = PointCylSdf(f, a0 + x1 * d);
  double f2 = PointCylSdf(f, a0 + x2 * d);
  for (int it = 0; it < 52; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = PointCylSdf(f, a0 + x1 * d);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = PointCylSdf(f, a0 + x2 * d);
    }
  }
  double best = std::min(f1, f2);
  *s_best = f1 <= f2 ? x1 : x2;
  // The ends: a golden-section bracket never evaluates exactly 0 or 1.
  const double e0 = PointCylSdf(f, a0);
  const double e1 = PointCylSdf(f, a1);
  if (e0 <= best) {
    best = e0;
    *s_best = 0.0;
  }
  if (e1 < best) {
    best = e1;
    *s_best = 1.0;
  }
  return best;
}

void FinishWitness(const V3& axis_point, double radius, double sdf, const V3& y, const V3& m,
                   Witness* w) {
  w->normal = -m;
  w->distance = sdf - radius;
  w->p_a = axis_point + radius * w->normal;
  w->p_b = y;
}

}  // namespace

// ---- segments ----------------------------------------------------------------------------

double PointSegmentDistance(const V3& p, const V3& a, const V3& b, double* s) {
  const V3 ab = b - a;
  const double l2 = ab.squaredNorm();
  double t = 0.0;
  if (l2 > kTiny * kTiny) t = std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
  if (s != nullptr) *s = t;
  return (a + t * ab - p).norm();
}

double SegmentSegmentDistanceSq(const V3& p0, const V3& p1, const V3& q0, const V3& q1,
                                double* s_out, double* t_out) {
  // Ericson, Real-Time Collision Detection §5.1.9, with the degenerate cases.
  const V3 d1 = p1 - p0;
  const V3 d2 = q1 - q0;
  const V3 r = p0 - q0;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  double s = 0.0;
  double t = 0.0;
  constexpr double kEps = 1e-24;
  if (a <= kEps && e <= kEps) {
    s = t = 0.0;
  } else if (a <= kEps) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      t = 0.0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  if (s_out != nullptr) *s_out = s;
  if (t_out != nullptr) *t_out = t;
  return (p0 + s * d1 - (q0 + t * d2)).squaredNorm();
}

// ---- values ------------------------------------------------------------------------------

double CapsuleCapsuleDistance(const Capsule& a, const Capsule& b) {
  return std::sqrt(SegmentSegmentDistanceSq(a.p0, a.p1, b.p0, b.p1, nullptr, nullptr)) - a.radius -
         b.radius;
}

double CapsuleBoxDistance(const Capsule& a, const Box& b) {
  const V3 la = b.R.transpose() * (a.p0 - b.centre);
  const V3 lb = b.R.transpose() * (a.p1 - b.centre);
  double s = 0.0;
  int k = -1;
  int l = -1;
  return SegmentBoxLocal(la, lb - la, b.half, &s, &k, &l) - a.radius;
}

double CapsuleCylinderDistance(const Capsule& a, const Cylinder& b) {
  double s = 0.0;
  return SegmentCylMin(MakeCylFrame(b), a.p0, a.p1, &s) - a.radius;
}

double CapsulePlaneZDistance(const Capsule& a) { return std::min(a.p0.z(), a.p1.z()) - a.radius; }

double BoxPlaneZDistance(const Box& b) {
  double down = 0.0;
  for (int i = 0; i < 3; ++i) down += b.half[i] * std::abs(b.R(2, i));
  return b.centre.z() - down;
}

double CylinderPlaneZDistance(const Cylinder& c) {
  const CylFrame f = MakeCylFrame(c);
  const double uz = std::abs(f.u.z());
  return f.centre.z() - f.half * uz - f.r * std::sqrt(std::max(0.0, 1.0 - uz * uz));
}

// ---- witnesses ---------------------------------------------------------------------------

void CapsuleCapsuleWitness(const Capsule& a, const Capsule& b, Witness* w) {
  double s = 0.0;
  double t = 0.0;
  const double d2 = SegmentSegmentDistanceSq(a.p0, a.p1, b.p0, b.p1, &s, &t);
  const V3 ca = a.p0 + s * (a.p1 - a.p0);
  const V3 cb = b.p0 + t * (b.p1 - b.p0);
  const double dist = std::sqrt(d2);
  if (dist > 1e-12) {
    w->normal = (cb - ca) / dist;
  } else {
    const V3 cr = (a.p1 - a.p0).cross(b.p1 - b.p0);
    const double n = cr.norm();
    w->normal = n > 1e-12 ? V3(cr / n)
                          : ((a.p1 - a.p0).squaredNorm() > 0.0 ? AnyPerpendicular(a.p1 - a.p0)
                                                               : V3(1, 0, 0));
  }
  w->distance = dist - a.radius - b.radius;
  w->p_a = ca + a.radius * w->normal;
  w->p_b = cb - b.radius * w->normal;
  w->s = s;
  w->t = t;
}

void CapsuleBoxWitness(const Capsule& a, const Box& b, Witness* w) {
  const V3 la = b.R.transpose() * (a.p0 - b.centre);
  const V3 lb = b.R.transpose() * (a.p1 - b.centre);
  const V3 d = lb - la;
  double s = 0.0;
  int k = -1;
  int l = -1;
  SegmentBoxLocal(la, d, b.half, &s, &k, &l);
  const V3 x = la + s * d;
  V3 y;
  V3 m;
  const double sdf = PointBoxLocal(x, b.half, &y, &m);
  FinishWitness(b.centre + b.R * x, a.radius, sdf, b.centre + b.R * y, b.R * m, w);
  w->s = s;
  w->t = 0.0;
  if (k >= 0 && l >= 0) {
    // Inside, at the crossing of two face lines f_k = σ_k x_i - h_i: the exact derivative is
    // λ·g_l + (1 - λ)·g_k with λ = f'_k/(f'_k - f'_l) (implicit function theorem on f_k = f_l).
    auto grad = [](int line) {
      V3 g = V3::Zero();
      g[line / 2] = (line % 2 == 0) ? 1.0 : -1.0;
      return g;
    };
    const V3 gk = grad(k);
    const V3 gl = grad(l);
    const double fk = gk.dot(d);
    const double fl = gl.dot(d);
    if (fk * fl < 0.0) {
      const double lambda = fk / (fk - fl);
      w->normal = -(b.R * (lambda * gl + (1.0 - lambda) * gk));
    }
  }
}

void CapsuleCylinderWitness(const Capsule& a, const Cylinder& b, Witness* w) {
  const CylFrame f = MakeCylFrame(b);
  double s = 0.0;
  SegmentCylMin(f, a.p0, a.p1, &s);
  const V3 d = a.p1 - a.p0;
  const V3 x = a.p0 + s * d;
  V3 y;
  V3 m;
  const double sdf = PointCylClosest(f, x, &y, &m);
  FinishWitness(x, a.radius, sdf, y, m, w);
  w->s = s;
  if (sdf < 0.0 && s > 0.0 && s < 1.0) {
    // Inside, the minimum along the axis can sit where the side and a cap are equally deep
    // (a kink of max(ρ - r, |z| - h)); moving the capsule then moves that point, and the
    // exact derivative is the combination λ·g_cap + (1 - λ)·g_side, λ = f'_side/(f'_side -
    // f'_cap), with f' the slopes along the axis (implicit function theorem on f_side = f_cap).
    const V3 v = x - f.centre;
    const double z = v.dot(f.u);
    const V3 radial = v - z * f.u;
    const double rho = radial.norm();
    const double side = rho - f.r;
    const double cap = std::abs(z) - f.half;
    if (rho > kTiny && std::abs(side - cap) <= 1e-8 * (1.0 + d.norm())) {
      const V3 g_side = radial / rho;
      const V3 g_cap = (z >= 0.0 ? 1.0 : -1.0) * f.u;
      const double f_side = g_side.dot(d);
      const double f_cap = g_cap.dot(d);
      if (f_side * f_cap < 0.0) {
        const double lambda = f_side / (f_side - f_cap);
        w->normal = -(lambda * g_cap + (1.0 - lambda) * g_side);
      }
    }
  }
  w->t = 0.0;
}

void CapsulePlaneZWitness(const Capsule& a, Witness* w) {
  const double z0 = a.p0.z();
  const double z1 = a.p1.z();
  w->s = z0 < z1 ? 0.0 : (z1 < z0 ? 1.0 : 0.5);
  const V3 x = a.p0 + w->s * (a.p1 - a.p0);
  w->normal = V3(0, 0, -1);
  w->distance = x.z() - a.radius;
  w->p_a = x + a.radius * w->normal;
  w->p_b = V3(x.x(), x.y(), 0.0);
  w->t = 0.0;
}

// ---- single shapes -----------------------------------------------------------------------

double PointBoxSignedDistance(const V3& p, const Box& b, V3* closest) {
  V3 y;
  V3 m;
  const double d = PointBoxLocal(b.R.transpose() * (p - b.centre), b.half, &y, &m);
  if (closest != nullptr) *closest = b.centre + b.R * y;
  return d;
}

double PointCylinderSignedDistance(const V3& p, const Cylinder& c, V3* closest) {
  V3 y;
  V3 m;
  const double d = PointCylClosest(MakeCylFrame(c), p, &y, &m);
  if (closest != nullptr) *closest = y;
  return d;
}

// ---- intersection tests ------------------------------------------------------------------

bool SegmentIntersectsCapsule(const V3& a, const V3& b, const Capsule& c) {
  return SegmentSegmentDistanceSq(a, b, c.p0, c.p1, nullptr, nullptr) <= c.radius * c.radius;
}

bool SegmentIntersectsBox(const V3& a, const V3& b, const Box& box) {
  const V3 la = box.R.transpose() * (a - box.centre);
  const V3 lb = box.R.transpose() * (b - box.centre);
  double s_in = 0.0;
  double s_out = 0.0;
  return ClipToBox(la, lb - la, box.half, &s_in, &s_out);
}

bool SegmentIntersectsCylinder(const V3& a, const V3& b, const Cylinder& c) {
  const CylFrame f = MakeCylFrame(c);
  const V3 va = a - f.centre;
  const V3 d = b - a;
  // Axial slab |z| ≤ half, then the radial quadratic on the clipped interval.
  const double za = va.dot(f.u);
  const double dz = d.dot(f.u);
  double lo = 0.0;
  double hi = 1.0;
  if (std::abs(dz) < kTiny) {
    if (std::abs(za) > f.half) return false;
  } else {
    double t0 = (-f.half - za) / dz;
    double t1 = (f.half - za) / dz;
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  const V3 ra = va - za * f.u;
  const V3 rd = d - dz * f.u;
  const double qa = rd.squaredNorm();
  double t = lo;
  if (qa > kTiny * kTiny) t = std::clamp(-ra.dot(rd) / qa, lo, hi);
  return (ra + t * rd).squaredNorm() <= f.r * f.r;
}

}  // namespace owb::kern
