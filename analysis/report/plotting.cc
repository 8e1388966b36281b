#include "analysis/report/plotting.h"

#include <filesystem>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "analysis/report/curves.h"
#include "analysis/report/diagnostics.h"
#include "analysis/report/process.h"
#include "core/errors.h"
#include "core/suggest.h"

namespace optionher::report {

std::string DiagnosticsPlotScript(const std::string& curve_script) {
  return (std::filesystem::path(curve_script).parent_path() / "plot_diagnostics.py").string();
}


std::string FindPlottingPython(const std::string& requested) {
  const std::vector<std::string> candidates =
      requested.empty() ? std::vector<std::string>{"python3", "/usr/bin/python3"} : std::vector<std::string>{requested};
  for (const std::string& python : candidates) {
    if (RunProcess({python, "-c", "import matplotlib, numpy"}, /*quiet=*/true) == 0) return python;
  }
  throw UserError("--plots needs Python 3 with matplotlib and numpy, and " + JoinNames(candidates) +
                  (candidates.size() == 1 ? " does" : " do") +
                  " not have them. Install them (Debian: apt-get install python3-matplotlib python3-numpy) or name "
                  "an interpreter that has them with --python.");
}

std::vector<std::string> WritePlots(const RunSelection& selection, const PlotSettings& settings) {
  const std::string python = settings.python.empty() ? FindPlottingPython("") : settings.python;
  if (!std::filesystem::is_regular_file(settings.script)) {
    throw UserError("plot script '" + settings.script + "' not found; name it with --plot-script");
  }
  std::vector<std::string> pngs;
  // Curves need a run that did not diverge; a tree whose every run diverged still gets its
  // diagnostics, which show why.
  if (!selection.runs.empty()) {
    const CurveFiles files = WriteCurves(selection, settings.metric, settings.window, settings.dir);
    const int code = RunProcess({python, settings.script, files.bands, settings.dir, "--metric", settings.metric,
                                 "--window", std::to_string(settings.window)},
                                /*quiet=*/false);
    if (code != 0) {
      throw std::runtime_error(fmt::format("the plot script {} failed (exit code {})", settings.script, code));
    }
    // The script's contract: one success figure per task, one usage figure per task with usage.
    std::set<std::string> tasks, usage_tasks;
    for (const SelectedRun& run : selection.runs) {
      tasks.insert(run.task);
      if (!run.metrics.option_usage.empty()) usage_tasks.insert(run.task);
    }
    for (const std::string& task : tasks) pngs.push_back(settings.dir + "/success_" + task + ".png");
    for (const std::string& task : usage_tasks) pngs.push_back(settings.dir + "/option_usage_" + task + ".png");
  }

  // Per-seed diagnostics, diverged runs included.
  const std::string diagnostics =
      WriteDiagnostics(settings.root, selection, settings.metric, settings.window, settings.dir);
  if (!diagnostics.empty()) {
    const std::string script = DiagnosticsPlotScript(settings.script);
    if (!std::filesystem::is_regular_file(script)) {
      throw UserError("diagnostics plot script '" + script + "' not found next to " + settings.script);
    }
    const int status = RunProcess({python, script, diagnostics, settings.dir, "--metric", settings.metric, "--window",
                                   std::to_string(settings.window)},
                                  /*quiet=*/false);
    if (status != 0) throw std::runtime_error(fmt::format("the plot script {} failed (exit code {})", script, status));
    std::set<std::string> cells;
    for (const auto* runs : {&selection.runs, &selection.diverged}) {
      for (const SelectedRun& run : *runs) {
        cells.insert(DiagnosticsPngName(run.task, run.row));
      }
    }
    for (const std::string& cell : cells) pngs.push_back(settings.dir + "/" + cell);
  }
  for (const std::string& png : pngs) {
    std::error_code ec;
    if (std::filesystem::file_size(png, ec) == 0 || ec) {
      throw std::runtime_error("the plot script " + settings.script + " did not write " + png);
    }
  }
  return pngs;
}

}  // namespace optionher::report
