#include "analysis/report/testing/synthetic_tree.h"

#include <filesystem>
#include <fstream>

namespace optionher::report::testing {

using Json = nlohmann::json;

std::string RunPath(const RunSpec& spec) {
  std::string cell = spec.algorithm;
  for (const std::string& w : spec.wrappers) cell += "-" + w;
  if (spec.options) cell += "_o" + std::to_string(*spec.options);
  return spec.env + "/" + cell + "/seed_" + std::to_string(spec.seed);
}

std::string WriteRun(const std::string& root, const RunSpec& spec) {
  const std::filesystem::path dir = std::filesystem::path(root) / RunPath(spec);
  std::filesystem::create_directories(dir);
  Json algorithm = {{"name", spec.algorithm}, {"lr", 0.0001}};
  if (spec.options) algorithm["options"] = *spec.options;
  Json wrappers = Json::array();
  for (const std::string& w : spec.wrappers) {
    Json block = spec.extra_wrapper_params;
    block["name"] = w;
    block["k"] = 4;
    wrappers.push_back(block);
  }
  const Json manifest = {{"name", "synthetic_" + spec.env},
                         {"description", ""},
                         {"env", {{"name", spec.env}}},
                         {"algorithm", algorithm},
                         {"wrappers", wrappers},
                         {"relabel", spec.wrappers.empty() ? Json() : Json({{"name", "future_paper"}})},
                         {"run", {{"iterations", spec.values.size()}, {"seeds", {spec.seed}},
                                  {"output", "results/synthetic_" + spec.env}}}};
  std::ofstream(dir / "manifest.json") << manifest.dump(2) << "\n";
  std::ofstream metrics(dir / "metrics.jsonl");
  for (size_t i = 0; i < spec.values.size(); ++i) {
    Json line = {{"iteration", i}, {"success_paper", spec.values[i]}, {"env_steps", 2000 * (i + 1)}};
    if (!spec.usage.empty()) line["option_usage"] = spec.usage[i];
    line.update(spec.extra_metrics);
    metrics << line.dump() << "\n";
  }
  if (spec.done) std::ofstream(dir / "DONE");
  if (!spec.status.empty()) {
    std::ofstream(dir / "summary.json") << Json{{"status", spec.status}, {"seed", spec.seed}}.dump(2) << "\n";
  }
  return dir.string();
}

void WriteGoldenTree(const std::string& root) {
  const std::vector<std::vector<double>> even = {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}};
  const std::vector<std::vector<double>> skewed = {{0.5, 0.5}, {0.75, 0.25}, {0.625, 0.375}};
  const std::vector<std::vector<double>> four = {{0.25, 0.25, 0.25, 0.25}, {0.5, 0.25, 0.125, 0.125},
                                                 {0.5, 0.125, 0.25, 0.125}};
  const std::vector<RunSpec> runs = {
      // Reach, window 2: finals are the mean of the last two values.
      {"FetchReach", "moc", 2, {}, 0, {0, 0.25, 0.5}, even},          // 0.375
      {"FetchReach", "moc", 2, {}, 1, {0, 0.5, 0.5}, skewed},         // 0.5
      {"FetchReach", "moc", 4, {}, 0, {0, 0.5, 1}, four},             // 0.75
      {"FetchReach", "moc", 4, {}, 1, {0, 0.25, 0.25}, four},         // 0.25
      {"FetchReach", "moc", 2, {"her"}, 0, {0.5, 1, 1}, even},        // 1
      {"FetchReach", "moc", 2, {"her"}, 1, {0.25, 0.75, 0.75}, skewed},  // 0.75
      {"FetchReach", "ioc", 2, {}, 0, {0, 0, 0}, {}},                 // 0
      {"FetchReach", "ioc", 2, {}, 1, {0, 0, 0.5}, {}},               // 0.25
      // Push.
      {"FetchPush", "moc", 2, {}, 0, {0, 0.125, 0.125}, even},        // 0.125
      {"FetchPush", "moc", 2, {}, 1, {0, 0, 0.25}, skewed},           // 0.125
      {"FetchPush", "moc", 2, {}, 2, {0.25, 0.25, 0.25}, even},       // 0.25
      {"FetchPush", "moc", 2, {"her"}, 0, {0, 0.5, 0.5}, even},       // 0.5
      {"FetchPush", "moc", 2, {"her"}, 1, {0.5, 0.75, 0.75}, skewed},  // 0.75
      {"FetchPush", "moc", 2, {"2her"}, 0, {0.5, 1, 1}, skewed},      // 1
      {"FetchPush", "moc", 2, {"2her"}, 1, {0.5, 0.75, 1}, even},     // 0.875
      {"FetchPush", "ioc", 2, {}, 0, {0, 0.125, 0.125}, {}},          // 0.125
      {"FetchPush", "ioc", 2, {}, 1, {0.125, 0, 0.25}, {}},           // 0.125
  };
  for (const RunSpec& run : runs) WriteRun(root, run);
  RunSpec unfinished("FetchPush", "moc", 2, {"her"}, 2, {0.5, 0.75}, skewed);  // left out
  unfinished.done = false;
  WriteRun(root, unfinished);
}

}  // namespace optionher::report::testing
