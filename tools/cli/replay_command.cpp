// `optiwb replay RESULT --scenario S -o plan.html`: one self-contained page (tools/replay): the
// template, the viz data with the iiwa visual meshes, and the script bundled at build time.
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "viz/assets.hpp"
#include "viz/viz_data.hpp"
#include "viz_commands.hpp"

namespace owb::cli {
namespace {

struct ReplayCliOptions {
  std::string result;
  std::string scenario;
  std::string out;
  bool no_meshes = false;
};

// "</script" inside the script would end the element; "<\/script" means the same in JavaScript
// strings and regular expressions, the only places it can occur.
std::string ScriptSafe(const std::string& js) {
  std::string out;
  out.reserve(js.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    if (js.compare(i, 8, "</script") == 0) {
      out += "<\\/";
      i += 1;
      continue;
    }
    out += js[i];
  }
  return out;
}

bool Replace(std::string* text, const std::string& key, const std::string& value) {
  const std::size_t pos = text->find(key);
  if (pos == std::string::npos) return false;
  text->replace(pos, key.size(), value);
  return true;
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') {
      o += "&lt;";
    } else if (c == '>') {
      o += "&gt;";
    } else if (c == '&') {
      o += "&amp;";
    } else {
      o += c;
    }
  }
  return o;
}

int RunReplay(const ReplayCliOptions& opt) {
  Problem problem;
  PlanResult result;
  if (!ReadVizInputs("replay", opt.scenario, opt.result, &problem, &result)) return 2;
  std::string error;
  if (!result.has_ddp && !result.has_smoothed) {
    std::fprintf(stderr, "optiwb replay: %s: status %s, no trajectory to replay\n",
                 opt.result.c_str(), PlanStatusName(result.status));
    return 2;
  }
  std::string page, bundle;
  if (!viz::ReadTextFile(viz::ReplayTemplatePath(), &page, &error) ||
      !viz::ReadTextFile(viz::ReplayBundlePath(), &bundle, &error)) {
    std::fprintf(stderr,
                 "optiwb replay: %s (the page script is bundled at build time with npm: "
                 "target owb_replay_bundle)\n",
                 error.c_str());
    return 3;
  }
  viz::VizOptions options;
  if (!opt.no_meshes) options.mesh_dir = viz::IiwaVisualMeshDir();
  nlohmann::ordered_json data;
  if (!viz::MakeVizData(problem, result, options, &data, &error)) {
    std::fprintf(stderr, "optiwb replay: %s\n", error.c_str());
    return 2;
  }
  // Data and script go in last, so that nothing inside them is taken for a placeholder.
  if (!Replace(&page, "@SCENARIO@", HtmlEscape(problem.name))) {
    std::fprintf(stderr, "optiwb replay: %s: no @SCENARIO@\n", viz::ReplayTemplatePath().c_str());
    return 3;
  }
  const std::size_t data_pos = page.find("@DATA@");
  const std::size_t bundle_pos = page.find("@BUNDLE@");
  if (data_pos == std::string::npos || bundle_pos == std::string::npos || bundle_pos < data_pos) {
    std::fprintf(stderr, "optiwb replay: %s: needs @DATA@ before @BUNDLE@\n",
                 viz::ReplayTemplatePath().c_str());
    return 3;
  }
  std::ofstream out(opt.out, std::ios::binary);
  out << page.substr(0, data_pos) << viz::JsonForScriptElement(data)
      << page.substr(data_pos + 6, bundle_pos - data_pos - 6) << ScriptSafe(bundle)
      << page.substr(bundle_pos + 8);
  if (!out) {
    std::fprintf(stderr, "optiwb replay: %s: cannot write\n", opt.out.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

void AddReplayCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<ReplayCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "a self-contained HTML page replaying a result in 3D (no network needed)");
  cmd->add_option("result", opt->result, "result file (optiwb-result/1)")->required();
  cmd->add_option("--scenario", opt->scenario, "its scenario file (optiwb-scenario/1)")->required();
  cmd->add_option("-o,--out", opt->out, "the page to write, e.g. plan.html")->required();
  cmd->add_flag("--no-meshes", opt->no_meshes, "leave out the iiwa visual meshes (smaller page)");
  cmd->callback([opt, exit_code] { *exit_code = RunReplay(*opt); });
}

}  // namespace owb::cli
