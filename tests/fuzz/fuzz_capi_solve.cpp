// libFuzzer target: owb_solve (optiwb.h) on small scenarios that the input bytes describe. The
// bytes choose (FuzzedDataProvider) a task of 2–4 waypoints near the rover (positions, steps,
// tool orientation, q3, uneven times), up to four obstacles of the primitive shapes, a forbidden
// polygon, a sun and a target, and the planner's options (base motion, reverse, footprint, base
// acceleration, σ, margins, rolling tolerance, smoothing with its samples, rest-to-rest and TCP
// tolerance), on a coarse lattice over a small region, so that a plan takes milliseconds to a
// fraction of a second. JSON syntax is not what is fuzzed here (fuzz_capi_json does that): every
// input is a well-formed scenario, most of them valid, and the planner runs on each.
//
// The contract checked (docs/capi.md, problem.md §6–7): the scenario is accepted or refused with
// OWB_STATUS_INVALID_INPUT and a message; owb_solve returns OWB_STATUS_OK (never an internal
// error) with a plan status of the table; `optimal` carries the checker's pass with no violation
// and a smoothed cost not above the DDP trajectory's; `ddp_only` carries a verdict; `infeasible`
// names its waypoint and says why; every cost a result reports is finite; the result's JSON is
// produced. Anything else aborts (and so does every sanitizer report).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "optiwb.h"

namespace {

[[noreturn]] void Die(const char* what, const std::string& scenario) {
  std::fprintf(stderr, "%s (last error '%s')\nscenario: %s\n", what, owb_last_error(),
               scenario.c_str());
  std::abort();
}

double Real(FuzzedDataProvider* in, double lo, double hi) {
  return in->ConsumeFloatingPointInRange<double>(lo, hi);
}

// The tool's orientation: pointing down, tilted by `tilt` about y, turned by `yaw` about z.
nlohmann::json ToolQuaternion(double yaw, double tilt) {
  const double a = 0.5 * (std::numbers::pi - tilt);
  const double cz = std::cos(0.5 * yaw);
  const double sz = std::sin(0.5 * yaw);
  // q_z(yaw) * q_y(π - tilt)
  return {cz * std::cos(a), -sz * std::sin(a), cz * std::sin(a), sz * std::cos(a)};
}

nlohmann::json Obstacle(FuzzedDataProvider* in, int k) {
  nlohmann::json o = {{"id", "o" + std::to_string(k)}};
  const double x = Real(in, -0.6, 1.8);
  const double y = Real(in, -1.0, 1.0);
  const double z = Real(in, 0.0, 1.3);
  switch (in->ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      o["shape"] = "sphere";
      o["radius"] = Real(in, 0.02, 0.3);
      o["p"] = {x, y, z};
      break;
    case 1:
      o["shape"] = "box";
      o["size"] = {Real(in, 0.02, 0.5), Real(in, 0.02, 0.5), Real(in, 0.02, 0.5)};
      o["p"] = {x, y, z};
      break;
    case 2:
      o["shape"] = "cylinder";
      o["radius"] = Real(in, 0.02, 0.2);
      o["length"] = Real(in, 0.05, 1.0);
      o["p"] = {x, y, z};
      break;
    default:
      o["shape"] = "capsule";
      o["radius"] = Real(in, 0.02, 0.15);
      o["p0"] = {x, y, z};
      o["p1"] = {x + Real(in, -0.6, 0.6), y + Real(in, -0.6, 0.6), Real(in, 0.0, 1.3)};
      break;
  }
  return o;
}

std::string MakeScenario(FuzzedDataProvider* in) {
  nlohmann::json j = {{"format", "optiwb-scenario/1"}, {"name", "fuzz_solve"}};
  // First, so that it gets bytes of its own: a value read after the input is exhausted takes
  // the minimum (false), and most inputs would plan without the smoothing stage.
  const bool smooth = in->ConsumeBool();
  const int n = in->ConsumeIntegralInRange<int>(2, 4);
  double x = Real(in, 0.6, 1.3);
  double y = Real(in, -0.4, 0.4);
  double z = Real(in, 0.1, 1.2);
  const double dx = Real(in, -0.15, 0.15);
  const double dy = Real(in, -0.15, 0.15);
  const double dz = Real(in, -0.1, 0.1);
  double yaw = Real(in, -std::numbers::pi, std::numbers::pi);
  const double yaw_rate = Real(in, -0.4, 0.4);
  const double tilt = Real(in, 0.0, 0.8);
  const double q3 = Real(in, -0.5, 0.5);
  double t = 0.0;
  nlohmann::json waypoints = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    waypoints.push_back(
        {{"t", t}, {"p", {x, y, z}}, {"quat_wxyz", ToolQuaternion(yaw, tilt)}, {"q3", q3}});
    t += in->PickValueInArray({0.5, 1.0, 1.0, 1.5});
    x += dx;
    y += dy;
    z += dz;
    yaw += yaw_rate;
  }
  j["task"]["waypoints"] = waypoints;

