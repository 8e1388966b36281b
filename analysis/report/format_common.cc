#include "analysis/report/format_common.h"

#include <algorithm>
#include <climits>

#include <fmt/format.h>

namespace optionher::report {

std::string Fixed(double value) {
  const std::string text = fmt::format("{:.2f}", value);
  return text == "-0.00" ? "0.00" : text;
}

std::string Exact(double value) { return fmt::format("{}", value); }

std::string TableTitle(const Report& report) {
  const std::string& metric = report.settings.metric;
  return metric.find("success") != std::string::npos ? "Final success rate" : "Final " + metric;
}

std::vector<std::pair<std::string, std::string>> CaptionFacts(const Report& report) {
  const ReportSettings& s = report.settings;
  int fewest = INT_MAX, most = 0;
  for (const Row& row : report.rows) {
    for (const auto& [task, cell] : row.cells) {
      fewest = std::min(fewest, cell.stats.n);
      most = std::max(most, cell.stats.n);
    }
  }
  const std::string seeds = fewest > most    ? std::string("none (no cell has a run)")
                            : fewest == most ? fmt::format("{} in every cell", most)
                                             : fmt::format("{} to {}, shown in each cell", fewest, most);
  std::string runs = fmt::format("{} used", report.runs_used);
  if (!report.incomplete_included.empty()) {
    runs += fmt::format(", {} of them incomplete (--include-incomplete)", report.incomplete_included.size());
  }
  runs += report.left_out.empty() ? "; none left out" : fmt::format("; {} left out (listed)", report.left_out.size());
  return {
      {"metric", s.metric},
      {"final value", fmt::format("mean of the last {} logged values of each run (the paper's window-{} smoothing, "
                                  "read at the last iteration)",
                                  s.window, s.window)},
      {"cells", "mean (std) over seeds of the final value; the std divides by n; n = seeds per cell"},
      {"seeds per cell", seeds},
      {"Mean column", "mean of a row's task means; its std is the within-task std pooled over those tasks"},
      {"IQM", "the interquartile mean, i.e. the 25 % trimmed mean of a row's runs over all its tasks pooled"},
      {"confidence intervals",
       fmt::format("{:g} % percentile intervals of a stratified bootstrap (runs resampled with replacement within "
                   "each task), {} reps, seed {}",
                   kConfidencePercent, s.bootstrap_reps, s.seed)},
      {"runs", runs},
  };
}

bool IsPartial(const Report& report, const Row& row) { return row.tasks.size() < report.tasks.size(); }

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string JoinTasks(const std::vector<std::string>& tasks, const std::string& separator) {
  std::string out;
  for (const std::string& task : tasks) out += (out.empty() ? "" : separator) + task;
  return out;
}

}  // namespace optionher::report
