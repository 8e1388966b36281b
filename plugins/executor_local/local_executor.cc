// `local` executor: every cell as its own `optionher run` process on this machine, N at a time,
// with one live progress line for the whole sweep.
#include <sched.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "core/executor.h"
#include "core/progress.h"
#include "core/registry.h"
#include "core/runner.h"
#include "plugins/executor_local/process_pool.h"
#include "plugins/sweep/shell_words.h"

namespace optionher {
namespace {

// The cores this process may run on (a taskset or a Slurm allocation limits them), not the
// machine's.
size_t UsableCores() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<size_t>(CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

class LocalExecutor : public Executor {
 public:
  explicit LocalExecutor(const Params& params) : jobs_(static_cast<size_t>(params.Int("jobs"))) {}

  void CheckReady(const SweepPlan&) const override {}

  void Describe(const SweepPlan& plan, std::ostream& out) const override {
    out << fmt::format("# local executor: {} cells, {} at a time\n", plan.jobs.size(), Workers(plan));
    std::string exports = "export";
    for (const auto& [key, value] : CellEnvironment()) exports += " " + key + "=" + value;
    out << exports << "\n";
    for (const CellJob& job : plan.jobs) out << JobShellLine(job) << "\n";
  }

  bool Run(const SweepPlan& plan, std::vector<std::string>* endings) override {
    std::vector<ChildSpec> specs;
    for (const CellJob& job : plan.jobs) specs.push_back({job.command, job.stdout_path, job.stderr_path});
    ProgressLine progress(static_cast<long long>(specs.size()), 1, stderr);
    PoolOptions options;
    options.slots = Workers(plan);
    options.environment = CellEnvironment();
    options.stop_requested = StopRequested;
    options.success_codes = {0, kExitDiverged};  // a diverged run ended with an outcome, not a failure
    // Off a terminal, one line per change is the log; on one, the line also refreshes its ETA.
    options.report = [&progress](const PoolCounts& c, bool changed) {
      if (!changed && !progress.interactive()) return;
      progress.Update(static_cast<long long>(c.finished),
                      fmt::format("cells: {} done, {} running, {} failed", c.finished - c.failed, c.running, c.failed));
    };
    std::cerr << fmt::format("running {} cells, {} at a time; logs in <cell>/logs/\n", specs.size(), options.slots);
    const std::vector<ChildExit> exits = RunChildren(specs, options);
    progress.Finish("");
    endings->clear();
    for (const ChildExit& e : exits) {
      const bool success = e.started && e.signal == 0 && (e.code == 0 || e.code == kExitDiverged);
      std::string ending = success ? "" : DescribeExit(e);
      if (!e.log_error.empty()) ending += " (its log could not be written: " + e.log_error + ")";
      endings->push_back(ending);
    }
    return !StopRequested();
  }

 private:
  size_t Workers(const SweepPlan& plan) const {
    return std::max<size_t>(1, std::min(jobs_ > 0 ? jobs_ : UsableCores(), plan.jobs.size()));
  }

  size_t jobs_;  // 0: one per usable core
};

std::unique_ptr<Executor> Make(const Params& params) { return std::make_unique<LocalExecutor>(params); }

}  // namespace

OPTIONHER_REGISTER(Executor,
                   PluginInfo{"executor", "local", "cells as worker processes on this machine, N at a time",
                              {Range(IntParam("jobs", 0, "worker processes at a time (0: one per usable core)"), 0,
                                     4096)}},
                   Make);

}  // namespace optionher