  nlohmann::json env = nlohmann::json::object();
  const int n_obstacles = in->ConsumeIntegralInRange<int>(0, 4);
  for (int k = 0; k < n_obstacles; ++k) env["obstacles"].push_back(Obstacle(in, k));
  if (in->ConsumeBool()) {
    const double fx = Real(in, -0.6, 1.4);
    const double fy = Real(in, -0.8, 0.6);
    const double w = Real(in, 0.05, 0.6);
    const double h = Real(in, 0.05, 0.6);
    env["forbidden_areas"]["polygons"] = {{{fx, fy}, {fx + w, fy}, {fx + w, fy + h}, {fx, fy + h}}};
  }
  if (in->ConsumeBool()) {
    env["sun"] = {{"azimuth_deg", Real(in, 0.0, 360.0)}, {"elevation_deg", Real(in, 5.0, 60.0)}};
    env["target"]["p"] = {x + Real(in, -0.5, 0.5), y + Real(in, -0.5, 0.5), 0.0};
  }
  if (!env.empty()) j["environment"] = env;

  nlohmann::json& p = j["planner"];
  p["lattice"] = {{"xy_step", 0.2},
                  {"heading_step", in->PickValueInArray({0.4, 0.8})},
                  {"region", {{"x", {-0.6, 0.8}}, {"y", {-0.7, 0.7}}}}};
  p["sigma"] = Real(in, 0.0, 1.0);
  p["base_motion"] = in->ConsumeBool() ? "arc" : "turn_in_place";
  p["allow_reverse"] = in->ConsumeBool();
  p["footprint"] = in->ConsumeBool() ? "rectangle" : "point";
  p["base_acceleration"] = in->ConsumeBool();
  p["collision_margin"] = Real(in, 0.0, 0.05);
  p["rolling_tolerance"] = Real(in, 0.02, 0.12);
  p["smoothing"] = {{"enabled", smooth},
                    {"samples_per_interval", in->ConsumeIntegralInRange<int>(2, 10)},
                    {"rest_to_rest", in->ConsumeBool()},
                    {"tcp_tolerance", Real(in, 0.005, 0.05)},
                    {"ipopt", {{"max_iter", 150}}}};
  p["output_rate_hz"] = in->PickValueInArray({5.0, 10.0, 25.0});
  return j.dump();
}

