// `slurm` executor: the cells of a sweep as one Slurm job array (see sbatch_script.h), submitted
// with `sbatch --parsable` and waited for by polling squeue. Results are then read from the run
// folders by the sweep, never from Slurm's accounting.
#include <chrono>
#include <iostream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/executor.h"
#include "core/progress.h"
#include "core/registry.h"
#include "core/runner.h"
#include "plugins/executor_slurm/captured_command.h"
#include "plugins/executor_slurm/sbatch_script.h"
#include "plugins/executor_slurm/slurm_queue.h"

namespace optionher {
namespace {

constexpr int kCommandTimeoutSeconds = 60;
// squeue may fail now and then while the controller is busy; this many failures in a row mean
// the cluster is gone.
constexpr int kMaxQueryFailures = 10;

std::vector<std::string> Words(const std::string& text) {
  std::stringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string Trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

class SlurmExecutor : public Executor {
 public:
  explicit SlurmExecutor(const Params& params) : params_(params) {
    const auto limit = SlurmTimeSeconds(params.String("time"));
    if (!limit) {
      throw ValidationError("executor.time", "'" + params.String("time") +
                                                 "' is not a Slurm time limit; use minutes, MM:SS, HH:MM:SS, D-HH, "
                                                 "D-HH:MM, D-HH:MM:SS or UNLIMITED");
    }
    if (params.Int("signal_seconds") >= *limit) {
      throw ValidationError("executor.signal_seconds",
                            fmt::format("{} s is not shorter than the time limit ({} s); lower it, or 0 for no "
                                        "early signal",
                                        params.Int("signal_seconds"), *limit));
    }
    for (const char* field : {"partition", "account", "qos"}) {
      const std::string problem = SlurmNameProblem(params.String(field), std::string(field) == "partition");
      if (!problem.empty()) throw ValidationError(std::string("executor.") + field, problem);
    }
    if (const std::string problem = SlurmMemoryProblem(params.String("mem")); !problem.empty()) {
      throw ValidationError("executor.mem", problem);
    }
    for (const std::string& option : Words(params.String("extra"))) {
      if (const std::string problem = SbatchOptionProblem(option); !problem.empty()) {
        throw ValidationError("executor.extra", problem);
      }
    }
  }

  void CheckReady(const SweepPlan& plan) const override {
    for (const char* program : {"sbatch", "squeue", "scancel"}) {
      if (FindOnPath(program).empty()) {
        throw UserError(std::string("the slurm executor needs Slurm's '") + program +
                        "' on PATH: run the sweep on a cluster's login node, or use --executor local");
      }
    }
    CheckSweepFolder(plan);
    // Two arrays working on the same run folders would corrupt them.
    const std::string ids = SlurmFolder(plan.sweep_dir) + "/job_ids";
    if (!FileExists(ids)) return;
    const std::vector<std::string> submitted = Words(ReadFile(ids));
    if (!submitted.empty() && QueryArray(submitted.back()).active()) {
      throw UserError(fmt::format("job array {} of an earlier sweep of '{}' is still queued or running; wait for it "
                                  "to end (squeue -j {}) or cancel it (scancel {}), then run this sweep again",
                                  submitted.back(), plan.sweep_dir, submitted.back(), submitted.back()));
    }
  }

  void Describe(const SweepPlan& plan, std::ostream& out) const override {
    CheckSweepFolder(plan);
    out << RenderSbatchScript(plan, Settings(plan));
  }

  bool Run(const SweepPlan& plan, std::vector<std::string>* endings) override {
    endings->assign(plan.jobs.size(), "");  // Slurm tasks report through their run folders and logs
    const std::string folder = SlurmFolder(plan.sweep_dir);
    MakeDirs(folder + "/logs");  // Slurm does not create a missing log folder: the task would fail unseen
    const std::string script = folder + "/array.sbatch";
    WriteFileAtomic(script, RenderSbatchScript(plan, Settings(plan)));
    const CapturedOutput submitted = RunCaptured({"sbatch", "--parsable", script}, kCommandTimeoutSeconds);
    if (submitted.exit_code != 0) {
      throw UserError("sbatch refused " + script + ": " + Trimmed(submitted.err + submitted.out));
    }
    const std::string job = Trimmed(submitted.out.substr(0, submitted.out.find(';')));  // "id" or "id;cluster"
    if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos) {
      throw UserError("sbatch printed no job id for " + script + ": '" + Trimmed(submitted.out) + "'");
    }
    LineAppender(folder + "/job_ids").Append(job);
    std::cerr << fmt::format("submitted job array {} ({} tasks, script {}); Slurm's log of task T is "
                             "{}/logs/{}_T.out\n",
                             job, plan.jobs.size(), script, folder, job);
    return Wait(job, plan);
  }

 private:
  static void CheckSweepFolder(const SweepPlan& plan) {
    if (const std::string problem = SlurmPathProblem(plan.sweep_dir); !problem.empty()) {
      throw UserError(problem + "; choose another --out");
    }
  }

  SbatchSettings Settings(const SweepPlan& plan) const {
    SbatchSettings s;
    s.job_name = "optionher-" + plan.name;
    s.throttle = params_.Int("jobs");
    s.time = params_.String("time");
    s.partition = params_.String("partition");
    s.account = params_.String("account");
    s.qos = params_.String("qos");
    s.mem = params_.String("mem");
    s.cpus_per_task = params_.Int("cpus_per_task");
    s.signal_seconds = params_.Int("signal_seconds");
    s.extra = Words(params_.String("extra"));
    s.log_dir = SlurmFolder(plan.sweep_dir) + "/logs";
    return s;
  }

  // Polls squeue until no task of `job` is left; a stop request cancels the array (its runs get
  // SIGTERM and stop at a checkpoint) and waits for it to go. Returns false after a cancel.
  bool Wait(const std::string& job, const SweepPlan& plan) const {
    const auto poll = std::chrono::seconds(params_.Int("poll_seconds"));
    ProgressLine progress(static_cast<long long>(plan.jobs.size()), 1, stderr);
    std::string last_text;
    bool cancelled = false;
    int failures = 0;
    while (true) {
      if (StopRequested() && !cancelled) {
        const CapturedOutput r = RunCaptured({"scancel", job}, kCommandTimeoutSeconds);
        std::cerr << fmt::format("\nstop requested: cancelled job array {}{}\n", job,
                                 r.exit_code == 0 ? "" : " (scancel: " + Trimmed(r.err) + ")");
        cancelled = true;
      }
      ArrayState state;
      try {
        state = QueryArray(job);
        failures = 0;
      } catch (const UserError& e) {
        if (++failures >= kMaxQueryFailures) {
          throw UserError(fmt::format("{} ({} times in a row); job array {} may still be running: check it with "
                                      "'squeue -j {}', and run this sweep again to collect its results",
                                      e.what(), failures, job, job));
        }
      }
      long long done = 0;
      for (const CellJob& j : plan.jobs) done += FileExists(j.run_dir + "/DONE");
      const std::string text = fmt::format("cells: {} done, {} running, {} queued", done, state.running, state.waiting);
      if (text != last_text || progress.interactive()) progress.Update(done, text);
      last_text = text;
      if (failures == 0 && !state.active()) break;
      for (auto slept = std::chrono::milliseconds(0); slept < poll && (cancelled || !StopRequested());
           slept += std::chrono::milliseconds(100)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    progress.Finish("");
    return !cancelled;
  }

  Params params_;
};

std::unique_ptr<Executor> Make(const Params& params) { return std::make_unique<SlurmExecutor>(params); }

}  // namespace

OPTIONHER_REGISTER(
    Executor,
    PluginInfo{"executor", "slurm", "cells as one Slurm job array, submitted with sbatch and waited for",
               {Range(IntParam("jobs", 0, "array tasks running at once (the '%' throttle; 0: no limit)"), 0, 1000000),
                StringParam("time", "1:00:00", "time limit per cell (--time), e.g. 30, 4:00:00, 2-00:00:00"),
                StringParam("partition", "", "partition (--partition); empty: the cluster's default"),
                StringParam("account", "", "account to charge (--account); empty: your default"),
                StringParam("qos", "", "quality of service (--qos); empty: the default"),
                StringParam("mem", "", "memory per cell (--mem), e.g. 4G; empty: the partition's default"),
                Range(IntParam("cpus_per_task", 1, "cores reserved per cell (each run uses one thread)"), 1, 1024),
                Range(IntParam("signal_seconds", 120,
                               "SIGTERM this many seconds before the time limit, so a run checkpoints (0: none)"),
                      0, 65535),
                StringParam("extra", "", "further sbatch options separated by spaces, e.g. '--constraint=avx2'"),
                Range(IntParam("poll_seconds", 10, "seconds between two squeue polls while waiting"), 1, 600)}},
    Make);

}  // namespace optionher
