// The numbers of a report, computed once and rendered by every format (formats.h).
//
//   final value of a run   trailing mean of its last `window` logged values of the metric
//   cell                   the runs of one (row, task): mean and std over seeds, 95 % CI of the mean
//   Mean column            mean of the row's task means; std pooled over its tasks; CI of that mean
//   IQM                    25 % trimmed mean of the row's runs over all its tasks pooled, with CI
//   comparison             probability that a run of X beats a run of Y, averaged over tasks
//   option usage           final share of steps per option, mean and std over seeds
//
// Every interval is a percentile stratified bootstrap seeded by (settings.seed, the statistic's
// name), so an interval does not change when rows are added to or removed from the tree.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/report/labels.h"
#include "analysis/report/run_selection.h"
#include "analysis/report/statistics.h"

namespace optionher::report {

// Coverage of every interval in a report, in percent.
constexpr double kConfidencePercent = 95.0;

struct ReportSettings {
  std::string metric = "success_paper";
  int window = 20;
  int bootstrap_reps = 50000;  // rliable's default for interval estimates
  uint64_t seed = 0;
  bool include_incomplete = false;
  // Pairs (X, Y) of row labels for P(X > Y); empty: MOC-2HER vs MOC-HER and MOC vs IOC.
  std::vector<std::pair<std::string, std::string>> comparisons;
};

struct SeedStats {
  int n = 0;
  double mean = 0.0;
  double std = 0.0;
  Interval ci;
};

struct Cell {
  std::vector<long long> seeds;
  Sample finals;  // final value of each seed's run, in seed order
  SeedStats stats;  // over the runs that did not diverge
  std::vector<long long> diverged_seeds;  // runs of this cell that stopped with status "diverged"
};

struct Row {
  RowKey key;
  std::map<std::string, Cell> cells;  // by task label
  std::vector<std::string> tasks;     // tasks this row has, in column order
  SeedStats mean;                     // Mean column: n = runs, std = pooled within-task std
  double iqm = 0.0;
  Interval iqm_ci;
};

struct UsageRow {
  RowKey key;
  std::string task;
  int n = 0;
  std::vector<double> mean;  // per option
  std::vector<double> std;
};

struct Comparison {
  std::string x, y;  // row labels
  std::optional<long long> options;
  std::vector<std::string> tasks;  // the tasks both have
  double probability = 0.0;        // P(X > Y)
  Interval ci;
};

struct Report {
  ReportSettings settings;
  std::vector<std::string> tasks;  // columns, paper order
  std::vector<Row> rows;           // paper order
  std::vector<UsageRow> usage;
  size_t max_options = 0;          // usage columns
  std::vector<Comparison> comparisons;
  std::vector<std::string> notes;  // what a reader must know to read the tables right
  size_t runs_used = 0;
  size_t runs_diverged = 0;
  std::vector<LeftOutRun> left_out;
  std::vector<std::string> incomplete_included;
};

// Throws UserError for a --compare label that names no row.
Report BuildReport(const RunSelection& selection, const ReportSettings& settings);

}  // namespace optionher::report
