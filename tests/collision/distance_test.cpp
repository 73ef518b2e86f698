// Primitive distance kernels (kernels/distance.hpp) against brute-force sampling with
// independent point distance functions, against FCL for separated pairs, witness consistency
// and the gradient rule of the header (∂d/∂(translation of A) = -normal).
#include "kernels/distance.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace owb::kern {
namespace {

using V3 = Eigen::Vector3d;

// ---- independent reference signed distance functions of single shapes -------------------

double RefBoxSdf(const Box& b, const V3& p) {
  const V3 l = b.R.transpose() * (p - b.centre);
  const V3 q = l.cwiseAbs() - b.half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

double RefCylSdf(const Cylinder& c, const V3& p) {
  const V3 ax = c.p1 - c.p0;
  const double len = ax.norm();
  const V3 u = ax / len;
  const double t = (p - c.p0).dot(u);  // along the axis from p0
  const double rho = (p - c.p0 - t * u).norm();
  const double dr = rho - c.radius;
  const double dz = std::max(-t, t - len);
  if (dr <= 0 && dz <= 0) return std::max(dr, dz);
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
}

double RefCapSdf(const Capsule& c, const V3& p) {
  const V3 d = c.p1 - c.p0;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - c.p0).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - c.p0 - t * d).norm() - c.radius;
}

/// min over the capsule's axis of sdf_B, minus the capsule radius (the kernels' definition).
template <typename F>
double BruteAxis(const Capsule& a, F sdf_b, int n = 20000) {
  double best = 1e300;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    best = std::min(best, sdf_b(a.p0 + s * (a.p1 - a.p0)));
  }
  return best - a.radius;
}

struct Rng {
  std::mt19937_64 gen{20261214};
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  V3 P(double r) { return V3(U(-r, r), U(-r, r), U(-r, r)); }
  Eigen::Matrix3d R() {
    Eigen::Quaterniond q(U(-1, 1), U(-1, 1), U(-1, 1), U(-1, 1));
    return q.normalized().toRotationMatrix();
  }
  Capsule Cap() {
    Capsule c;
    c.p0 = P(0.7);
    c.p1 = U(0, 1) < 0.15 ? c.p0 : V3(c.p0 + P(0.6));
    c.radius = U(0.0, 0.3);
    return c;
  }
  Box B() {
    Box b;
    b.centre = P(0.3);
    b.R = R();
    b.half = V3(U(0.05, 0.5), U(0.05, 0.5), U(0.05, 0.5));
    return b;
  }
  Cylinder Cyl() {
    Cylinder c;
    c.p0 = P(0.4);
    c.p1 = c.p0 + P(0.5) + V3(0.01, 0, 0);
    c.radius = U(0.03, 0.4);
    return c;
  }
};

constexpr int kCases = 400;

TEST(Distance, PointBoxAndCylinderMatchReference) {
  Rng rng;
  for (int i = 0; i < kCases; ++i) {
    const Box b = rng.B();
    const Cylinder c = rng.Cyl();
    const V3 p = rng.P(1.0);
    V3 cb;
    V3 cc;
    EXPECT_NEAR(PointBoxSignedDistance(p, b, &cb), RefBoxSdf(b, p), 1e-12);
    EXPECT_NEAR(PointCylinderSignedDistance(p, c, &cc), RefCylSdf(c, p), 1e-12);
    EXPECT_NEAR(RefBoxSdf(b, cb), 0.0, 1e-12);  // the closest point is on the surface
    EXPECT_NEAR(RefCylSdf(c, cc), 0.0, 1e-12);
    EXPECT_NEAR((p - cb).norm(), std::abs(RefBoxSdf(b, p)), 1e-12);
    EXPECT_NEAR((p - cc).norm(), std::abs(RefCylSdf(c, p)), 1e-12);
  }
}

