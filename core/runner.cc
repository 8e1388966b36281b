#include "core/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/checkpoints.h"
#include "core/errors.h"
#include "core/folder_lock.h"
#include "core/progress.h"
#include "core/provenance.h"
#include "core/registry.h"

namespace optionher {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
void OnStopSignal(int) { g_stop = true; }

constexpr const char* kLockFile = "run.lock";

// The first metric that is not a finite number (NaN and ±Inf would be written as null), or "".
std::string NonFiniteMetric(const Json& metrics) {
  for (const auto& [key, value] : metrics.items()) {
    if (value.is_null() || (value.is_number_float() && !std::isfinite(value.get<double>()))) return key;
    if (value.is_array()) {
      for (const Json& element : value) {
        if (element.is_null() || (element.is_number_float() && !std::isfinite(element.get<double>()))) return key;
      }
    }
  }
  return "";
}

// summary.json's `divergence`: what stopped the run, with every finite reading under its key.
Json DivergenceRecord(const DivergenceError& e) {
  Json record = {{"quantity", e.quantity()}, {"advice", e.advice()}, {"message", e.what()}};
  for (const DivergenceReading& r : e.readings()) {
    if (std::isfinite(r.value)) record[r.key] = r.value;
  }
  return record;
}

// A --set path may change a recorded run on resume only inside the learner's parameters (the
// switches a divergence message names); the env, the hindsight setup and the run settings define
// which run it is.
bool IsDeliberateChange(const std::string& difference, const std::vector<std::string>& requested) {
  if (difference.rfind("algorithm.", 0) != 0 || difference == "algorithm.name") return false;
  for (const std::string& path : requested) {
    if (difference == path || difference.rfind(path + ".", 0) == 0 || difference.rfind(path + "[", 0) == 0) {
      return true;
    }
  }
  return false;
}

// Where the folder's recorded manifest differs from the one given: empty, or only deliberate
// changes on resume. Any other difference is refused.
std::vector<std::string> AcceptedDifferences(const Json& recorded, const Json& wanted, const RunOptions& options,
                                             const std::string& manifest_path) {
  std::vector<std::string> differences;
  try {
    differences = ManifestDifferences(recorded, wanted);
  } catch (const UserError& e) {
    throw UserError("'" + manifest_path + "' is damaged: " + e.what() + "; delete the run folder to start over");
  }
  std::vector<std::string> accepted;
  for (const std::string& d : differences) {
    std::string ran_with;
    if (PredatesParameter(recorded, wanted, d, &ran_with)) continue;  // the same run, spelt out
    const bool requested = IsDeliberateChange(d, options.requested_changes);
    if (!options.resume || !requested) {
      const std::string predates =
          ran_with.empty() ? ""
                           : fmt::format(" (the run predates that parameter and ran with {}: set it to {} in the "
                                         "manifest to continue it)",
                                         ran_with, ran_with);
      throw UserError("results folder '" + options.out_dir + "' was made by a different manifest (first difference at '" +
                      d + "'" + predates + "); " +
                      (requested ? "add --resume to continue this run with the change, or choose another --out"
                                 : "choose another --out, or delete the folder to start over"));
    }
    accepted.push_back(d);
  }
  return accepted;
}

Json ValueAt(const Json& manifest, const std::string& dotted) {
  std::string pointer;
  for (const char c : dotted) pointer += c == '.' ? '/' : c;
  try {
    const Json::json_pointer p("/" + pointer);
    return manifest.contains(p) ? manifest.at(p) : Json();
  } catch (const Json::exception&) {
    return Json();  // not a path into the manifest: nothing recorded there
  }
}

// What provenance.json records under `key` (null when nothing), to carry it over when the file
// is written again: the deliberate changes, where the run started from.
Json RecordedProvenance(const std::string& provenance_path, const std::string& key) {
  if (!fs::is_regular_file(provenance_path)) return Json();
  const Json p = Json::parse(ReadFile(provenance_path), nullptr, false);
  if (p.is_object() && p.contains(key)) return p[key];
  return Json();
}

Json RecordedChanges(const std::string& provenance_path) {
  const Json changes = RecordedProvenance(provenance_path, "changes");
  return changes.is_array() ? changes : Json::array();
}

// The run a run.init_from names: its folder (`init_from` itself, or its seed_<seed> folder), its
// latest checkpoint and the metrics lines written up to it, all checked as a resume checks them.
struct InitSource {
  std::string dir;
  Checkpoint checkpoint;
  std::string metrics_prefix;
  Json manifest;
};

InitSource FindInitSource(const std::string& init_from, long long seed) {
  const auto fail = [&](const std::string& why) { return UserError("run.init_from '" + init_from + "': " + why); };
  std::error_code ec;
  if (!fs::is_directory(init_from, ec)) throw fail("no such folder");
  InitSource source;
  source.dir = init_from;
  const std::string seed_dir = fmt::format("{}/seed_{}", init_from, seed);
  if (!fs::exists(init_from + "/manifest.json", ec) && fs::is_directory(seed_dir, ec)) source.dir = seed_dir;
  if (!fs::exists(source.dir + "/manifest.json", ec)) {
    throw fail(fmt::format("neither a run folder (no manifest.json) nor a folder holding seed_{}", seed));
  }
  // Read while no run writes it.
  const FolderLock lock(source.dir + "/" + kLockFile, FolderLock::Describe("optionher run (reading run.init_from)"),
                        "run folder '" + source.dir + "'", "wait for its run to end");
  try {
    const std::optional<Checkpoint> checkpoint = FindCheckpoint(source.dir);
    if (!checkpoint) throw UserError("run folder '" + source.dir + "' has no checkpoint yet");
    source.checkpoint = *checkpoint;
    source.manifest = ParseJsonText(ReadFile(source.dir + "/manifest.json"), source.dir + "/manifest.json");
    if (ManifestHash(source.manifest) != checkpoint->record.manifest_hash) {
      throw UserError("its checkpoint belongs to another manifest than its manifest.json");
    }
    source.metrics_prefix = VerifiedMetricsPrefix(source.dir + "/metrics.jsonl", checkpoint->record);
  } catch (const UserError& e) {
    throw fail(e.what());
  }
  if (source.checkpoint.record.seed != seed) {
    throw fail(fmt::format("'{}' is a run of seed {}, not of this run's seed {}", source.dir,
                           source.checkpoint.record.seed, seed));
  }
  return source;
}

std::string ProgressText(const Json& m, double steps_per_second) {
  std::string text;
  if (m.contains("success_paper") && m["success_paper"].is_number()) {
    text += fmt::format("success {:.2f}", m["success_paper"].get<double>());
  }
  if (m.contains("eval_success_paper") && m["eval_success_paper"].is_number()) {
    text += fmt::format(" | eval {:.2f}", m["eval_success_paper"].get<double>());
  }
  text += fmt::format(" | {:.0f} env steps/s", steps_per_second);
  return text;
}

// Removes a run folder this call created if it ends before the run has written anything.
class CreatedFolder {
 public:
  explicit CreatedFolder(const std::string& dir) : dir_(dir), created_(!fs::exists(dir)) {}
  void Keep() { created_ = false; }
  ~CreatedFolder() {
    if (created_) RemoveAll(dir_);
  }

