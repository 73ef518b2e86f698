#include "viz/assets.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace owb::viz {
namespace {
namespace fs = std::filesystem;

/// The environment variable `name`; else `installed` (relative to InstalledDataDir()) when it
/// exists there; else the build-time `fallback`.
std::string Locate(const char* name, const char* installed, const char* fallback) {
  const char* v = std::getenv(name);
  if (v != nullptr && *v != '\0') return v;
  const std::string data = InstalledDataDir();
  if (!data.empty()) {
    std::error_code ec;
    const fs::path p = fs::path(data) / installed;
    if (fs::exists(p, ec)) return p.string();
  }
  return fallback;
}

bool ImportsMatplotlib(const std::string& python) {
  const std::string cmd = "'" + python + "' -c 'import matplotlib' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}
}  // namespace

std::string InstalledDataDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  const fs::path data = (exe.parent_path() / OWB_DATA_FROM_BIN).lexically_normal();
  // The marker every install of the assets has: without it this is not an install tree.
  if (!fs::exists(data / "optiwb_plot.py", ec)) return "";
  return data.string();
}

std::string PlotScriptPath() {
  return Locate("OWB_PLOT_SCRIPT", "optiwb_plot.py", OWB_PLOT_SCRIPT);
}
std::string ReplayTemplatePath() {
  return Locate("OWB_REPLAY_TEMPLATE", "replay/page.html", OWB_REPLAY_TEMPLATE);
}
std::string ReplayBundlePath() {
  return Locate("OWB_REPLAY_BUNDLE", "replay/replay.bundle.js", OWB_REPLAY_BUNDLE);
}
std::string IiwaVisualMeshDir() {
  return Locate("OWB_IIWA_VISUAL_DIR", "iiwa14/visual", OWB_IIWA_VISUAL_DIR);
}

std::string FindPlotPython() {
  const char* env = std::getenv("OWB_PYTHON");
  if (env != nullptr && *env != '\0') return ImportsMatplotlib(env) ? env : "";
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    if (ImportsMatplotlib(candidate)) return candidate;
  }
  return "";
}

bool ReadTextFile(const std::string& path, std::string* out, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot read";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  *out = s.str();
  return true;
}

}  // namespace owb::viz
