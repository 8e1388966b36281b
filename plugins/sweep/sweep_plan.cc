#include "plugins/sweep/sweep_plan.h"

#include <algorithm>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/manifest.h"
#include "core/run_folder.h"
#include "core/runner.h"

namespace optionher {

namespace fs = std::filesystem;

namespace {

// The folder's record with the seeds of `manifest` added after its own: more seeds make more runs
// of the same cells, and no run depends on the list (each records only its own seed).
Json WithSeedsOf(Json record, const Json& manifest) {
  Json& seeds = record["run"]["seeds"];
  for (const Json& seed : manifest["run"]["seeds"]) {
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
  }
  return record;
}

// The first difference between two recorded manifests that is not a parameter the recorded one
// predates and is asked for at the value it ran with ("" when none).
std::string RealDifference(const Json& recorded, const Json& wanted, std::string* ran_with) {
  for (const std::string& diff : ManifestDifferences(recorded, wanted)) {
    std::string predates;
    if (PredatesParameter(recorded, wanted, diff, &predates)) continue;
    *ran_with = predates;
    return diff;
  }
  return "";
}

// True when the folder holds exactly the cells of `configs` and each recorded cell.json is that
// cell's manifest (other seeds and parameters the cell predates aside).
bool SameCells(const std::string& dir, const std::vector<SweepConfig>& configs) {
  size_t recorded_cells = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory() && FileExists(entry.path().string() + "/cell.json")) ++recorded_cells;
  }
  if (recorded_cells != configs.size()) return false;
  for (const SweepConfig& config : configs) {
    const std::string cell = dir + "/" + config.id + "/cell.json";
    if (!FileExists(cell)) return false;
    Json recorded = LoadJsonFile(cell);
    if (recorded.contains("run") && recorded["run"].is_object()) recorded["run"]["seeds"] = config.manifest["run"]["seeds"];
    std::string ignored;
    if (!RealDifference(recorded, config.manifest, &ignored).empty()) return false;
  }
  return true;
}

// Refuses a folder that was made from another manifest, or that is not a sweep folder at all,
// before anything in it is touched. A manifest that only lists other seeds is the same sweep; so
// is one that spells out, for parameters added since the folder was made, the values its runs ran
// with — at the top (the record) or in a variant (then every cell's own record must agree).
void CheckSweepFolder(const std::string& dir, const Json& manifest, const std::vector<SweepConfig>& configs) {
  const std::string record = dir + "/sweep.json";
  if (FileExists(record)) {
    Json recorded = LoadJsonFile(record);
    if (recorded.contains("run") && recorded["run"].is_object()) recorded["run"]["seeds"] = manifest["run"]["seeds"];
    std::string ran_with;
    const std::string diff = RealDifference(recorded, manifest, &ran_with);
    if (!diff.empty() && !SameCells(dir, configs)) {
      const std::string predates = ran_with.empty() ? "" : "; its runs predate that parameter and ran with " + ran_with;
      throw UserError("sweep folder '" + dir + "' was made by a different manifest (first difference at '" + diff +
                      "'" + predates + "); choose another --out, or delete the folder to start over");
    }
  } else if (fs::exists(dir) && (!fs::is_directory(dir) || !fs::is_empty(dir))) {
    throw UserError("'" + dir + "' exists and is not an OptionHER sweep folder (it has no sweep.json); " +
                    "choose another --out");
  }
}

CellState StateOf(const std::string& run_dir) {
  switch (InspectRunFolder(run_dir).status) {
    case RunStatus::kCompleted: return CellState::kDone;
    case RunStatus::kDiverged: return CellState::kDiverged;
    case RunStatus::kDamaged: return CellState::kDamaged;
    case RunStatus::kUnfinished:
    case RunStatus::kAbsent: break;
  }
  return FileExists(run_dir + "/checkpoints/LATEST") ? CellState::kResume : CellState::kStart;
}

}  // namespace

Sweep PlanSweep(const Json& raw, const std::string& dir, const std::string& binary) {
  const std::vector<SweepCell> expanded = ExpandSweep(raw);  // validates every configuration
  CheckCellsBuild(expanded);  // and what its plugins check when they are built
  const Manifest base = ResolveManifest(raw);
  Sweep sweep;
  sweep.name = base.name;
  sweep.dir = fs::absolute(dir.empty() ? base.run.output : dir).lexically_normal().string();
  while (sweep.dir.size() > 1 && sweep.dir.back() == '/') sweep.dir.pop_back();
  sweep.manifest = base.ToJson();
  sweep.manifest["run"]["output"] = sweep.dir;

  for (const SweepCell& cell : expanded) {
    const Manifest resolved = ResolveManifest(cell.raw);
    const std::string cell_dir = sweep.dir + "/" + cell.id;
    SweepConfig config{cell.id, resolved.ToJson()};
    config.manifest["run"]["output"] = cell_dir;
    for (const long long seed : resolved.run.seeds) {
      CellJob job;
      job.cell_id = cell.id;
      job.seed = seed;
      job.manifest_path = cell_dir + "/cell.json";
      job.run_dir = cell_dir + "/seed_" + std::to_string(seed);
      job.stdout_path = cell_dir + "/logs/seed_" + std::to_string(seed) + ".out";
      job.stderr_path = cell_dir + "/logs/seed_" + std::to_string(seed) + ".err";
      // --resume always: it continues an interrupted run and starts an absent one, so the same
      // command serves a first attempt, a retry, a Slurm requeue and a second sweep.
      job.command = {binary, "run", job.manifest_path, "--out", cell_dir, "--seed", std::to_string(seed),
                     "--resume", "--no-progress"};
      sweep.cells.push_back(std::move(job));
    }
    sweep.configs.push_back(std::move(config));
  }
  CheckSweepFolder(sweep.dir, sweep.manifest, sweep.configs);
  for (const CellJob& job : sweep.cells) sweep.states.push_back(StateOf(job.run_dir));
  return sweep;
}

SweepPlan PendingPlan(const Sweep& sweep) {
  SweepPlan plan{sweep.name, sweep.dir, {}};
  for (size_t i = 0; i < sweep.cells.size(); ++i) {
    if (sweep.states[i] != CellState::kDone && sweep.states[i] != CellState::kDiverged) {
      plan.jobs.push_back(sweep.cells[i]);
    }
  }
  return plan;
}

void WriteSweepFiles(const Sweep& sweep) {
  MakeDirs(sweep.dir);
  const std::string record = sweep.dir + "/sweep.json";
  if (!FileExists(record)) {
    WriteFileAtomic(record, sweep.manifest.dump(2) + "\n");
  } else {
    const Json recorded = LoadJsonFile(record);
    const Json grown = WithSeedsOf(recorded, sweep.manifest);
    if (grown != recorded) WriteFileAtomic(record, grown.dump(2) + "\n");
  }
  for (const SweepConfig& config : sweep.configs) {
    const std::string cell_dir = sweep.dir + "/" + config.id;
    WriteFileAtomic(cell_dir + "/cell.json", config.manifest.dump(2) + "\n");
    MakeDirs(cell_dir + "/logs");
  }
}

}  // namespace optionher
