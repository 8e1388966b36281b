// Results trees with known numbers for the report's tests, written the way the runner writes
// them: <root>/<env>/<cell>/seed_<s>/{manifest.json, metrics.jsonl, DONE}.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace optionher::report::testing {

struct RunSpec {
  RunSpec(std::string env_name, std::string algorithm_name, std::optional<long long> option_count,
          std::vector<std::string> wrapper_names, long long run_seed, std::vector<double> success,
          std::vector<std::vector<double>> option_usage = {})
      : env(std::move(env_name)), algorithm(std::move(algorithm_name)), options(option_count),
        wrappers(std::move(wrapper_names)), seed(run_seed), values(std::move(success)),
        usage(std::move(option_usage)) {}

  std::string env;        // "FetchPush"
  std::string algorithm;  // "moc"
  std::optional<long long> options;
  std::vector<std::string> wrappers;  // "her", "2her"
  long long seed = 0;
  std::vector<double> values;              // success_paper, one per iteration
  std::vector<std::vector<double>> usage;  // option_usage per iteration; empty: not logged
  bool done = true;
  nlohmann::json extra_wrapper_params = nlohmann::json::object();  // merged into every wrapper block
  nlohmann::json extra_metrics = nlohmann::json::object();  // merged into every metrics line
  std::string status;  // summary.json "status" ("diverged"); "" writes no summary.json
};

// The run folder's path relative to the root, e.g. "FetchPush/moc-her_o2/seed_0".
std::string RunPath(const RunSpec& spec);
// Writes one run folder; returns its absolute path.
std::string WriteRun(const std::string& root, const RunSpec& spec);

// The golden tree (docs of each number in golden_test.cc): Reach and Push; MOC, MOC-HER, IOC
// with 2 options, MOC-2HER on Push only, MOC with 4 options on Reach only; 2 or 3 seeds per
// cell; one incomplete run. Read with window 2.
void WriteGoldenTree(const std::string& root);

}  // namespace optionher::report::testing
