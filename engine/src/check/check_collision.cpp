// The checker's geometric checks: self collision (robot.md's checked pairs only) and
// environment collision (every body vs every obstacle, the ground for vs_ground bodies), both
// as signed distances ≥ collision_margin (problem.md §4 items 3–4); forbidden areas for the
// base point along its path and the rectangle footprint (item 2 and the paths of item 9); the
// shadow at the final time (item 5). Geometry from check_geometry / check_planar only.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "check/check_context.hpp"
#include "check/check_geometry.hpp"
#include "check/check_planar.hpp"

namespace owb::check {
namespace {

std::vector<Convex> RobotShapes(const RobotModel& robot, const Q& q) {
  RobotPoints pts;
  RobotForward(robot, q, &pts);
  std::vector<Convex> shapes;
  shapes.reserve(robot.bodies.size());
  for (const Body& b : robot.bodies) {
    if (b.attachment == Attachment::kArm) {
      const Eigen::Vector3d& p0 = pts.p_W[static_cast<int>(b.from)];
      const Eigen::Vector3d& p1 = pts.p_W[static_cast<int>(b.to)];
      shapes.push_back(b.shape == ShapeKind::kSphere ? Convex::Point(p0, b.radius)
                                                     : Convex::Segment(p0, p1, b.radius));
      continue;
    }
    const Eigen::Isometry3d& X = pts.X_WB;
    switch (b.shape) {
      case ShapeKind::kSphere:
        shapes.push_back(Convex::Point(X * b.p0_B, b.radius));
        break;
      case ShapeKind::kCapsule:
        shapes.push_back(Convex::Segment(X * b.p0_B, X * b.p1_B, b.radius));
        break;
      case ShapeKind::kCylinder:
        shapes.push_back(Convex::Cylinder(X * b.p0_B, X * b.p1_B, b.radius));
        break;
      case ShapeKind::kBox:
        shapes.push_back(Convex::Box(X * b.p0_B, X.linear() * b.R_B, b.size));
        break;
    }
  }
  return shapes;
}

std::vector<Convex> ObstacleShapes(const Environment& env) {
  std::vector<Convex> shapes;
  for (const Obstacle& o : env.obstacles) {
    switch (o.shape) {
      case ObstacleShape::kBox:
        shapes.push_back(Convex::Box(o.X_WO.translation(), o.X_WO.linear(), o.size));
        break;
      case ObstacleShape::kSphere:
        shapes.push_back(Convex::Point(o.X_WO.translation(), o.radius));
        break;
      case ObstacleShape::kCylinder:
        shapes.push_back(Convex::Cylinder(o.p0, o.p1, o.radius));
        break;
      case ObstacleShape::kCapsule:
        shapes.push_back(Convex::Segment(o.p0, o.p1, o.radius));
        break;
      case ObstacleShape::kMesh:
        shapes.push_back(Convex::Polytope(&o.vertices));
        break;
    }
  }
  return shapes;
}

Quad2 Footprint(const RobotModel& robot, const Q& q) {
  const Envelope& e = robot.envelope;
  const double c = std::cos(q[2]);
  const double s = std::sin(q[2]);
  const auto corner = [&](double x, double y) {
    return Eigen::Vector2d(q[0] + c * x - s * y, q[1] + s * x + c * y);
  };
  return {corner(e.x_min, e.y_min), corner(e.x_max, e.y_min), corner(e.x_max, e.y_max),
          corner(e.x_min, e.y_max)};
}

}  // namespace

void CheckCollision(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const RobotModel& robot = p.robot;
  const double margin = p.planner.collision_margin;
  const auto& sw = p.planner.constraints;
  std::vector<std::string> pair_names;
  for (const auto& [a, b] : robot.self_pairs) {
    pair_names.push_back(robot.bodies[static_cast<std::size_t>(a)].name + " / " +
                         robot.bodies[static_cast<std::size_t>(b)].name);
  }
  std::vector<std::string> env_names;
  for (const Body& b : robot.bodies) {
    for (const Obstacle& o : p.environment.obstacles) env_names.push_back(b.name + " / " + o.id);
  }
  const std::vector<Convex> obstacles = ObstacleShapes(p.environment);
  TableRow self(report, s.options, "self_collision", "m", false, ModeOf(sw.self_collision));
  TableRow env(report, s.options, "environment_collision", "m", false,
               ModeOf(sw.environment_collision));
  TableRow ground(report, s.options, "ground_collision", "m", false,
                  ModeOf(sw.environment_collision));
  // A DDP trajectory judged at its waypoints only (CheckOptions::collision_between_binding):
  // the samples between them go to information rows.
  const bool split =
      s.kind == TrajectoryKind::kDdp && !s.options.collision_between_binding.value_or(true);
  std::optional<TableRow> self_between;
  std::optional<TableRow> env_between;
  std::optional<TableRow> ground_between;
  if (split) {
    self_between.emplace(report, s.options, "self_collision_between", "m", false, RowStatus::kInfo);
    env_between.emplace(report, s.options, "environment_collision_between", "m", false,
                        RowStatus::kInfo);
    ground_between.emplace(report, s.options, "ground_collision_between", "m", false,
                           RowStatus::kInfo);
  }
  for (std::size_t k = 0; k < s.dense.size(); ++k) {
    const double t = s.dense[k].t;
    const bool between = split && s.dense[k].waypoint < 0;
    TableRow& self_row = between ? *self_between : self;
    TableRow& env_row = between ? *env_between : env;
    TableRow& ground_row = between ? *ground_between : ground;
    const std::vector<Convex> bodies = RobotShapes(robot, s.dense_q[k]);
    for (std::size_t i = 0; i < robot.self_pairs.size(); ++i) {
      const auto [a, b] = robot.self_pairs[i];
      self_row.Add(
          SignedDistance(bodies[static_cast<std::size_t>(a)], bodies[static_cast<std::size_t>(b)]),
          margin, t, pair_names[i]);
    }
    for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
      for (std::size_t oi = 0; oi < obstacles.size(); ++oi) {
        env_row.Add(SignedDistance(bodies[bi], obstacles[oi]), margin, t,
                    env_names[bi * obstacles.size() + oi]);
      }
      if (robot.bodies[bi].vs_ground) {
        ground_row.Add(GroundDistance(bodies[bi]), margin, t, robot.bodies[bi].name + " / ground");
      }
    }
  }
}

