#include "viz/viz_data.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "cost/trajectory_cost.hpp"
#include "io/environment_reader.hpp"
#include "io/stl_reader.hpp"
#include "kernels/arm_kinematics.hpp"
#include "planner/linear_sampling.hpp"
#include "robot/robot_kinematics.hpp"
#include "viz/arm_frames.hpp"

namespace owb::viz {
namespace {

using Json = nlohmann::ordered_json;

Json Vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json RowMajor(const Eigen::Matrix3d& R) {
  Json a = Json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(R(r, c));
  }
  return a;
}

Json PoseJson(const Eigen::Isometry3d& X) {
  return {{"p", Vec(X.translation())}, {"R", RowMajor(X.linear())}};
}

Json CostJson(const Cost& c) { return {{"total", c.total}, {"tv", c.tv}, {"snv", c.snv}}; }

// Names of the robot's body shapes, in the order of ShapeKind.
constexpr std::array<const char*, 4> kBodyShapeNames = {"sphere", "capsule", "cylinder", "box"};

std::string Base64(const std::uint8_t* data, std::size_t n) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const std::uint32_t b0 = data[i];
    const std::uint32_t b1 = i + 1 < n ? data[i + 1] : 0u;
    const std::uint32_t b2 = i + 2 < n ? data[i + 2] : 0u;
    const std::uint32_t w = (b0 << 16) | (b1 << 8) | b2;
    out += kAlphabet[(w >> 18) & 63u];
    out += kAlphabet[(w >> 12) & 63u];
    out += i + 1 < n ? kAlphabet[(w >> 6) & 63u] : '=';
    out += i + 2 < n ? kAlphabet[w & 63u] : '=';
  }
  return out;
}

// Little-endian float32 positions and uint32 indices (the layout of three.js typed arrays on
// every platform the page runs on).
template <typename T>
std::string PackLe(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint32_t w = 0;
    static_assert(sizeof(T) == 4);
    std::memcpy(&w, &values[i], 4);
    for (int b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<std::uint8_t>(w >> (8 * b));
  }
  return Base64(bytes.data(), bytes.size());
}

bool MeshJson(const std::string& path, Json* out, std::string* error) {
  StlMesh mesh;
  if (!ReadStl(path, &mesh, error)) return false;
  std::vector<float> positions;
  positions.reserve(mesh.vertices.size() * 3);
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(v[c]));
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.triangles.size() * 3);
  for (const auto& tri : mesh.triangles) {
    for (int c = 0; c < 3; ++c) indices.push_back(static_cast<std::uint32_t>(tri[c]));
  }
  *out = {{"vertex_count", mesh.vertices.size()},
          {"triangle_count", mesh.triangles.size()},
          {"positions_f32_base64", PackLe(positions)},
          {"indices_u32_base64", PackLe(indices)}};
  return true;
}

Json RobotJson(const RobotModel& m) {
  Json r;
  r["id"] = m.id;
  Json joints = Json::array();
  for (int j = 0; j < kern::kArmDof; ++j) {
    const ArmJointLimits& l = m.joints[j];
    joints.push_back({{"name", m.joint_names[3 + j]},
                      {"q_min", l.q_min},
                      {"q_max", l.q_max},
                      {"v_max", l.v_max},
                      {"a_max", l.a_max}});
  }
  r["arm_joints"] = joints;
  r["base_limits"] = {{"v_max", m.base.v_max}, {"omega_max", m.base.omega_max}};
  r["X_BM"] = PoseJson(m.X_BM);
  r["tool_length"] = m.tool_length;
  r["camera"] = {{"X_BC", PoseJson(m.camera.X_BC)},
                 {"focal_length", m.camera.focal_length},
                 {"sensor_width", m.camera.sensor_width},
                 {"sensor_height", m.camera.sensor_height}};
  r["envelope"] = {{"x", {m.envelope.x_min, m.envelope.x_max}},
                   {"y", {m.envelope.y_min, m.envelope.y_max}}};
  r["skeleton_points"] = {"mount", "shoulder", "elbow", "wrist", "flange", "tcp"};
  Json bodies = Json::array();
  for (const Body& b : m.bodies) {
    Json j = {{"name", b.name},
              {"shape", kBodyShapeNames[static_cast<int>(b.shape)]},
              {"attachment", b.attachment == Attachment::kArm ? "arm" : "base"},
              {"radius", b.radius}};
    if (b.attachment == Attachment::kArm) {
      j["from"] = static_cast<int>(b.from);
      j["to"] = static_cast<int>(b.to);
    } else {
      j["p0_B"] = Vec(b.p0_B);
      j["p1_B"] = Vec(b.p1_B);
      j["size"] = Vec(b.size);
      j["R_B"] = RowMajor(b.R_B);
    }
    bodies.push_back(j);
  }
  r["bodies"] = bodies;
  return r;
}

