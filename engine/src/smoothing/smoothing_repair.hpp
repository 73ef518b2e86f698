// The repair rounds of the smoothing (docs/smoothing.md): what a validation that found the exact
// trajectory breaking a constraint between the rows' samples changes in the geometry of the next
// round, and the sorted row sets SmoothingGeometry keeps.
#pragma once

#include <vector>

#include "problem/problem.hpp"
#include "smoothing/smoothing_nlp.hpp"
#include "smoothing/smoothing_validate.hpp"

namespace owb {

/// Sorted, without duplicates (as SmoothingGeometry wants its rows).
void Normalize(std::vector<GeometryRowSpec>* rows);
/// rows ∪ more, normalized.
void Merge(std::vector<GeometryRowSpec>* rows, const std::vector<GeometryRowSpec>& more);

/// The forbidden repair round: the rows hold the clearance at their samples, but the exact base
/// path can enter an area between them (an arc bulging into an edge by ~κΔs²/8, a segment
/// cutting a corner). Each such interval gets rows for every footprint point and its rows'
/// clearance raised (1e-4 m, then ×3 per round, never beyond 3 cm; within the solve rounds that
/// is at most 8.1 mm). Returns how many intervals were raised.
int RepairForbidden(const Problem& problem, const ValidationReport& report,
                    SmoothingGeometry* geometry);

/// The collision repair round: the rows hold the margin at their samples (a soft minimum over
/// them), but a pair can come closer between two samples, or FCL's distance can be off by its
/// error. Each row whose pair the validation found short gets its margin raised: by twice the
/// shortfall and at least 1e-4 m, at least ×3 the previous extra, never beyond 3 cm. Returns how
/// many rows were raised.
int RepairCollision(const ValidationReport& report, SmoothingGeometry* geometry);

}  // namespace owb