void CheckForbidden(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const ForbiddenAreas& fa = p.environment.forbidden;
  const RowStatus mode = ModeOf(p.planner.constraints.forbidden_areas);
  {
    // The base point along its path: each segment between consecutive dense samples.
    TableRow poly(report, s.options, "forbidden_area", "m", false, mode);
    TableRow cells(report, s.options, "forbidden_cells", "cells", true, mode);
    for (std::size_t k = 0; k + 1 < s.dense.size(); ++k) {
      const Eigen::Vector2d a(s.dense_q[k][0], s.dense_q[k][1]);
      const Eigen::Vector2d b(s.dense_q[k + 1][0], s.dense_q[k + 1][1]);
      for (std::size_t i = 0; i < fa.polygons.size(); ++i) {
        poly.Add(SegmentPolygonDistance(fa.polygons[i], a, b), kForbiddenBoundary, s.dense[k].t,
                 "polygon " + std::to_string(i));
      }
      for (std::size_t i = 0; i < fa.grids.size(); ++i) {
        cells.Add(SegmentForbiddenCells(fa.grids[i], a, b), 0.0, s.dense[k].t,
                  "grid " + std::to_string(i) + " (" + fa.grids[i].source + ")");
      }
    }
  }
  if (p.planner.footprint != Footprint::kRectangle) return;
  TableRow poly(report, s.options, "footprint_forbidden_area", "m", false, mode);
  TableRow cells(report, s.options, "footprint_forbidden_cells", "cells", true, mode);
  for (std::size_t k = 0; k < s.dense.size(); ++k) {
    const Quad2 quad = Footprint(p.robot, s.dense_q[k]);
    for (std::size_t i = 0; i < fa.polygons.size(); ++i) {
      poly.Add(QuadPolygonDistance(quad, fa.polygons[i]), kForbiddenBoundary, s.dense[k].t,
               "polygon " + std::to_string(i));
    }
    for (std::size_t i = 0; i < fa.grids.size(); ++i) {
      cells.Add(QuadForbiddenCells(fa.grids[i], quad), 0.0, s.dense[k].t,
                "grid " + std::to_string(i) + " (" + fa.grids[i].source + ")");
    }
  }
}

void CheckShadow(const Sampled& s, CheckReport* report) {
  const Problem& p = s.problem;
  const Environment& env = p.environment;
  if (!env.sun || !env.target) {
    TableRow row(report, s.options, "shadow", "m", false, RowStatus::kNotApplicable);
    report->notes.push_back("no sun or no target: shadow not checked");
    return;
  }
  if (env.sun->elevation <= 0.0) {
    TableRow row(report, s.options, "shadow", "m", false, RowStatus::kOff);
    report->notes.push_back("sun below the horizon: shadow constraint skipped");
    return;
  }
  TableRow row(report, s.options, "shadow", "m", false, ModeOf(p.planner.constraints.shadow));
  const Eigen::Vector3d& target = *env.target;
  const Convex ray =
      Convex::Segment(target, target + env.sun->ray_length * env.sun->Direction(), 0.0);
  const std::vector<Convex> bodies = RobotShapes(p.robot, s.waypoint_q.back());
  for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
    const Body& b = p.robot.bodies[bi];
    if (b.is_tool && p.planner.shadow_ignore_tool) continue;
    row.Add(SignedDistance(bodies[bi], ray), 0.0, p.task.waypoints.back().t, b.name + " / sun ray");
  }
}

}  // namespace owb::check
