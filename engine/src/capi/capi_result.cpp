// optiwb.h, second half: reading a result. Every accessor is const on an immutable PlanResult
// (the JSON text is built once, under std::call_once), so results are readable from any thread.
#include <algorithm>
#include <string>

#include "capi/capi_internal.hpp"
#include "io/result_writer.hpp"

using owb::capi::Fail;
using owb::capi::Guarded;
using owb::capi::NullArgument;

namespace {

constexpr int kOk = OWB_STATUS_OK;

int InvalidEnum(const char* function, const char* what, int value) {
  return Fail(OWB_STATUS_INVALID_ARGUMENT,
              std::string(function) + ": " + what + " " + std::to_string(value) + " is not one");
}

int IndexOutOfRange(const char* function, const char* what, std::size_t index, std::size_t size) {
  return Fail(OWB_STATUS_INVALID_ARGUMENT, std::string(function) + ": " + what + " index " +
                                               std::to_string(index) +
                                               " >= " + std::to_string(size));
}

int NotAvailable(const char* function, const std::string& what) {
  return Fail(OWB_STATUS_NOT_AVAILABLE, std::string(function) + ": the result has no " + what);
}

// The trajectory of a kind, or nullptr with the last error set in *status.
const owb::Trajectory* TrajectoryOf(const char* function, const owb_result* r, int kind,
                                    int* status) {
  if (kind == OWB_TRAJECTORY_DDP) {
    if (r->result.has_ddp) return &r->result.ddp.trajectory;
    *status = NotAvailable(function, "DDP trajectory (status " +
                                         std::string(owb::PlanStatusName(r->result.status)) + ")");
    return nullptr;
  }
  if (kind == OWB_TRAJECTORY_SMOOTHED) {
    if (r->result.has_smoothed) return &r->result.smoothed.trajectory;
    *status = NotAvailable(function, "smoothed trajectory (status " +
                                         std::string(owb::PlanStatusName(r->result.status)) + ")");
    return nullptr;
  }
  *status = InvalidEnum(function, "trajectory kind", kind);
  return nullptr;
}

// The rows of one quantity, or nullptr with *status set.
const std::vector<std::array<double, 10>>* RowsOf(const char* function, const owb::Trajectory& t,
                                                  int quantity, int* status) {
  const std::vector<std::array<double, 10>>* rows = nullptr;
  const char* name = "";
  switch (quantity) {
    case OWB_QUANTITY_POSITION:
      rows = &t.q;
      name = "positions";
      break;
    case OWB_QUANTITY_VELOCITY:
      rows = &t.qd;
      name = "velocities";
      break;
    case OWB_QUANTITY_ACCELERATION:
      rows = &t.qdd;
      name = "accelerations";
      break;
    default:
      *status = InvalidEnum(function, "quantity", quantity);
      return nullptr;
  }
  if (rows->size() != t.t.size()) {
    *status = NotAvailable(function, std::string(name) + " in this trajectory");
    return nullptr;
  }
  return rows;
}

// The checks of an accessor that fills a caller's struct with struct_size.
template <class T>
int CheckOut(const char* function, const owb_result* r, const T* out, const char* out_name,
             const char* type) {
  if (r == nullptr) return NullArgument(function, "result");
  if (out == nullptr) return NullArgument(function, out_name);
  return owb::capi::CheckStructSize(function, type, out->struct_size, sizeof(T));
}

void CopyCost(const owb::Cost& c, owb_cost* out) {
  out->total = c.total;
  out->tv = c.tv;
  out->snv = c.snv;
}

}  // namespace

extern "C" {

int owb_result_status(const owb_result* result, int* plan_status) {
  constexpr const char* kFn = "owb_result_status";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (plan_status == nullptr) return NullArgument(kFn, "plan_status");
    *plan_status = static_cast<int>(result->result.status);
    return kOk;
  });
}

