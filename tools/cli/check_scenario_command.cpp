#include "check_scenario_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <memory>
#include <numbers>

#include "ddp/lattice_estimate.hpp"
#include "io/environment_reader.hpp"
#include "io/occupancy_map.hpp"
#include "io/scenario_reader.hpp"

namespace owb::cli {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// printf into a growing text; the compiler checks every call's format against its arguments.
struct Appender {
  std::string text;
  [[gnu::format(printf, 2, 3)]] void operator()(const char* fmt, ...) {
    std::array<char, 512> buf{};
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf.data(), buf.size(), fmt, args);
    va_end(args);
    text += buf.data();
  }
};

}  // namespace

std::string ScenarioSummary(const Problem& p) {
  Appender out;
  const std::vector<Waypoint>& w = p.task.waypoints;
  out("scenario   %s\n", p.name.c_str());
  out("robot      %s\n", p.robot.id.c_str());
  out("waypoints  %zu, t = %g .. %g s (duration %g s)\n", w.size(), w.front().t, w.back().t,
      w.back().t - w.front().t);
  Eigen::Vector3d lo = w.front().p;
  Eigen::Vector3d hi = w.front().p;
  double length = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    lo = lo.cwiseMin(w[i].p);
    hi = hi.cwiseMax(w[i].p);
    if (i > 0) length += (w[i].p - w[i - 1].p).norm();
  }
  out("path       x [%.3f, %.3f]  y [%.3f, %.3f]  z [%.3f, %.3f] m, polyline length %.3f m\n",
      lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z(), length);
  auto base = [&out](const char* what, const std::optional<BasePose2>& b) {
    if (b) out("%s (%.3f, %.3f) m, heading %.4f rad\n", what, b->x, b->y, b->h);
  };
  base("start_base", p.task.start_base);
  base("goal_base ", p.task.goal_base);
  const Environment& env = p.environment;
  out("obstacles  %zu\n", env.obstacles.size());
  for (const Obstacle& o : env.obstacles) {
    const Eigen::Vector3d c = o.X_WO.translation();
    out("  %-12s %-8s centre (%.3f, %.3f, %.3f)", o.id.c_str(), io::ObstacleShapeName(o.shape),
        c.x(), c.y(), c.z());
    if (o.shape == ObstacleShape::kMesh) out(", %zu vertices", o.vertices.size());
    if (o.shape != ObstacleShape::kBox && o.shape != ObstacleShape::kMesh)
      out(", r %.3f", o.radius);
    out("\n");
  }
  long long cells = 0;
  for (const ForbiddenGrid& g : env.forbidden.grids) cells += io::ForbiddenCellCount(g);
  out("forbidden  %zu polygon(s), %zu grid(s) with %lld forbidden cell(s)\n",
      env.forbidden.polygons.size(), env.forbidden.grids.size(), cells);
  for (const ForbiddenGrid& g : env.forbidden.grids) {
    out("  grid %s: %d x %d cells of %g m from (%.3f, %.3f), %lld forbidden\n", g.source.c_str(),
        g.width, g.height, g.resolution, g.origin_x, g.origin_y, io::ForbiddenCellCount(g));
  }
  if (env.sun) {
    const Eigen::Vector3d d = env.sun->Direction();
    out("sun        azimuth %.2f deg, elevation %.2f deg, d_sun (%.4f, %.4f, %.4f), ray %g m%s\n",
        env.sun->azimuth * kRadToDeg, env.sun->elevation * kRadToDeg, d.x(), d.y(), d.z(),
        env.sun->ray_length,
        env.sun->elevation <= 0.0 ? " (below the horizon: no shadow check)" : "");
  } else {
    out("sun        none (no shadow constraint)\n");
  }
  if (env.target) {
    out("target     (%.3f, %.3f, %.3f) m\n", env.target->x(), env.target->y(), env.target->z());
  } else {
    out("target     none\n");
  }
  const PlannerSettings& s = p.planner;
  const std::array<double, 4> r = EffectiveRegion(p);
  const LatticeEstimate est = EstimateLattice(p);
  out("lattice    xy_step %g m, %d headings (step %.4f rad), region x [%.3f, %.3f] y [%.3f, %.3f] "
      "m%s\n",
      s.lattice.xy_step, est.headings, 2.0 * std::numbers::pi / est.headings, r[0], r[1], r[2],
      r[3], s.lattice.region ? "" : " (default)");
  out("           %lld region cells, %lld candidate poses (largest layer %lld), <= %lld nodes\n",
      static_cast<long long>(est.region_cells), static_cast<long long>(est.candidate_poses),
      static_cast<long long>(est.max_layer_poses), static_cast<long long>(est.nodes_upper_bound));
  out("memory     estimated peak %.1f MiB of a budget of %.1f MiB\n",
      static_cast<double>(est.peak_bytes) / static_cast<double>(kBytesPerMiB),
      static_cast<double>(MemoryBudgetBytes(p)) / static_cast<double>(kBytesPerMiB));
  out("cost       sigma %g; base motion %s, reverse %s; smoothing %s\n", s.sigma,
      s.base_motion == BaseMotion::kArc ? "arc" : "turn_in_place", s.allow_reverse ? "yes" : "no",
      s.smoothing.enabled ? "on" : "off");
  return out.text;
}

void AddCheckScenarioCommand(CLI::App& app, int* exit_code) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "check-scenario",
      "Validate a scenario file (optiwb-scenario/1) and print a summary. Exit 0 when valid, 2 "
      "with the error (JSON path and rule) on stderr otherwise.");
  cmd->add_option("FILE", *file, "scenario file")->required();
  cmd->callback([file, exit_code] {
    Problem problem;
    std::string error;
    if (!ReadScenarioFile(*file, &problem, &error)) {
      // The reader already names the file when it cannot open it.
      std::fprintf(stderr, "%s\n",
                   error.rfind(*file, 0) == 0 ? error.c_str() : (*file + ": " + error).c_str());
      *exit_code = 2;
      return;
    }
    std::fputs(ScenarioSummary(problem).c_str(), stdout);
    std::printf("valid\n");
    *exit_code = 0;
  });
}

}  // namespace owb::cli
