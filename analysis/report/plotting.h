// `report --plots DIR`: writes the curve data (curves.h) and has analysis/plot_curves.py draw
//   DIR/success_<task>.png       one panel per option count, one line per algorithm, mean ± std
//   DIR/option_usage_<task>.png  one panel per algorithm and option count: stacked option shares
//   DIR/diagnostics_<task>_<algorithm>_<options>.png  per-seed diagnostics (diagnostics.h)
#pragma once

#include <string>
#include <vector>

#include "analysis/report/run_selection.h"

namespace optionher::report {

struct PlotSettings {
  std::string dir;
  std::string root;    // the results tree the runs were read from (for their metrics.jsonl)
  std::string metric;
  int window = 20;
  std::string script;  // the plot script; DefaultPlotScript() unless overridden
  std::string python;  // interpreter to use as is; "" to search with FindPlottingPython
};

// This build's analysis/plot_curves.py (configured by CMake, so no tracked file names a path).
std::string DefaultPlotScript();
// The per-seed diagnostics script, analysis/plot_diagnostics.py, found next to `curve_script`.
std::string DiagnosticsPlotScript(const std::string& curve_script);

// A Python 3 that imports matplotlib and numpy: `requested` when given, else python3 on PATH,
// else the system's /usr/bin/python3 (where Debian's python3-matplotlib installs, also when
// another python3 comes first on PATH). Throws UserError naming what was tried and how to fix it.
std::string FindPlottingPython(const std::string& requested);

// Writes the curve CSVs and the PNGs; returns the paths of the PNGs. Throws UserError for a
// missing interpreter or script, std::runtime_error when the script fails.
std::vector<std::string> WritePlots(const RunSelection& selection, const PlotSettings& settings);

}  // namespace optionher::report
