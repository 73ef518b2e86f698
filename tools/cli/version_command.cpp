#include "version_command.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "optiwb.h"
#include "viz/assets.hpp"

namespace owb::cli {

namespace {
void PrintAsset(const char* what, const std::string& path) {
  std::error_code ec;
  const bool found = std::filesystem::exists(path, ec);
  std::printf("%-16s %s%s\n", what, path.c_str(), found ? "" : "  (missing)");
}
}  // namespace

void AddVersionCommand(CLI::App& app, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "version", "Print the version, the C API's ABI, and the assets the commands use");
  cmd->callback([exit_code] {
    std::printf("optiwb %s\n", OWB_PROJECT_VERSION);
    std::printf("%-16s %d (header %d)\n", "abi", owb_abi_version(), OWB_ABI_VERSION);
    const std::string data = viz::InstalledDataDir();
    std::printf("%-16s %s\n", "install data", data.empty() ? "(not installed)" : data.c_str());
    PrintAsset("plot script", viz::PlotScriptPath());
    PrintAsset("replay page", viz::ReplayTemplatePath());
    PrintAsset("replay script", viz::ReplayBundlePath());
    PrintAsset("iiwa meshes", viz::IiwaVisualMeshDir());
    *exit_code = 0;
  });
}

}  // namespace owb::cli