int owb_result_cost(const owb_result* result, int cost_kind, owb_cost* cost) {
  constexpr const char* kFn = "owb_result_cost";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (cost == nullptr) return NullArgument(kFn, "cost");
    const owb::PlanResult& r = result->result;
    switch (cost_kind) {
      case OWB_COST_DDP:
      case OWB_COST_DDP_CONTINUOUS:
        if (!r.has_ddp) return NotAvailable(kFn, "DDP plan");
        CopyCost(cost_kind == OWB_COST_DDP ? r.ddp.cost : r.ddp.cost_continuous, cost);
        return kOk;
      case OWB_COST_SMOOTHED:
        if (!r.has_smoothed) return NotAvailable(kFn, "smoothed trajectory");
        CopyCost(r.smoothed.cost_continuous, cost);
        return kOk;
      default:
        return InvalidEnum(kFn, "cost kind", cost_kind);
    }
  });
}

int owb_result_stats(const owb_result* result, owb_stats* stats) {
  constexpr const char* kFn = "owb_result_stats";
  return Guarded(kFn, [&] {
    const int s = CheckOut(kFn, result, stats, "stats", "owb_stats");
    if (s != kOk) return s;
    const owb::Stats& st = result->result.stats;
    stats->threads = st.threads;
    stats->time_total_s = st.time_s.total;
    stats->time_ik_s = st.time_s.ik;
    stats->time_feasibility_s = st.time_s.feasibility;
    stats->time_relaxation_s = st.time_s.relaxation;
    stats->time_smoothing_s = st.time_s.smoothing;
    stats->time_check_s = st.time_s.check;
    stats->nodes = st.nodes;
    stats->transitions = st.transitions;
    stats->narrow_phase_calls = st.narrow_phase_calls;
    stats->solver_iterations =
        result->result.has_smoothed ? result->result.smoothed.solver.iterations : 0;
    return kOk;
  });
}

int owb_result_trajectory_size(const owb_result* result, int trajectory_kind, size_t* samples,
                               size_t* joints) {
  constexpr const char* kFn = "owb_result_trajectory_size";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (samples == nullptr) return NullArgument(kFn, "samples");
    if (joints == nullptr) return NullArgument(kFn, "joints");
    int status = kOk;
    const owb::Trajectory* t = TrajectoryOf(kFn, result, trajectory_kind, &status);
    if (t == nullptr) return status;
    *samples = t->t.size();
    *joints = 10;
    return kOk;
  });
}

int owb_result_trajectory(const owb_result* result, int trajectory_kind, int quantity,
                          double* values, size_t capacity, size_t* count) {
  constexpr const char* kFn = "owb_result_trajectory";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    int status = kOk;
    const owb::Trajectory* t = TrajectoryOf(kFn, result, trajectory_kind, &status);
    if (t == nullptr) return status;
    if (quantity == OWB_QUANTITY_TIME) {
      return owb::capi::CopyArray(kFn, t->t.size(), values, capacity, count,
                                  [&](double* out) { std::copy(t->t.begin(), t->t.end(), out); });
    }
    const std::vector<std::array<double, 10>>* rows = RowsOf(kFn, *t, quantity, &status);
    if (rows == nullptr) return status;
    return owb::capi::CopyArray(kFn, rows->size() * 10, values, capacity, count, [&](double* out) {
      for (const std::array<double, 10>& row : *rows) out = std::copy(row.begin(), row.end(), out);
    });
  });
}

int owb_result_joint_name(const owb_result* result, int trajectory_kind, size_t joint, char* buffer,
                          size_t capacity, size_t* length) {
  constexpr const char* kFn = "owb_result_joint_name";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    int status = kOk;
    const owb::Trajectory* t = TrajectoryOf(kFn, result, trajectory_kind, &status);
    if (t == nullptr) return status;
    if (joint >= t->joint_names.size()) {
      return IndexOutOfRange(kFn, "joint", joint, t->joint_names.size());
    }
    return owb::capi::CopyText(kFn, t->joint_names[joint], buffer, capacity, length);
  });
}

