#include "plugins/executor_slurm/slurm_queue.h"

#include <set>
#include <sstream>

#include "core/errors.h"
#include "plugins/executor_slurm/captured_command.h"

namespace optionher {

namespace {
constexpr int kSqueueTimeoutSeconds = 60;
}  // namespace

ArrayState CountStates(const std::string& squeue_states) {
  // Slurm's job state codes after which a task never runs again by itself.
  static const std::set<std::string> kFinal = {"BOOT_FAIL", "CANCELLED", "COMPLETED", "DEADLINE", "FAILED",
                                               "NODE_FAIL", "OUT_OF_MEMORY", "PREEMPTED", "REVOKED", "TIMEOUT"};
  ArrayState state;
  std::stringstream lines(squeue_states);
  for (std::string line; std::getline(lines, line);) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line.empty() || kFinal.count(line)) continue;
    if (line == "RUNNING" || line == "COMPLETING") {
      ++state.running;
    } else {
      ++state.waiting;
    }
  }
  return state;
}

ArrayState QueryArray(const std::string& job_id) {
  const CapturedOutput r = RunCaptured(
      {"squeue", "--noheader", "--array", "--jobs=" + job_id, "--states=all", "--format=%T"}, kSqueueTimeoutSeconds);
  if (r.exit_code == 0) return CountStates(r.out);
  if (r.err.find("Invalid job id") != std::string::npos) return ArrayState{};
  throw UserError("squeue failed for job " + job_id + ": " + r.err);
}

}  // namespace optionher
