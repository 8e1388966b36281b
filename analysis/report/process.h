// Running a helper program (the plot script's interpreter) without a shell, so no argument is
// ever re-parsed or quoted.
#pragma once

#include <string>
#include <vector>

namespace optionher::report {

// Runs argv[0] (searched on PATH) with `argv` and waits. Returns its exit code, or -1 when it
// could not be started or was killed by a signal. `quiet` sends its stdout and stderr to
// /dev/null; otherwise they go where ours go.
int RunProcess(const std::vector<std::string>& argv, bool quiet);

}  // namespace optionher::report
