// Files the plot/replay/export commands use, fixed at build time; each can be overridden by an
// environment variable (for an installed or relocated build).
#pragma once

#include <string>

namespace owb::viz {

/// tools/plot/optiwb_plot.py (OWB_PLOT_SCRIPT).
std::string PlotScriptPath();
/// tools/replay/page.html (OWB_REPLAY_TEMPLATE).
std::string ReplayTemplatePath();
/// The bundled page script in the build tree (OWB_REPLAY_BUNDLE).
std::string ReplayBundlePath();
/// engine/data/iiwa14/visual (OWB_IIWA_VISUAL_DIR).
std::string IiwaVisualMeshDir();
/// A Python 3 interpreter that imports matplotlib: $OWB_PYTHON, else /usr/bin/python3 (Debian's
/// python3-matplotlib), else python3 on PATH; empty when none does.
std::string FindPlotPython();

/// Whole file as a string; false with *error when it cannot be read.
bool ReadTextFile(const std::string& path, std::string* out, std::string* error);

}  // namespace owb::viz
