// Problem: everything one planning run needs, immutable once built (architecture.md). Built
// from a scenario file by io/scenario_reader, or in code by tests. Units: SI, radians.
// The meaning of every field is that of the scenario key of the same name in
// shared/spec/files.md; defaults are those of files.md and problem.md.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"

namespace owb {

/// One task waypoint: TCP pose X_WE at time t, and the fixed value of joint a3.
struct Waypoint {
  double t = 0.0;                                            ///< s
  Eigen::Vector3d p = Eigen::Vector3d::Zero();               ///< TCP position in W, m
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();  ///< TCP orientation (unit)
  double q3 = 0.0;                                           ///< rad
  [[nodiscard]] Eigen::Isometry3d Pose() const;
};

struct BasePose2 {
  double x = 0.0;  ///< m
  double y = 0.0;  ///< m
  double h = 0.0;  ///< rad
};

struct Task {
  std::vector<Waypoint> waypoints;  ///< N ≥ 2, strictly increasing t
  std::optional<BasePose2> start_base;
  std::optional<BasePose2> goal_base;
};

enum class ObstacleShape : std::uint8_t { kBox, kSphere, kCylinder, kCapsule, kMesh };

/// A static obstacle in W. Box: centre X_WO.translation(), full extents `size`, orientation
/// X_WO.linear(). Sphere: centre, radius. Cylinder/capsule: axis from p0 to p1 (for a capsule
/// the centres of its end spheres), radius. Mesh: the convex hull of `vertices` (already in W).
struct Obstacle {
  std::string id;
  ObstacleShape shape = ObstacleShape::kSphere;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> vertices;  ///< mesh only, in W
};

/// A forbidden-area grid (ROS occupancy conventions resolved at load time): cell (ix, iy)
/// covers [origin_x + ix·res, origin_x + (ix+1)·res) × [origin_y + iy·res, ...); iy = 0 is the
/// bottom row (smallest y). forbidden[iy·width + ix] is 1 when the cell is forbidden.
struct ForbiddenGrid {
  double resolution = 0.05;  ///< m
  double origin_x = 0.0;     ///< m
  double origin_y = 0.0;     ///< m
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> forbidden;
  std::string source;  ///< file or "inline", for messages
};

struct ForbiddenAreas {
  std::vector<std::vector<Eigen::Vector2d>> polygons;  ///< simple polygons in W (x, y)
  std::vector<ForbiddenGrid> grids;
};

struct Sun {
  double azimuth = 0.0;      ///< rad, clockwise from north (+y) toward east (+x)
  double elevation = 0.0;    ///< rad above the horizon; ≤ 0: target unlit, shadow skipped
  double ray_length = 50.0;  ///< m
  /// d_sun = (cos θ sin ψ, cos θ cos ψ, sin θ) (problem.md §1).
  [[nodiscard]] Eigen::Vector3d Direction() const;
};

struct Environment {
  std::vector<Obstacle> obstacles;
  ForbiddenAreas forbidden;
  std::optional<Sun> sun;
  std::optional<Eigen::Vector3d> target;  ///< m, in W
};

enum class BaseMotion : std::uint8_t { kTurnInPlace, kArc };
enum class Footprint : std::uint8_t { kPoint, kRectangle };

/// planner.constraints: each switch turns one constraint of problem.md §4 on or off.
struct ConstraintSwitches {
  bool joint_limits = true;
  bool velocity = true;
  bool acceleration = true;
  bool base_limits = true;
  bool rolling = true;
  bool self_collision = true;
  bool environment_collision = true;
  bool forbidden_areas = true;
  bool shadow = true;
};

struct IpoptSettings {
  int max_iter = 500;  ///< iterations
  double tol = 1e-8;   ///< Ipopt's tol
};

struct SmoothingSettings {
  bool enabled = true;
  int samples_per_interval = 10;  ///< dense constraint sampling per waypoint interval, ≥ 1
  bool rest_to_rest = true;       ///< arm velocity zero at t_0 and t_{N-1}
  double tcp_tolerance = 0.02;    ///< m, TCP distance from the task between waypoints
  IpoptSettings ipopt;
};

struct LatticeSettings {
  double xy_step = 0.1;       ///< Δx = Δy, m
  double heading_step = 0.2;  ///< nominal Δh, rad; N_h = round(2π/Δh)
  /// Base region (x_min, x_max, y_min, y_max); when absent the default of problem.md §3.
  std::optional<std::array<double, 4>> region;
};

struct PlannerSettings {
  LatticeSettings lattice;
  double sigma = 0.95;  ///< weight of ζ_TV in φ, [0, 1]
  BaseMotion base_motion = BaseMotion::kTurnInPlace;
  bool allow_reverse = true;
  std::optional<double> rolling_tolerance;  ///< m; default xy_step / 2
  Footprint footprint = Footprint::kPoint;
  double collision_margin = 0.02;   ///< m
  double joint_limit_margin = 0.0;  ///< rad
  bool shadow_ignore_tool = false;
  bool base_acceleration = false;
  ConstraintSwitches constraints;
  SmoothingSettings smoothing;
  double output_rate_hz = 10.0;   ///< Hz
  int threads = 0;                ///< 0: all cores
  double time_limit_s = 60.0;     ///< s
  double memory_budget_mb = 0.0;  ///< MiB; 0: half the physical memory

  [[nodiscard]] double RollingTolerance() const {
    return rolling_tolerance ? *rolling_tolerance : lattice.xy_step / 2.0;
  }
};

struct Problem {
  std::string name;
  RobotModel robot;
  Task task;
  Environment environment;
  PlannerSettings planner;
  std::string source_dir;  ///< folder of the scenario file (relative file paths), may be empty
};

/// The base region actually used: the scenario's, or the default of problem.md §3 (the task's
/// ground projection grown by the arm's reach from the base centre plus 0.5 m).
std::array<double, 4> EffectiveRegion(const Problem& problem);

/// The arm's reach from the base origin (horizontal distance from B to the farthest TCP).
double ArmReachFromBase(const RobotModel& robot);

}  // namespace owb
