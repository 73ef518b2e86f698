// Signed distances for the checker (problem.md §4 items 3–5; docs/checker.md). GJK on the
// support functions of the cores (Gilbert–Johnson–Keerthi, with the closest point of each
// simplex found by the region tests of Ericson, "Real-Time Collision Detection" §5.1), the
// sweeping radii subtracted afterwards; when the cores overlap, the penetration depth is the
// minimum over unit directions d of h_A(d) + h_B(-d) (the support function of A - B), found by
// a sphere sampling refined by a shrinking local search.
#include "check/check_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace owb::check {

Convex Convex::Point(const Eigen::Vector3d& p, double r) {
  Convex c;
  c.kind = CoreKind::kPoint;
  c.a = p;
  c.b = p;
  c.radius = r;
  return c;
}

Convex Convex::Segment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r) {
  Convex c = Point(p0, r);
  c.kind = CoreKind::kSegment;
  c.b = p1;
  return c;
}

Convex Convex::Box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& R_W,
                   const Eigen::Vector3d& size) {
  Convex c;
  c.kind = CoreKind::kBox;
  c.a = centre;
  c.R = R_W;
  c.half = 0.5 * size;
  return c;
}

Convex Convex::Cylinder(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double r) {
  Convex c;
  c.kind = CoreKind::kCylinder;
  c.a = p0;
  c.b = p1;
  c.cylinder_radius = r;
  return c;
}

Convex Convex::Polytope(const std::vector<Eigen::Vector3d>* vertices_W) {
  Convex c;
  c.kind = CoreKind::kPolytope;
  c.vertices = vertices_W;
  if (vertices_W != nullptr && !vertices_W->empty()) c.a = vertices_W->front();
  return c;
}

Eigen::Vector3d Convex::CoreSupport(const Eigen::Vector3d& d) const {
  switch (kind) {
    case CoreKind::kPoint:
      return a;
    case CoreKind::kSegment:
      return d.dot(a) >= d.dot(b) ? a : b;
    case CoreKind::kBox: {
      const Eigen::Vector3d d_local = R.transpose() * d;
      Eigen::Vector3d s;
      for (int k = 0; k < 3; ++k) s[k] = d_local[k] >= 0.0 ? half[k] : -half[k];
      return a + R * s;
    }
    case CoreKind::kCylinder: {
      const Eigen::Vector3d axis = b - a;
      const double len = axis.norm();
      Eigen::Vector3d end = d.dot(a) >= d.dot(b) ? a : b;  // not const: returned
      Eigen::Vector3d d_perp = d;
      if (len > 0.0) {
        // Two projections: for d nearly along the axis one leaves a rounding residue along it
        // that the scaling to the radius below would blow up (a "support point" mm beyond the
        // cap, found by the random sweep: a wheel 6.8 mm closer to a sphere than it was).
        const Eigen::Vector3d u = axis / len;
        d_perp -= d.dot(u) * u;
        d_perp -= d_perp.dot(u) * u;
      }
      const double n = d_perp.norm();
      // A direction (almost) along the axis: the cap's centre is a support point to within
      // radius × n/|d| of the support value.
      if (n <= 1e-12 * d.norm()) return end;
      return end + (cylinder_radius / n) * d_perp;
    }
    case CoreKind::kPolytope: {
      if (vertices == nullptr || vertices->empty()) return a;
      const Eigen::Vector3d* best = &vertices->front();
      double best_dot = d.dot(*best);
      for (const Eigen::Vector3d& v : *vertices) {
        const double s = d.dot(v);
        if (s > best_dot) {
          best_dot = s;
          best = &v;
        }
      }
      return *best;
    }
  }
  return a;
}

