// `optiwb plot RESULT --scenario S -o DIR`: the viz data (C++ kinematics and cost) written to
// DIR/plot_data.json, then tools/plot/optiwb_plot.py draws the figures from it with matplotlib.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "viz/assets.hpp"
#include "viz/viz_data.hpp"
#include "viz_commands.hpp"

namespace owb::cli {
namespace {

struct PlotCliOptions {
  std::string result;
  std::string scenario;
  std::string out_dir;
  std::string formats = "png,svg";
};

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int RunPlot(const PlotCliOptions& opt) {
  Problem problem;
  PlanResult result;
  if (!ReadVizInputs("plot", opt.scenario, opt.result, &problem, &result)) return 2;
  std::string error;
  nlohmann::ordered_json data;
  if (!viz::MakeVizData(problem, result, {}, &data, &error)) {
    std::fprintf(stderr, "optiwb plot: %s: %s\n", opt.result.c_str(), error.c_str());
    return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(opt.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "optiwb plot: %s: %s\n", opt.out_dir.c_str(), ec.message().c_str());
    return 2;
  }
  const std::string data_path = opt.out_dir + "/plot_data.json";
  {
    std::ofstream out(data_path);
    out << data.dump() << "\n";
    if (!out) {
      std::fprintf(stderr, "optiwb plot: %s: cannot write\n", data_path.c_str());
      return 2;
    }
  }
  const std::string python = viz::FindPlotPython();
  if (python.empty()) {
    std::fprintf(stderr,
                 "optiwb plot: no Python 3 with matplotlib (install python3-matplotlib, or set "
                 "OWB_PYTHON); the data is in %s\n",
                 data_path.c_str());
    return 3;
  }
  const std::string cmd = ShellQuote(python) + " " + ShellQuote(viz::PlotScriptPath()) + " " +
                          ShellQuote(data_path) + " -o " + ShellQuote(opt.out_dir) + " --formats " +
                          ShellQuote(opt.formats);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "optiwb plot: the plotting script failed (%s)\n", cmd.c_str());
    return 3;
  }
  return 0;
}

}  // namespace

void AddPlotCommand(CLI::App& app, int* exit_code) {
  auto opt = std::make_shared<PlotCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "figures of a result: joints, base path, task in 3D, camera image plane, cost");
  cmd->add_option("result", opt->result, "result file (optiwb-result/1)")->required();
  cmd->add_option("--scenario", opt->scenario, "its scenario file (optiwb-scenario/1)")->required();
  cmd->add_option("-o,--out", opt->out_dir, "output folder (created)")->required();
  cmd->add_option("--formats", opt->formats, "comma-separated image formats (default png,svg)");
  cmd->callback([opt, exit_code] { *exit_code = RunPlot(*opt); });
}

}  // namespace owb::cli
