// The curve data behind the plots, computed here so that the plot script only draws:
//
//   curves.csv       tidy per-run data: task, algorithm, options, seed, iteration, metric, option,
//                    value (as logged), smoothed (trailing window mean); the reported metric only
//                    (per-run option usage stays in each run's metrics.jsonl)
//   curve_bands.csv  task, algorithm, options, metric, option, iteration, mean, std, n: mean and
//                    std over seeds of the smoothed values at each iteration, for the reported
//                    metric and for each option's usage share (metric "option_usage")
#pragma once

#include <string>

#include "analysis/report/run_selection.h"

namespace optionher::report {

struct CurveFiles {
  std::string tidy;   // <dir>/curves.csv
  std::string bands;  // <dir>/curve_bands.csv
};

// Writes both files atomically into `dir` (created when missing).
CurveFiles WriteCurves(const RunSelection& selection, const std::string& metric, int window, const std::string& dir);

}  // namespace optionher::report
