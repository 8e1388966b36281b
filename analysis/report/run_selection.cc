#include "analysis/report/run_selection.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "analysis/report/unrecorded_value.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/suggest.h"

namespace optionher::report {

namespace {

using Config = std::map<std::string, Json>;

std::string JsonText(const Json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

// What a run ran with at `key`: the recorded value or, for a run made before the parameter
// existed, what its plugin says such runs used (the legacy value where a parameter came with a
// change of behaviour, else the default); nullopt when neither is known.
std::optional<std::string> KnownValue(const Config& config, const std::string& key) {
  const auto it = config.find(key);
  if (it != config.end()) return JsonText(it->second);
  if (const auto fallback = UnrecordedValue(config, key)) return JsonText(*fallback);
  return std::nullopt;
}

std::string ValueText(const Config& config, const std::string& key) { return KnownValue(config, key).value_or("none"); }

// For runs sharing (task, algorithm, options): names each distinct configuration by the
// parameters in which the configurations differ ("" when there is only one).
void AssignVariants(std::vector<SelectedRun>& runs) {
  std::map<std::tuple<std::string, std::string, std::optional<long long>>, std::vector<SelectedRun*>> groups;
  for (auto& run : runs) groups[{run.task, run.row.algorithm, run.row.options}].push_back(&run);
  for (auto& [key, members] : groups) {
    std::set<std::string> keys;
    for (const SelectedRun* run : members) {
      for (const auto& [path, value] : run->info.config) keys.insert(path);
    }
    // A run whose value is not known (a parameter added after it was made, of a plugin this binary
    // does not know) tells nothing apart.
    std::vector<std::string> differing;
    for (const std::string& path : keys) {
      std::set<std::string> values;
      for (const SelectedRun* run : members) {
        if (const auto value = KnownValue(run->info.config, path)) values.insert(*value);
      }
      if (values.size() > 1) differing.push_back(path);
    }
    for (SelectedRun* run : members) {
      std::string variant;
      for (const std::string& path : differing) {
        variant += (variant.empty() ? "" : ", ") + path + "=" + ValueText(run->info.config, path);
      }
      run->row.variant = variant;
    }
  }
}

void CheckUniqueSeeds(const std::vector<SelectedRun>& runs) {
  for (size_t i = 1; i < runs.size(); ++i) {
    const SelectedRun& a = runs[i - 1];
    const SelectedRun& b = runs[i];
    if (a.task == b.task && a.row == b.row && a.info.seed == b.info.seed) {
      throw UserError(fmt::format("two runs of the same experiment ({} {}, {} options) have seed {}: '{}' and '{}'; "
                                  "point the report at a folder that holds only one of them",
                                  a.row.Label(), a.task, a.row.options ? std::to_string(*a.row.options) : "no",
                                  a.info.seed, a.info.path, b.info.path));
    }
  }
}

}  // namespace

RunSelection SelectRuns(const std::string& root, const std::string& metric, bool include_incomplete) {
  const std::vector<RunInfo> found = DiscoverRuns(root);
  if (found.empty()) {
    throw UserError("no runs under '" + root +
                    "' (a run folder holds manifest.json and metrics.jsonl, as `optionher run` and `optionher sweep` "
                    "write them)");
  }
  RunSelection selection;
  std::set<std::string> logged_keys;
  size_t loaded = 0;  // runs whose metrics were read
  for (const RunInfo& info : found) {
    if (info.diverged) {
      RunMetrics metrics = LoadMetrics(root, info, metric);
      ++loaded;
      selection.diverged.push_back({info, TaskLabel(info.env), RowKey{info.algorithm, "", info.options}, std::move(metrics)});
      continue;
    }
    if (!info.complete && !include_incomplete) {
      const size_t lines = ReadCompleteLines((std::filesystem::path(root) / info.path / "metrics.jsonl").string()).size();
      selection.left_out.push_back({info.path, fmt::format("incomplete (no DONE, {} iterations logged)", lines)});
      continue;
    }
    RunMetrics metrics = LoadMetrics(root, info, metric);
    ++loaded;
    logged_keys.insert(metrics.numeric_keys.begin(), metrics.numeric_keys.end());
    if (metrics.metric.values.empty()) {
      selection.left_out.push_back({info.path, "logs no '" + metric + "'"});
      continue;
    }
    if (!info.complete) selection.incomplete_included.push_back(info.path);
    selection.runs.push_back({info, TaskLabel(info.env), RowKey{info.algorithm, "", info.options}, std::move(metrics)});
  }
  if (selection.runs.empty() && selection.diverged.empty()) {
    if (loaded == 0) {
      throw UserError(fmt::format("no completed runs under '{}': {} run(s) have no DONE marker yet (e.g. '{}'); wait "
                                  "for them to finish or pass --include-incomplete",
                                  root, selection.left_out.size(), selection.left_out.front().path));
    }
    const std::vector<std::string> known(logged_keys.begin(), logged_keys.end());
    throw UserError("no run under '" + root + "' logs the metric '" + metric + "'." + DidYouMean(metric, known) +
                    " Metrics logged: " + JoinNames(known) + ".");
  }
  // Variants are named over finished and diverged runs together, so both land in the same rows.
  const size_t finished = selection.runs.size();
  std::vector<SelectedRun> all = std::move(selection.runs);
  all.insert(all.end(), std::make_move_iterator(selection.diverged.begin()),
             std::make_move_iterator(selection.diverged.end()));
  AssignVariants(all);
  selection.runs.assign(std::make_move_iterator(all.begin()), std::make_move_iterator(all.begin() + finished));
  selection.diverged.assign(std::make_move_iterator(all.begin() + finished), std::make_move_iterator(all.end()));
  const auto order = [](const SelectedRun& a, const SelectedRun& b) {
    if (a.task != b.task) return TaskLess(a.task, b.task);
    if (!(a.row == b.row)) return RowLess(a.row, b.row);
    return a.info.seed < b.info.seed;
  };
  std::sort(selection.runs.begin(), selection.runs.end(), order);
  std::sort(selection.diverged.begin(), selection.diverged.end(), order);
  CheckUniqueSeeds(selection.runs);
  CheckUniqueSeeds(selection.diverged);
  return selection;
}

std::string RunEngine(const SelectedRun& run) {
  const auto it = run.info.config.find("env.engine");
  return it == run.info.config.end() ? "default" : JsonText(it->second);
}

std::vector<std::pair<size_t, size_t>> RowGroups(const std::vector<SelectedRun>& runs) {
  std::vector<std::pair<size_t, size_t>> groups;
  for (size_t i = 0; i < runs.size();) {
    size_t j = i;
    while (j < runs.size() && runs[j].task == runs[i].task && runs[j].row == runs[i].row) ++j;
    groups.emplace_back(i, j);
    i = j;
  }
  return groups;
}

}  // namespace optionher::report
