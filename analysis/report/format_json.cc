// JSON: everything the tables show plus each cell's seeds and final values, for other tools.
#include <nlohmann/json.hpp>

#include "analysis/report/format_common.h"
#include "analysis/report/formats.h"

namespace optionher::report {

namespace {

Json Options(const std::optional<long long>& options) { return options ? Json(*options) : Json(); }

Json IntervalJson(const Interval& ci) { return Json::array({ci.low, ci.high}); }

Json CaptionJson(const Report& report) {
  const ReportSettings& s = report.settings;
  Json facts = Json::object();
  for (const auto& [label, text] : CaptionFacts(report)) facts[label] = text;
  return {{"metric", s.metric},
          {"window", s.window},
          {"final", "mean of the last `window` logged values of each run"},
          {"std", "population (divides by n)"},
          {"confidence_percent", kConfidencePercent},
          {"bootstrap", {{"method", "percentile, stratified by task"}, {"reps", s.bootstrap_reps}, {"seed", s.seed}}},
          {"runs_used", report.runs_used},
          {"text", facts}};
}

}  // namespace

std::string RenderJson(const Report& report) {
  Json rows = Json::array();
  for (const Row& row : report.rows) {
    Json cells = Json::object();
    for (const std::string& task : row.tasks) {
      const Cell& cell = row.cells.at(task);
      cells[task] = {{"n", cell.stats.n},       {"mean", cell.stats.mean},        {"std", cell.stats.std},
                     {"ci", IntervalJson(cell.stats.ci)}, {"seeds", cell.seeds}, {"final", cell.finals}};
      if (!cell.diverged_seeds.empty()) cells[task]["diverged_seeds"] = cell.diverged_seeds;
    }
    rows.push_back({{"algorithm", row.key.Label()},
                    {"options", Options(row.key.options)},
                    {"cells", cells},
                    {"mean", {{"tasks", row.tasks}, {"n", row.mean.n}, {"mean", row.mean.mean},
                              {"pooled_std", row.mean.std}, {"ci", IntervalJson(row.mean.ci)}}},
                    {"iqm", {{"tasks", row.tasks}, {"value", row.iqm}, {"ci", IntervalJson(row.iqm_ci)}}}});
  }
  Json usage = Json::array();
  for (const UsageRow& row : report.usage) {
    usage.push_back({{"algorithm", row.key.Label()}, {"options", Options(row.key.options)}, {"task", row.task},
                     {"n", row.n}, {"mean", row.mean}, {"std", row.std}});
  }
  Json comparisons = Json::array();
  for (const Comparison& c : report.comparisons) {
    comparisons.push_back({{"x", c.x}, {"y", c.y}, {"options", Options(c.options)}, {"tasks", c.tasks},
                           {"probability", c.probability}, {"ci", IntervalJson(c.ci)}});
  }
  Json left_out = Json::array();
  for (const LeftOutRun& run : report.left_out) left_out.push_back({{"run", run.path}, {"reason", run.reason}});
  const Json out = {{"caption", CaptionJson(report)},
                    {"tasks", report.tasks},
                    {"success", rows},
                    {"option_usage", usage},
                    {"probability_of_improvement", comparisons},
                    {"notes", report.notes},
                    {"incomplete_included", report.incomplete_included},
                    {"left_out", left_out}};
  return out.dump(2) + "\n";
}

}  // namespace optionher::report