// Writes `text` to the file `path` (replay aids; a file that cannot be opened is skipped).
void WriteText(const std::string& path, const std::string& text) {
  if (std::FILE* f = std::fopen(path.c_str(), "w")) {
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
}

// One cost of the result; false when that trajectory is absent.
bool CostOf(const owb_result* r, int kind, owb_cost* c) {
  return owb_result_cost(r, kind, c) == OWB_STATUS_OK;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::string scenario = MakeScenario(&in);
  // OWB_FUZZ_SCENARIO_OUT=file: the scenario of the (last) input, for `optiwb plan` and `check`.
  if (const char* out = std::getenv("OWB_FUZZ_SCENARIO_OUT")) WriteText(out, scenario);
  // OWB_FUZZ_SCENARIO_DIR=dir: write each input's scenario to dir/scenario_<n>.json (n counts the
  // inputs of the run from 0) and plan nothing: a corpus turned into scenarios for `optiwb plan`
  // in a build without sanitizers (docs/reliability.md).
  if (const char* dir = std::getenv("OWB_FUZZ_SCENARIO_DIR")) {
    static int written = 0;
    WriteText(std::string(dir) + "/scenario_" + std::to_string(written++) + ".json", scenario);
    return 0;
  }
  owb_problem* problem = nullptr;
  const int created = owb_problem_create_from_json(scenario.c_str(), "", &problem);
  if (created != OWB_STATUS_OK) {
    if (created != OWB_STATUS_INVALID_INPUT || problem != nullptr || owb_last_error()[0] == '\0')
      Die("create failed outside the contract", scenario);
    return 0;
  }
  owb_options options;
  if (owb_options_init(&options, sizeof options) != OWB_STATUS_OK) Die("options", scenario);
  options.threads = 1;
  // A slower plan is a time_limit or ddp_only outcome, both allowed. OWB_FUZZ_TIME_LIMIT=s
  // changes the 5 s (in the sanitizer build about a quarter of the smoothing runs reach 5 s; a
  // longer limit explores their later rounds, with a libFuzzer -timeout above it).
  static const double time_limit = [] {
    const char* e = std::getenv("OWB_FUZZ_TIME_LIMIT");
    const double v = e != nullptr ? std::strtod(e, nullptr) : 0.0;
    return v > 0.0 ? v : 5.0;
  }();
  options.time_limit_s = time_limit;
  owb_result* result = nullptr;
  const int solved = owb_solve(problem, &options, &result);
  owb_problem_destroy(problem);
  if (solved != OWB_STATUS_OK || result == nullptr)
    Die("owb_solve did not return a result", scenario);

  int status = -1;
  if (owb_result_status(result, &status) != OWB_STATUS_OK) Die("status", scenario);
  int verdict = -1;
  std::size_t violations = 0;
  if (owb_result_check(result, &verdict, &violations) != OWB_STATUS_OK) Die("check", scenario);
  for (int kind : {OWB_COST_DDP, OWB_COST_DDP_CONTINUOUS, OWB_COST_SMOOTHED}) {
    owb_cost c{};
    if (CostOf(result, kind, &c) &&
        !(std::isfinite(c.total) && std::isfinite(c.tv) && std::isfinite(c.snv)))
      Die("a reported cost is not finite", scenario);
  }
  switch (status) {
    case OWB_PLAN_OPTIMAL: {
      if (verdict != OWB_CHECK_PASS || violations != 0) Die("optimal without a pass", scenario);
      owb_cost smoothed{};
      owb_cost seed{};
      if (!CostOf(result, OWB_COST_SMOOTHED, &smoothed) ||
          !CostOf(result, OWB_COST_DDP_CONTINUOUS, &seed) ||
          !(smoothed.total <= seed.total * (1.0 + 1e-9) + 1e-12))
        Die("optimal but costlier than the DDP trajectory (or without its costs)", scenario);
      break;
    }
    case OWB_PLAN_DDP_ONLY:
      if (verdict == OWB_CHECK_NOT_RUN) Die("ddp_only without a verdict", scenario);
      break;
    case OWB_PLAN_INFEASIBLE: {
      owb_diagnostics d{};
      d.struct_size = sizeof d;
      if (owb_result_diagnostics(result, &d) != OWB_STATUS_OK || d.first_dead_waypoint < 0)
        Die("infeasible without its waypoint", scenario);
      std::size_t length = 0;
      if (owb_result_text(result, OWB_TEXT_MESSAGE, 0, nullptr, 0, &length) != OWB_STATUS_OK ||
          length == 0)
        Die("infeasible without a message", scenario);
      break;
    }
    case OWB_PLAN_TIME_LIMIT:
    case OWB_PLAN_INVALID_INPUT:
      break;
    default:
      Die("a plan status outside the table", scenario);
  }
  // OWB_FUZZ_VERBOSE=1: one line per input, its status and message (to see the mix of outcomes
  // a corpus explores).
  if (std::getenv("OWB_FUZZ_VERBOSE") != nullptr) {
    std::string message(4096, '\0');
    std::size_t length = 0;
    if (owb_result_text(result, OWB_TEXT_MESSAGE, 0, message.data(), message.size(), &length) !=
        OWB_STATUS_OK)
      message.clear();
    std::fprintf(stderr, "owb_solve: %s | %s\n", owb_plan_status_string(status), message.c_str());
  }
  std::size_t json_size = 0;
  if (owb_result_json(result, nullptr, 0, &json_size) != OWB_STATUS_OK || json_size == 0)
    Die("no result JSON", scenario);
  std::string json(json_size + 1, '\0');
  if (owb_result_json(result, json.data(), json.size(), nullptr) != OWB_STATUS_OK)
    Die("result JSON copy", scenario);
  owb_result_destroy(result);
  return 0;
}
