// The checker's own geometry (engine/src/check/check_geometry, check_planar) against closed
// forms: distances in and out of contact, the 1e-9 polygon boundary rule, half-open grid cells.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "check/check_geometry.hpp"
#include "check/check_planar.hpp"

namespace owb::check {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(CheckGeometry, SpheresAndCapsulesAreExactInAndOutOfContact) {
  const Convex a = Convex::Point(Vector3d(0, 0, 0), 0.3);
  EXPECT_NEAR(SignedDistance(a, Convex::Point(Vector3d(1, 0, 0), 0.2)), 0.5, 1e-14);
  EXPECT_NEAR(SignedDistance(a, Convex::Point(Vector3d(0.4, 0, 0), 0.2)), -0.1, 1e-14);
  // Crossed capsules: axes 0.25 apart.
  const Convex c1 = Convex::Segment(Vector3d(-1, 0, 0), Vector3d(1, 0, 0), 0.1);
  const Convex c2 = Convex::Segment(Vector3d(0, -1, 0.25), Vector3d(0, 1, 0.25), 0.1);
  EXPECT_NEAR(SignedDistance(c1, c2), 0.05, 1e-13);
  const Convex c3 = Convex::Segment(Vector3d(0, -1, 0.15), Vector3d(0, 1, 0.15), 0.1);
  EXPECT_NEAR(SignedDistance(c1, c3), -0.05, 1e-13);
}

TEST(CheckGeometry, BoxCylinderAndPolytopeAgainstClosedForms) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(0.3, -0.5, 0.8).normalized()).matrix();
  const Vector3d c(0.2, -0.1, 0.4);
  const Convex box = Convex::Box(c, R, Vector3d(0.6, 0.4, 0.2));
  // A sphere off a face centre, in the box frame.
  const Vector3d n = R.col(0);
  EXPECT_NEAR(SignedDistance(box, Convex::Point(c + 0.5 * n, 0.05)), 0.5 - 0.3 - 0.05, 1e-12);
  // Same sphere inside: its core 0.1 deep under the face; depth from the support search.
  EXPECT_NEAR(SignedDistance(box, Convex::Point(c + 0.2 * n, 0.05)), -0.1 - 0.05, 1e-6);
  // The same box as a polytope of its 8 corners.
  std::vector<Vector3d> corners;
  corners.reserve(8);
  for (int k = 0; k < 8; ++k) {
    corners.push_back(
        c + R * Vector3d((k & 1) ? 0.3 : -0.3, (k & 2) ? 0.2 : -0.2, (k & 4) ? 0.1 : -0.1));
  }
  const Convex poly = Convex::Polytope(&corners);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Convex seg =
        Convex::Segment(Vector3d(u(rng), u(rng), u(rng)), Vector3d(u(rng), u(rng), u(rng)), 0.02);
    const double d_box = SignedDistance(box, seg);
    const double d_poly = SignedDistance(poly, seg);
    if (d_box > -0.02) {
      EXPECT_NEAR(d_box, d_poly, 1e-10) << k;
    } else {
      EXPECT_NEAR(d_box, d_poly, 1e-5) << k;  // both from the depth search
    }
  }
  // Cylinder (axis z, r 0.2, z ∈ [0, 1]) vs a point beside its rim and above its cap.
  const Convex cyl = Convex::Cylinder(Vector3d(0, 0, 0), Vector3d(0, 0, 1), 0.2);
  EXPECT_NEAR(SignedDistance(cyl, Convex::Point(Vector3d(0.5, 0, 0.5), 0)), 0.3, 1e-9);
  EXPECT_NEAR(SignedDistance(cyl, Convex::Point(Vector3d(0.3, 0.4, 1.3), 0)),
              std::hypot(0.5 - 0.2, 0.3), 1e-9);
  EXPECT_NEAR(SignedDistance(cyl, Convex::Point(Vector3d(0.05, 0, 0.5), 0)), -0.15, 1e-6);
  EXPECT_NEAR(GroundDistance(cyl), 0.0, 1e-15);
  EXPECT_NEAR(GroundDistance(Convex::Segment(Vector3d(0, 0, 0.5), Vector3d(1, 0, 0.2), 0.1)), 0.1,
              1e-15);
}

