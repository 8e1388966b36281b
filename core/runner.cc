#include "core/runner.h"

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/progress.h"
#include "core/provenance.h"
#include "core/registry.h"

namespace optionher {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop{false};
void OnStopSignal(int) { g_stop = true; }

// Settings that change no number of the run: a folder stays "the same run" if only these differ.
Json Comparable(Json manifest) {
  manifest["run"].erase("output");
  manifest["run"].erase("log_every");
  manifest["run"].erase("checkpoint_every");
  return manifest;
}

// First JSON path where a and b differ, for the "different manifest" message.
std::string FirstDifference(const Json& a, const Json& b, const std::string& path) {
  if (a.is_number() && b.is_number()) return a == b ? "" : path;  // 3 (unsigned) equals 3 (signed)
  if (a.type() != b.type()) return path.empty() ? "(root)" : path;
  if (a.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string p = path.empty() ? k : path + "." + k;
      if (!b.contains(k)) return p;
      const std::string d = FirstDifference(v, b[k], p);
      if (!d.empty()) return d;
    }
    for (const auto& [k, v] : b.items()) {
      if (!a.contains(k)) return path.empty() ? k : path + "." + k;
    }
    return "";
  }
  if (a.is_array()) {
    if (a.size() != b.size()) return path;
    for (size_t i = 0; i < a.size(); ++i) {
      const std::string d = FirstDifference(a[i], b[i], fmt::format("{}[{}]", path, i));
      if (!d.empty()) return d;
    }
    return "";
  }
  return a == b ? "" : path;
}

std::string LatestCheckpoint(const std::string& out) {
  const std::string latest = out + "/checkpoints/LATEST";
  if (!FileExists(latest)) return "";
  std::string name = ReadFile(latest);
  while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
  const std::string dir = out + "/checkpoints/" + name;
  if (name.empty() || !fs::is_directory(dir)) {
    throw UserError("corrupt checkpoint index '" + latest + "' (names '" + name +
                    "', which is missing); delete the run folder or restore the checkpoint");
  }
  return dir;
}

void WriteCheckpoint(const Algorithm& algo, const std::string& out) {
  const std::string name = fmt::format("iter_{:06}", algo.iterations_done());
  const std::string root = out + "/checkpoints";
  const std::string tmp = root + "/.tmp_" + name;
  const std::string final_dir = root + "/" + name;
  RemoveAll(tmp);
  MakeDirs(tmp);
  algo.Save(tmp);
  RemoveAll(final_dir);
  fs::rename(tmp, final_dir);
  WriteFileAtomic(root + "/LATEST", name + "\n");
  // Keep only the newest checkpoint; LATEST already points to it.
  for (const auto& entry : fs::directory_iterator(root)) {
    if (entry.is_directory() && entry.path().filename() != name) RemoveAll(entry.path().string());
  }
}

// Rewrites metrics.jsonl keeping only iterations before `iterations_done`.
void TruncateMetrics(const std::string& path, long long iterations_done) {
  std::string kept;
  long long count = 0;
  for (const auto& line : ReadCompleteLines(path)) {
    if (line.empty()) continue;
    const Json m = Json::parse(line, nullptr, false);
    if (m.is_discarded() || !m.contains("iteration")) continue;
    if (m["iteration"].get<long long>() >= iterations_done) break;
    kept += line + "\n";
    ++count;
  }
  if (count != iterations_done && iterations_done > 0) {
    throw UserError(fmt::format("'{}' holds {} iterations but the checkpoint is at iteration {}; the run "
                                "folder is inconsistent — delete it and start again",
                                path, count, iterations_done));
  }
  WriteFileAtomic(path, kept);
}

std::string ProgressText(const Json& m, double steps_per_second) {
  std::string text;
  if (m.contains("success_paper")) text += fmt::format("success {:.2f}", m["success_paper"].get<double>());
  if (m.contains("eval_success_paper")) text += fmt::format(" | eval {:.2f}", m["eval_success_paper"].get<double>());
  text += fmt::format(" | {:.0f} env steps/s", steps_per_second);
  return text;
}

}  // namespace

bool StopRequested() { return g_stop; }

void InstallStopHandlers() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
}

bool IsTimingMetric(const std::string& key) {
  return key.rfind("time_", 0) == 0 || key == "wall_time" || key == "steps_per_second";
}

std::string ManifestDifference(const Json& recorded, const Json& wanted) {
  return FirstDifference(Comparable(recorded), Comparable(wanted), "");
}