TEST(Distance, SegmentSegmentMatchesBruteForce) {
  Rng rng;
  for (int i = 0; i < kCases; ++i) {
    const Capsule a = rng.Cap();
    const Capsule b = rng.Cap();
    double best = 1e300;
    constexpr int n = 600;
    for (int k = 0; k <= n; ++k) {
      const V3 x = a.p0 + (static_cast<double>(k) / n) * (a.p1 - a.p0);
      best = std::min(best, PointSegmentDistance(x, b.p0, b.p1, nullptr));
    }
    const double d = std::sqrt(SegmentSegmentDistanceSq(a.p0, a.p1, b.p0, b.p1, nullptr, nullptr));
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GE(d, best - (a.p1 - a.p0).norm() / n - 1e-12);
  }
  // Parallel and degenerate segments.
  double s = 0, t = 0;
  EXPECT_NEAR(
      SegmentSegmentDistanceSq(V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 1, 0), V3(2, 1, 0), &s, &t), 1.0,
      1e-15);
  EXPECT_NEAR(SegmentSegmentDistanceSq(V3(0, 0, 0), V3(0, 0, 0), V3(3, 4, 0), V3(3, 4, 0), &s, &t),
              25.0, 1e-12);
}

/// exact_depth: the kernel returns -(translational penetration depth) - r_A in penetration,
/// which is ≤ the deepest-axis-point value the brute force computes.
template <typename Shape, typename Kernel, typename Witn, typename Ref>
void CheckAgainstBrute(const char* name, Shape (Rng::*make)(), Kernel kernel, Witn witness, Ref ref,
                       bool exact_depth) {
  Rng rng;
  int penetrating = 0;
  for (int i = 0; i < kCases; ++i) {
    const Capsule a = rng.Cap();
    const Shape b = (rng.*make)();
    const double d = kernel(a, b);
    const double brute = BruteAxis(a, [&](const V3& p) { return ref(b, p); });
    const double step = (a.p1 - a.p0).norm() / 20000.0;
    SCOPED_TRACE(std::string(name) + " case " + std::to_string(i));
    EXPECT_LE(d, brute + 1e-9);
    const bool axis_inside = brute + a.radius < 0.0;
    if (!(exact_depth && axis_inside)) {
      EXPECT_GE(d, brute - step - 1e-9);
    }
    if (d < 0) ++penetrating;
    Witness w;
    witness(a, b, &w);
    EXPECT_NEAR(w.distance, d, 1e-9);
    if (std::abs(w.normal.norm() - 1.0) < 1e-12) {
      EXPECT_LT((w.p_b - w.p_a - w.distance * w.normal).norm(), 1e-9);
      // The witness on B is on B's surface (or, for a box depth, on a support plane).
      if (!(exact_depth && axis_inside)) {
        EXPECT_NEAR(ref(b, w.p_b), 0.0, 1e-9);
      }
    } else {
      EXPECT_LT(w.normal.norm(), 1.0);  // a side/cap tie of the cylinder
    }
    // Gradient: translating A by ε·δ changes d by -ε·n·δ (skip kinks: compare one-sided FDs).
    const V3 dir = rng.P(1.0).normalized();
    const double eps = 1e-6;
    Capsule ap = a, am = a;
    ap.p0 += eps * dir;
    ap.p1 += eps * dir;
    am.p0 -= eps * dir;
    am.p1 -= eps * dir;
    const double fp = (kernel(ap, b) - d) / eps;
    const double fm = (d - kernel(am, b)) / eps;
    if (std::abs(fp - fm) < 1e-4) {
      EXPECT_NEAR(0.5 * (fp + fm), -w.normal.dot(dir), 1e-4);
    }
  }
  EXPECT_GT(penetrating, kCases / 10) << name << ": the random cases must include penetration";
}

TEST(Distance, CapsuleBoxMatchesBruteForce) {
  CheckAgainstBrute("capsule-box", &Rng::B, CapsuleBoxDistance, CapsuleBoxWitness, RefBoxSdf,
                    false);
}

TEST(Distance, CapsuleCylinderMatchesBruteForce) {
  CheckAgainstBrute("capsule-cylinder", &Rng::Cyl, CapsuleCylinderDistance, CapsuleCylinderWitness,
                    RefCylSdf, false);
}

TEST(Distance, CapsuleCapsuleMatchesBruteForce) {
  CheckAgainstBrute("capsule-capsule", &Rng::Cap, CapsuleCapsuleDistance, CapsuleCapsuleWitness,
                    RefCapSdf, false);
}

