// Runs one (manifest, seed) cell into a run folder:
//
//   <out>/run.lock          flock'ed for the whole run: one writer per folder (core/folder_lock.h)
//   <out>/manifest.json     the resolved manifest of exactly this run (run.seeds = [seed])
//   <out>/provenance.json   code and library versions, and every deliberate change (below)
//   <out>/metrics.jsonl     one JSON object per iteration, appended and flushed line by line
//   <out>/checkpoints/      the latest checkpoint (folder written, then renamed; LATEST names it),
//                           with run.json recording what it belongs to (core/run_folder.h)
//   <out>/summary.json      written at the end: "status" is "completed" or "diverged"
//   <out>/DONE              written last, recording the hashes of summary and metrics
//
// A folder made from another manifest is refused; an unfinished one resumes with `resume`, after
// checking that its checkpoint belongs to this seed and manifest and that metrics.jsonl holds
// what the run wrote up to it (later lines are cut, so the result equals an uninterrupted run).
//
// A learner that throws DivergenceError, or returns a non-finite metric, ends the run at that
// iteration with status "diverged": that iteration's metrics line is not written and no
// checkpoint is taken, so the last finite checkpoint stays. Resuming such a run with a changed
// algorithm parameter (`--resume --set algorithm.X=...`) continues from that checkpoint; the change
// is recorded in provenance.json and summary.json. Any other difference is still refused.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/algorithm.h"
#include "core/manifest.h"
#include "core/run_folder.h"

namespace optionher {

// Exit code of `optionher run` when a run diverged (docs/METRICS.md).
constexpr int kExitDiverged = 3;

struct RunOptions {
  std::string out_dir;
  long long seed = 0;
  bool resume = false;
  bool show_progress = true;
  // Parameter paths given with --set: on resume, a recorded manifest may differ from this one in
  // algorithm parameters under these paths (a deliberate change), and nowhere else.
  std::vector<std::string> requested_changes;
  // Started by a sweep (which holds the sweep folder's lock); otherwise a run into a sweep's cell
  // takes that lock too, so it never runs beside the sweep.
  bool started_by_sweep = false;
};

struct RunOutcome {
  bool already_done = false;
  bool diverged = false;
  long long iterations = 0;  // iterations completed
  nlohmann::json summary;
};

RunOutcome RunExperiment(const Manifest& manifest, const RunOptions& options);

// The resolved manifest a run folder records for (manifest, seed).
nlohmann::json RunManifestJson(const Manifest& manifest, long long seed);

// A fresh env as the manifest's env block describes it.
std::unique_ptr<GoalEnv> BuildEnv(const Manifest& manifest);
// Builds the learner a manifest describes (env factory, wrappers, relabel strategy, algorithm).
std::unique_ptr<Algorithm> BuildAlgorithm(const Manifest& manifest, long long seed);
// The same from a raw manifest, validated first (throws its UserError): how tests and benchmarks
// build a learner, e.g. {"name": "t", "env": "ToyPush", "algorithm": {"name": "moc", "horizon": 23}}.
std::unique_ptr<Algorithm> BuildAlgorithm(const nlohmann::json& raw_manifest, long long seed);

// Builds every plugin of `manifest` once and discards them, so that the checks plugins make when
// they are built (e.g. a Fetch env's substeps × dt) run before anything is written. Throws the
// plugin's UserError.
void CheckPluginsBuild(const Manifest& manifest);
// CheckPluginsBuild for every cell of a sweep; errors name the cell (not for a single "default").
void CheckCellsBuild(const std::vector<SweepCell>& cells);

// A results folder made before a plugin parameter existed does not record it: true when `path`
// ("env.arm_max_pan") is such a parameter and `wanted` asks for the value the folder ran with
// (its legacy value, else its default), so the difference is the same run spelt out. `ran_with`
// is set to that value whenever the recorded manifest predates the parameter.
bool PredatesParameter(const nlohmann::json& recorded, const nlohmann::json& wanted, const std::string& path,
                       std::string* ran_with);

// Metric keys that measure time, not learning: excluded when runs are compared for determinism.
bool IsTimingMetric(const std::string& key);

// Moving average of the last `window` values of `key` in a metrics file (the paper's smoothing).
double FinalMovingAverage(const std::string& metrics_path, const std::string& key, int window);

// Set by SIGINT/SIGTERM: the runner checkpoints after the current iteration and stops.
bool StopRequested();
void InstallStopHandlers();

// Thrown when a stop signal ended a run early (after its checkpoint was written).
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace optionher
