// JSON experiment manifests: parsing, complete validation before anything is built, `--set`
// overrides, the resolved form (every default filled in) and sweep-grid expansion.
// The format is documented in docs/MANIFESTS.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json_text.h"
#include "core/params.h"

namespace optionher {

// A plugin named in a manifest, with its resolved parameters.
struct PluginRef {
  std::string name;
  Json params = Json::object();
};

struct RunSettings {
  long long iterations = 0;
  std::vector<long long> seeds;
  std::string output;
  long long checkpoint_every = 0;  // 0: only the final checkpoint
  long long eval_every = 0;        // 0: no separate evaluation
  long long eval_episodes = 0;
  long long log_every = 0;         // plain progress line period when not on a terminal
  // A run folder (or a folder of seed_<s> run folders) whose latest checkpoint's learner state
  // this run starts from, in this manifest's env (Algorithm::LoadLearnerState); "" for none.
  std::string init_from;
};

struct Manifest {
  std::string name;
  std::string description;
  PluginRef env;
  PluginRef algorithm;
  std::vector<PluginRef> wrappers;
  std::optional<PluginRef> relabel;
  RunSettings run;
  Json sweep = Json::object();  // validated sweep block ({} when absent)

  // The resolved manifest: the same shape a user writes, with every default filled in.
  Json ToJson() const;
};

// Schema of the "run" block (shared with docs and `list`).
const Schema& RunSchema();

// Validates a raw manifest completely and resolves it. Throws ValidationError naming the JSON
// path of the problem and what is allowed there; with several problems, ValidationErrors listing
// every one, sorted by path (core/errors.h).
Manifest ResolveManifest(const Json& raw);

// Applies "path=value" to a raw manifest. The value is parsed as JSON when it parses, else taken
// as a string. Paths are dotted: "algorithm.options", "run.iterations", "wrappers.her.k"
// (a wrapper by name) or "wrappers.0.k" (by index).
void ApplySet(Json& raw, const std::string& assignment);
void SetPath(Json& raw, const std::string& path, const Json& value);

// One configuration of a sweep (seeds are expanded by the sweep runner from run.seeds).
struct SweepCell {
  std::string id;          // readable and filesystem-safe, e.g. "MOC-HER__options=2"
  Json raw;                // the manifest with this cell's assignments applied, "sweep" removed
  Json assignments = Json::object();  // path -> value that define the cell
};

// Expands sweep.variants × sweep.grid (a manifest without a sweep gives one cell, id "default").
// Every cell is validated; errors name the cell.
std::vector<SweepCell> ExpandSweep(const Json& raw);

}  // namespace optionher
