// What squeue says about a job array: whether any of its tasks is still to end.
#pragma once

#include <string>

namespace optionher {

struct ArrayState {
  int running = 0;  // RUNNING or COMPLETING
  int waiting = 0;  // any other state that is not final: pending, requeued, suspended, held, ...
  bool active() const { return running + waiting > 0; }
};

// Counts the task states squeue printed, one per line (`--format=%T`).
ArrayState CountStates(const std::string& squeue_states);

// Asks squeue about every task of job `job_id`. A job Slurm no longer knows (it ended a while
// ago, or belongs to another cluster) has no active task. Throws UserError when squeue fails
// for any other reason.
ArrayState QueryArray(const std::string& job_id);

}  // namespace optionher
