#include "analysis/report/curves.h"

#include <map>

#include <fmt/format.h>

#include "analysis/report/format_common.h"
#include "analysis/report/smoothing.h"
#include "analysis/report/statistics.h"
#include "core/atomic_file.h"

namespace optionher::report {

namespace {

std::string Options(const std::optional<long long>& options) { return options ? std::to_string(*options) : ""; }

// Smoothed values of one series of every seed of one (task, row), keyed by iteration.
using Band = std::map<long long, Sample>;

void AddToBand(const Series& series, int window, Band& band) {
  const std::vector<double> smoothed = TrailingMean(series.values, window);
  for (size_t i = 0; i < smoothed.size(); ++i) band[series.iterations[i]].push_back(smoothed[i]);
}

void AppendBand(const std::string& prefix, const std::string& metric, const std::string& option, const Band& band,
                std::string& out) {
  for (const auto& [iteration, values] : band) {
    out += fmt::format("{},{},{},{},{},{},{}\n", prefix, CsvField(metric), option, iteration, Mean(values),
                       StdDev(values), values.size());
  }
}

}  // namespace

CurveFiles WriteCurves(const RunSelection& selection, const std::string& metric, int window, const std::string& dir) {
  std::string tidy = "task,algorithm,options,seed,iteration,metric,option,value,smoothed\n";
  std::string bands = "task,algorithm,options,metric,option,iteration,mean,std,n\n";
  // Runs are sorted by (task, row), so each (task, row) is one contiguous group.
  for (size_t begin = 0; begin < selection.runs.size();) {
    const SelectedRun& first = selection.runs[begin];
    size_t end = begin;
    while (end < selection.runs.size() && selection.runs[end].task == first.task &&
           selection.runs[end].row == first.row) {
      ++end;
    }
    const std::string prefix = fmt::format("{},{},{}", CsvField(first.task), CsvField(first.row.Label()),
                                           Options(first.row.options));
    Band metric_band;
    std::vector<Band> usage_bands;
    for (size_t r = begin; r < end; ++r) {
      const SelectedRun& run = selection.runs[r];
      const Series& series = run.metrics.metric;
      const std::vector<double> smoothed = TrailingMean(series.values, window);
      for (size_t i = 0; i < smoothed.size(); ++i) {
        tidy += fmt::format("{},{},{},{},,{},{}\n", prefix, run.info.seed, series.iterations[i], CsvField(metric),
                            series.values[i], smoothed[i]);
      }
      AddToBand(series, window, metric_band);
      const auto& usage = run.metrics.option_usage;
      if (usage_bands.size() < usage.size()) usage_bands.resize(usage.size());
      for (size_t o = 0; o < usage.size(); ++o) AddToBand(usage[o], window, usage_bands[o]);
    }
    AppendBand(prefix, metric, "", metric_band, bands);
    for (size_t o = 0; o < usage_bands.size(); ++o) {
      AppendBand(prefix, "option_usage", std::to_string(o), usage_bands[o], bands);
    }
    begin = end;
  }
  MakeDirs(dir);
  const CurveFiles files{dir + "/curves.csv", dir + "/curve_bands.csv"};
  WriteFileAtomic(files.tidy, tidy);
  WriteFileAtomic(files.bands, bands);
  return files;
}

}  // namespace optionher::report
