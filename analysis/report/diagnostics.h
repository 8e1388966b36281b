// `report --plots DIR` also writes, for every run, the per-iteration diagnostics that explain a
// run (docs/METRICS.md, "Diagnostics") next to its success curve:
//
//   diagnostics.csv  task, algorithm, options, seed, diverged, metric, iteration, value, smoothed,
//                    figure (smoothed: trailing mean over the report's window; figure, on each
//                    run's first line only: the PNG its cell goes to, DiagnosticsPngName); array
//                    metrics such as norm_desired_std become one metric per entry,
//                    "norm_desired_std[1]"
//
// and analysis/plot_diagnostics.py draws DIR/diagnostics_<task>_<algorithm>_<options>.png: one
// panel per diagnostic, one line per seed, diverged seeds marked where they stopped.
#pragma once

#include <string>
#include <vector>

#include "analysis/report/run_selection.h"

namespace optionher::report {

// The file plot_diagnostics.py writes for one cell: diagnostics_<task>_<label>[_<options>].png,
// every run of characters outside [A-Za-z0-9_.=-] in the task and row label replaced by one "_";
// a label longer than 120 characters is cut there and followed by a hash of the whole label.
std::string DiagnosticsPngName(const std::string& task, const RowKey& row);

// The metrics.jsonl keys drawn, in panel order; a run that logs none of a key simply has no line.
const std::vector<std::string>& DiagnosticKeys();

// Writes DIR/diagnostics.csv for the runs and diverged runs of `selection`; returns its path, or
// "" when no run logs any diagnostic besides option_usage.
std::string WriteDiagnostics(const std::string& root, const RunSelection& selection, const std::string& metric,
                             int window, const std::string& dir);

}  // namespace optionher::report