// A point off a cylinder's cap, close to its axis, at random orientations: GJK's search
// directions come nearly parallel to the axis. The cylinder's support used to project the axis
// out of such a direction once; the rounding residue, scaled to the radius, put "support
// points" up to 2 mm beyond the cap, and a wheel of the random sweep (seed 593) came out
// 6.8 mm closer to a rock than it was (a false environment_collision, the plan ddp_only).
TEST(CheckGeometry, CylinderCapDistanceNearTheAxisIsExact) {
  // The sweep's case: wheel_fr (r 0.2, width 0.15) and a sphere of r 0.31.
  const double h = 1.077202;
  const Vector3d axis(-std::sin(h), std::cos(h), 0.0);
  const Vector3d centre = Vector3d(-0.568184, 0.219559, 0.2) +
                          Vector3d(std::cos(h) * 0.45 + std::sin(h) * 0.475,
                                   std::sin(h) * 0.45 - std::cos(h) * 0.475, 0.0) -
                          0.0025 * Vector3d(std::cos(h), std::sin(h), 0.0);
  const Vector3d rock(0.415, 0.18, 0.155);
  const Convex wheel = Convex::Cylinder(centre - 0.075 * axis, centre + 0.075 * axis, 0.2);
  const double axial = std::abs((rock - centre).dot(axis));
  EXPECT_LT(((rock - centre) - (rock - centre).dot(axis) * axis).norm(), 0.2);  // over the cap
  EXPECT_NEAR(SignedDistance(wheel, Convex::Point(rock, 0.31)), axial - 0.075 - 0.31, 1e-9);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const Vector3d dir = Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Vector3d c(u(rng), u(rng), u(rng));
    const double half = 0.05 + 0.1 * (u(rng) + 1.0);
    const double r = 0.1 + 0.1 * (u(rng) + 1.0);
    const Convex cyl = Convex::Cylinder(c - half * dir, c + half * dir, r);
    // A point over the cap, within r/4 of the axis, 0.01–0.5 beyond the cap.
    const Vector3d side = dir.unitOrthogonal();
    const double gap = 0.01 + 0.245 * (u(rng) + 1.0);
    const Vector3d p =
        c + (half + gap) * dir * (k % 2 == 0 ? 1.0 : -1.0) + 0.25 * r * u(rng) * side;
    EXPECT_NEAR(SignedDistance(cyl, Convex::Point(p, 0.0)), gap, 1e-9) << k;
  }
}

TEST(CheckPlanar, PolygonDistanceAndBoundaryRule) {
  const Polygon2 sq = {Vector2d(0, 0), Vector2d(1, 0), Vector2d(1, 1), Vector2d(0, 1)};
  EXPECT_NEAR(PolygonSignedDistance(sq, Vector2d(0.5, 0.25)), -0.25, 1e-15);
  EXPECT_NEAR(PolygonSignedDistance(sq, Vector2d(2, 1)), 1.0, 1e-15);
  EXPECT_LE(std::abs(PolygonSignedDistance(sq, Vector2d(1, 0.5))), kForbiddenBoundary);
  // A segment that crosses the square with both ends outside.
  EXPECT_EQ(SegmentPolygonDistance(sq, Vector2d(-1, 0.5), Vector2d(2, 0.5)), 0.0);
  EXPECT_NEAR(SegmentPolygonDistance(sq, Vector2d(-1, 1.5), Vector2d(2, 1.5)), 0.5, 1e-15);
  // A rectangle beside the square, 0.1 away, and one overlapping a corner.
  const Quad2 near = {Vector2d(1.1, 0), Vector2d(2, 0), Vector2d(2, 1), Vector2d(1.1, 1)};
  EXPECT_NEAR(QuadPolygonDistance(near, sq), 0.1, 1e-15);
  const Quad2 over = {Vector2d(0.9, 0.9), Vector2d(2, 0.9), Vector2d(2, 2), Vector2d(0.9, 2)};
  EXPECT_LT(QuadPolygonDistance(over, sq), 0.0);
}

TEST(CheckPlanar, GridCellsAreHalfOpen) {
  ForbiddenGrid g;
  g.resolution = 0.1;
  g.origin_x = 0.0;
  g.origin_y = 0.0;
  g.width = 3;
  g.height = 1;
  g.forbidden = {0, 1, 0};  // cell x ∈ [0.1, 0.2)
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.05, 0.05), Vector2d(0.05, 0.05)), 0);
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.1, 0.05), Vector2d(0.1, 0.05)), 1);
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.2, 0.05), Vector2d(0.2, 0.05)), 0);
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.0, 0.05), Vector2d(0.3, 0.05)), 1);
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.0, 0.05), Vector2d(0.1, 0.05)), 1);
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.2, 0.05), Vector2d(0.25, 0.05)), 0);
  // Outside the map nothing is forbidden.
  EXPECT_EQ(SegmentForbiddenCells(g, Vector2d(0.15, 0.5), Vector2d(0.15, 0.6)), 0);
  const Quad2 q = {Vector2d(0.19, 0.0), Vector2d(0.3, 0.0), Vector2d(0.3, 0.1),
                   Vector2d(0.19, 0.1)};
  EXPECT_EQ(QuadForbiddenCells(g, q), 1);
  const Quad2 q2 = {Vector2d(0.2, 0.0), Vector2d(0.3, 0.0), Vector2d(0.3, 0.1), Vector2d(0.2, 0.1)};
  EXPECT_EQ(QuadForbiddenCells(g, q2), 0);
}

}  // namespace
}  // namespace owb::check
