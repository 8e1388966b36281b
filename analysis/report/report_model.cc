#include "analysis/report/report_model.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "analysis/report/smoothing.h"
#include "core/errors.h"
#include "core/rng.h"
#include "core/suggest.h"

namespace optionher::report {

namespace {

std::string OptionsName(const std::optional<long long>& options) {
  return options ? std::to_string(*options) : "-";
}

// Each interval draws from its own stream, named after the statistic, so it depends only on
// the data it summarises and on (seed, reps).
Interval Bootstrap(const TaskSamples& samples, const Statistic& statistic, const ReportSettings& settings,
                   const std::string& stream) {
  Rng rng = Rng::Stream(settings.seed, stream);
  return PercentileInterval(StratifiedBootstrap(samples, statistic, settings.bootstrap_reps, rng),
                            kConfidencePercent);
}

Row& FindOrAddRow(std::vector<Row>& rows, const RowKey& key) {
  for (Row& row : rows) {
    if (row.key == key) return row;
  }
  rows.push_back(Row{key, {}, {}, {}, 0.0, {}});
  return rows.back();
}

void SummariseRow(Row& row, const ReportSettings& settings) {
  const std::string name = row.key.Label() + "|" + OptionsName(row.key.options);
  TaskSamples samples;
  double pooled_variance = 0.0;
  int runs = 0;
  for (const std::string& task : row.tasks) {
    Cell& cell = row.cells.at(task);
    SeedStats& s = cell.stats;
    s.n = static_cast<int>(cell.finals.size());
    s.mean = Mean(cell.finals);
    s.std = StdDev(cell.finals);
    s.ci = Bootstrap({cell.finals}, MeanOfTaskMeans, settings, "cell|" + name + "|" + task);
    samples.push_back(cell.finals);
    pooled_variance += s.n * s.std * s.std;
    runs += s.n;
  }
  row.mean.n = runs;
  row.mean.mean = MeanOfTaskMeans(samples);
  row.mean.std = std::sqrt(pooled_variance / runs);
  row.mean.ci = Bootstrap(samples, MeanOfTaskMeans, settings, "mean|" + name);
  row.iqm = InterquartileMean(samples);
  row.iqm_ci = Bootstrap(samples, InterquartileMean, settings, "iqm|" + name);
}

// Notes for rows whose Mean and IQM cover fewer tasks than the table has, one per set of missing
// tasks: "† MOC-2HER (2, 4 options) has no runs on Reach: ...".
void NotePartialRows(Report& report) {
  // missing tasks -> row label -> option counts
  std::map<std::vector<std::string>, std::vector<std::pair<std::string, std::vector<std::string>>>> by_missing;
  for (const Row& row : report.rows) {
    std::vector<std::string> missing;
    for (const std::string& task : report.tasks) {
      if (!row.cells.count(task)) missing.push_back(task);
    }
    if (missing.empty()) continue;
    auto& labels = by_missing[missing];
    if (labels.empty() || labels.back().first != row.key.Label()) labels.push_back({row.key.Label(), {}});
    if (row.key.options) labels.back().second.push_back(std::to_string(*row.key.options));
  }
  for (const auto& [missing, labels] : by_missing) {
    std::vector<std::string> names;
    size_t rows = 0;
    for (const auto& [label, options] : labels) {
      names.push_back(options.empty() ? label : label + " (" + JoinNames(options) + " options)");
      rows += std::max<size_t>(options.size(), 1);
    }
    report.notes.push_back(fmt::format("† {} {} no runs on {}: {} Mean and IQM cover the other tasks only.",
                                       JoinNames(names), rows == 1 ? "has" : "have", JoinNames(missing),
                                       rows == 1 ? "its" : "their"));
  }
}

void BuildUsage(const RunSelection& selection, Report& report) {
  std::vector<std::string> without;  // row labels with runs that log no option_usage
  for (const SelectedRun& run : selection.runs) {
    if (run.metrics.option_usage.empty()) {
      if (std::find(without.begin(), without.end(), run.row.Label()) == without.end()) without.push_back(run.row.Label());
      continue;
    }
    const size_t k = run.metrics.option_usage.size();
    if (report.usage.empty() || !(report.usage.back().key == run.row) || report.usage.back().task != run.task) {
      report.usage.push_back(UsageRow{run.row, run.task, 0, std::vector<double>(k), std::vector<double>(k)});
    }
    UsageRow& row = report.usage.back();
    if (row.mean.size() != k) {
      throw UserError(fmt::format("'{}' logs {} options in option_usage, other seeds of the same experiment log {}",
                                  run.info.path, k, row.mean.size()));
    }
    ++row.n;
  }
  std::sort(report.usage.begin(), report.usage.end(), [](const UsageRow& a, const UsageRow& b) {
    if (!(a.key == b.key)) return RowLess(a.key, b.key);
    return TaskLess(a.task, b.task);
  });
  // Second pass: per usage row and option, the final shares over its seeds.
  for (UsageRow& row : report.usage) {
    std::vector<Sample> shares(row.mean.size());
    for (const SelectedRun& run : selection.runs) {
      if (!(run.row == row.key) || run.task != row.task || run.metrics.option_usage.empty()) continue;
      for (size_t o = 0; o < shares.size(); ++o) {
        shares[o].push_back(FinalValue(run.metrics.option_usage[o].values, report.settings.window));
      }
    }
    for (size_t o = 0; o < shares.size(); ++o) {
      row.mean[o] = Mean(shares[o]);
      row.std[o] = StdDev(shares[o]);
    }
    report.max_options = std::max(report.max_options, row.mean.size());
  }
  if (report.usage.empty()) {
    report.notes.push_back("No run logs option_usage, so there is no option-usage table.");
  } else if (!without.empty()) {
    report.notes.push_back("Runs of " + JoinNames(without) + " log no option_usage and are missing from the option-usage table.");
  }
}

const Row* FindRow(const Report& report, const std::string& label, const std::optional<long long>& options) {
  for (const Row& row : report.rows) {
    if (row.key.Label() == label && row.key.options == options) return &row;
  }
  return nullptr;
}

void BuildComparisons(Report& report) {
  const ReportSettings& settings = report.settings;
  const bool explicit_pairs = !settings.comparisons.empty();
  const std::vector<std::pair<std::string, std::string>> pairs =
      explicit_pairs ? settings.comparisons
                     : std::vector<std::pair<std::string, std::string>>{{"MOC-2HER", "MOC-HER"}, {"MOC", "IOC"}};
  std::vector<std::string> labels;
  for (const Row& row : report.rows) {
    if (std::find(labels.begin(), labels.end(), row.key.Label()) == labels.end()) labels.push_back(row.key.Label());
  }
  for (const auto& [x, y] : pairs) {
    for (const std::string& label : {x, y}) {
      if (explicit_pairs && std::find(labels.begin(), labels.end(), label) == labels.end()) {
        throw UserError("--compare: no row is labelled '" + label + "'." + DidYouMean(label, labels) +
                        " Rows: " + JoinNames(labels) + ".");
      }
    }
    bool any = false;
    for (const Row& row_x : report.rows) {
      if (row_x.key.Label() != x) continue;
      const Row* row_y = FindRow(report, y, row_x.key.options);
      if (!row_y) continue;
      Comparison c{x, y, row_x.key.options, {}, 0.0, {}};
      TaskSamples sx, sy;
      for (const std::string& task : row_x.tasks) {
        if (!row_y->cells.count(task)) continue;
        c.tasks.push_back(task);
        sx.push_back(row_x.cells.at(task).finals);
        sy.push_back(row_y->cells.at(task).finals);
      }
      if (c.tasks.empty()) continue;
      c.probability = ProbabilityOfImprovement(sx, sy);
      Rng rng = Rng::Stream(settings.seed, "poi|" + x + "|" + y + "|" + OptionsName(c.options));
      c.ci = PercentileInterval(ProbabilityOfImprovementBootstrap(sx, sy, settings.bootstrap_reps, rng),
                                kConfidencePercent);
      report.comparisons.push_back(std::move(c));
      any = true;
    }
    if (explicit_pairs && !any) {
      report.notes.push_back(x + " and " + y + " share no number of options and task, so they are not compared.");
    }
  }
}

}  // namespace

Report BuildReport(const RunSelection& selection, const ReportSettings& settings) {
  Report report;
  report.settings = settings;
  report.runs_used = selection.runs.size();
  report.left_out = selection.left_out;
  report.incomplete_included = selection.incomplete_included;

  std::set<std::string> tasks;
  for (const SelectedRun& run : selection.runs) {
    Cell& cell = FindOrAddRow(report.rows, run.row).cells[run.task];
    cell.seeds.push_back(run.info.seed);
    cell.finals.push_back(FinalValue(run.metrics.metric.values, settings.window));
    tasks.insert(run.task);
  }
  report.runs_diverged = selection.diverged.size();
  std::map<std::string, std::vector<long long>> only_diverged;  // cells with no finished run
  for (const SelectedRun& run : selection.diverged) {
    Row* row = nullptr;
    for (Row& r : report.rows) {
      if (r.key == run.row) row = &r;
    }
    if (row != nullptr && row->cells.count(run.task)) {
      row->cells.at(run.task).diverged_seeds.push_back(run.info.seed);
    } else {
      const std::string options = run.row.options ? fmt::format(", {} options", *run.row.options) : "";
      only_diverged[run.row.Label() + " on " + run.task + options].push_back(run.info.seed);
    }
  }
  if (report.runs_diverged > 0) {
    report.notes.push_back(fmt::format(
        "{} run(s) diverged (summary.json status \"diverged\"): a cell's n counts them, its mean and std are over "
        "the runs that did not diverge.",
        report.runs_diverged));
  }
  for (const auto& [cell, seeds] : only_diverged) {
    report.notes.push_back(fmt::format("{}: every run diverged ({} run(s), seeds {}), so the cell is not in the tables.",
                                       cell, seeds.size(), fmt::join(seeds, ", ")));
  }
  report.tasks.assign(tasks.begin(), tasks.end());
  std::sort(report.tasks.begin(), report.tasks.end(), TaskLess);
  std::sort(report.rows.begin(), report.rows.end(), [](const Row& a, const Row& b) { return RowLess(a.key, b.key); });
  for (Row& row : report.rows) {
    for (const std::string& task : report.tasks) {
      if (row.cells.count(task)) row.tasks.push_back(task);
    }
    SummariseRow(row, settings);
  }
  NotePartialRows(report);
  BuildUsage(selection, report);
  BuildComparisons(report);
  return report;
}

}  // namespace optionher::report
