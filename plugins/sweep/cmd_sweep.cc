// optionher sweep MANIFEST [--out DIR] [--jobs N] [--executor NAME] [--executor-param key=value ...]
//                          [--set path=value ...] [--dry-run]
//
// Expands the manifest's sweep grid × seeds into cells, runs every cell that is not DONE as its
// own `optionher run` process through an executor plugin, and reports the cells that failed.
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/cli/command.h"
#include "core/cli/manifest_args.h"
#include "core/cli/options.h"
#include "core/errors.h"
#include "core/executor.h"
#include "core/manifest.h"
#include "core/registry.h"
#include "core/runner.h"
#include "plugins/sweep/sweep_lock.h"
#include "plugins/sweep/sweep_plan.h"
#include "plugins/sweep/sweep_results.h"

namespace optionher {
namespace {

constexpr int kStderrTailLines = 10;
constexpr int kExitCellsFailed = 1;
constexpr int kExitInterrupted = 130;  // what `optionher run` returns when stopped by a signal

// Each cell runs this very binary, so a sweep never mixes builds.
std::string SelfPath() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

// Executor parameters from `key=value` words, typed by the executor's schema: a string parameter
// takes the text as it is (`account=1234` stays a string), others parse as JSON.
Json ExecutorParams(const Schema& schema, const std::vector<std::string>& assignments) {
  Json given = Json::object();
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UserError("--executor-param expects key=value (e.g. --executor-param time=2:00:00), got '" + a + "'");
    }
    const std::string key = a.substr(0, eq), text = a.substr(eq + 1);
    if (given.contains(key)) throw UserError("--executor-param " + key + " is given twice");
    bool is_string = false;
    for (const ParamSpec& spec : schema) is_string = is_string || (spec.name == key && spec.type == ParamType::kString);
    Json value = is_string ? Json(text) : Json::parse(text, nullptr, false);
    given[key] = value.is_discarded() ? Json(text) : value;
  }
  return given;
}

std::unique_ptr<Executor> MakeExecutor(const std::string& name, const std::vector<std::string>& assignments,
                                       std::optional<long long> jobs) {
  const auto& entry = Registry<Executor>::Get().Find(name);
  Json given = ExecutorParams(entry.info.schema, assignments);
  if (jobs) {
    if (given.contains("jobs")) throw UserError("give --jobs or --executor-param jobs=..., not both");
    given["jobs"] = *jobs;
  }
  return entry.factory(Params(ResolveParams(entry.info.schema, given, "executor")));
}

