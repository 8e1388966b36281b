// Reading a results tree: every run folder (manifest.json + metrics.jsonl, as the runner writes
// them) found recursively under a root, whatever sweeps put them there.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace optionher::report {

struct RunInfo {
  std::string path;  // relative to the root, e.g. "push/MOC-HER__options=2/seed_0"
  std::string env;   // env.name, e.g. "FetchPush"
  std::string algorithm;  // row label, e.g. "MOC-HER"
  std::optional<long long> options;
  long long seed = 0;
  bool complete = false;  // DONE is present
  // summary.json says "status": "diverged" (the learner stopped on a non-finite value); a run
  // without summary.json or without that field counts as not diverged.
  bool diverged = false;
  // ComparableConfig of the manifest the run started with: a parameter changed deliberately on a
  // resume (provenance.json "changes") keeps its value from before the change here...
  std::map<std::string, nlohmann::json> config;
  // ...and the change is listed, e.g. "algorithm.ppo_dual_clip=3.0 from iteration 220".
  std::vector<std::string> resumed_with;
};

// One metric over a run: the iterations that logged it and the values they logged.
struct Series {
  std::vector<long long> iterations;
  std::vector<double> values;
};

struct RunMetrics {
  Series metric;                      // the metric being reported
  std::vector<Series> option_usage;   // one series per option; empty when the run logs none
  std::vector<std::string> numeric_keys;  // the scalar keys of the first line, for error messages
};

// Every run folder under `root`, sorted by path; folders below a run folder are not searched.
// Throws UserError when `root` is not a folder or a manifest is unreadable or incomplete.
std::vector<RunInfo> DiscoverRuns(const std::string& root);

// Reads `metric` and option_usage from a run's metrics.jsonl. A value of null counts as not
// logged. Throws UserError naming the file and line for a corrupt line, a line without
// "iteration", a non-numeric value, or option_usage arrays of changing length.
RunMetrics LoadMetrics(const std::string& root, const RunInfo& run, const std::string& metric);

}  // namespace optionher::report