 private:
  std::string dir_;
  bool created_;
};

// Whether `dir` holds anything but the lock file of a run that never started.
bool HoldsFiles(const std::string& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().filename() != kLockFile) return true;
  }
  return false;
}

}  // namespace

bool PredatesParameter(const Json& recorded, const Json& wanted, const std::string& path, std::string* ran_with) {
  const size_t dot = path.find('.');
  if (dot == std::string::npos) return false;
  const std::string block = path.substr(0, dot), key = path.substr(dot + 1);
  if (block != "env" && block != "algorithm" && block != "relabel") return false;
  const auto recorded_block = recorded.find(block), wanted_block = wanted.find(block);
  if (recorded_block == recorded.end() || wanted_block == wanted.end() || !recorded_block->is_object() ||
      !wanted_block->is_object() || recorded_block->contains(key) || !wanted_block->contains(key) ||
      !wanted_block->contains("name") || !(*wanted_block)["name"].is_string()) {
    return false;
  }
  const auto value = Catalogue::Get().UnrecordedValue(
      block, (*wanted_block)["name"].get<std::string>(), key, [&](const std::string& param) -> std::optional<Json> {
        if (!recorded_block->contains(param)) return std::nullopt;
        return (*recorded_block)[param];
      });
  if (!value) return false;
  *ran_with = value->dump();
  return (*wanted_block)[key] == *value;
}