TEST(Distance, SeparatedPairsAgreeWithFcl) {
  Rng rng;
  int separated = 0;
  for (int i = 0; i < kCases; ++i) {
    const Capsule a = rng.Cap();
    const Box b = rng.B();
    const Cylinder c = rng.Cyl();
    const V3 ax = a.p1 - a.p0;
    const double len = ax.norm();
    if (len < 1e-6) continue;
    fcl::Capsuled fa(a.radius, len);
    fcl::Transform3d ta = fcl::Transform3d::Identity();
    ta.translation() = 0.5 * (a.p0 + a.p1);
    ta.linear() = Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), ax / len).toRotationMatrix();
    fcl::Boxd fb(2.0 * b.half);
    fcl::Transform3d tb = fcl::Transform3d::Identity();
    tb.linear() = b.R;
    tb.translation() = b.centre;
    const V3 cax = c.p1 - c.p0;
    fcl::Cylinderd fc(c.radius, cax.norm());
    fcl::Transform3d tc = fcl::Transform3d::Identity();
    tc.translation() = 0.5 * (c.p0 + c.p1);
    tc.linear() =
        Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), cax.normalized()).toRotationMatrix();
    fcl::DistanceRequestd req;
    req.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd rb, rc;
    const double db = CapsuleBoxDistance(a, b);
    const double dc = CapsuleCylinderDistance(a, c);
    if (db > 1e-3) {
      fcl::distance(&fa, ta, &fb, tb, req, rb);
      // Our value is exact (checked against brute force); libccd's GJK stops early.
      EXPECT_LE(db, rb.min_distance + 1e-9) << "box case " << i;
      EXPECT_GE(db, rb.min_distance - 1e-3) << "box case " << i;
      ++separated;
    }
    if (dc > 1e-3) {
      fcl::distance(&fa, ta, &fc, tc, req, rc);
      EXPECT_LE(dc, rc.min_distance + 1e-9) << "cylinder case " << i;
      EXPECT_GE(dc, rc.min_distance - 1e-3) << "cylinder case " << i;
      ++separated;
    }
  }
  EXPECT_GT(separated, 100);
}

TEST(Distance, BoxPenetrationIsBoundedByFclEpaDepth) {
  Rng rng;
  int penetrating = 0;
  for (int i = 0; i < kCases; ++i) {
    Capsule a = rng.Cap();
    const Box b = rng.B();
    const V3 ax = a.p1 - a.p0;
    const double len = ax.norm();
    if (len < 1e-3) continue;
    const double d = CapsuleBoxDistance(a, b);
    if (d > -1e-3) continue;
    ++penetrating;
    fcl::Capsuled fa(a.radius, len);
    fcl::Transform3d ta = fcl::Transform3d::Identity();
    ta.translation() = 0.5 * (a.p0 + a.p1);
    ta.linear() = Eigen::Quaterniond::FromTwoVectors(V3::UnitZ(), ax / len).toRotationMatrix();
    fcl::Boxd fb(2.0 * b.half);
    fcl::Transform3d tb = fcl::Transform3d::Identity();
    tb.linear() = b.R;
    tb.translation() = b.centre;
    fcl::DistanceRequestd req(true, true);
    req.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd r;
    fcl::distance(&fa, ta, &fb, tb, req, r);
    // -(deepest axis point depth) - r ≥ -(translational depth) (EPA, ~1e-3 accurate).
    EXPECT_GE(d, r.min_distance - 2e-3) << "case " << i;
  }
  EXPECT_GT(penetrating, 40);
}

