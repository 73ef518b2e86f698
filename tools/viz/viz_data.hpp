// The data file the pictures and the replay page are drawn from (`optiwb-viz/1`, docs/viz.md):
// everything that depends on our kinematics and cost — TCP path and frames, camera poses and
// the target on the image plane, skeleton points, link frames of the iiwa meshes, the cost
// integrands and their running integrals — computed here, so the Python and JavaScript sides
// only draw and never re-implement forward kinematics.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "problem/problem.hpp"
#include "problem/result.hpp"

namespace owb::viz {

struct VizOptions {
  /// Folder of the iiwa visual meshes link_0..7.stl; empty: no meshes in the data.
  std::string mesh_dir;
};

/// Pinhole projection of a point given in the camera frame C (x = optical axis, z up): image
/// coordinates in sensor metres, u to the right and v up as seen from behind the camera,
/// u = -f·y/x, v = f·z/x. False when the point is not in front of the camera (x ≤ 0).
bool ProjectToImage(const CameraModel& camera, const Eigen::Vector3d& p_C, double* u, double* v);

/// The trajectory drawn as "ddp": the DDP waypoints' linear interpolation sampled like a result
/// trajectory (planner/linear_sampling) at the scenario's output rate.
Trajectory DdpDrawnTrajectory(const Problem& problem, const PlanResult& result);

/// True when the result holds a smoothed trajectory of its own (not, as under ddp_only, the
/// DDP trajectory's linear interpolation).
bool HasOwnSmoothed(const PlanResult& result);

/// The viz data; false with *error when the result does not fit the scenario (joint count,
/// waypoint count) or a mesh cannot be read.
bool MakeVizData(const Problem& problem, const PlanResult& result, const VizOptions& options,
                 nlohmann::ordered_json* out, std::string* error);

/// JSON text that is safe inside an HTML <script> element ("</" written as "<\/").
std::string JsonForScriptElement(const nlohmann::ordered_json& j);

}  // namespace owb::viz
