// Command lines as a POSIX shell reads them: shown to people by `--dry-run` and written into
// Slurm job scripts, so a path with a space or a quote still reaches `optionher run` intact.
#pragma once

#include <string>
#include <vector>

#include "core/executor.h"

namespace optionher {

// `word` unchanged when it holds only characters no shell treats specially, else single-quoted.
std::string ShellQuote(const std::string& word);

// argv as one shell line.
std::string ShellCommandLine(const std::vector<std::string>& argv);

// The job's command with its stdout and stderr appended to the job's log files.
std::string JobShellLine(const CellJob& job);

}  // namespace optionher
