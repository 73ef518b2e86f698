// Forbidden areas of problem.md §4 item 2 and §4 item 9 (paths between waypoints), and the
// signed distance of §6 for the smoothing stage. Immutable, built once from ForbiddenAreas,
// shared const& by all threads; every query is allocation-free.
//
// Rules (docs/collision.md, "Forbidden areas"):
// - Polygons are closed: a point inside, on the boundary or within kBoundaryTolerance (1e-9 m)
//   of it is forbidden. Every polygon answer is exact (a raster is only a quick reject/accept).
// - Grids: a point is forbidden when the cell containing it (half-open cells of problem.hpp)
//   is forbidden; outside a grid nothing is. Footprints and paths take cells as CLOSED squares
//   (touching a forbidden cell's edge counts), exact otherwise, cell by cell.
// - Rectangle footprint: the envelope (in B) placed at (x, y, h) must not meet any area.
// - Paths: the point footprint is tested exactly along the straight segment / circular arc;
//   the rectangle footprint along a path by sampling poses whose every envelope point moves
//   ≤ 2·kSweepInflation between samples, each tested with the envelope grown by
//   kSweepInflation: conservative (never misses a forbidden contact, may reject a path that
//   passes within 2·kSweepInflation).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "problem/problem.hpp"
#include "robot/robot_model.hpp"

namespace owb {

inline constexpr double kBoundaryTolerance = 1e-9;  ///< m
inline constexpr double kSweepInflation = 0.005;    ///< m, rectangle sweep sampling

/// The base's path between two waypoints (problem.md §4 item 9).
/// turn_in_place: position linear from (x0, y0) to (x1, y1), heading linear along the wrapped
/// difference (a translation keeps h, a turn keeps (x, y)). arc: the circular arc through both
/// points whose travel direction turns by 2δ, δ = wrap(h1 - h0)/2 (tangent to h0 and h1 when the
/// chord bisects them); |δ| ≤ 1e-12 or a zero chord: the straight segment.
struct BasePath {
  BasePose2 from;
  BasePose2 to;
  BaseMotion motion = BaseMotion::kTurnInPlace;
};

class ForbiddenMap {
 public:
  ForbiddenMap() = default;  ///< nothing forbidden
  explicit ForbiddenMap(const ForbiddenAreas& areas);

  [[nodiscard]] bool empty() const { return polygons_.empty() && grids_.empty(); }

  /// The base point (x, y) is forbidden.
  [[nodiscard]] bool PointForbidden(double x, double y) const;
  /// The envelope placed at pose (x, y, h) meets a forbidden area (grown by `grow` m each side).
  [[nodiscard]] bool RectangleForbidden(const Envelope& envelope, double x, double y, double h,
                                        double grow = 0.0) const;
  /// Node test with the footprint option: point or rectangle.
  [[nodiscard]] bool PoseForbidden(Footprint footprint, const Envelope& envelope, double x,
                                   double y, double h) const {
    return footprint == Footprint::kPoint ? PointForbidden(x, y)
                                          : RectangleForbidden(envelope, x, y, h);
  }
  /// The closed segment a–b meets a forbidden area (point footprint).
  [[nodiscard]] bool SegmentForbidden(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// The path meets a forbidden area with the given footprint (endpoints included).
  [[nodiscard]] bool PathForbidden(const BasePath& path, Footprint footprint,
                                   const Envelope& envelope) const;

  /// A radius r such that no forbidden area comes within r of (x, y), from the bounding boxes
  /// of the polygons and grids grown by kBoundaryTolerance (≤ 0 inside a box; +∞ with no
  /// area): a conservative quick reject of every query confined to a smaller disc.
  [[nodiscard]] double ClearRadius(double x, double y) const;

  /// Signed distance of the point (x, y) to the forbidden set: > 0 outside (distance to the
  /// nearest area), ≤ 0 inside (minus the distance to the nearest free point). *gradient (may be
  /// null) = ∂d/∂(x, y), a unit vector (zero where undefined). Grid cells count as closed squares.
  [[nodiscard]] double SignedDistance(double x, double y, Eigen::Vector2d* gradient) const;

 private:
  struct Polygon {
    std::vector<Eigen::Vector2d> v;
    Eigen::Vector2d lo, hi;  // bounding box
  };
  struct Grid {
    double res = 0.05, ox = 0.0, oy = 0.0;
    int w = 0, h = 0;
    std::vector<std::uint8_t> cell;  // 1 forbidden
    // Nearest forbidden / free cell (flat index into a (w+2)×(h+2) padded grid) per padded cell,
    // from exact Euclidean feature transforms of the cell centres.
    std::vector<std::int32_t> near_forbidden, near_free;
  };
  /// Polygon quick-reject raster: 0 clear, 1 inside a polygon, 2 boundary (test exactly).
  struct Raster {
    double res = 1.0, ox = 0.0, oy = 0.0;
    int w = 0, h = 0;
    std::vector<std::uint8_t> state;
  };

  [[nodiscard]] bool PointInPolygons(double x, double y) const;
  [[nodiscard]] bool PointInGrids(double x, double y) const;
  [[nodiscard]] bool ArcForbidden(const BasePath& path) const;
  [[nodiscard]] bool SweepForbidden(const BasePath& path, const Envelope& envelope) const;

  std::vector<Polygon> polygons_;
  std::vector<Grid> grids_;
  Raster raster_;
};

}  // namespace owb
