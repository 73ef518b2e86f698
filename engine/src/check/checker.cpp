// The checker's entry points (issue 5 item 4; docs/checker.md): sampling, the table, the
// verdict, the costs of problem.md §5, the text form of the report.
#include "check/checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "check/check_context.hpp"
#include "check/check_cost.hpp"

namespace owb {

const char* TrajectoryKindName(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::kAuto:
      return "auto";
    case TrajectoryKind::kDdp:
      return "ddp";
    case TrajectoryKind::kSmoothed:
      return "smoothed";
  }
  return "?";
}

const char* RowStatusName(RowStatus s) {
  switch (s) {
    case RowStatus::kPass:
      return "pass";
    case RowStatus::kFail:
      return "FAIL";
    case RowStatus::kOff:
      return "off";
    case RowStatus::kInfo:
      return "info";
    case RowStatus::kNotApplicable:
      return "n/a";
  }
  return "?";
}

const CheckRow* CheckReport::Row(std::string_view constraint) const {
  for (const CheckRow& r : rows) {
    if (r.constraint == constraint) return &r;
  }
  return nullptr;
}

namespace check {

TableRow::TableRow(CheckReport* report, const CheckOptions& options, std::string constraint,
                   std::string unit, bool upper, RowStatus mode)
    : report_(report),
      slot_(report->rows.size()),
      cap_(options.max_violations_per_constraint),
      mode_(mode),
      default_upper_(upper) {
  report_->rows.emplace_back();
  row_.constraint = std::move(constraint);
  row_.unit = std::move(unit);
  row_.upper = upper;
}

TableRow::~TableRow() {
  if (mode_ == RowStatus::kPass) {
    row_.status = row_.evaluations == 0 ? RowStatus::kNotApplicable
                  : row_.violations > 0 ? RowStatus::kFail
                                        : RowStatus::kPass;
  } else {
    row_.status = mode_;
  }
  report_->rows[slot_] = std::move(row_);
}

void TableRow::Add(double value, double limit, double t, std::string_view where, bool upper) {
  ++row_.evaluations;
  const bool meets =
      std::isnan(limit) || (upper ? MeetsUpper(value, limit) : MeetsLower(value, limit));
  if (!meets) {
    ++row_.violations;
    if (mode_ == RowStatus::kPass && row_.violations <= cap_) {
      report_->verdict.violations.push_back(
          Violation{row_.constraint, t, value, limit, std::string(where)});
    }
  }
  const double reference = std::isnan(limit) ? 0.0 : limit;
  const double slack = upper ? reference - value : value - reference;
  if (slack < worst_slack_ || row_.evaluations == 1) {
    worst_slack_ = slack;
    row_.upper = upper;
    row_.worst = value;
    row_.limit = limit;
    row_.t = t;
    row_.where = std::string(where);
  }
}

const std::string& JointName(const Problem& problem, int j) {
  return problem.robot.joint_names[static_cast<std::size_t>(j)];
}

Sampled::Sampled(const Problem& p, const Trajectory& t, const CheckOptions& o, TrajectoryKind k)
    : problem(p),
      traj(t),
      options(o),
      kind(k),
      interpolant(t, k == TrajectoryKind::kSmoothed,
                  k == TrajectoryKind::kSmoothed && p.planner.base_motion == BaseMotion::kArc) {
  dense = DenseTimes(p, t, o.samples_per_interval);
  dense_q.resize(dense.size());
  dense_qd.resize(dense.size());
  for (std::size_t i = 0; i < dense.size(); ++i) {
    interpolant.Evaluate(dense[i].t, &dense_q[i], &dense_qd[i]);
  }
  grid = GridTimes(p, t, k == TrajectoryKind::kDdp);
  grid_q.resize(grid.size());
  Q qd;
  for (std::size_t i = 0; i < grid.size(); ++i) interpolant.Evaluate(grid[i].t, &grid_q[i], &qd);
  waypoint_q.resize(p.task.waypoints.size());
  for (std::size_t i = 0; i < waypoint_q.size(); ++i) {
    interpolant.Evaluate(p.task.waypoints[i].t, &waypoint_q[i], &qd);
  }
}

}  // namespace check

