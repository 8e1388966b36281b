// How run manifests map onto the tables: row labels (MOC-HER), option counts, task columns
// (FetchPush -> Push) and the paper's orders for both.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace optionher::report {

using Json = nlohmann::json;

// One table row: an algorithm with its hindsight wrapper, a number of options, and, only when
// runs of one task share that label but differ in configuration, what tells them apart.
struct RowKey {
  std::string algorithm;  // "MOC", "MOC-HER", "IOC-2HER"
  std::string variant;    // "" or e.g. "wrappers.2her.cr=0.2"
  std::optional<long long> options;

  std::string Label() const;  // "MOC-2HER" or "MOC-2HER [wrappers.2her.cr=0.2]" (without the options)
  bool operator==(const RowKey& o) const;
};
// The paper's row order: algorithm (IOC before MOC; plain, then -HER, then -2HER), variant
// (numbers compared as numbers), options ascending.
bool RowLess(const RowKey& a, const RowKey& b);

// "moc" with a "her" wrapper -> "MOC-HER"; each wrapper adds "-" + its name upper-cased.
std::string AlgorithmLabel(const Json& manifest);
// algorithm.options, or nullopt for an algorithm without options.
std::optional<long long> OptionsCount(const Json& manifest);

// Column label of an env: "FetchPickAndPlace" -> "PickAndPlace"; other names stay as they are.
std::string TaskLabel(const std::string& env_name);
// Reach, Push, Slide, PickAndPlace first (the paper's order), then other tasks alphabetically.
bool TaskLess(const std::string& a, const std::string& b);

// What must agree between the seeds of one table cell: the manifest without name, description,
// run.seeds and run.output, flattened to "path" -> value. Wrappers are keyed by name
// ("wrappers.2her.cr"), the paths `--set` takes.
std::map<std::string, Json> ComparableConfig(const Json& manifest);

// "a < b" comparing digit runs as numbers, so "k=4" sorts before "k=12".
bool NaturalLess(const std::string& a, const std::string& b);

}  // namespace optionher::report