Json RunManifestJson(const Manifest& manifest, long long seed) {
  Json m = manifest.ToJson();
  m.erase("sweep");
  m["run"]["seeds"] = Json::array({seed});
  return m;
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

double FinalMovingAverage(const std::string& metrics_path, const std::string& key, int window) {
  std::vector<double> values;
  for (const auto& line : ReadCompleteLines(metrics_path)) {
    const Json m = Json::parse(line, nullptr, false);
    if (!m.is_discarded() && m.contains(key) && m[key].is_number()) values.push_back(m[key]);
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
  const std::string manifest_path = out + "/manifest.json";
  const std::string metrics_path = out + "/metrics.jsonl";
  RunOutcome outcome;

  // 1. Decide what the folder holds before touching anything.
  std::string checkpoint;
  if (FileExists(manifest_path)) {
    const Json existing = ParseJsonText(ReadFile(manifest_path), manifest_path);
    const std::string diff = FirstDifference(Comparable(existing), Comparable(run_manifest), "");
    if (!diff.empty()) {
      throw UserError("results folder '" + out + "' was made by a different manifest (first difference at '" +
                      diff + "'); choose another --out, or delete the folder to start over");
    }
    if (FileExists(out + "/DONE")) {
      outcome.already_done = true;
      outcome.iterations = manifest.run.iterations;
      outcome.summary = ParseJsonText(ReadFile(out + "/summary.json"), out + "/summary.json");
      return outcome;
    }
    checkpoint = LatestCheckpoint(out);
    if (!options.resume) {
      throw UserError("results folder '" + out + "' holds an unfinished run" +
                      (checkpoint.empty() ? std::string(" (no checkpoint yet)") : " (checkpoint " + checkpoint + ")") +
                      "; pass --resume to continue it, or choose another --out");
    }
  } else if (fs::exists(out) && !fs::is_empty(out)) {
    throw UserError("results folder '" + out + "' exists and is not an OptionHER run folder; choose another --out");
  }

  // 2. Build the learner (and load its checkpoint) before writing anything.
  std::unique_ptr<Algorithm> algo = BuildAlgorithm(manifest, options.seed);
  if (!checkpoint.empty()) algo->Load(checkpoint);
  const long long start = algo->iterations_done();

  MakeDirs(out);
  WriteFileAtomic(manifest_path, run_manifest.dump(2) + "\n");
  WriteFileAtomic(out + "/provenance.json", Provenance().dump(2) + "\n");
  TruncateMetrics(metrics_path, start);

  // 3. Iterate.
  LineAppender metrics(metrics_path);
  ProgressLine progress(manifest.run.iterations, manifest.run.log_every, stderr);
  const auto run_start = std::chrono::steady_clock::now();
  long long steps_before = algo->env_steps();
  for (long long it = start; it < manifest.run.iterations; ++it) {
    const auto t0 = std::chrono::steady_clock::now();
    Json m = algo->Iterate();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long long steps = algo->env_steps();
    const double sps = seconds > 0 ? static_cast<double>(steps - steps_before) / seconds : 0.0;
    steps_before = steps;
    m["iteration"] = it;
    m["env_steps"] = steps;
    m["wall_time"] = seconds;
    m["steps_per_second"] = sps;
    metrics.Append(m.dump());
    if (options.show_progress) progress.Update(it + 1, ProgressText(m, sps));
    const bool last = it + 1 == manifest.run.iterations;
    const bool periodic = manifest.run.checkpoint_every > 0 && (it + 1) % manifest.run.checkpoint_every == 0;
    if (periodic || last || StopRequested()) WriteCheckpoint(*algo, out);
    if (StopRequested() && !last) {
      if (options.show_progress) progress.Finish("");
      throw RunInterrupted(fmt::format("stopped by signal after iteration {}; checkpoint written, resume with "
                                       "--resume",
                                       it + 1));
    }
  }
  if (options.show_progress) progress.Finish("");

  // 4. Summary, then DONE last.
  Json summary = {
      {"name", manifest.name},
      {"seed", options.seed},
      {"iterations", manifest.run.iterations},
      {"env_steps", algo->env_steps()},
      {"wall_time_this_session",
       std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count()},
  };
  const auto lines = ReadCompleteLines(metrics_path);
  if (!lines.empty()) summary["final"] = Json::parse(lines.back());
  for (const char* key : {"success_paper", "success_env", "eval_success_paper"}) {
    const double v = FinalMovingAverage(metrics_path, key, 20);
    if (!std::isnan(v)) summary[std::string(key) + "_window20"] = v;
  }
  WriteFileAtomic(out + "/summary.json", summary.dump(2) + "\n");
  WriteFileAtomic(out + "/DONE", "");
  outcome.iterations = manifest.run.iterations;
  outcome.summary = summary;
  return outcome;
}

}  // namespace optionher
