// optiwb-result/1 reader: the inverse of result_writer.cpp (write → read → write is the
// identity, byte for byte). null numbers read back as NaN.
#include <cmath>
#include <limits>

#include "io/json_input.hpp"
#include "io/result_writer.hpp"

namespace owb {
namespace {

using io::Fail;
using io::Index;
using io::Key;
using nlohmann::json;

const json& At(const json& j, const std::string& path, const char* key) {
  if (!j.is_object()) Fail(path, "must be an object, not " + io::TypeName(j));
  if (!j.contains(key)) Fail(Key(path, key), "missing required key");
  return j.at(key);
}

double Dbl(const json& j, const std::string& path) {
  if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!j.is_number()) Fail(path, "must be a number, not " + io::TypeName(j));
  return j.get<double>();
}

double Dbl(const json& j, const std::string& path, const char* key) {
  return Dbl(At(j, path, key), Key(path, key));
}

std::int64_t Int(const json& j, const std::string& path, const char* key) {
  const json& v = At(j, path, key);
  if (!v.is_number_integer()) Fail(Key(path, key), "must be an integer, not " + io::TypeName(v));
  return v.get<std::int64_t>();
}

std::string Str(const json& j, const std::string& path, const char* key) {
  return io::AsString(At(j, path, key), Key(path, key));
}

std::vector<std::array<double, 10>> Rows(const json& j, const std::string& path) {
  io::AsArray(j, path);
  std::vector<std::array<double, 10>> rows(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    const std::string rp = Index(path, k);
    io::AsArray(j[k], rp, 10, 10);
    for (std::size_t c = 0; c < 10; ++c) rows[k][c] = Dbl(j[k][c], Index(rp, c));
  }
  return rows;
}

Trajectory ReadTrajectory(const json& j, const std::string& path) {
  Trajectory t;
  const json& names = io::AsArray(At(j, path, "joint_names"), Key(path, "joint_names"));
  for (std::size_t i = 0; i < names.size(); ++i) {
    t.joint_names.push_back(io::AsString(names[i], Index(Key(path, "joint_names"), i)));
  }
  const json& times = io::AsArray(At(j, path, "t"), Key(path, "t"));
  for (std::size_t i = 0; i < times.size(); ++i)
    t.t.push_back(Dbl(times[i], Index(Key(path, "t"), i)));
  t.q = Rows(At(j, path, "q"), Key(path, "q"));
  if (j.contains("qd")) t.qd = Rows(j.at("qd"), Key(path, "qd"));
  if (j.contains("qdd")) t.qdd = Rows(j.at("qdd"), Key(path, "qdd"));
  return t;
}

Cost ReadCost(const json& j, const std::string& path) {
  return {Dbl(j, path, "total"), Dbl(j, path, "tv"), Dbl(j, path, "snv")};
}

DdpResult ReadDdp(const json& j, const std::string& path) {
  DdpResult d;
  d.trajectory = ReadTrajectory(At(j, path, "trajectory"), Key(path, "trajectory"));
  const json& br = io::AsArray(At(j, path, "ik_branch"), Key(path, "ik_branch"));
  for (std::size_t i = 0; i < br.size(); ++i) {
    d.ik_branch.push_back(static_cast<int>(io::AsInteger(br[i], Index(Key(path, "ik_branch"), i))));
  }
  const json& bm = io::AsArray(At(j, path, "base_motion"), Key(path, "base_motion"));
  for (std::size_t i = 0; i < bm.size(); ++i) {
    const std::string p = Index(Key(path, "base_motion"), i);
    BaseMotionKind k{};
    if (!ParseBaseMotionKind(io::AsString(bm[i], p), &k)) Fail(p, "unknown base motion");
    d.base_motion.push_back(k);
  }
  d.cost = ReadCost(At(j, path, "cost"), Key(path, "cost"));
  d.cost_continuous = ReadCost(At(j, path, "cost_continuous"), Key(path, "cost_continuous"));
  return d;
}

SmoothedResult ReadSmoothed(const json& j, const std::string& path) {
  SmoothedResult s;
  s.trajectory = ReadTrajectory(At(j, path, "trajectory"), Key(path, "trajectory"));
  s.cost_continuous = ReadCost(At(j, path, "cost_continuous"), Key(path, "cost_continuous"));
  const std::string sp = Key(path, "solver");
  const json& solver = At(j, path, "solver");
  s.solver.status = Str(solver, sp, "status");
  s.solver.iterations = static_cast<int>(Int(solver, sp, "iterations"));
  if (solver.contains("message")) s.solver.message = Str(solver, sp, "message");
  return s;
}

CheckVerdict ReadCheck(const json& j, const std::string& path) {
  CheckVerdict c;
  c.verdict = Str(j, path, "verdict");
  const json& v = io::AsArray(At(j, path, "violations"), Key(path, "violations"));
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = Index(Key(path, "violations"), i);
    c.violations.push_back({Str(v[i], p, "constraint"), Dbl(v[i], p, "t"), Dbl(v[i], p, "value"),
                            Dbl(v[i], p, "limit"), Str(v[i], p, "detail")});
  }
  return c;
}