CheckReport AnalyzeTrajectory(const Problem& problem, const Trajectory& traj,
                              const CheckOptions& options) {
  CheckReport report;
  report.kind = options.kind;
  if (report.kind == TrajectoryKind::kAuto) {
    report.kind = traj.qd.empty() ? TrajectoryKind::kDdp : TrajectoryKind::kSmoothed;
  }
  report.input_error = check::ValidateTrajectory(problem, traj);
  if (!report.input_error.empty()) {
    report.verdict.verdict = "fail";
    report.verdict.violations.push_back(Violation{"trajectory", 0.0, 0.0, 0.0, report.input_error});
    return report;
  }
  const check::Sampled s(problem, traj, options, report.kind);
  report.dense_samples = static_cast<std::int64_t>(s.dense.size());
  check::CheckTask(s, &report);
  check::CheckLimits(s, &report);
  check::CheckRolling(s, &report);
  check::CheckCollision(s, &report);
  check::CheckForbidden(s, &report);
  check::CheckShadow(s, &report);

  if (report.kind == TrajectoryKind::kDdp) {
    report.has_discrete_cost = true;
    report.discrete_cost = check::DiscreteCost(problem, s.waypoint_q);
  }
  report.continuous_cost = check::ContinuousCost(problem, s.interpolant);
  if (!problem.environment.target) report.notes.push_back("no target: the view cost is 0");

  const bool failed = std::any_of(report.rows.begin(), report.rows.end(),
                                  [](const CheckRow& r) { return r.status == RowStatus::kFail; });
  report.verdict.verdict = failed ? "fail" : "pass";
  return report;
}

CheckVerdict CheckTrajectory(const Problem& problem, const Trajectory& traj,
                             const CheckOptions& options) {
  return AnalyzeTrajectory(problem, traj, options).verdict;
}

std::string FormatCheckReport(const CheckReport& report, std::string_view title) {
  std::string out;
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*s (%s, %lld dense samples): %s\n",
                static_cast<int>(title.size()), title.data(), TrajectoryKindName(report.kind),
                static_cast<long long>(report.dense_samples), report.verdict.verdict.c_str());
  out += buf;
  if (!report.input_error.empty()) return out + "  bad trajectory: " + report.input_error + "\n";
  std::snprintf(buf, sizeof buf, "  %-29s %-5s %16s %2s %-14s %-7s %9s %-11s %s\n", "constraint",
                "state", "worst", "", "limit", "unit", "t [s]", "violations", "where");
  out += buf;
  for (const CheckRow& r : report.rows) {
    char count[48];
    std::snprintf(count, sizeof count, "%lld/%lld", static_cast<long long>(r.violations),
                  static_cast<long long>(r.evaluations));
    char limit[32] = "-";
    if (!std::isnan(r.limit)) std::snprintf(limit, sizeof limit, "%.9g", r.limit);
    std::snprintf(buf, sizeof buf, "  %-29s %-5s %16.9g %2s %-14s %-7s %9.4f %-11s %s\n",
                  r.constraint.c_str(), RowStatusName(r.status), r.worst,
                  r.upper ? "<=" : ">=", limit, r.unit.c_str(), r.t, count, r.where.c_str());
    out += buf;
  }
  const auto cost_line = [&](const char* name, const Cost& c) {
    std::snprintf(buf, sizeof buf, "  cost %-10s total %.12g  tv %.12g  snv %.12g\n", name, c.total,
                  c.tv, c.snv);
    out += buf;
  };
  if (report.has_discrete_cost) cost_line("discrete", report.discrete_cost);
  cost_line("continuous", report.continuous_cost);
  for (const std::string& n : report.notes) out += "  note: " + n + "\n";
  for (const Violation& v : report.verdict.violations) {
    std::snprintf(buf, sizeof buf, "  violation %-24s t %.4f  value %.9g  limit %.9g  %s\n",
                  v.constraint.c_str(), v.t, v.value, v.limit, v.detail.c_str());
    out += buf;
  }
  return out;
}

}  // namespace owb