namespace {

struct Simplex {
  // Zeroed: Eigen leaves vectors uninitialised, and GCC 12 at -O3 warns about the unused ones.
  std::array<Eigen::Vector3d, 4> p = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int n = 0;
};

Eigen::Vector3d ClosestOnSegment(Simplex* s) {
  // Copies, not references (s->p changes below), and not const: they are returned.
  Eigen::Vector3d a = s->p[0];
  Eigen::Vector3d b = s->p[1];
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? -a.dot(ab) / len2 : 0.0;
  if (t <= 0.0) {
    s->n = 1;
    return a;
  }
  if (t >= 1.0) {
    s->p[0] = b;
    s->n = 1;
    return b;
  }
  return a + t * ab;
}

// Closest point of triangle (p0, p1, p2) to the origin; s keeps the vertices that span it.
Eigen::Vector3d ClosestOnTriangle(Simplex* s) {
  // Copies (s->p changes below), not const: they are returned.
  Eigen::Vector3d a = s->p[0];
  Eigen::Vector3d b = s->p[1];
  Eigen::Vector3d c = s->p[2];
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const double d1 = -ab.dot(a);
  const double d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) {
    s->n = 1;
    return a;
  }
  const double d3 = -ab.dot(b);
  const double d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    s->p[0] = b;
    s->n = 1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    s->n = 2;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const double d5 = -ab.dot(c);
  const double d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    s->p[0] = c;
    s->n = 1;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    s->p[1] = c;
    s->n = 2;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    s->p[0] = b;
    s->p[1] = c;
    s->n = 2;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    // Degenerate (collinear) triangle: the best of its edges.
    Eigen::Vector3d best = a;
    Simplex best_s;
    best_s.p[0] = a;
    best_s.n = 1;
    const std::array<std::array<int, 2>, 3> edges = {{{0, 1}, {1, 2}, {0, 2}}};
    const Simplex orig = *s;
    for (const auto& e : edges) {
      Simplex t;
      t.p[0] = orig.p[e[0]];
      t.p[1] = orig.p[e[1]];
      t.n = 2;
      const Eigen::Vector3d q = ClosestOnSegment(&t);
      if (q.squaredNorm() < best.squaredNorm()) {
        best = q;
        best_s = t;
      }
    }
    *s = best_s;
    return best;
  }
  s->n = 3;
  return a + (vb / sum) * ab + (vc / sum) * ac;
}

// Closest point of the tetrahedron to the origin; sets *inside when the origin is in it.
Eigen::Vector3d ClosestOnTetrahedron(Simplex* s, bool* inside) {
  const Simplex orig = *s;
  const std::array<std::array<int, 4>, 4> faces = {
      {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}}};
  const Eigen::Vector3d& a = orig.p[0];
  const double volume = (orig.p[1] - a).dot((orig.p[2] - a).cross(orig.p[3] - a));
  const double scale = std::max({(orig.p[1] - a).squaredNorm(), (orig.p[2] - a).squaredNorm(),
                                 (orig.p[3] - a).squaredNorm(), 1e-300});
  const bool flat = std::abs(volume) <= 1e-12 * std::pow(scale, 1.5);
  bool any_outside = false;
  double best2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best = a;
  Simplex best_s = orig;
  for (const auto& f : faces) {
    const Eigen::Vector3d& p0 = orig.p[f[0]];
    const Eigen::Vector3d n = (orig.p[f[1]] - p0).cross(orig.p[f[2]] - p0);
    const double side_origin = -n.dot(p0);
    const double side_opposite = n.dot(orig.p[f[3]] - p0);
    const bool outside = flat || side_origin * side_opposite < 0.0;
    if (!outside) continue;
    any_outside = true;
    Simplex t;
    t.p[0] = p0;
    t.p[1] = orig.p[f[1]];
    t.p[2] = orig.p[f[2]];
    t.n = 3;
    const Eigen::Vector3d q = ClosestOnTriangle(&t);
    if (q.squaredNorm() < best2) {
      best2 = q.squaredNorm();
      best = q;
      best_s = t;
    }
  }
  *inside = !any_outside;
  if (*inside) return Eigen::Vector3d::Zero();
  *s = best_s;
  return best;
}

Eigen::Vector3d MinkowskiSupport(const Convex& A, const Convex& B, const Eigen::Vector3d& d) {
  return A.CoreSupport(d) - B.CoreSupport(-d);
}