bool StopRequested() { return g_stop; }

void InstallStopHandlers() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool IsTimingMetric(const std::string& key) {
  return key.rfind("time_", 0) == 0 || key == "wall_time" || key == "steps_per_second";
}

Json RunManifestJson(const Manifest& manifest, long long seed) {
  Json m = manifest.ToJson();
  m.erase("sweep");
  m["run"]["seeds"] = Json::array({seed});
  return m;
}

std::unique_ptr<GoalEnv> BuildEnv(const Manifest& manifest) {
  return Registry<GoalEnv>::Get().Find(manifest.env.name).factory(Params(manifest.env.params));
}

std::unique_ptr<Algorithm> BuildAlgorithm(const Manifest& manifest, long long seed) {
  const auto& env_entry = Registry<GoalEnv>::Get().Find(manifest.env.name);
  const Params env_params(manifest.env.params);
  AlgorithmContext ctx;
  ctx.make_env = [factory = env_entry.factory, env_params] { return factory(env_params); };
  ctx.env_spec = ctx.make_env()->spec();
  for (const auto& w : manifest.wrappers) {
    ctx.wrappers.push_back(Registry<Wrapper>::Get().Find(w.name).factory(Params(w.params), ctx.env_spec));
  }
  if (manifest.relabel) {
    ctx.relabel = Registry<RelabelStrategy>::Get().Find(manifest.relabel->name).factory(Params(manifest.relabel->params));
  }
  ctx.seed = static_cast<uint64_t>(seed);
  ctx.eval_every = static_cast<int>(manifest.run.eval_every);
  ctx.eval_episodes = static_cast<int>(manifest.run.eval_episodes);
  const auto& algo_entry = Registry<Algorithm>::Get().Find(manifest.algorithm.name);
  return algo_entry.factory(Params(manifest.algorithm.params), std::move(ctx));
}

std::unique_ptr<Algorithm> BuildAlgorithm(const Json& raw_manifest, long long seed) {
  return BuildAlgorithm(ResolveManifest(raw_manifest), seed);
}

void CheckPluginsBuild(const Manifest& manifest) { BuildAlgorithm(manifest, 0); }

void CheckCellsBuild(const std::vector<SweepCell>& cells) {
  for (const SweepCell& cell : cells) {
    try {
      CheckPluginsBuild(ResolveManifest(cell.raw));
    } catch (const UserError& e) {
      if (cells.size() == 1 && cell.id == "default") throw;
      throw UserError("sweep cell '" + cell.id + "': " + e.what());
    }
  }
}

double FinalMovingAverage(const std::string& metrics_path, const std::string& key, int window) {
  std::vector<double> values;
  for (const auto& line : ReadCompleteLines(metrics_path)) {
    const Json m = Json::parse(line, nullptr, false);
    if (!m.is_discarded() && m.is_object() && m.contains(key) && m[key].is_number()) values.push_back(m[key]);
  }
  if (values.empty()) return std::nan("");
  const size_t n = std::min<size_t>(values.size(), static_cast<size_t>(window));
  double s = 0.0;
  for (size_t i = values.size() - n; i < values.size(); ++i) s += values[i];
  return s / static_cast<double>(n);
}