void PrintPlan(const Sweep& sweep) {
  int done = 0, diverged = 0, resume = 0, start = 0, damaged = 0;
  for (const CellState s : sweep.states) {
    done += s == CellState::kDone;
    diverged += s == CellState::kDiverged;
    resume += s == CellState::kResume;
    start += s == CellState::kStart;
    damaged += s == CellState::kDamaged;
  }
  const auto count = [](size_t n, const char* noun) { return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s"); };
  std::cerr << fmt::format("sweep '{}': {}, {} -> {}\n", sweep.name, count(sweep.configs.size(), "configuration"),
                           count(sweep.cells.size(), "cell"), sweep.dir)
            << fmt::format("  {} done already (skipped), {} to resume from a checkpoint, {} to start\n", done,
                           resume, start);
  if (diverged > 0) {
    std::cerr << fmt::format("  {} diverged already (finished with that outcome; skipped):\n", diverged)
              << DivergedReport(sweep.cells, DivergedJobs(sweep.cells));
  }
  if (damaged > 0) {
    std::cerr << fmt::format("  {} with a DONE marker that does not match the run's files (their runs will say why)\n",
                             damaged);
  }
}

int RunSweep(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string path, out, executor_name = "local";
  std::vector<std::string> sets, executor_params;
  long long jobs = 0;
  options.add_options()("manifest", po::value(&path)->required(), "manifest file")(
      "out", po::value(&out),
      "sweep folder (default: the manifest's run.output); each cell runs in <out>/<cell id>/seed_<s>")(
      "jobs", po::value(&jobs),
      "cells at a time: local worker processes (default: one per core) or the Slurm array throttle "
      "(default: none); the same as --executor-param jobs=N")(
      "executor", po::value(&executor_name), "where cells run: local (default) or slurm")(
      "executor-param", po::value(&executor_params)->composing(),
      "an executor parameter key=value (repeatable), e.g. time=4:00:00 or partition=gpu; "
      "'optionher list --kind executor' shows them all")(
      "set", po::value(&sets)->composing(), "override a manifest parameter: path=value (repeatable)")(
      "dry-run", "print what would run (for slurm: the job script) and write or submit nothing");
  po::positional_options_description positional;
  positional.add("manifest", 1);
  po::variables_map vm;
  if (!ParseCommandLine(args,
                        "optionher sweep MANIFEST [--out DIR] [--jobs N] [--executor local|slurm] "
                        "[--executor-param key=value ...] [--set path=value ...] [--dry-run]",
                        options, vm, &positional)) {
    return 0;
  }
  // Everything is validated before anything is written: the manifest, every configuration, the
  // folder and the executor's parameters.
  const Json raw = LoadManifestWithOverrides(path, sets);
  const Sweep sweep = PlanSweep(raw, out, SelfPath());
  const auto executor = MakeExecutor(executor_name, executor_params,
                                     vm.count("jobs") ? std::optional<long long>(jobs) : std::nullopt);
  const SweepPlan plan = PendingPlan(sweep);
  PrintPlan(sweep);
  if (plan.jobs.empty()) {
    const size_t diverged = DivergedJobs(sweep.cells).size();
    std::cout << fmt::format("results: {} (every cell is done{})\n", sweep.dir,
                             diverged ? fmt::format("; {} diverged", diverged) : "");
    return 0;
  }
  if (vm.count("dry-run")) {
    executor->Describe(plan, std::cout);
    return 0;
  }
  executor->CheckReady(plan);

  MakeDirs(sweep.dir);
  const SweepLock lock(sweep.dir);
  WriteSweepFiles(sweep);
  InstallStopHandlers();
  std::vector<std::string> endings;
  const bool completed = executor->Run(plan, &endings);
  // How each process ended, as this sweep saw it: the reason stays known even when a cell's log
  // could not be written (a full disk).
  std::map<std::string, std::string> ending_of;
  for (size_t i = 0; i < plan.jobs.size() && i < endings.size(); ++i) ending_of[plan.jobs[i].run_dir] = endings[i];

  const std::vector<CellJob> unfinished = UnfinishedJobs(plan.jobs);
  const std::vector<CellJob> diverged = DivergedJobs(sweep.cells);
  const size_t done = sweep.cells.size() - unfinished.size();
  const std::string diverged_text = diverged.empty() ? "" : fmt::format(", {} diverged", diverged.size());
  if (!diverged.empty()) {
    std::cerr << fmt::format("sweep '{}': {} of {} cells diverged (finished with that outcome; see their "
                             "summary.json):\n",
                             sweep.name, diverged.size(), sweep.cells.size())
              << DivergedReport(sweep.cells, diverged);
  }
  if (unfinished.empty()) {
    std::cout << fmt::format("results: {} ({} cells done{})\n", sweep.dir, done, diverged_text);
    return 0;
  }
  if (!completed) {
    std::cerr << fmt::format("sweep '{}' stopped: {} of {} cells unfinished; running cells stopped at a checkpoint. "
                             "Run the same command again to resume them.\n",
                             sweep.name, unfinished.size(), sweep.cells.size());
    return kExitInterrupted;
  }
  std::cerr << fmt::format("sweep '{}': {} of {} cells failed:\n", sweep.name, unfinished.size(), sweep.cells.size())
            << UnfinishedReport(unfinished, ending_of, kStderrTailLines)
            << "Fix the cause and run the same command again: done cells are skipped, the others resume.\n";
  std::cout << fmt::format("results: {} ({} cells done{}, {} failed)\n", sweep.dir, done, diverged_text,
                           unfinished.size());
  return kExitCellsFailed;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("sweep", "run every (configuration, seed) cell of a sweep, locally or on Slurm", RunSweep);

}  // namespace optionher