Stats ReadStats(const json& j, const std::string& path) {
  Stats s;
  s.threads = static_cast<int>(Int(j, path, "threads"));
  const std::string tp = Key(path, "time_s");
  const json& t = At(j, path, "time_s");
  s.time_s = {Dbl(t, tp, "total"),      Dbl(t, tp, "ik"),        Dbl(t, tp, "feasibility"),
              Dbl(t, tp, "relaxation"), Dbl(t, tp, "smoothing"), Dbl(t, tp, "check")};
  s.nodes = Int(j, path, "nodes");
  s.transitions = Int(j, path, "transitions");
  if (j.contains("narrow_phase_calls")) s.narrow_phase_calls = Int(j, path, "narrow_phase_calls");
  return s;
}

Diagnostics ReadDiagnostics(const json& j, const std::string& path) {
  Diagnostics d;
  const json& layers = io::AsArray(At(j, path, "layers"), Key(path, "layers"));
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string p = Index(Key(path, "layers"), i);
    const json& l = layers[i];
    LayerDiagnostics e;
    e.waypoint = static_cast<int>(Int(l, p, "waypoint"));
    e.candidates = Int(l, p, "candidates");
    e.no_ik = Int(l, p, "no_ik");
    e.joint_limits = Int(l, p, "joint_limits");
    e.forbidden_area = Int(l, p, "forbidden_area");
    e.self_collision = Int(l, p, "self_collision");
    e.environment_collision = Int(l, p, "environment_collision");
    e.shadow = Int(l, p, "shadow");
    e.feasible = Int(l, p, "feasible");
    e.reachable = Int(l, p, "reachable");
    d.layers.push_back(e);
  }
  if (j.contains("first_dead_waypoint")) {
    d.first_dead_waypoint = static_cast<int>(Int(j, path, "first_dead_waypoint"));
  }
  if (j.contains("dead_reason")) d.dead_reason = Str(j, path, "dead_reason");
  if (j.contains("notes")) {
    const json& n = io::AsArray(j.at("notes"), Key(path, "notes"));
    for (std::size_t i = 0; i < n.size(); ++i) {
      d.notes.push_back(io::AsString(n[i], Index(Key(path, "notes"), i)));
    }
  }
  return d;
}

void ReadResult(const json& j, PlanResult* r) {
  const std::string format = Str(j, "", "format");
  if (format != "optiwb-result/1")
    Fail("format", "must be \"optiwb-result/1\" (got \"" + format + "\")");
  r->scenario = Str(j, "", "scenario");
  if (!ParsePlanStatus(Str(j, "", "status"), &r->status)) Fail("status", "unknown status");
  r->message = Str(j, "", "message");
  const json& ddp = At(j, "", "ddp");
  r->has_ddp = !ddp.is_null();
  if (r->has_ddp) r->ddp = ReadDdp(ddp, "ddp");
  const json& smoothed = At(j, "", "smoothed");
  r->has_smoothed = !smoothed.is_null();
  if (r->has_smoothed) r->smoothed = ReadSmoothed(smoothed, "smoothed");
  r->check = ReadCheck(At(j, "", "check"), "check");
  r->stats = ReadStats(At(j, "", "stats"), "stats");
  r->diagnostics = ReadDiagnostics(At(j, "", "diagnostics"), "diagnostics");
}

}  // namespace

bool ReadResultString(const std::string& text, PlanResult* out, std::string* error) {
  PlanResult r;
  if (!io::Guarded([&] { ReadResult(io::ParseJson(text, ""), &r); }, "result", error)) return false;
  *out = std::move(r);
  return true;
}

bool ReadResultFile(const std::string& path, PlanResult* out, std::string* error) {
  std::string text;
  if (!io::ReadTextFile(path, &text)) {
    *error = path + ": cannot open the result file";
    return false;
  }
  return ReadResultString(text, out, error);
}

}  // namespace owb
