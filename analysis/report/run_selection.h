// Which runs a report uses and in which table cell each one lands.
//
// Complete runs (and, when asked, incomplete ones) that log the metric are used; diverged runs
// are kept apart so that their cells can count them; every other run is listed with the reason
// it was left out. Runs of one task with the same row label but
// different configurations (an ablation, say) become separate rows whose variant names the
// differing parameters, so seeds of different experiments are never averaged together.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "analysis/report/labels.h"
#include "analysis/report/results_tree.h"

namespace optionher::report {

struct SelectedRun {
  RunInfo info;
  std::string task;  // column label, e.g. "Push"
  RowKey row;
  RunMetrics metrics;
};

struct LeftOutRun {
  std::string path;
  std::string reason;
};

struct RunSelection {
  std::vector<SelectedRun> runs;  // sorted by task (paper order), row (paper order), seed
  // Runs that stopped with status "diverged", in the same order: counted per cell, never averaged.
  std::vector<SelectedRun> diverged;
  std::vector<LeftOutRun> left_out;
  std::vector<std::string> incomplete_included;  // paths of incomplete runs used
};

// Throws UserError when `root` holds no run, no usable run, or two runs of one cell share a seed.
RunSelection SelectRuns(const std::string& root, const std::string& metric, bool include_incomplete);

// The run's `env.engine`, or "default" when its manifest names none.
std::string RunEngine(const SelectedRun& run);

// [begin, end) index ranges of the consecutive runs that share a task and row: one per table line,
// since runs come sorted by task and row.
std::vector<std::pair<size_t, size_t>> RowGroups(const std::vector<SelectedRun>& runs);

}  // namespace optionher::report