int owb_result_ik_branches(const owb_result* result, int* branches, size_t capacity,
                           size_t* count) {
  constexpr const char* kFn = "owb_result_ik_branches";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (!result->result.has_ddp) return NotAvailable(kFn, "DDP plan");
    const std::vector<int>& b = result->result.ddp.ik_branch;
    return owb::capi::CopyArray(kFn, b.size(), branches, capacity, count,
                                [&](int* out) { std::copy(b.begin(), b.end(), out); });
  });
}

int owb_result_base_motions(const owb_result* result, int* motions, size_t capacity,
                            size_t* count) {
  constexpr const char* kFn = "owb_result_base_motions";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (!result->result.has_ddp) return NotAvailable(kFn, "DDP plan");
    const std::vector<owb::BaseMotionKind>& m = result->result.ddp.base_motion;
    return owb::capi::CopyArray(kFn, m.size(), motions, capacity, count, [&](int* out) {
      for (owb::BaseMotionKind k : m) *out++ = static_cast<int>(k);
    });
  });
}

int owb_result_check(const owb_result* result, int* verdict, size_t* violation_count) {
  constexpr const char* kFn = "owb_result_check";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (verdict == nullptr) return NullArgument(kFn, "verdict");
    if (violation_count == nullptr) return NullArgument(kFn, "violation_count");
    const owb::CheckVerdict& c = result->result.check;
    if (c.verdict == "pass") {
      *verdict = OWB_CHECK_PASS;
    } else if (c.verdict == "fail") {
      *verdict = OWB_CHECK_FAIL;
    } else if (c.verdict == "not_run") {
      *verdict = OWB_CHECK_NOT_RUN;
    } else {
      return Fail(OWB_STATUS_INTERNAL_ERROR,
                  std::string(kFn) + ": unknown checker verdict \"" + c.verdict + "\"");
    }
    *violation_count = c.violations.size();
    return kOk;
  });
}

int owb_result_violation(const owb_result* result, size_t index, owb_violation* violation) {
  constexpr const char* kFn = "owb_result_violation";
  return Guarded(kFn, [&] {
    const int s = CheckOut(kFn, result, violation, "violation", "owb_violation");
    if (s != kOk) return s;
    const std::vector<owb::Violation>& v = result->result.check.violations;
    if (index >= v.size()) return IndexOutOfRange(kFn, "violation", index, v.size());
    violation->t = v[index].t;
    violation->value = v[index].value;
    violation->limit = v[index].limit;
    return kOk;
  });
}

int owb_result_diagnostics(const owb_result* result, owb_diagnostics* diagnostics) {
  constexpr const char* kFn = "owb_result_diagnostics";
  return Guarded(kFn, [&] {
    const int s = CheckOut(kFn, result, diagnostics, "diagnostics", "owb_diagnostics");
    if (s != kOk) return s;
    const owb::Diagnostics& d = result->result.diagnostics;
    diagnostics->layer_count = d.layers.size();
    diagnostics->first_dead_waypoint = d.first_dead_waypoint;
    diagnostics->note_count = d.notes.size();
    return kOk;
  });
}

int owb_result_layer(const owb_result* result, size_t index, owb_layer_diagnostics* layer) {
  constexpr const char* kFn = "owb_result_layer";
  return Guarded(kFn, [&] {
    const int s = CheckOut(kFn, result, layer, "layer", "owb_layer_diagnostics");
    if (s != kOk) return s;
    const std::vector<owb::LayerDiagnostics>& layers = result->result.diagnostics.layers;
    if (index >= layers.size()) return IndexOutOfRange(kFn, "layer", index, layers.size());
    const owb::LayerDiagnostics& l = layers[index];
    layer->waypoint = l.waypoint;
    layer->candidates = l.candidates;
    layer->no_ik = l.no_ik;
    layer->joint_limits = l.joint_limits;
    layer->forbidden_area = l.forbidden_area;
    layer->self_collision = l.self_collision;
    layer->environment_collision = l.environment_collision;
    layer->shadow = l.shadow;
    layer->feasible = l.feasible;
    layer->reachable = l.reachable;
    return kOk;
  });
}

