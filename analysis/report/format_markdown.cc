// Markdown: the paper's table first, then what the paper does not report.
#include <fmt/format.h>

#include "analysis/report/format_common.h"
#include "analysis/report/formats.h"

namespace optionher::report {

namespace {

constexpr const char* kMissing = "–";

std::string OptionsCell(const std::optional<long long>& options) {
  return options ? std::to_string(*options) : kMissing;
}

std::string TableRow(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) line += " " + cell + " |";
  return line + "\n";
}

std::string Header(const std::vector<std::string>& columns) {
  std::string rule = "|";
  for (size_t i = 0; i < columns.size(); ++i) rule += "---|";
  return TableRow(columns) + rule + "\n";
}

std::string MeanStd(const SeedStats& s) { return fmt::format("{} ({}) n={}", Fixed(s.mean), Fixed(s.std), s.n); }

// A cell's runs: "n=10, 2 diverged" when some diverged (mean and std are over the others).
std::string CellText(const Cell& cell) {
  if (cell.diverged_seeds.empty()) return MeanStd(cell.stats);
  return fmt::format("{} ({}) n={}, {} diverged", Fixed(cell.stats.mean), Fixed(cell.stats.std),
                     cell.stats.n + static_cast<int>(cell.diverged_seeds.size()), cell.diverged_seeds.size());
}

std::string WithInterval(double value, const Interval& ci) {
  return fmt::format("{} [{}, {}]", Fixed(value), Fixed(ci.low), Fixed(ci.high));
}

std::string SuccessTable(const Report& report) {
  std::vector<std::string> columns = {"algorithm", "options"};
  columns.insert(columns.end(), report.tasks.begin(), report.tasks.end());
  columns.push_back("Mean");
  std::string out = Header(columns);
  for (const Row& row : report.rows) {
    std::vector<std::string> cells = {MarkdownCell(row.key.Label()), OptionsCell(row.key.options)};
    for (const std::string& task : report.tasks) {
      cells.push_back(row.cells.count(task) ? CellText(row.cells.at(task)) : kMissing);
    }
    cells.push_back(MeanStd(row.mean) + (IsPartial(report, row) ? " †" : ""));
    out += TableRow(cells);
  }
  return out;
}

std::string IntervalTable(const Report& report) {
  std::vector<std::string> columns = {"algorithm", "options"};
  columns.insert(columns.end(), report.tasks.begin(), report.tasks.end());
  columns.insert(columns.end(), {"Mean", "IQM"});
  std::string out = Header(columns);
  for (const Row& row : report.rows) {
    std::vector<std::string> cells = {MarkdownCell(row.key.Label()), OptionsCell(row.key.options)};
    for (const std::string& task : report.tasks) {
      cells.push_back(row.cells.count(task) ? WithInterval(row.cells.at(task).stats.mean, row.cells.at(task).stats.ci)
                                            : kMissing);
    }
    const std::string mark = IsPartial(report, row) ? " †" : "";
    cells.push_back(WithInterval(row.mean.mean, row.mean.ci) + mark);
    cells.push_back(WithInterval(row.iqm, row.iqm_ci) + mark);
    out += TableRow(cells);
  }
  return out;
}

std::string ComparisonTable(const Report& report) {
  std::string out =
      Header({"X", "Y", "options", "tasks", "P(X > Y)", fmt::format("{:g} % CI", kConfidencePercent)});
  for (const Comparison& c : report.comparisons) {
    out += TableRow({MarkdownCell(c.x), MarkdownCell(c.y), OptionsCell(c.options), JoinTasks(c.tasks, ", "), Fixed(c.probability),
                     fmt::format("[{}, {}]", Fixed(c.ci.low), Fixed(c.ci.high))});
  }
  return out;
}

std::string UsageTable(const Report& report) {
  std::vector<std::string> columns = {"algorithm", "options", "task", "n"};
  for (size_t o = 0; o < report.max_options; ++o) columns.push_back("o" + std::to_string(o));
  std::string out = Header(columns);
  for (const UsageRow& row : report.usage) {
    std::vector<std::string> cells = {MarkdownCell(row.key.Label()), OptionsCell(row.key.options), row.task,
                                      std::to_string(row.n)};
    for (size_t o = 0; o < report.max_options; ++o) {
      cells.push_back(o < row.mean.size() ? fmt::format("{} ({})", Fixed(row.mean[o]), Fixed(row.std[o])) : kMissing);
    }
    out += TableRow(cells);
  }
  return out;
}

}  // namespace

std::string RenderMarkdown(const Report& report) {
  const ReportSettings& s = report.settings;
  std::string out = "# " + TableTitle(report) + "\n\n";
  for (const auto& [label, text] : CaptionFacts(report)) out += "- " + label + ": " + text + "\n";
  out += "\n" + SuccessTable(report);
  out += fmt::format("\n## {:g} % confidence intervals and IQM\n\n", kConfidencePercent);
  out += "Each value with its bootstrap interval; IQM is the interquartile mean over the row's tasks.\n\n";
  out += IntervalTable(report);
  out += "\n## Probability of improvement\n\n";
  if (report.comparisons.empty()) {
    out += "No pair to compare: the rows of a pair need a number of options and a task in common.\n";
  } else {
    out += "P(X > Y): the chance that a run of X ends above a run of Y on the same task (Mann–Whitney U / (n_X n_Y), "
           "ties count 1/2), averaged over the tasks both have.\n\n";
    out += ComparisonTable(report);
  }
  if (!report.usage.empty()) {
    out += "\n## Option usage\n\n";
    out += fmt::format("Final share of steps each option ran (mean of the last {} logged shares), mean (std) over seeds; "
                       "oK is option K.\n\n",
                       s.window);
    out += UsageTable(report);
  }
  if (!report.notes.empty()) {
    out += "\n## Notes\n\n";
    for (const std::string& note : report.notes) out += "- " + note + "\n";
  }
  if (!report.incomplete_included.empty()) {
    out += "\n## Incomplete runs included\n\n";
    for (const std::string& path : report.incomplete_included) out += "- `" + path + "`\n";
  }
  if (!report.left_out.empty()) {
    out += "\n## Runs left out\n\n";
    for (const LeftOutRun& run : report.left_out) out += "- `" + run.path + "`: " + run.reason + "\n";
  }
  return out;
}

}  // namespace optionher::report
