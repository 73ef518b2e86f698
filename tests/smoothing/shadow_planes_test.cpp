// The rover's shadow planes (shadow_planes.hpp): the polytopes contain their bodies, the planes
// separate them from the ray with the margin they claim, and the rows mean what they say.
#include "smoothing/shadow_planes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "collision/collision_model.hpp"
#include "robot/robot_kinematics.hpp"
#include "robot/robot_model.hpp"
#include "smoothing_fixture.hpp"

namespace owb {
namespace {

// Support function h(n) = max over the body of n·p, exact for the primitive.
double Support(const Body& b, const Eigen::Vector3d& n) {
  switch (b.shape) {
    case ShapeKind::kBox: {
      const Eigen::Vector3d m = b.R_B.transpose() * n;
      return n.dot(b.p0_B) + 0.5 * (std::abs(m.x()) * b.size.x() + std::abs(m.y()) * b.size.y() +
                                    std::abs(m.z()) * b.size.z());
    }
    case ShapeKind::kSphere:
      return n.dot(b.p0_B) + b.radius;
    case ShapeKind::kCapsule:
      return std::max(n.dot(b.p0_B), n.dot(b.p1_B)) + b.radius;
    case ShapeKind::kCylinder: {
      const Eigen::Vector3d a = (b.p1_B - b.p0_B).normalized();
      const double along = n.dot(a);
      return std::max(n.dot(b.p0_B), n.dot(b.p1_B)) +
             b.radius * std::sqrt(std::max(0.0, 1.0 - along * along));
    }
  }
  return 0.0;
}

double HullSupport(const std::vector<Eigen::Vector3d>& v, const Eigen::Vector3d& n) {
  double h = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : v) h = std::max(h, n.dot(p));
  return h;
}

Body MakeBody(ShapeKind shape) {
  Body b;
  b.attachment = Attachment::kBase;
  b.shape = shape;
  b.p0_B = Eigen::Vector3d(0.3, -0.2, 0.4);
  b.p1_B = Eigen::Vector3d(0.5, 0.1, 0.9);
  b.radius = 0.12;
  b.size = Eigen::Vector3d(0.4, 0.3, 0.2);
  b.R_B = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).matrix();
  return b;
}

TEST(ShadowPlanes, HullsContainTheirBodies) {
  // A convex polytope contains the body iff its support function dominates the body's in every
  // direction; the prism's vertices lie 2 % beyond the radius, so for boxes and cylinders it is
  // also tight.
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (const ShapeKind s :
       {ShapeKind::kBox, ShapeKind::kSphere, ShapeKind::kCapsule, ShapeKind::kCylinder}) {
    const Body b = MakeBody(s);
    const std::vector<Eigen::Vector3d> hull = BaseBodyHull(b);
    EXPECT_EQ(hull.size(), s == ShapeKind::kBox ? 8U : 32U);
    double worst_excess = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const double excess = HullSupport(hull, n) - Support(b, n);
      EXPECT_GE(excess, -1e-12) << "direction " << n.transpose();
      worst_excess = std::max(worst_excess, excess);
    }
    if (s == ShapeKind::kBox) {
      EXPECT_LT(worst_excess, 1e-12);  // the corners are the box
    } else if (s == ShapeKind::kCylinder) {
      EXPECT_LT(worst_excess, 0.021 * b.radius);  // r / cos(π/16) - r
    } else {
      // The caps of spheres and capsules sit in the prism's ends: its corners are
      // √(1 + 1/cos²(π/16))·r from an end's centre.
      const double corner = std::hypot(1.0, 1.0 / std::cos(std::numbers::pi / 16.0));
      EXPECT_LT(worst_excess, (corner - 1.0) * b.radius + 1e-12);
    }
  }
}