RunOutcome RunExperiment(const Manifest& manifest, const RunOptions& options) {
  const std::string out = options.out_dir;
  const Json run_manifest = RunManifestJson(manifest, options.seed);
  // What the folder records and its checkpoints are hashed by: this manifest, unless the folder's
  // own one differs only by parameters its run predates, which stays as it was.
  Json folder_manifest = run_manifest;
  const std::string manifest_path = out + "/manifest.json";
  const std::string metrics_path = out + "/metrics.jsonl";
  const std::string summary_path = out + "/summary.json";
  RunOutcome outcome;

  // 1. Refuse what is plainly not this run's folder before touching anything.
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw UserError("results folder '" + out + "' is a file, not a folder; choose another --out");
  }
  if (fs::exists(out, ec) && !fs::exists(manifest_path, ec) && HoldsFiles(out)) {
    throw UserError("results folder '" + out + "' exists and is not an OptionHER run folder; choose another --out");
  }

  // 2. One writer per folder: a run into a sweep's cell also takes the sweep's lock, then the
  //    run's own lock is held until the run ends.
  std::optional<FolderLock> sweep_lock;
  const fs::path cell_dir = fs::path(out).parent_path();
  if (!options.started_by_sweep && !cell_dir.empty() && fs::exists(cell_dir / "cell.json", ec) &&
      fs::exists(cell_dir.parent_path() / "sweep.json", ec)) {
    const std::string sweep_dir = cell_dir.parent_path().string();
    sweep_lock.emplace(sweep_dir + "/sweep.lock", FolderLock::Describe("optionher run --out " + out),
                       "the sweep folder '" + sweep_dir + "' of this run",
                       "wait for the sweep to end, or run the same `optionher sweep` again to resume its cells");
  }
  CreatedFolder created(out);
  MakeDirs(out);
  const FolderLock lock(out + "/" + kLockFile, FolderLock::Describe("optionher run --out " + out),
                        "run folder '" + out + "'", "wait for it to end, or choose another --out");
  RemoveStaleTemporaries(out);

  // 3. Decide what the folder holds.
  std::optional<Checkpoint> checkpoint;
  bool continues_diverged = false;
  Json changes = RecordedChanges(out + "/provenance.json");
  Json new_changes = Json::array();
  if (fs::exists(manifest_path, ec)) {
    const Json existing = ParseJsonText(ReadFile(manifest_path), manifest_path);
    const std::vector<std::string> differences = AcceptedDifferences(existing, run_manifest, options, manifest_path);
    if (differences.empty()) folder_manifest = existing;
    if (!differences.empty()) {
      for (const std::string& path : options.requested_changes) {
        const Json from = ValueAt(existing, path), to = ValueAt(run_manifest, path);
        if (from != to) new_changes.push_back({{"path", path}, {"from", from}, {"to", to}});
      }
    }
    const std::string identity = ManifestHash(existing);
    if (FileExists(out + "/DONE")) {
      const RunFolderState state = InspectRunFolder(out);
      if (state.status == RunStatus::kDamaged) {
        throw UserError("run folder '" + out + "' has a DONE marker that cannot be trusted: " + state.problem +
                        "; delete the folder and run again");
      }
      if (differences.empty() || state.status == RunStatus::kCompleted) {
        if (!differences.empty()) {
          throw UserError("results folder '" + out + "' was made by a different manifest (first difference at '" +
                          differences.front() + "') and its run is complete: a changed setting makes another run, so "
                          "choose another --out");
        }
        outcome.already_done = true;
        outcome.diverged = state.status == RunStatus::kDiverged;
        outcome.summary = state.summary;
        outcome.iterations = state.summary.value("iterations", 0LL);
        created.Keep();
        return outcome;
      }
      continues_diverged = true;  // continued deliberately: once it starts, it is no longer finished
    }
    checkpoint = FindCheckpoint(out);
    if (!options.resume) {
      throw UserError("results folder '" + out + "' holds an unfinished run" +
                      (checkpoint ? " (checkpoint " + checkpoint->dir + ")" : std::string(" (no checkpoint yet)")) +
                      "; pass --resume to continue it, or choose another --out");
    }
    if (checkpoint) {
      if (checkpoint->record.seed != options.seed) {
        throw UserError(fmt::format("checkpoint '{}' belongs to seed {}, not to this run's seed {}: it was copied in "
                                    "from another run; delete the run folder and start again",
                                    checkpoint->dir, checkpoint->record.seed, options.seed));
      }
      if (checkpoint->record.manifest_hash != identity) {
        throw UserError("checkpoint '" + checkpoint->dir +
                        "' belongs to another manifest than the folder's manifest.json (another cell or run); "
                        "delete the run folder and start again");
      }
    }
  }

  // 4. Build the learner (and load its checkpoint, or the learner state of the run it starts
  //    from), then check the metrics it continues.
  std::unique_ptr<Algorithm> algo = BuildAlgorithm(manifest, options.seed);
  CheckpointRecord position;  // where the run stands: iteration and metrics written so far
  position.seed = options.seed;
  position.manifest_hash = ManifestHash(folder_manifest);
  position.metrics_hash = HashOf("");
  std::optional<long long> last_checkpoint;
  Json init_from = RecordedProvenance(out + "/provenance.json", "init_from");
  std::string initial_metrics;
  const bool adopts = !checkpoint && !manifest.run.init_from.empty();
  if (adopts) {
    const InitSource source = FindInitSource(manifest.run.init_from, options.seed);
    const CheckpointRecord& record = source.checkpoint.record;
    try {
      if (!algo->LoadLearnerState(source.checkpoint.dir)) {
        throw UserError("the '" + manifest.algorithm.name + "' learner cannot start from another run's state");
      }
    } catch (const UserError& e) {
      throw UserError("run.init_from '" + manifest.run.init_from + "': " + e.what());
    }
    if (algo->iterations_done() != record.iteration) {
      throw UserError(fmt::format("run.init_from '{}': checkpoint '{}' records iteration {} but its learner state is "
                                  "at iteration {}",
                                  manifest.run.init_from, source.checkpoint.dir, record.iteration,
                                  algo->iterations_done()));
    }
    if (record.iteration >= manifest.run.iterations) {
      throw UserError(fmt::format("run.init_from '{}': its checkpoint is at iteration {}, and run.iterations is {}: "
                                  "nothing is left to run",
                                  manifest.run.init_from, record.iteration, manifest.run.iterations));
    }
    std::vector<std::string> differences = ManifestDifferences(source.manifest, run_manifest);
    differences.erase(std::remove(differences.begin(), differences.end(), "run.init_from"), differences.end());
    init_from = {{"run", fs::absolute(source.dir).lexically_normal().string()},
                 {"iteration", record.iteration},
                 {"checkpoint_state_hash", record.state_hash},
                 {"metrics_hash", record.metrics_hash},
                 {"differences", differences}};
    initial_metrics = source.metrics_prefix;
    position.iteration = record.iteration;
    position.metrics_lines = record.metrics_lines;
    position.metrics_bytes = record.metrics_bytes;
    position.metrics_hash = record.metrics_hash;
  }
  if (checkpoint) {
    algo->Load(checkpoint->dir);
    if (algo->iterations_done() != checkpoint->record.iteration) {
      throw UserError(fmt::format("checkpoint '{}' records iteration {} but its learner state is at iteration {}; "
                                  "delete the run folder and start again",
                                  checkpoint->dir, checkpoint->record.iteration, algo->iterations_done()));
    }
    RestoreMetricsPrefix(metrics_path, checkpoint->record);
    position.iteration = checkpoint->record.iteration;
    position.metrics_lines = checkpoint->record.metrics_lines;
    position.metrics_bytes = checkpoint->record.metrics_bytes;
    position.metrics_hash = checkpoint->record.metrics_hash;
    last_checkpoint = position.iteration;
  }
  ContentHash metrics_hash;
  if (checkpoint) metrics_hash.Update(ReadFile(metrics_path));
  metrics_hash.Update(initial_metrics);
  const long long start = algo->iterations_done();
  for (Json& change : new_changes) change["iteration"] = start;
  for (const Json& change : new_changes) changes.push_back(change);

  if (continues_diverged) {
    RemoveAll(out + "/DONE");  // DONE first: a folder never claims a summary it no longer has
    RemoveAll(summary_path);
  }
  WriteFileAtomic(manifest_path, folder_manifest.dump(2) + "\n");
  created.Keep();
  Json provenance = Provenance();
  if (!changes.empty()) provenance["changes"] = changes;
  if (!init_from.is_null()) provenance["init_from"] = init_from;
  WriteFileAtomic(out + "/provenance.json", provenance.dump(2) + "\n");
  if (!checkpoint) WriteFileAtomic(metrics_path, initial_metrics);
  // A run started from another's state is checkpointed at once: from here on it resumes from its
  // own checkpoints, whatever later happens to the run it started from.
  if (adopts) {
    WriteCheckpoint(*algo, out, position);
    last_checkpoint = position.iteration;
  }

  // 5. Iterate.
  LineAppender metrics(metrics_path);
  ProgressLine progress(manifest.run.iterations, manifest.run.log_every, stderr);
  const auto run_start = std::chrono::steady_clock::now();
  long long steps_before = algo->env_steps();
  std::optional<Json> divergence;
  long long it = start;
  for (; it < manifest.run.iterations; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    Json m;
    try {
      m = algo->Iterate();
    } catch (const DivergenceError& e) {
      divergence = DivergenceRecord(e);
      break;
    }
    if (const std::string bad = NonFiniteMetric(m); !bad.empty()) {
      std::vector<DivergenceReading> readings;
      if (m.contains("max_log_ratio") && m["max_log_ratio"].is_number()) {
        readings.push_back(LogImportanceRatioReading(m["max_log_ratio"].get<double>()));
      }
      divergence = DivergenceRecord(DivergenceError(static_cast<int>(it), "metric '" + bad + "'", readings, ""));
      break;
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long long steps = algo->env_steps();
    const double sps = seconds > 0 ? static_cast<double>(steps - steps_before) / seconds : 0.0;
    steps_before = steps;
    m["iteration"] = it;
    m["env_steps"] = steps;
    m["wall_time"] = seconds;
    m["steps_per_second"] = sps;
    const std::string line = m.dump();
    metrics.Append(line);
    metrics_hash.Update(line + "\n");
    position.iteration = it + 1;
    position.metrics_lines += 1;
    position.metrics_bytes += static_cast<long long>(line.size()) + 1;
    position.metrics_hash = metrics_hash.Hex();
    if (options.show_progress) progress.Update(it + 1, ProgressText(m, sps));
    const bool last = it + 1 == manifest.run.iterations;
    const bool periodic = manifest.run.checkpoint_every > 0 && (it + 1) % manifest.run.checkpoint_every == 0;
    if (periodic || last || StopRequested()) {
      WriteCheckpoint(*algo, out, position);
      last_checkpoint = it + 1;
    }
    if (StopRequested() && !last) {
      if (options.show_progress) progress.Finish("");
      throw RunInterrupted(fmt::format("stopped by signal after iteration {}; checkpoint written, resume with "
                                       "--resume",
                                       it + 1));
    }
  }
  if (options.show_progress) progress.Finish("");

  // 6. Summary, then DONE last.
  const bool diverged = divergence.has_value();
  Json summary = {
      {"name", manifest.name},
      {"seed", options.seed},
      {"status", diverged ? "diverged" : "completed"},
      {"iterations", it},
      {"iterations_planned", manifest.run.iterations},
      {"env_steps", algo->env_steps()},
      {"wall_time_this_session", std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count()},
  };
  if (diverged) {
    (*divergence)["iteration"] = it;
    (*divergence)["resume_from"] = last_checkpoint ? Json(*last_checkpoint) : Json();
    summary["divergence"] = *divergence;
  }
  if (!changes.empty()) summary["changes"] = changes;
  if (!init_from.is_null()) summary["init_from"] = init_from;
  const auto lines = ReadCompleteLines(metrics_path);
  if (!lines.empty()) summary["final"] = Json::parse(lines.back());
  for (const char* key : {"success_paper", "success_env", "eval_success_paper"}) {
    const double v = FinalMovingAverage(metrics_path, key, 20);
    if (!std::isnan(v)) summary[std::string(key) + "_window20"] = v;
  }
  WriteFileAtomic(summary_path, summary.dump(2) + "\n");
  WriteDone(out, summary["status"]);
  outcome.iterations = it;
  outcome.diverged = diverged;
  outcome.summary = summary;
  return outcome;
}

}  // namespace optionher
