#include "analysis/report/diagnostics.h"

#include <cctype>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "analysis/report/format_common.h"
#include "analysis/report/smoothing.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/run_folder.h"

namespace optionher::report {

namespace {

std::string SafeName(const std::string& text) {
  std::string out;
  bool in_run = false;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '=' || c == '-';
    if (keep) {
      out += c;
      in_run = false;
    } else if (!in_run) {
      out += '_';
      in_run = true;
    }
  }
  return out;
}

constexpr std::size_t kMaxLabelInName = 120;

}  // namespace

std::string DiagnosticsPngName(const std::string& task, const RowKey& row) {
  std::string label = SafeName(row.Label());
  // A row whose variant names many parameters would pass the file system's 255-byte name limit
  // (the plot script adds a temporary suffix too): keep the start and tell rows apart by a hash.
  if (label.size() > kMaxLabelInName) label = label.substr(0, kMaxLabelInName) + "_" + HashOf(row.Label());
  return "diagnostics_" + SafeName(task) + "_" + label + (row.options ? "_" + std::to_string(*row.options) : "") +
         ".png";
}

const std::vector<std::string>& DiagnosticKeys() {
  static const std::vector<std::string> keys = {
      "success_unmoved",  "object_hit_rate",        "filter_pass_rate",      "her_reward_zero",
      "her_goal_reward_zero", "her_object_reward_zero", "gripper_object_distance", "object_displacement",
      "norm_desired_mean", "norm_desired_std",      "norm_achieved_mean",    "norm_achieved_std",
      "max_log_ratio",    "max_ppo_log_ratio",      "max_loss_value",        "max_grad_norm",
      "policy_entropy",   "log_std_max",            "option_usage",          "her_rows"};
  return keys;
}

namespace {

using Json = nlohmann::json;

// Every wanted key of one run's metrics.jsonl, arrays split per entry, in first-seen order.
std::vector<std::pair<std::string, Series>> ReadSeries(const std::string& path, const std::vector<std::string>& keys) {
  std::map<std::string, Series> by_name;
  std::vector<std::string> order;
  auto add = [&](const std::string& name, long long iteration, const Json& value) {
    if (!value.is_number()) return;
    auto [it, inserted] = by_name.try_emplace(name);
    if (inserted) order.push_back(name);
    it->second.iterations.push_back(iteration);
    it->second.values.push_back(value.get<double>());
  };
  for (const std::string& line : ReadCompleteLines(path)) {
    const Json record = Json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!record.is_object() || !record.contains("iteration") || !record["iteration"].is_number_integer()) continue;
    const long long iteration = record["iteration"];
    for (const std::string& key : keys) {
      if (!record.contains(key)) continue;
      const Json& value = record[key];
      if (value.is_array()) {
        for (size_t i = 0; i < value.size(); ++i) add(fmt::format("{}[{}]", key, i), iteration, value[i]);
      } else {
        add(key, iteration, value);
      }
    }
  }
  std::vector<std::pair<std::string, Series>> out;
  for (const std::string& name : order) out.emplace_back(name, std::move(by_name[name]));
  return out;
}

}  // namespace

std::string WriteDiagnostics(const std::string& root, const RunSelection& selection, const std::string& metric,
                             int window, const std::string& dir) {
  std::vector<std::string> keys = {metric};
  for (const std::string& key : DiagnosticKeys()) {
    if (key != metric) keys.push_back(key);
  }
  std::string csv = "task,algorithm,options,seed,diverged,metric,iteration,value,smoothed,figure\n";
  size_t diagnostic_series = 0;
  for (const auto* runs : {&selection.runs, &selection.diverged}) {
    const bool diverged = runs == &selection.diverged;
    for (const SelectedRun& run : *runs) {
      const std::string path = (std::filesystem::path(root) / run.info.path / "metrics.jsonl").string();
      // The figure's name only on a run's first line: a row label can be long, and the lines many.
      std::string figure = CsvField(DiagnosticsPngName(run.task, run.row));
      const std::string prefix =
          fmt::format("{},{},{},{},{}", CsvField(run.task), CsvField(run.row.Label()),
                      run.row.options ? std::to_string(*run.row.options) : "", run.info.seed, diverged ? 1 : 0);
      for (const auto& [name, series] : ReadSeries(path, keys)) {
        // option_usage alone has its own figure; it does not call for a diagnostics figure.
        if (name != metric && name.rfind("option_usage", 0) != 0) ++diagnostic_series;
        const std::vector<double> smoothed = TrailingMean(series.values, window);
        for (size_t i = 0; i < series.values.size(); ++i) {
          csv += fmt::format("{},{},{},{},{},{}\n", prefix, CsvField(name), series.iterations[i],
                             Exact(series.values[i]), Exact(smoothed[i]), figure);
          figure.clear();
        }
      }
    }
  }
  if (diagnostic_series == 0) return "";
  MakeDirs(dir);
  const std::string file = dir + "/diagnostics.csv";
  WriteFileAtomic(file, csv);
  return file;
}

}  // namespace optionher::report
