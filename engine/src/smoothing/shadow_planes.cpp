#include "smoothing/shadow_planes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "collision/collision_model.hpp"

namespace owb {
namespace {

constexpr int kPrismSides = 16;        // vertices 2 % beyond the radius
constexpr int kAngleSamples = 720;     // 0.5° over the full turn about the segment
constexpr int kGoldenIterations = 40;  // refines the best sample to ~1e-10 rad

// min_k n(φ)·q_k with n(φ) = (cos φ, sin φ): the margin of a plane containing the line.
double LineMargin(const std::vector<Eigen::Vector2d>& q, double phi) {
  const Eigen::Vector2d n(std::cos(phi), std::sin(phi));
  double m = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& v : q) m = std::min(m, n.dot(v));
  return m;
}

// Unit vector normal to the unit vector u.
Eigen::Vector3d AnyNormal(const Eigen::Vector3d& u) {
  const Eigen::Vector3d axis =
      std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(axis).normalized();
}

}  // namespace

std::vector<Eigen::Vector3d> BaseBodyHull(const Body& body) {
  std::vector<Eigen::Vector3d> out;
  if (body.shape == ShapeKind::kBox) {
    const Eigen::Vector3d h = 0.5 * body.size;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d s((k & 1) != 0 ? h.x() : -h.x(), (k & 2) != 0 ? h.y() : -h.y(),
                              (k & 4) != 0 ? h.z() : -h.z());
      out.push_back(body.p0_B + body.R_B * s);
    }
    return out;
  }
  Eigen::Vector3d p0 = body.p0_B;
  Eigen::Vector3d p1 = body.shape == ShapeKind::kSphere ? body.p0_B : body.p1_B;
  Eigen::Vector3d axis = p1 - p0;
  axis = axis.norm() > 0.0 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitZ();
  if (body.shape != ShapeKind::kCylinder) {  // capsule, sphere: the caps lie within r of the ends
    p0 -= body.radius * axis;
    p1 += body.radius * axis;
  }
  const Eigen::Vector3d e1 = AnyNormal(axis);
  const Eigen::Vector3d e2 = axis.cross(e1);
  // A regular polygon with its edges tangent to the circle of radius r: vertices at r/cos(π/n).
  const double rv = body.radius / std::cos(std::numbers::pi / kPrismSides);
  for (const Eigen::Vector3d& end : {p0, p1}) {
    for (int k = 0; k < kPrismSides; ++k) {
      const double a = 2.0 * std::numbers::pi * (k + 0.5) / kPrismSides;
      out.push_back(end + rv * (std::cos(a) * e1 + std::sin(a) * e2));
    }
  }
  return out;
}

double SeparatingPlane(const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, ShadowPlane* plane) {
  const Eigen::Vector3d u = (b - a).normalized();
  // Planes through a and b normal to the segment: the points beyond either end.
  double best = std::numeric_limits<double>::infinity();
  double beyond_b = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : p) {
    best = std::min(best, -u.dot(v - a));
    beyond_b = std::min(beyond_b, u.dot(v - b));
  }
  plane->n = -u;
  plane->c = -u.dot(a);
  if (beyond_b > best) {
    best = beyond_b;
    plane->n = u;
    plane->c = u.dot(b);
  }
  // Planes that contain the line: the points projected along u, a search over the angle.
  const Eigen::Vector3d e1 = AnyNormal(u);
  const Eigen::Vector3d e2 = u.cross(e1);
  std::vector<Eigen::Vector2d> q;
  q.reserve(p.size());
  for (const Eigen::Vector3d& v : p) q.emplace_back((v - a).dot(e1), (v - a).dot(e2));
  const double step = 2.0 * std::numbers::pi / kAngleSamples;
  double phi = 0.0;
  double line_best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kAngleSamples; ++k) {
    const double m = LineMargin(q, k * step);
    if (m > line_best) {
      line_best = m;
      phi = k * step;
    }
  }
  // The margin is the minimum of sinusoids; near the best sample it is unimodal.
  double lo = phi - step;
  double hi = phi + step;
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < kGoldenIterations; ++it) {
    const double x1 = hi - r * (hi - lo);
    const double x2 = lo + r * (hi - lo);
    if (LineMargin(q, x1) < LineMargin(q, x2)) {
      lo = x1;
    } else {
      hi = x2;
    }
  }
  const double refined = 0.5 * (lo + hi);
  if (LineMargin(q, refined) > line_best) {
    phi = refined;
    line_best = LineMargin(q, refined);
  }
  if (line_best > best) {
    best = line_best;
    plane->n = std::cos(phi) * e1 + std::sin(phi) * e2;
    plane->c = plane->n.dot(a);
  }
  return best;
}

std::vector<RoverShadowRow> RoverShadowRows(const RobotModel& robot,
                                            const CollisionModel& collision,
                                            const Eigen::Isometry3d& X_WB, double min_margin) {
  std::vector<RoverShadowRow> rows;
  if (!collision.ShadowActive()) return rows;
  for (const int body : collision.ShadowBodies()) {
    const Body& bd = robot.bodies[static_cast<std::size_t>(body)];
    if (bd.attachment != Attachment::kBase) continue;
    const std::vector<Eigen::Vector3d> hull = BaseBodyHull(bd);
    std::vector<Eigen::Vector3d> hull_W;
    hull_W.reserve(hull.size());
    for (const Eigen::Vector3d& v : hull) hull_W.push_back(X_WB * v);
    ShadowPlane plane;
    if (SeparatingPlane(hull_W, collision.ShadowRayStart(), collision.ShadowRayEnd(), &plane) <
        min_margin) {
      continue;
    }
    for (const Eigen::Vector3d& v : hull) rows.push_back({body, v, plane});
  }
  return rows;
}

}  // namespace owb