Json EnvironmentJson(const Environment& env) {
  Json e;
  Json obstacles = Json::array();
  for (const Obstacle& o : env.obstacles) {
    Json j = {{"id", o.id}, {"shape", io::ObstacleShapeName(o.shape)}};
    switch (o.shape) {
      case ObstacleShape::kBox:
        j["p"] = Vec(o.X_WO.translation());
        j["R"] = RowMajor(o.X_WO.linear());
        j["size"] = Vec(o.size);
        break;
      case ObstacleShape::kSphere:
        j["p"] = Vec(o.X_WO.translation());
        j["radius"] = o.radius;
        break;
      case ObstacleShape::kCylinder:
      case ObstacleShape::kCapsule:
        j["p0"] = Vec(o.p0);
        j["p1"] = Vec(o.p1);
        j["radius"] = o.radius;
        break;
      case ObstacleShape::kMesh: {
        Json v = Json::array();
        for (const Eigen::Vector3d& p : o.vertices) v.push_back(Vec(p));
        j["vertices"] = v;
        break;
      }
    }
    obstacles.push_back(j);
  }
  e["obstacles"] = obstacles;
  Json polygons = Json::array();
  for (const auto& poly : env.forbidden.polygons) {
    Json p = Json::array();
    for (const Eigen::Vector2d& v : poly) p.push_back({v.x(), v.y()});
    polygons.push_back(p);
  }
  Json grids = Json::array();
  for (const ForbiddenGrid& g : env.forbidden.grids) {
    // Forbidden cells as (ix, iy) pairs: the grids are sparse where plans are drawn.
    Json cells = Json::array();
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        if (g.forbidden[static_cast<std::size_t>(iy) * g.width + ix] != 0) {
          cells.push_back({ix, iy});
        }
      }
    }
    grids.push_back({{"resolution", g.resolution},
                     {"origin", {g.origin_x, g.origin_y}},
                     {"width", g.width},
                     {"height", g.height},
                     {"source", g.source},
                     {"forbidden_cells", cells}});
  }
  e["forbidden_areas"] = {{"polygons", polygons}, {"grids", grids}};
  if (env.sun) {
    e["sun"] = {{"azimuth", env.sun->azimuth},
                {"elevation", env.sun->elevation},
                {"ray_length", env.sun->ray_length},
                {"direction", Vec(env.sun->Direction())}};
  } else {
    e["sun"] = nullptr;
  }
  e["target"] = env.target ? Vec(*env.target) : Json(nullptr);
  return e;
}

double SquaredNorm(const std::array<double, 10>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return s;
}

