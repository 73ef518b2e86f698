// optiwb-result/1 writer (files.md "Result"), keys in the order of files.md; keys beyond it
// (solver.message, stats.narrow_phase_calls, diagnostics.first_dead_waypoint/dead_reason/notes)
// are documented in docs/files.md.
#include "io/result_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace owb {
namespace {

using OJson = nlohmann::ordered_json;

OJson Number(double v) { return std::isfinite(v) ? OJson(v) : OJson(nullptr); }

OJson Rows(const std::vector<std::array<double, 10>>& rows) {
  OJson a = OJson::array();
  for (const auto& r : rows) {
    OJson row = OJson::array();
    for (double v : r) row.push_back(Number(v));
    a.push_back(std::move(row));
  }
  return a;
}

OJson TrajectoryJson(const Trajectory& t, bool derivatives) {
  OJson j;
  j["joint_names"] = t.joint_names;
  OJson times = OJson::array();
  for (double v : t.t) times.push_back(Number(v));
  j["t"] = std::move(times);
  j["q"] = Rows(t.q);
  if (derivatives || !t.qd.empty()) j["qd"] = Rows(t.qd);
  if (derivatives || !t.qdd.empty()) j["qdd"] = Rows(t.qdd);
  return j;
}

OJson CostJson(const Cost& c) {
  OJson j;
  j["total"] = Number(c.total);
  j["tv"] = Number(c.tv);
  j["snv"] = Number(c.snv);
  return j;
}

OJson DdpJson(const DdpResult& d) {
  OJson j;
  j["trajectory"] = TrajectoryJson(d.trajectory, false);
  j["ik_branch"] = d.ik_branch;
  OJson motion = OJson::array();
  for (BaseMotionKind k : d.base_motion) motion.push_back(BaseMotionKindName(k));
  j["base_motion"] = std::move(motion);
  j["cost"] = CostJson(d.cost);
  j["cost_continuous"] = CostJson(d.cost_continuous);
  return j;
}

OJson SmoothedJson(const SmoothedResult& s) {
  OJson j;
  j["trajectory"] = TrajectoryJson(s.trajectory, true);
  j["cost_continuous"] = CostJson(s.cost_continuous);
  OJson solver;
  solver["status"] = s.solver.status;
  solver["iterations"] = s.solver.iterations;
  solver["message"] = s.solver.message;
  j["solver"] = std::move(solver);
  return j;
}

OJson CheckJson(const CheckVerdict& c) {
  OJson j;
  j["verdict"] = c.verdict;
  OJson v = OJson::array();
  for (const Violation& x : c.violations) {
    OJson e;
    e["constraint"] = x.constraint;
    e["t"] = Number(x.t);
    e["value"] = Number(x.value);
    e["limit"] = Number(x.limit);
    e["detail"] = x.detail;
    v.push_back(std::move(e));
  }
  j["violations"] = std::move(v);
  return j;
}

OJson StatsJson(const Stats& s) {
  OJson j;
  j["threads"] = s.threads;
  OJson t;
  t["total"] = Number(s.time_s.total);
  t["ik"] = Number(s.time_s.ik);
  t["feasibility"] = Number(s.time_s.feasibility);
  t["relaxation"] = Number(s.time_s.relaxation);
  t["smoothing"] = Number(s.time_s.smoothing);
  t["check"] = Number(s.time_s.check);
  j["time_s"] = std::move(t);
  j["nodes"] = s.nodes;
  j["transitions"] = s.transitions;
  j["narrow_phase_calls"] = s.narrow_phase_calls;
  return j;
}

OJson DiagnosticsJson(const Diagnostics& d) {
  OJson j;
  OJson layers = OJson::array();
  for (const LayerDiagnostics& l : d.layers) {
    OJson e;
    e["waypoint"] = l.waypoint;
    e["candidates"] = l.candidates;
    e["no_ik"] = l.no_ik;
    e["joint_limits"] = l.joint_limits;
    e["forbidden_area"] = l.forbidden_area;
    e["self_collision"] = l.self_collision;
    e["environment_collision"] = l.environment_collision;
    e["shadow"] = l.shadow;
    e["feasible"] = l.feasible;
    e["reachable"] = l.reachable;
    layers.push_back(std::move(e));
  }
  j["layers"] = std::move(layers);
  j["first_dead_waypoint"] = d.first_dead_waypoint;
  j["dead_reason"] = d.dead_reason;
  j["notes"] = d.notes;
  return j;
}

bool IsFlat(const OJson& a) {
  for (const OJson& e : a) {
    if (e.is_structured()) return false;
  }
  return true;
}

// Pretty printing with two-space indentation, except that arrays of scalars (trajectory rows,
// times) stay on one line: readable and compact.
void Emit(const OJson& j, int indent, std::string* out) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object()) {
    if (j.empty()) {
      *out += "{}";
      return;
    }
    *out += "{\n";
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) *out += ",\n";
      first = false;
      *out += pad + OJson(key).dump() + ": ";
      Emit(value, indent + 2, out);
    }
    *out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (j.is_array()) {
    if (j.empty() || IsFlat(j)) {
      *out += j.dump();
      return;
    }
    *out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) *out += ",\n";
      *out += pad;
      Emit(j[i], indent + 2, out);
    }
    *out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
  } else {
    *out += j.dump();
  }
}

bool WriteText(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  if (!out) {
    *error = path + ": cannot write the file";
    return false;
  }
  return true;
}

}  // namespace

std::string ResultToJson(const PlanResult& r) {
  OJson j;
  j["format"] = "optiwb-result/1";
  j["scenario"] = r.scenario;
  j["status"] = PlanStatusName(r.status);
  j["message"] = r.message;
  j["ddp"] = r.has_ddp ? DdpJson(r.ddp) : OJson(nullptr);
  j["smoothed"] = r.has_smoothed ? SmoothedJson(r.smoothed) : OJson(nullptr);
  j["check"] = CheckJson(r.check);
  j["stats"] = StatsJson(r.stats);
  j["diagnostics"] = DiagnosticsJson(r.diagnostics);
  std::string out;
  Emit(j, 0, &out);
  out += "\n";
  return out;
}

bool WriteResultFile(const std::string& path, const PlanResult& result, std::string* error) {
  return WriteText(path, ResultToJson(result), error);
}

std::string TrajectoryCsv(const Trajectory& t, bool with_derivatives) {
  std::string out = "t";
  for (const std::string& n : t.joint_names) out += "," + n;
  if (with_derivatives) {
    for (const std::string& n : t.joint_names) out += ",qd_" + n;
    for (const std::string& n : t.joint_names) out += ",qdd_" + n;
  }
  out += "\n";
  char buf[32];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out += buf;
  };
  for (std::size_t k = 0; k < t.t.size(); ++k) {
    put(t.t[k]);
    // A missing sample leaves its cells empty rather than inventing values.
    auto row = [&](const std::vector<std::array<double, 10>>& m) {
      for (std::size_t c = 0; c < t.joint_names.size(); ++c) {
        out += ",";
        if (k < m.size() && c < 10) put(m[k][c]);
      }
    };
    row(t.q);
    if (with_derivatives) {
      row(t.qd);
      row(t.qdd);
    }
    out += "\n";
  }
  return out;
}

bool WriteTrajectoryCsv(const std::string& path, const Trajectory& trajectory,
                        bool with_derivatives, std::string* error) {
  return WriteText(path, TrajectoryCsv(trajectory, with_derivatives), error);
}

}  // namespace owb