int owb_result_text(const owb_result* result, int text, size_t index, char* buffer, size_t capacity,
                    size_t* length) {
  constexpr const char* kFn = "owb_result_text";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    const owb::PlanResult& r = result->result;
    const bool indexed = text == OWB_TEXT_NOTE || text == OWB_TEXT_VIOLATION_CONSTRAINT ||
                         text == OWB_TEXT_VIOLATION_DETAIL;
    if (!indexed && index != 0) {
      return Fail(OWB_STATUS_INVALID_ARGUMENT,
                  std::string(kFn) + ": text " + std::to_string(text) + " takes index 0");
    }
    const std::string* s = nullptr;
    switch (text) {
      case OWB_TEXT_SCENARIO:
        s = &r.scenario;
        break;
      case OWB_TEXT_MESSAGE:
        s = &r.message;
        break;
      case OWB_TEXT_SOLVER_STATUS:
        s = &r.smoothed.solver.status;
        break;
      case OWB_TEXT_SOLVER_MESSAGE:
        s = &r.smoothed.solver.message;
        break;
      case OWB_TEXT_DEAD_REASON:
        s = &r.diagnostics.dead_reason;
        break;
      case OWB_TEXT_NOTE:
        if (index >= r.diagnostics.notes.size()) {
          return IndexOutOfRange(kFn, "note", index, r.diagnostics.notes.size());
        }
        s = &r.diagnostics.notes[index];
        break;
      case OWB_TEXT_VIOLATION_CONSTRAINT:
      case OWB_TEXT_VIOLATION_DETAIL: {
        const std::vector<owb::Violation>& v = r.check.violations;
        if (index >= v.size()) return IndexOutOfRange(kFn, "violation", index, v.size());
        s = text == OWB_TEXT_VIOLATION_CONSTRAINT ? &v[index].constraint : &v[index].detail;
        break;
      }
      default:
        return InvalidEnum(kFn, "text", text);
    }
    return owb::capi::CopyText(kFn, *s, buffer, capacity, length);
  });
}

int owb_result_json(const owb_result* result, char* buffer, size_t capacity, size_t* length) {
  constexpr const char* kFn = "owb_result_json";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    std::call_once(result->json_once,
                   [result] { result->json = owb::ResultToJson(result->result); });
    return owb::capi::CopyText(kFn, result->json, buffer, capacity, length);
  });
}

int owb_result_write_json(const owb_result* result, const char* path) {
  constexpr const char* kFn = "owb_result_write_json";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (path == nullptr) return NullArgument(kFn, "path");
    std::string error;
    if (!owb::WriteResultFile(path, result->result, &error)) {
      return Fail(OWB_STATUS_IO_ERROR, std::string(kFn) + ": " + error);
    }
    return kOk;
  });
}

int owb_result_write_csv(const owb_result* result, int trajectory_kind, const char* path) {
  constexpr const char* kFn = "owb_result_write_csv";
  return Guarded(kFn, [&] {
    if (result == nullptr) return NullArgument(kFn, "result");
    if (path == nullptr) return NullArgument(kFn, "path");
    int status = kOk;
    const owb::Trajectory* t = TrajectoryOf(kFn, result, trajectory_kind, &status);
    if (t == nullptr) return status;
    std::string error;
    if (!owb::WriteTrajectoryCsv(path, *t, trajectory_kind == OWB_TRAJECTORY_SMOOTHED, &error)) {
      return Fail(OWB_STATUS_IO_ERROR, std::string(kFn) + ": " + error);
    }
    return kOk;
  });
}

}  // extern "C"
