// Running a Slurm client command (sbatch, squeue, scancel) and capturing what it prints.
#pragma once

#include <string>
#include <vector>

namespace optionher {

struct CapturedOutput {
  int exit_code = -1;  // -1: killed (by the timeout or a signal)
  std::string out;
  std::string err;
};

// Runs argv (argv[0] looked up on PATH) with stdin from /dev/null and returns its exit code and
// output; kills it after `timeout_seconds`. Throws UserError when it cannot be started.
CapturedOutput RunCaptured(const std::vector<std::string>& argv, int timeout_seconds);

// The path of `program` on PATH, or "" when it is not there.
std::string FindOnPath(const std::string& program);

}  // namespace optionher
