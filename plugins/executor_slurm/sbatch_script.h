// The sbatch job-array script of a sweep: one array task per cell still to run.
//
// Each task `exec`s its cell's `optionher run ... --resume`, so the run itself is the batch
// shell: `--signal=B:TERM@<s>` reaches it before the time limit and it stops at a checkpoint, and
// a requeued or resubmitted task continues from there. Tasks append their run's output to the
// cell's log files; Slurm's own log of each task goes to <sweep>/_slurm/logs/<job>_<task>.out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/executor.h"

namespace optionher {

struct SbatchSettings {
  std::string job_name;
  long long throttle = 0;  // at most this many tasks at once (`--array=...%N`); 0: no limit
  std::string time;        // per task, in Slurm's format ("1:00:00", "2-00:00:00")
  std::string partition;   // "" leaves the option out, like account, qos and mem
  std::string account;
  std::string qos;
  std::string mem;
  long long cpus_per_task = 1;
  long long signal_seconds = 0;    // SIGTERM this long before the time limit; 0: no early signal
  std::vector<std::string> extra;  // further sbatch options, one `#SBATCH` line each
  std::string log_dir;             // where Slurm writes each task's log
};

// A Slurm time limit in seconds ("90" minutes, "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM",
// "D-HH:MM:SS"; "UNLIMITED" or "INFINITE": the largest value), or nullopt when malformed or out of
// range (seconds and minutes after the first field < 60, hours after days < 24).
std::optional<long long> SlurmTimeSeconds(const std::string& time);

// What is wrong with an executor parameter for the job script, or "" when it is fine (empty
// names and sizes are fine: the option is left out). Nothing that fails these reaches a script.
std::string SlurmNameProblem(const std::string& value, bool list);  // partition (a list), account, qos
std::string SlurmMemoryProblem(const std::string& value);    // mem: 4G, 500M, 1024
std::string SbatchOptionProblem(const std::string& option);  // one word of `extra`
std::string SlurmPathProblem(const std::string& path);       // a sweep folder

// `value` in double quotes for an #SBATCH line (sbatch reads quotes and backslash escapes).
std::string SbatchQuote(const std::string& value);

// The folder of a sweep that holds its Slurm scripts, job ids and task logs. Its name starts with
// '_', which no cell id does.
std::string SlurmFolder(const std::string& sweep_dir);

std::string RenderSbatchScript(const SweepPlan& plan, const SbatchSettings& settings);

}  // namespace optionher