// Everything drawn per sample of one trajectory.
Json SamplesJson(const Problem& problem, const Trajectory& traj) {
  const RobotModel& robot = problem.robot;
  const auto& target = problem.environment.target;
  const double sigma = problem.planner.sigma;
  const auto& offsets = IiwaMeshOffsets();
  Json t = Json::array(), q = Json::array(), qd = Json::array();
  Json tcp_p = Json::array(), tcp_R = Json::array(), cam_p = Json::array(), cam_R = Json::array();
  Json skeleton = Json::array(), links = Json::array();
  Json u = Json::array(), v = Json::array(), in_view = Json::array();
  Json tv = Json::array(), snv = Json::array(), phi = Json::array();
  const double half_w = robot.camera.sensor_width / 2.0;
  const double half_h = robot.camera.sensor_height / 2.0;
  for (std::size_t k = 0; k < traj.t.size(); ++k) {
    Q qk;
    std::copy(traj.q[k].begin(), traj.q[k].end(), qk.begin());
    t.push_back(traj.t[k]);
    q.push_back(traj.q[k]);
    if (k < traj.qd.size()) qd.push_back(traj.qd[k]);
    RobotPoints pts;
    RobotForward(robot, qk, &pts);
    tcp_p.push_back(Vec(pts.p_W[static_cast<int>(ArmPoint::kTcp)]));
    tcp_R.push_back(RowMajor(pts.R_WE));
    Json sk = Json::array();
    for (const Eigen::Vector3d& p : pts.p_W) sk.push_back(Vec(p));
    skeleton.push_back(sk);
    const Eigen::Isometry3d X_WC = CameraPose(robot, qk[0], qk[1], qk[2]);
    cam_p.push_back(Vec(X_WC.translation()));
    cam_R.push_back(RowMajor(X_WC.linear()));
    // iiwa mesh frames U_k in W: position and quaternion (x, y, z, w), three.js order.
    ArmFrames frames;
    ComputeArmFrames(robot, ArmCoordinates(traj.q[k]), &frames);
    const Eigen::Isometry3d X_WM = pts.X_WB * robot.X_BM;
    Json lk = Json::array();
    for (int i = 0; i < kArmLinks; ++i) {
      const Eigen::Isometry3d X_WU = X_WM * frames.X_MC[i] * offsets[i];
      const Eigen::Quaterniond quat(X_WU.linear());
      lk.push_back({X_WU.translation().x(), X_WU.translation().y(), X_WU.translation().z(),
                    quat.x(), quat.y(), quat.z(), quat.w()});
    }
    links.push_back(lk);
    double uk = 0.0, vk = 0.0;
    if (target && ProjectToImage(robot.camera, X_WC.inverse() * *target, &uk, &vk)) {
      u.push_back(uk);
      v.push_back(vk);
      in_view.push_back(std::abs(uk) <= half_w && std::abs(vk) <= half_h);
    } else {
      u.push_back(nullptr);
      v.push_back(nullptr);
      in_view.push_back(false);
    }
    const double z_tv = TargetVisibility(robot, target, qk[0], qk[1], qk[2]);
    const double z_snv = k < traj.qd.size() ? SquaredNorm(traj.qd[k]) : 0.0;
    tv.push_back(z_tv);
    snv.push_back(z_snv);
    phi.push_back(sigma * z_tv + (1.0 - sigma) * z_snv);
  }
  Json j;
  j["t"] = t;
  j["q"] = q;
  j["qd"] = qd;
  j["tcp"] = {{"p", tcp_p}, {"R", tcp_R}};
  j["camera"] = {{"p", cam_p}, {"R", cam_R}};
  j["skeleton"] = skeleton;
  j["links"] = links;
  j["image"] = {{"u", u}, {"v", v}, {"in_view", in_view}};
  j["integrand"] = {{"tv", tv}, {"snv", snv}, {"phi", phi}};
  return j;
}

// Running integrals of the smoothed trajectory's cost by the trapezoid rule on its samples.
Json TrapezoidCumulative(const Json& samples, double sigma) {
  const Json& t = samples["t"];
  const Json& tv = samples["integrand"]["tv"];
  const Json& snv = samples["integrand"]["snv"];
  Json ct = Json::array(), ctv = Json::array(), csnv = Json::array(), ctot = Json::array();
  double a = 0.0, b = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (k > 0) {
      const double dt = t[k].get<double>() - t[k - 1].get<double>();
      a += 0.5 * dt * (tv[k].get<double>() + tv[k - 1].get<double>());
      b += 0.5 * dt * (snv[k].get<double>() + snv[k - 1].get<double>());
    }
    ct.push_back(t[k]);
    ctv.push_back(a);
    csnv.push_back(b);
    ctot.push_back(sigma * a + (1.0 - sigma) * b);
  }
  return {
      {"rule", "trapezoid on the samples"}, {"t", ct}, {"tv", ctv}, {"snv", csnv}, {"total", ctot}};
}

// Running integrals of the DDP cost at the waypoints: the continuous cost of problem.md §5 of
// every prefix of the waypoint trajectory (so the last value is ddp.cost_continuous).
Json DdpCumulative(const Problem& problem, const Trajectory& wp) {
  Json ct = Json::array(), ctv = Json::array(), csnv = Json::array(), ctot = Json::array();
  Trajectory prefix;
  prefix.joint_names = wp.joint_names;
  for (std::size_t i = 0; i < wp.t.size(); ++i) {
    prefix.t.push_back(wp.t[i]);
    prefix.q.push_back(wp.q[i]);
    const Cost c = LinearContinuousCost(problem, prefix);
    ct.push_back(wp.t[i]);
    ctv.push_back(c.tv);
    csnv.push_back(c.snv);
    ctot.push_back(c.total);
  }
  return {{"rule", "Gauss-Legendre on each waypoint interval (problem.md 5)"},
          {"t", ct},
          {"tv", ctv},
          {"snv", csnv},
          {"total", ctot}};
}

}  // namespace

bool ProjectToImage(const CameraModel& camera, const Eigen::Vector3d& p_C, double* u, double* v) {
  if (!(p_C.x() > 0.0)) return false;
  *u = -camera.focal_length * p_C.y() / p_C.x();
  *v = camera.focal_length * p_C.z() / p_C.x();
  return true;
}

Trajectory DdpDrawnTrajectory(const Problem& problem, const PlanResult& result) {
  return SampleLinear(result.ddp.trajectory, problem.planner.output_rate_hz);
}

