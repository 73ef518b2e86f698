// The scenario reader: top level, robot, task and planner settings of files.md; the
// environment is in environment_reader.cpp, robot overrides in robot_overrides.cpp.
#include "io/scenario_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "ddp/lattice_estimate.hpp"
#include "io/environment_reader.hpp"
#include "io/json_input.hpp"
#include "io/robot_overrides.hpp"

namespace owb {
namespace {

using io::AsArray;
using io::AsNumbers;
using io::Fail;
using io::Index;
using io::Object;

constexpr const char* kFormat = "optiwb-scenario/1";

void ReadRobot(const nlohmann::json& j, Problem* p) {
  const Object o(j, "robot", {"model", "overrides"});
  const std::string model = o.String("model", "analog1_iiwa14");
  if (!MakeBuiltinRobot(model, &p->robot)) {
    Fail(o.PathOf("model"), "unknown robot model \"" + model + "\" (built in: analog1_iiwa14)");
  }
  if (o.Has("overrides"))
    io::ApplyRobotOverrides(j.at("overrides"), o.PathOf("overrides"), &p->robot);
}

BasePose2 ReadBasePose(const nlohmann::json& j, const std::string& path) {
  const std::vector<double> v = AsNumbers(j, path, 3);
  return {v[0], v[1], v[2]};
}

void ReadTask(const nlohmann::json& j, Problem* p) {
  const Object o(j, "task", {"waypoints", "start_base", "goal_base"});
  const std::string wpath = o.PathOf("waypoints");
  const nlohmann::json& arr = AsArray(o.Required("waypoints"), wpath);
  if (arr.size() < 2) {
    Fail(wpath, "needs at least 2 waypoints (got " + std::to_string(arr.size()) + ")");
  }
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const Object w(arr[i], Index(wpath, i), {"t", "p", "quat_wxyz", "q3"});
    Waypoint wp;
    wp.t = w.RequiredNumber("t");
    wp.p = io::AsVec3(w.Required("p"), w.PathOf("p"));
    wp.quat = io::AsQuatWxyz(w.Required("quat_wxyz"), w.PathOf("quat_wxyz"));
    wp.q3 = w.Number("q3", 0.0);
    if (i > 0 && !(wp.t > p->task.waypoints.back().t)) {
      Fail(w.PathOf("t"), "times must be strictly increasing (" + io::Num(wp.t) + " after " +
                              io::Num(p->task.waypoints.back().t) + ")");
    }
    p->task.waypoints.push_back(wp);
  }
  if (o.Has("start_base"))
    p->task.start_base = ReadBasePose(j.at("start_base"), o.PathOf("start_base"));
  if (o.Has("goal_base"))
    p->task.goal_base = ReadBasePose(j.at("goal_base"), o.PathOf("goal_base"));
}

std::array<double, 2> ReadInterval(const nlohmann::json& j, const std::string& path) {
  const std::vector<double> v = AsNumbers(j, path, 2);
  if (!(v[0] <= v[1]))
    Fail(path, "needs min <= max (got [" + io::Num(v[0]) + ", " + io::Num(v[1]) + "])");
  return {v[0], v[1]};
}

void ReadLattice(const Object& o, LatticeSettings* l) {
  l->xy_step = o.Positive("xy_step", l->xy_step);
  l->heading_step = o.Positive("heading_step", l->heading_step);
  if (l->heading_step > 2.0 * std::numbers::pi) {
    Fail(o.PathOf("heading_step"), "must be <= 2*pi (got " + io::Num(l->heading_step) + ")");
  }
  if (o.Has("region")) {
    const Object r(o.json().at("region"), o.PathOf("region"), {"x", "y"});
    const auto x = ReadInterval(r.Required("x"), r.PathOf("x"));
    const auto y = ReadInterval(r.Required("y"), r.PathOf("y"));
    l->region = std::array<double, 4>{x[0], x[1], y[0], y[1]};
  }
}

int ReadCount(const Object& o, const char* key, int def, int min) {
  const std::int64_t v = o.Integer(key, def);
  if (v < min)
    Fail(o.PathOf(key), "must be >= " + std::to_string(min) + " (got " + std::to_string(v) + ")");
  return static_cast<int>(v);
}

void ReadSmoothing(const Object& o, SmoothingSettings* s) {
  s->enabled = o.Bool("enabled", s->enabled);
  s->samples_per_interval = ReadCount(o, "samples_per_interval", s->samples_per_interval, 1);
  s->rest_to_rest = o.Bool("rest_to_rest", s->rest_to_rest);
  s->tcp_tolerance = o.Positive("tcp_tolerance", s->tcp_tolerance);
  if (o.Has("ipopt")) {
    const Object i(o.json().at("ipopt"), o.PathOf("ipopt"), {"max_iter", "tol"});
    s->ipopt.max_iter = ReadCount(i, "max_iter", s->ipopt.max_iter, 1);
    s->ipopt.tol = i.Positive("tol", s->ipopt.tol);
  }
}

void ReadConstraints(const Object& o, ConstraintSwitches* c) {
  c->joint_limits = o.Bool("joint_limits", c->joint_limits);
  c->velocity = o.Bool("velocity", c->velocity);
  c->acceleration = o.Bool("acceleration", c->acceleration);
  c->base_limits = o.Bool("base_limits", c->base_limits);
  c->rolling = o.Bool("rolling", c->rolling);
  c->self_collision = o.Bool("self_collision", c->self_collision);
  c->environment_collision = o.Bool("environment_collision", c->environment_collision);
  c->forbidden_areas = o.Bool("forbidden_areas", c->forbidden_areas);
  c->shadow = o.Bool("shadow", c->shadow);
}

void ReadPlanner(const nlohmann::json& j, PlannerSettings* s) {
  const Object o(j, "planner",
                 {"lattice", "sigma", "base_motion", "allow_reverse", "rolling_tolerance",
                  "footprint", "collision_margin", "joint_limit_margin", "shadow_ignore_tool",
                  "base_acceleration", "constraints", "smoothing", "output_rate_hz", "threads",
                  "time_limit_s", "memory_budget_mb"});
  if (o.Has("lattice")) {
    ReadLattice(Object(j.at("lattice"), o.PathOf("lattice"), {"xy_step", "heading_step", "region"}),
                &s->lattice);
  }
  s->sigma = o.InRange("sigma", s->sigma, 0.0, 1.0);
  if (o.Has("base_motion")) {
    s->base_motion =
        io::AsEnum(j.at("base_motion"), o.PathOf("base_motion"), {"turn_in_place", "arc"}) == 0
            ? BaseMotion::kTurnInPlace
            : BaseMotion::kArc;
  }
  s->allow_reverse = o.Bool("allow_reverse", s->allow_reverse);
  if (o.Has("rolling_tolerance")) s->rolling_tolerance = o.NonNegative("rolling_tolerance", 0.0);
  if (o.Has("footprint")) {
    s->footprint = io::AsEnum(j.at("footprint"), o.PathOf("footprint"), {"point", "rectangle"}) == 0
                       ? Footprint::kPoint
                       : Footprint::kRectangle;
  }
  s->collision_margin = o.NonNegative("collision_margin", s->collision_margin);
  s->joint_limit_margin = o.NonNegative("joint_limit_margin", s->joint_limit_margin);
  s->shadow_ignore_tool = o.Bool("shadow_ignore_tool", s->shadow_ignore_tool);
  s->base_acceleration = o.Bool("base_acceleration", s->base_acceleration);
  if (o.Has("constraints")) {
    ReadConstraints(
        Object(j.at("constraints"), o.PathOf("constraints"),
               {"joint_limits", "velocity", "acceleration", "base_limits", "rolling",
                "self_collision", "environment_collision", "forbidden_areas", "shadow"}),
        &s->constraints);
  }
  if (o.Has("smoothing")) {
    ReadSmoothing(
        Object(j.at("smoothing"), o.PathOf("smoothing"),
               {"enabled", "samples_per_interval", "rest_to_rest", "tcp_tolerance", "ipopt"}),
        &s->smoothing);
  }
  s->output_rate_hz = o.Positive("output_rate_hz", s->output_rate_hz);
  s->threads = ReadCount(o, "threads", s->threads, 0);
  s->time_limit_s = o.Positive("time_limit_s", s->time_limit_s);
  s->memory_budget_mb = o.NonNegative("memory_budget_mb", s->memory_budget_mb);
}

// Refuse a lattice whose DP would not fit in memory, before anything is allocated.
// The estimate enumerates the candidate poses, so an absurd step is refused first from a bound
// computed without allocation: the lattice points in the disc of the arm's reach × headings.
constexpr double kMaxPosesPerWaypoint = 2e8;
constexpr double kMaxLatticeIndex = 1e9;

void CheckLatticeSize(const Problem& p) {
  const LatticeSettings& l = p.planner.lattice;
  const double reach = ArmReachFromBase(p.robot) + l.xy_step;
  const std::array<double, 4> region = EffectiveRegion(p);
  const double side_x = std::min(2.0 * reach, region[1] - region[0]) / l.xy_step + 1.0;
  const double side_y = std::min(2.0 * reach, region[3] - region[2]) / l.xy_step + 1.0;
  const double headings = std::max(1.0, std::round(2.0 * std::numbers::pi / l.heading_step));
  // Lattice indices are 32-bit: keep every region bound well inside their range.
  const double far = std::max(
      {std::abs(region[0]), std::abs(region[1]), std::abs(region[2]), std::abs(region[3])});
  if (far / l.xy_step > kMaxLatticeIndex) {
    Fail("planner.lattice", "region too far from the origin for this xy_step (|x| / xy_step = " +
                                io::Num(far / l.xy_step) + " > " + io::Num(kMaxLatticeIndex) + ")");
  }
  const double bound = side_x * side_y * headings;
  if (bound > kMaxPosesPerWaypoint) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "lattice too large: up to %.3g candidate poses per waypoint (xy_step %g m, "
                  "%.0f headings), more than %.0e; use a coarser xy_step or heading_step",
                  bound, l.xy_step, headings, kMaxPosesPerWaypoint);
    Fail("planner.lattice", buf);
  }
  const LatticeEstimate est = EstimateLattice(p);
  const std::int64_t budget = MemoryBudgetBytes(p);
  if (est.peak_bytes > budget) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "lattice too large: estimated peak memory %.4g MiB (%lld candidate poses, "
                  "%d headings) exceeds the memory budget of %.4g MiB; use a coarser xy_step or "
                  "heading_step, a smaller region, or raise planner.memory_budget_mb",
                  static_cast<double>(est.peak_bytes) / static_cast<double>(kBytesPerMiB),
                  static_cast<long long>(est.candidate_poses), est.headings,
                  static_cast<double>(budget) / static_cast<double>(kBytesPerMiB));
    Fail("planner.lattice", buf);
  }
}

