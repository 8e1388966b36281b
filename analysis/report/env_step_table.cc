#include "analysis/report/env_step_table.h"

#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/report/format_common.h"
#include "core/atomic_file.h"

namespace optionher::report {

namespace fs = std::filesystem;

const std::vector<long long>& EnvStepMarks() {
  static const std::vector<long long> marks = {5'000,   10'000,  25'000,    50'000,   100'000,
                                               250'000, 500'000, 1'000'000, 3'000'000};
  return marks;
}

std::vector<MetricAtSteps> ValuesAtMarks(const std::string& metrics_jsonl, const std::string& metric, int window,
                                         const std::vector<long long>& marks) {
  // (env_steps, value) of every line that logs both, in file order.
  std::vector<std::pair<long long, double>> points;
  long long last_steps = -1;
  for (const std::string& line : ReadCompleteLines(metrics_jsonl)) {
    const nlohmann::json m = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!m.is_object() || !m.contains("env_steps") || !m["env_steps"].is_number()) continue;
    last_steps = m["env_steps"].get<long long>();
    if (m.contains(metric) && m[metric].is_number()) points.emplace_back(last_steps, m[metric].get<double>());
  }
  std::vector<MetricAtSteps> out(marks.size());
  for (size_t k = 0; k < marks.size(); ++k) {
    if (last_steps < marks[k]) continue;
    size_t end = 0;
    while (end < points.size() && points[end].first <= marks[k]) ++end;
    if (end == 0) continue;
    const size_t begin = end > static_cast<size_t>(window) ? end - window : 0;
    double sum = 0.0;
    for (size_t i = begin; i < end; ++i) sum += points[i].second;
    out[k] = {true, sum / static_cast<double>(end - begin)};
  }
  return out;
}

namespace {

std::string MarkLabel(long long steps) {
  return steps >= 1'000'000 ? fmt::format("{}M", steps / 1'000'000) : fmt::format("{}k", steps / 1000);
}

}  // namespace

double RunWallSeconds(const std::string& metrics_jsonl) {
  double total = 0.0;
  for (const std::string& line : ReadCompleteLines(metrics_jsonl)) {
    const nlohmann::json m = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (m.is_object() && m.contains("wall_time") && m["wall_time"].is_number()) total += m["wall_time"].get<double>();
  }
  return total;
}

std::string RenderEnvStepTable(const std::string& root, const RunSelection& selection, const std::string& metric,
                               int window) {
  const std::vector<long long>& marks = EnvStepMarks();
  std::string header = "| task | algorithm | options | engine | n |";
  std::string rule = "|---|---|---|---|---|";
  for (long long mark : marks) {
    header += " " + MarkLabel(mark) + " |";
    rule += "---|";
  }
  header += " wall per run |\n";
  rule += "---|\n";
  std::string body;
  for (const auto& [i, j] : RowGroups(selection.runs)) {
    std::vector<double> sums(marks.size(), 0.0);
    std::vector<int> reached(marks.size(), 0);
    std::set<std::string> engines;
    double wall = 0.0;
    bool any = false;
    for (size_t r = i; r < j; ++r) {
      const SelectedRun& run = selection.runs[r];
      const std::string file = (fs::path(root) / run.info.path / "metrics.jsonl").string();
      const auto values = ValuesAtMarks(file, metric, window, marks);
      for (size_t k = 0; k < marks.size(); ++k) {
        if (!values[k].reached) continue;
        sums[k] += values[k].value;
        ++reached[k];
        any = true;
      }
      engines.insert(RunEngine(run));
      wall += RunWallSeconds(file);
    }
    if (any) {
      const SelectedRun& first = selection.runs[i];
      std::string engine_text;
      for (const std::string& e : engines) engine_text += (engine_text.empty() ? "" : ", ") + e;
      const int n = static_cast<int>(j - i);
      body += fmt::format("| {} | {} | {} | {} | {} |", first.task, MarkdownCell(first.row.Label()),
                          first.row.options ? std::to_string(*first.row.options) : "–", engine_text, n);
      for (size_t k = 0; k < marks.size(); ++k) {
        if (reached[k] == 0) {
          body += " – |";
        } else {
          body += " " + Fixed(sums[k] / reached[k]) + (reached[k] < n ? fmt::format(" [{}/{}]", reached[k], n) : "") + " |";
        }
      }
      body += fmt::format(" {:.1f} min |\n", wall / n / 60.0);
    }
  }
  if (body.empty()) return "";
  return fmt::format(
             "\n## Success against env steps\n\nEvery row that ran, the paper's algorithms and learners outside its "
             "table alike: the mean over seeds of `{}` (each run's mean over its last {} logged iterations up to the "
             "mark). [r/n]: only r of the n runs reached the mark; –: none did. Wall is the mean wall time of a whole "
             "run. Compare learners here: the curves below are drawn against iterations, and an iteration's length "
             "differs between learners (2,001 env steps for the option-critic learners, 1,000 for ddpg's ten "
             "cycles).\n\n",
             metric, window) +
         header + rule + body;
}

}  // namespace optionher::report
