// Child processes side by side, at most `slots` at a time: how the local executor runs cells.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace optionher {

struct ChildSpec {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::string stdout_path;        // both appended to; stdin is /dev/null
  std::string stderr_path;
};

struct ChildExit {
  bool started = false;  // false: could not start (see `error`) or never started after a stop
  int code = -1;         // exit code; -1 when killed by a signal
  int signal = 0;        // the signal that killed it
  std::string error;     // why it could not start
  std::string log_error; // why the note on how it ended could not be added to its stderr file
  bool ok() const { return started && code == 0; }
};

// How a child ended, for a person: "exited with code 3", "killed by signal 9 (Killed)", or why it
// could not start.
std::string DescribeExit(const ChildExit& e);

struct PoolCounts {
  size_t total = 0;
  size_t finished = 0;  // ended, successfully or not (or could not start)
  size_t failed = 0;    // of those, the ones that did not exit with a success code
  size_t running = 0;
};

struct PoolOptions {
  size_t slots = 1;
  // Set in every child's environment, on top of this process's.
  std::vector<std::pair<std::string, std::string>> environment;
  // Polled: once true, no child is started any more and every running one gets SIGTERM once.
  std::function<bool()> stop_requested;
  // Called after every start and end (`changed`), and about once a second in between.
  std::function<void(const PoolCounts&, bool changed)> report;
  // Exit codes that count as a success (an `optionher run` that diverged ended with an outcome).
  std::vector<int> success_codes = {0};
};

// Runs every spec (after a stop: every started one) to its end and returns one exit per spec, in
// order. A child that fails gets a last line on its stderr saying how it ended (exit code, signal,
// or why it could not start), so its stderr file tells the whole story; when that line cannot be
// written, the exit's `log_error` says why.
std::vector<ChildExit> RunChildren(const std::vector<ChildSpec>& specs, const PoolOptions& options);

}  // namespace optionher