TEST(ShadowPlanes, BestPlaneSeparatesWithTheMarginItReturns) {
  const Eigen::Vector3d a(0.0, 0.0, 0.0);
  const Eigen::Vector3d b(10.0, 0.0, 0.0);
  const auto check = [&](const std::vector<Eigen::Vector3d>& p, double expected) {
    ShadowPlane pl;
    const double m = SeparatingPlane(p, a, b, &pl);
    EXPECT_NEAR(pl.n.norm(), 1.0, 1e-12);
    EXPECT_NEAR(m, expected, 1e-9);
    // The segment is on the other side, every point at least m beyond the plane.
    EXPECT_LE(pl.n.dot(a) - pl.c, 1e-12);
    EXPECT_LE(pl.n.dot(b) - pl.c, 1e-12);
    for (const Eigen::Vector3d& v : p) EXPECT_GE(pl.n.dot(v) - pl.c, m - 1e-12);
  };
  // A box beside the segment, 1 m from its line: the plane contains the line.
  // The unit cube's corners moved by d.
  const auto cube = [](const Eigen::Vector3d& d) {
    std::vector<Eigen::Vector3d> v(8);
    for (int k = 0; k < 8; ++k) v[k] = d + Eigen::Vector3d(k & 1, (k >> 1) & 1, (k >> 2) & 1);
    return v;
  };
  check(cube({2.0, 1.0, -0.5}), 1.0);
  // Behind the start (the target), 2 m: the plane through a normal to the segment.
  check(cube({-3.0, -0.5, -0.5}), 2.0);
  // Beyond the end: the plane through b.
  check(cube({11.5, -0.5, -0.5}), 1.5);
  // Across the segment: no plane separates, and the margin says so.
  ShadowPlane pl;
  EXPECT_LT(SeparatingPlane(cube({2.0, -0.5, -0.5}), a, b, &pl), 0.0);
}

TEST(ShadowPlanes, RowsAreTheHullsDistancesBeyondTheirPlanes) {
  Problem p = test::LineProblem(3);
  p.environment.target = Eigen::Vector3d(2.5, 1.0, 0.0);
  p.environment.sun = Sun{};
  p.environment.sun->azimuth = 4.2;  // from the west-south-west, low
  p.environment.sun->elevation = 0.45;
  const CollisionModel collision(p.robot, p.environment, p.planner);
  ASSERT_TRUE(collision.ShadowActive());
  const Eigen::Isometry3d X_WB = BasePose(0.3, -2.0, 0.2);
  const std::vector<RoverShadowRow> rows = RoverShadowRows(p.robot, collision, X_WB, 1e-3);
  // Every rover body of the shadow check is clear of this ray, so every one has its rows.
  std::size_t expected = 0;
  for (const int body : collision.ShadowBodies()) {
    if (p.robot.bodies[body].attachment == Attachment::kBase) {
      expected += BaseBodyHull(p.robot.bodies[body]).size();
    }
  }
  ASSERT_GT(expected, 0U);
  EXPECT_EQ(rows.size(), expected);
  for (const RoverShadowRow& r : rows) {
    EXPECT_GE(r.plane.n.dot(X_WB * r.p_B) - r.plane.c, 1e-3);
    EXPECT_LE(r.plane.n.dot(collision.ShadowRayStart()) - r.plane.c, 1e-12);
    EXPECT_LE(r.plane.n.dot(collision.ShadowRayEnd()) - r.plane.c, 1e-12);
  }
  // Parked on the ray's foot, the chassis is in the ray: no plane for it.
  const Eigen::Vector3d foot = collision.ShadowRayStart() +
                               0.8 * (collision.ShadowRayEnd() - collision.ShadowRayStart()) /
                                   (collision.ShadowRayEnd() - collision.ShadowRayStart()).norm();
  const std::vector<RoverShadowRow> in_ray =
      RoverShadowRows(p.robot, collision, BasePose(foot.x(), foot.y(), 0.0), 1e-3);
  EXPECT_LT(in_ray.size(), rows.size());
}

}  // namespace
}  // namespace owb
