// Runs a shell command line from a test and captures its exit code and output.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace optionher::testing {

struct CommandResult {
  int code = -1;       // exit status; -1 when killed by a signal
  std::string output;  // stdout, plus stderr when the command line redirects it
};

// Bounded by `timeout_seconds` so a hung command fails its test instead of stalling the suite.
inline CommandResult RunCommand(const std::string& command_line, int timeout_seconds = 300) {
  const std::string cmd = "timeout --kill-after=5 " + std::to_string(timeout_seconds) + " " + command_line;
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The built `optionher` binary with `args`, stderr merged into the output.
inline CommandResult RunOptionher(const std::string& args, int timeout_seconds = 300) {
  return RunCommand(std::string(OPTIONHER_BINARY) + " " + args + " 2>&1", timeout_seconds);
}

}  // namespace optionher::testing
