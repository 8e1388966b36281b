// CSV: one long table (one statistic per line) that pandas or R read directly; the caption facts
// are '#' comment lines above it (pandas: read_csv(..., comment="#")).
//
// Columns: table (success | success_mean | iqm | option_usage | poi), algorithm, options,
// versus (Y of a poi line), task (the task, or the tasks an aggregate covers joined by ';'),
// option, n, value (the statistic), std, ci_low, ci_high.
#include <fmt/format.h>

#include "analysis/report/format_common.h"
#include "analysis/report/formats.h"

namespace optionher::report {

namespace {

std::string Line(const std::vector<std::string>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) line += (i ? "," : "") + CsvField(fields[i]);
  return line + "\n";
}

std::string Options(const std::optional<long long>& options) { return options ? std::to_string(*options) : ""; }

std::string Comment(const std::string& text) {
  std::string out = "# ";
  for (char c : text) out += c == '\n' ? ' ' : c;
  return out + "\n";
}

}  // namespace

std::string RenderCsv(const Report& report) {
  std::string out;
  for (const auto& [label, text] : CaptionFacts(report)) out += Comment(label + ": " + text);
  for (const std::string& note : report.notes) out += Comment("note: " + note);
  for (const std::string& path : report.incomplete_included) out += Comment("incomplete run included: " + path);
  for (const LeftOutRun& run : report.left_out) out += Comment("left out: " + run.path + ": " + run.reason);
  out += Line({"table", "algorithm", "options", "versus", "task", "option", "n", "value", "std", "ci_low", "ci_high"});
  for (const Row& row : report.rows) {
    const std::string label = row.key.Label(), options = Options(row.key.options);
    for (const std::string& task : row.tasks) {
      const SeedStats& s = row.cells.at(task).stats;
      out += Line({"success", label, options, "", task, "", std::to_string(s.n), Exact(s.mean), Exact(s.std),
                   Exact(s.ci.low), Exact(s.ci.high)});
    }
    const std::string tasks = JoinTasks(row.tasks, ";"), runs = std::to_string(row.mean.n);
    out += Line({"success_mean", label, options, "", tasks, "", runs, Exact(row.mean.mean), Exact(row.mean.std),
                 Exact(row.mean.ci.low), Exact(row.mean.ci.high)});
    out += Line({"iqm", label, options, "", tasks, "", runs, Exact(row.iqm), "", Exact(row.iqm_ci.low),
                 Exact(row.iqm_ci.high)});
  }
  for (const UsageRow& row : report.usage) {
    for (size_t o = 0; o < row.mean.size(); ++o) {
      out += Line({"option_usage", row.key.Label(), Options(row.key.options), "", row.task, std::to_string(o),
                   std::to_string(row.n), Exact(row.mean[o]), Exact(row.std[o]), "", ""});
    }
  }
  for (const Comparison& c : report.comparisons) {
    out += Line({"poi", c.x, Options(c.options), c.y, JoinTasks(c.tasks, ";"), "", "", Exact(c.probability), "",
                 Exact(c.ci.low), Exact(c.ci.high)});
  }
  return out;
}

}  // namespace optionher::report