// GJK distance between the cores; *overlap when they touch or intersect.
double Gjk(const Convex& A, const Convex& B, bool* overlap) {
  *overlap = false;
  Eigen::Vector3d d0 = A.CoreSupport(Eigen::Vector3d::UnitZ()) - B.a;
  if (d0.squaredNorm() == 0.0) d0 = Eigen::Vector3d::UnitX();
  Simplex s;
  s.p[0] = MinkowskiSupport(A, B, -d0);
  s.n = 1;
  Eigen::Vector3d v = s.p[0];
  double dist2 = v.squaredNorm();
  constexpr double kTouch2 = 1e-28;
  for (int iter = 0; iter < 256; ++iter) {
    if (dist2 <= kTouch2) {
      *overlap = true;
      return 0.0;
    }
    const Eigen::Vector3d w = MinkowskiSupport(A, B, -v);
    // (|v|² - v·w)/|v| bounds the error of |v| as the distance: stop at 1e-13 relative.
    if (dist2 - v.dot(w) <= 1e-13 * dist2 + 1e-30) break;
    bool duplicate = false;
    for (int k = 0; k < s.n; ++k) duplicate = duplicate || (s.p[k] - w).squaredNorm() <= kTouch2;
    if (duplicate) break;
    s.p[s.n++] = w;
    Eigen::Vector3d nv;
    if (s.n == 2) {
      nv = ClosestOnSegment(&s);
    } else if (s.n == 3) {
      nv = ClosestOnTriangle(&s);
    } else {
      bool inside = false;
      nv = ClosestOnTetrahedron(&s, &inside);
      if (inside) {
        *overlap = true;
        return 0.0;
      }
    }
    const double n2 = nv.squaredNorm();
    if (n2 >= dist2) break;  // no progress: rounding floor reached
    v = nv;
    dist2 = n2;
  }
  return std::sqrt(dist2);
}

double SupportValue(const Convex& A, const Convex& B, const Eigen::Vector3d& d) {
  return d.dot(MinkowskiSupport(A, B, d));
}

// Penetration depth of overlapping cores: min over unit d of h_{A-B}(d).
double CoreDepth(const Convex& A, const Convex& B) {
  constexpr int kSamples = 600;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  std::array<std::pair<double, Eigen::Vector3d>, 4> best;
  best.fill({std::numeric_limits<double>::infinity(), Eigen::Vector3d::UnitZ()});
  for (int k = 0; k < kSamples; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / kSamples;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * k;
    const Eigen::Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    const double h = SupportValue(A, B, d);
    if (h < best.back().first) {
      best.back() = {h, d};
      std::sort(best.begin(), best.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
    }
  }
  double depth = best.front().first;
  for (auto [h, d] : best) {
    // Shrinking pattern search on the sphere around each of the best samples.
    double step = 0.15;
    while (step > 1e-9) {
      const Eigen::Vector3d t1 = d.unitOrthogonal();
      const Eigen::Vector3d t2 = d.cross(t1);
      bool improved = false;
      for (const Eigen::Vector3d& t : {t1, Eigen::Vector3d(-t1), t2, Eigen::Vector3d(-t2)}) {
        const Eigen::Vector3d dn = (d + step * t).normalized();
        const double hn = SupportValue(A, B, dn);
        if (hn < h) {
          h = hn;
          d = dn;
          improved = true;
        }
      }
      if (!improved) step *= 0.5;
    }
    depth = std::min(depth, h);
  }
  return std::max(depth, 0.0);
}

}  // namespace

double CoreDistance(const Convex& A, const Convex& B) {
  bool overlap = false;
  return Gjk(A, B, &overlap);
}

double SignedDistance(const Convex& A, const Convex& B) {
  bool overlap = false;
  const double d = Gjk(A, B, &overlap);
  const double core = overlap ? -CoreDepth(A, B) : d;
  return core - A.radius - B.radius;
}

double GroundDistance(const Convex& A) {
  return A.CoreSupport(-Eigen::Vector3d::UnitZ()).z() - A.radius;
}

}  // namespace owb::check
