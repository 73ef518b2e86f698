#include "viz/assets.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace owb::viz {
namespace {
std::string FromEnv(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

bool ImportsMatplotlib(const std::string& python) {
  const std::string cmd = "'" + python + "' -c 'import matplotlib' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}
}  // namespace

std::string PlotScriptPath() { return FromEnv("OWB_PLOT_SCRIPT", OWB_PLOT_SCRIPT); }
std::string ReplayTemplatePath() { return FromEnv("OWB_REPLAY_TEMPLATE", OWB_REPLAY_TEMPLATE); }
std::string ReplayBundlePath() { return FromEnv("OWB_REPLAY_BUNDLE", OWB_REPLAY_BUNDLE); }
std::string IiwaVisualMeshDir() { return FromEnv("OWB_IIWA_VISUAL_DIR", OWB_IIWA_VISUAL_DIR); }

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
