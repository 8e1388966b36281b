#include "plugins/executor_local/process_pool.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace optionher {

namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(50);
constexpr auto kReportInterval = std::chrono::seconds(1);

std::vector<std::string> ChildEnvironment(const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool overridden = false;
    for (const auto& [key, value] : overrides) overridden = overridden || key == name;
    if (!overridden) env.push_back(entry);
  }
  for (const auto& [key, value] : overrides) env.push_back(key + "=" + value);
  return env;
}

// execve wants NULL-terminated arrays of mutable C strings.
std::vector<char*> CStrings(std::vector<std::string>& words) {
  std::vector<char*> pointers;
  for (auto& w : words) pointers.push_back(w.data());
  pointers.push_back(nullptr);
  return pointers;
}

// Starts one child with its output appended to its log files; returns its pid, or -1 with
// `error` set.
pid_t Spawn(const ChildSpec& spec, std::vector<std::string>& env, std::string* error) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, spec.stdout_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, spec.stderr_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                   0644);
  // A child starts with default stop-signal handling and nothing blocked, whatever this process
  // inherited (e.g. SIGINT ignored when started in the background).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (const int s : {SIGINT, SIGTERM, SIGPIPE}) sigaddset(&defaults, s);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  std::vector<std::string> argv = spec.argv;
  const std::vector<char*> argv_c = CStrings(argv);
  const std::vector<char*> env_c = CStrings(env);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv_c[0], &actions, &attributes, argv_c.data(), env_c.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (rc != 0) {
    *error = fmt::format("could not start '{}': {}", spec.argv[0], std::strerror(rc));
    return -1;
  }
  return pid;
}

// Appends one line; returns "" or why it could not (a full disk, a removed folder).
std::string AppendLine(const std::string& path, const std::string& line) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return std::strerror(errno);
  const std::string text = line + "\n";
  const ssize_t n = ::write(fd, text.data(), text.size());
  const std::string error = n == static_cast<ssize_t>(text.size()) ? "" : n < 0 ? std::strerror(errno) : "short write";
  return ::close(fd) != 0 && error.empty() ? std::strerror(errno) : error;
}

}  // namespace

std::string DescribeExit(const ChildExit& e) {
  if (!e.error.empty()) return e.error;
  if (!e.started) return "not started (the sweep was stopped first)";
  if (e.signal != 0) return fmt::format("killed by signal {} ({})", e.signal, strsignal(e.signal));
  return fmt::format("exited with code {}", e.code);
}

std::vector<ChildExit> RunChildren(const std::vector<ChildSpec>& specs, const PoolOptions& options) {
  std::vector<ChildExit> exits(specs.size());
  std::vector<std::string> env = ChildEnvironment(options.environment);
  std::vector<std::pair<pid_t, size_t>> running;  // pid, spec index
  PoolCounts counts;
  counts.total = specs.size();
  size_t next = 0;
  bool stopping = false;
  auto last_report = std::chrono::steady_clock::now() - kReportInterval;

  const auto finish = [&](size_t index, ChildExit e) {
    ++counts.finished;
    const bool success = e.started && e.signal == 0 &&
                         std::find(options.success_codes.begin(), options.success_codes.end(), e.code) !=
                             options.success_codes.end();
    if (!success) {
      ++counts.failed;
      e.log_error = AppendLine(specs[index].stderr_path, "optionher sweep: " + DescribeExit(e));
    }
    exits[index] = e;
  };

  while (true) {
    bool changed = false;
    if (!stopping && options.stop_requested && options.stop_requested()) {
      stopping = true;
      for (const auto& [pid, index] : running) ::kill(pid, SIGTERM);
    }
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      const pid_t r = ::waitpid(it->first, &status, WNOHANG);
      if (r == 0 || (r < 0 && errno == EINTR)) {
        ++it;
        continue;
      }
      ChildExit e;
      e.started = true;
      if (r == it->first && WIFEXITED(status)) e.code = WEXITSTATUS(status);
      if (r == it->first && WIFSIGNALED(status)) e.signal = WTERMSIG(status);
      if (r < 0) e.error = fmt::format("lost track of process {}: {}", it->first, std::strerror(errno));
      finish(it->second, e);
      it = running.erase(it);
      changed = true;
    }
    for (; !stopping && running.size() < options.slots && next < specs.size(); ++next) {
      std::string error;
      const pid_t pid = Spawn(specs[next], env, &error);
      if (pid < 0) {
        ChildExit e;
        e.error = error;
        finish(next, e);
      } else {
        running.emplace_back(pid, next);
      }
      changed = true;
    }
    counts.running = running.size();
    const auto now = std::chrono::steady_clock::now();
    if (options.report && (changed || now - last_report >= kReportInterval)) {
      options.report(counts, changed);
      last_report = now;
    }
    if (running.empty() && (stopping || next == specs.size())) break;
    std::this_thread::sleep_for(kPollInterval);
  }
  return exits;
}

}  // namespace optionher
