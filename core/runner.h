// Runs one (manifest, seed) cell into a run folder:
//
//   <out>/manifest.json     the resolved manifest of exactly this run (run.seeds = [seed])
//   <out>/provenance.json   code and library versions
//   <out>/metrics.jsonl     one JSON object per iteration, appended and flushed line by line
//   <out>/checkpoints/      the latest checkpoint (folder written, then renamed; LATEST names it)
//   <out>/summary.json      written at the end
//   <out>/DONE              written last
//
// A folder made from another manifest is refused; an unfinished one resumes with `resume`,
// truncating metrics to the checkpoint so the result equals an uninterrupted run.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/algorithm.h"
#include "core/manifest.h"

namespace optionher {

struct RunOptions {
  std::string out_dir;
  long long seed = 0;
  bool resume = false;
  bool show_progress = true;
};

struct RunOutcome {
  bool already_done = false;
  long long iterations = 0;
  nlohmann::json summary;
};

RunOutcome RunExperiment(const Manifest& manifest, const RunOptions& options);

// The resolved manifest a run folder records for (manifest, seed).
nlohmann::json RunManifestJson(const Manifest& manifest, long long seed);

// First JSON path where two resolved manifests differ in a setting that changes results ("" when
// none; run.output, run.log_every and run.checkpoint_every are ignored). A results folder whose
// recorded manifest differs is refused (run folders here, sweep folders in `optionher sweep`).
std::string ManifestDifference(const nlohmann::json& recorded, const nlohmann::json& wanted);

// Builds the learner a manifest describes (env factory, wrappers, relabel strategy, algorithm).
std::unique_ptr<Algorithm> BuildAlgorithm(const Manifest& manifest, long long seed);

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
