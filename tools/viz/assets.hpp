// Files the plot/replay/export commands use. Each is looked up, in this order: its environment
// variable; the install tree next to the running executable (<prefix>/share/optiwb/..., when
// `optiwb` runs from <prefix>/bin and the file is there); the source or build tree it was built
// from.
#pragma once

#include <string>

namespace owb::viz {

/// tools/plot/optiwb_plot.py (OWB_PLOT_SCRIPT; installed: share/optiwb/optiwb_plot.py).
std::string PlotScriptPath();
/// tools/replay/page.html (OWB_REPLAY_TEMPLATE; installed: share/optiwb/replay/page.html).
std::string ReplayTemplatePath();
/// The bundled page script in the build tree (OWB_REPLAY_BUNDLE; installed:
/// share/optiwb/replay/replay.bundle.js).
std::string ReplayBundlePath();
/// engine/data/iiwa14/visual (OWB_IIWA_VISUAL_DIR; installed: share/optiwb/iiwa14/visual).
std::string IiwaVisualMeshDir();
/// The install tree's data directory next to the running executable
/// (<exe dir>/OWB_DATA_FROM_BIN), or empty when the executable does not run from one.
std::string InstalledDataDir();
/// A Python 3 interpreter that imports matplotlib: $OWB_PYTHON, else /usr/bin/python3 (Debian's
/// python3-matplotlib), else python3 on PATH; empty when none does.
std::string FindPlotPython();

/// Whole file as a string; false with *error when it cannot be read.
bool ReadTextFile(const std::string& path, std::string* out, std::string* error);

}  // namespace owb::viz