TEST(Distance, PlaneZ) {
  Capsule a{V3(0, 0, 0.5), V3(1, 0, 0.2), 0.1};
  EXPECT_DOUBLE_EQ(CapsulePlaneZDistance(a), 0.1);
  Witness w;
  CapsulePlaneZWitness(a, &w);
  EXPECT_DOUBLE_EQ(w.s, 1.0);
  EXPECT_NEAR((w.p_a - V3(1, 0, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((w.normal - V3(0, 0, -1)).norm(), 0.0, 0.0);
  a.p1.z() = -0.3;  // penetration depth 0.4
  EXPECT_DOUBLE_EQ(CapsulePlaneZDistance(a), -0.4);
  Rng rng;
  for (int i = 0; i < 200; ++i) {
    const Box b = rng.B();
    double low = 1e300;
    for (int k = 0; k < 8; ++k) {
      const V3 s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      low = std::min(low, (b.centre + b.R * s.cwiseProduct(b.half)).z());
    }
    EXPECT_NEAR(BoxPlaneZDistance(b), low, 1e-12);
    const Cylinder c = rng.Cyl();
    double clow = 1e300;
    const V3 u = (c.p1 - c.p0).normalized();
    const V3 e1 = u.unitOrthogonal();
    const V3 e2 = u.cross(e1);
    for (int k = 0; k < 20000; ++k) {
      const double th = 2 * M_PI * k / 20000.0;
      for (const V3& e : {c.p0, c.p1}) {
        clow = std::min(clow, (e + c.radius * (std::cos(th) * e1 + std::sin(th) * e2)).z());
      }
    }
    EXPECT_NEAR(CylinderPlaneZDistance(c), clow, 1e-6);
    EXPECT_LE(CylinderPlaneZDistance(c), clow + 1e-12);
  }
}

TEST(Distance, SegmentIntersectionsMatchBruteForce) {
  Rng rng;
  int hits[3] = {0, 0, 0};
  for (int i = 0; i < kCases; ++i) {
    const V3 a = rng.P(1.2);
    const V3 b = rng.P(1.2);
    const Capsule cap = rng.Cap();
    const Box box = rng.B();
    const Cylinder cyl = rng.Cyl();
    const Capsule seg{a, b, 0.0};
    const double dcap = BruteAxis(seg, [&](const V3& p) { return RefCapSdf(cap, p); });
    const double dbox = BruteAxis(seg, [&](const V3& p) { return RefBoxSdf(box, p); });
    const double dcyl = BruteAxis(seg, [&](const V3& p) { return RefCylSdf(cyl, p); });
    const double band = (b - a).norm() / 20000.0 + 1e-9;
    if (std::abs(dcap) > band) {
      EXPECT_EQ(SegmentIntersectsCapsule(a, b, cap), dcap < 0) << i;
    }
    if (std::abs(dbox) > band) {
      EXPECT_EQ(SegmentIntersectsBox(a, b, box), dbox < 0) << i;
    }
    if (std::abs(dcyl) > band) {
      EXPECT_EQ(SegmentIntersectsCylinder(a, b, cyl), dcyl < 0) << i;
    }
    hits[0] += dcap < 0;
    hits[1] += dbox < 0;
    hits[2] += dcyl < 0;
  }
  for (const int h : hits) {
    EXPECT_GT(h, kCases / 25);
    EXPECT_LT(h, kCases * 9 / 10);
  }
  // Touching counts as meeting (closed shapes).
  const Box unit{V3::Zero(), Eigen::Matrix3d::Identity(), V3(1, 1, 1)};
  EXPECT_TRUE(SegmentIntersectsBox(V3(1, -2, 0), V3(1, 2, 0), unit));
  EXPECT_FALSE(SegmentIntersectsBox(V3(1 + 1e-9, -2, 0), V3(1 + 1e-9, 2, 0), unit));
}

TEST(Distance, KnownPenetrationValues) {
  // A vertical capsule whose axis pierces a unit box: the deepest axis point is the centre.
  const Box unit{V3::Zero(), Eigen::Matrix3d::Identity(), V3(1, 2, 3)};
  const Capsule through{V3(0, 0, -5), V3(0, 0, 5), 0.1};
  EXPECT_NEAR(CapsuleBoxDistance(through, unit), -1.0 - 0.1, 1e-12);
  Witness w;
  CapsuleBoxWitness(through, unit, &w);
  EXPECT_NEAR(std::abs(w.normal.x()), 1.0, 1e-12);  // pushed out through the nearest face x
  // Sphere inside a cylinder, 0.05 below the side.
  const Cylinder cyl{V3(0, 0, 0), V3(0, 0, 2), 0.5};
  const Capsule ball{V3(0.45, 0, 1), V3(0.45, 0, 1), 0.02};
  EXPECT_NEAR(CapsuleCylinderDistance(ball, cyl), -0.05 - 0.02, 1e-9);
}

}  // namespace
}  // namespace owb::kern
