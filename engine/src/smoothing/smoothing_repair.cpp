// The repair rounds' geometry updates (smoothing_repair.hpp).
#include "smoothing/smoothing_repair.hpp"

#include <algorithm>
#include <cstddef>

namespace owb {
namespace {

// The forbidden repair round (RepairForbidden): the first extra clearance, m, and the largest.
constexpr double kForbiddenRepairStep = 1e-4;
constexpr double kForbiddenRepairMax = 0.03;
// The collision repair round (RepairCollision): the smallest extra margin, m, and the largest.
constexpr double kCollisionRepairStep = 1e-4;
constexpr double kCollisionRepairMax = 0.03;

}  // namespace

void Normalize(std::vector<GeometryRowSpec>* rows) {
  std::sort(rows->begin(), rows->end());
  rows->erase(std::unique(rows->begin(), rows->end()), rows->end());
}

void Merge(std::vector<GeometryRowSpec>* rows, const std::vector<GeometryRowSpec>& more) {
  rows->insert(rows->end(), more.begin(), more.end());
  Normalize(rows);
}

int RepairForbidden(const Problem& problem, const ValidationReport& report,
                    SmoothingGeometry* geometry) {
  const int points = static_cast<int>(FootprintPoints(problem).size());
  int changed = 0;
  for (const int i : report.forbidden_path) {
    const double extra = geometry->ForbiddenExtra(i);
    const double next = std::max(kForbiddenRepairStep, 3.0 * extra);
    if (next > kForbiddenRepairMax) continue;
    if (geometry->forbidden_extra.size() <= static_cast<std::size_t>(i)) {
      geometry->forbidden_extra.resize(static_cast<std::size_t>(i) + 1, 0.0);
    }
    geometry->forbidden_extra[static_cast<std::size_t>(i)] = next;
    std::vector<GeometryRowSpec> all(static_cast<std::size_t>(points));
    for (int f = 0; f < points; ++f) all[static_cast<std::size_t>(f)] = {i, f};
    Merge(&geometry->forbidden_rows, all);
    ++changed;
  }
  return changed;
}

int RepairCollision(const ValidationReport& report, SmoothingGeometry* geometry) {
  int changed = 0;
  for (const auto& [row, shortfall] : report.collision_shortfall) {
    if (!(shortfall > 0.0)) continue;
    const double extra = geometry->CollisionExtra(row);
    const double next =
        std::min(kCollisionRepairMax,
                 std::max({kCollisionRepairStep, 3.0 * extra, extra + 2.0 * shortfall}));
    if (!(next > extra)) continue;  // already at the largest
    geometry->collision_extra[row] = next;
    ++changed;
  }
  return changed;
}

}  // namespace owb