std::string DefaultName(const std::string& base_dir) {
  std::string d = base_dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  const std::size_t slash = d.find_last_of('/');
  const std::string last = slash == std::string::npos ? d : d.substr(slash + 1);
  return (last.empty() || last == "." || last == "..") ? "scenario" : last;
}

void ReadDocument(const nlohmann::json& j, const std::string& base_dir, Problem* p) {
  const Object o(
      j, "",
      {"$schema", "format", "name", "description", "robot", "task", "environment", "planner"});
  const std::string format = io::AsString(o.Required("format"), "format");
  if (format != kFormat) {
    Fail("format", "must be \"" + std::string(kFormat) + "\" (got \"" + format + "\")");
  }
  (void)o.String("$schema", "");
  (void)o.String("description", "");
  p->name = o.String("name", DefaultName(base_dir));
  p->source_dir = base_dir;
  if (o.Has("robot")) {
    ReadRobot(j.at("robot"), p);
  } else {
    MakeBuiltinRobot("analog1_iiwa14", &p->robot);
  }
  ReadTask(o.Required("task"), p);
  if (o.Has("environment"))
    p->environment = io::ReadEnvironment(j.at("environment"), "environment", base_dir);
  if (o.Has("planner")) ReadPlanner(j.at("planner"), &p->planner);
  CheckLatticeSize(*p);
}

}  // namespace

bool ReadScenarioString(const std::string& json, const std::string& base_dir, Problem* out,
                        std::string* error) {
  Problem p;
  if (!io::Guarded([&] { ReadDocument(io::ParseJson(json, ""), base_dir, &p); }, "scenario",
                   error)) {
    return false;
  }
  *out = std::move(p);
  return true;
}

bool ReadScenarioFile(const std::string& path, Problem* out, std::string* error) {
  std::string text;
  if (!io::ReadTextFile(path, &text)) {
    *error = path + ": cannot open the scenario file";
    return false;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash);
  return ReadScenarioString(text, dir, out, error);
}

}  // namespace owb