bool HasOwnSmoothed(const PlanResult& result) {
  return result.has_smoothed && result.status != PlanStatus::kDdpOnly &&
         !result.smoothed.trajectory.t.empty();
}

bool MakeVizData(const Problem& problem, const PlanResult& result, const VizOptions& options,
                 nlohmann::ordered_json* out, std::string* error) {
  const std::size_t n_wp = problem.task.waypoints.size();
  if (result.has_ddp) {
    const Trajectory& wp = result.ddp.trajectory;
    if (wp.t.size() != n_wp || wp.q.size() != n_wp) {
      *error = "the result's DDP trajectory has " + std::to_string(wp.t.size()) +
               " samples, the scenario " + std::to_string(n_wp) +
               " waypoints: not a result of this scenario";
      return false;
    }
  }
  if (result.has_smoothed &&
      result.smoothed.trajectory.q.size() != result.smoothed.trajectory.t.size()) {
    *error = "the result's smoothed trajectory has different t and q lengths";
    return false;
  }
  Json j;
  j["format"] = "optiwb-viz/1";
  j["scenario"] = problem.name;
  j["status"] = PlanStatusName(result.status);
  j["message"] = result.message;
  j["check_verdict"] = result.check.verdict;
  j["violations"] = result.check.violations.size();
  j["sigma"] = problem.planner.sigma;
  j["joint_names"] = problem.robot.joint_names;
  j["robot"] = RobotJson(problem.robot);
  j["environment"] = EnvironmentJson(problem.environment);
  Json waypoints = Json::array();
  for (const Waypoint& w : problem.task.waypoints) {
    const Eigen::Isometry3d X = w.Pose();
    waypoints.push_back({{"t", w.t}, {"p", Vec(X.translation())}, {"R", RowMajor(X.linear())}});
  }
  j["task"] = {{"waypoints", waypoints}};
  Json trajectories = Json::object();
  if (result.has_ddp) {
    Json d = SamplesJson(problem, DdpDrawnTrajectory(problem, result));
    d["label"] = "DDP (linear interpolation of the waypoint plan)";
    d["cumulative"] = DdpCumulative(problem, result.ddp.trajectory);
    d["written_cost"] = CostJson(result.ddp.cost_continuous);
    d["written_discrete_cost"] = CostJson(result.ddp.cost);
    Json motion = Json::array();
    for (BaseMotionKind m : result.ddp.base_motion) motion.push_back(BaseMotionKindName(m));
    Json wq = Json::array(), wtcp = Json::array();
    for (std::size_t i = 0; i < result.ddp.trajectory.q.size(); ++i) {
      wq.push_back(result.ddp.trajectory.q[i]);
      Q qi;
      std::copy(result.ddp.trajectory.q[i].begin(), result.ddp.trajectory.q[i].end(), qi.begin());
      wtcp.push_back(Vec(TcpPose(problem.robot, qi).translation()));
    }
    d["waypoints"] = {{"t", result.ddp.trajectory.t},
                      {"q", wq},
                      {"tcp_p", wtcp},
                      {"base_motion", motion},
                      {"ik_branch", result.ddp.ik_branch}};
    trajectories["ddp"] = d;
  }
  if (HasOwnSmoothed(result)) {
    Json s = SamplesJson(problem, result.smoothed.trajectory);
    s["label"] = "smoothed (Ipopt)";
    s["cumulative"] = TrapezoidCumulative(s, problem.planner.sigma);
    s["written_cost"] = CostJson(result.smoothed.cost_continuous);
    s["solver"] = {{"status", result.smoothed.solver.status},
                   {"iterations", result.smoothed.solver.iterations}};
    trajectories["smoothed"] = s;
  }
  j["trajectories"] = trajectories;
  j["smoothed_note"] =
      HasOwnSmoothed(result)
          ? ""
          : (result.has_smoothed
                 ? "no smoothed trajectory: status " + std::string(PlanStatusName(result.status)) +
                       " (" + result.smoothed.solver.status +
                       "), the result's smoothed entry is the DDP interpolation"
                 : "no smoothed trajectory in the result");
  if (!options.mesh_dir.empty()) {
    Json meshes = Json::array();
    for (int i = 0; i < kArmLinks; ++i) {
      Json m;
      if (!MeshJson(options.mesh_dir + "/link_" + std::to_string(i) + ".stl", &m, error)) {
        return false;
      }
      meshes.push_back(m);
    }
    j["iiwa_meshes"] = meshes;
  }
  *out = std::move(j);
  return true;
}

std::string JsonForScriptElement(const nlohmann::ordered_json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace owb::viz
