#include "plugins/executor_slurm/sbatch_script.h"

#include <climits>
#include <regex>

#include <fmt/format.h>

#include "plugins/sweep/shell_words.h"

namespace optionher {

std::optional<long long> SlurmTimeSeconds(const std::string& time) {
  if (time == "UNLIMITED" || time == "INFINITE") return LLONG_MAX;
  // Slurm's forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S. The leading field is unbounded; a field
  // after it is < 60 (minutes, seconds) or < 24 (hours after days).
  static const std::regex kDays(R"((\d{1,7})-(\d{1,2})(?::(\d{1,2}))?(?::(\d{1,2}))?)");
  static const std::regex kClock(R"((\d{1,9})(?::(\d{1,2}))?(?::(\d{1,2}))?)");
  std::smatch m;
  const auto number = [&m](int i) { return m[i].matched ? std::stoll(m[i].str()) : 0LL; };
  if (std::regex_match(time, m, kDays)) {
    if (number(2) >= 24 || number(3) >= 60 || number(4) >= 60) return std::nullopt;
    return ((number(1) * 24 + number(2)) * 60 + number(3)) * 60 + number(4);
  }
  if (!std::regex_match(time, m, kClock)) return std::nullopt;
  if (m[3].matched) {  // hours:minutes:seconds
    if (number(2) >= 60 || number(3) >= 60) return std::nullopt;
    return (number(1) * 60 + number(2)) * 60 + number(3);
  }
  if (number(2) >= 60) return std::nullopt;
  return number(1) * 60 + number(2);  // minutes[:seconds]
}

std::string SlurmNameProblem(const std::string& value, bool list) {
  static const std::regex kName("[A-Za-z0-9][A-Za-z0-9_.+-]{0,127}");
  static const std::regex kNames("[A-Za-z0-9][A-Za-z0-9_.+-]{0,127}(,[A-Za-z0-9][A-Za-z0-9_.+-]{0,127})*");
  if (value.empty() || std::regex_match(value, list ? kNames : kName)) return "";
  return "'" + value + "' is not a Slurm name: use letters, digits, '_', '.', '+', '-' (no spaces)" +
         (list ? ", several separated by ','" : "");
}

std::string SlurmMemoryProblem(const std::string& value) {
  static const std::regex kMemory("[0-9]{1,12}[KMGTkmgt]?");
  if (value.empty() || std::regex_match(value, kMemory)) return "";
  return "'" + value + "' is not a Slurm memory size: a whole number of megabytes, or one with a unit K, M, G or T "
                       "(e.g. 4G, 500M)";
}

std::string SbatchOptionProblem(const std::string& option) {
  // Set by the script itself; a second value would silently change how the sweep works.
  static const std::vector<std::string> kOwned = {"--array", "--output", "--open-mode", "--job-name", "-a", "-o",
                                                   "-J"};
  static const std::regex kOption(R"(--?[A-Za-z][A-Za-z0-9-]*(=[A-Za-z0-9_.,:=+@%/\[\]|&!*-]*)?)");
  if (!std::regex_match(option, kOption)) {
    return option.rfind("-", 0) == 0
               ? "'" + option + "' is not an sbatch option this sweep can pass on (an option name, then '=' and a "
                                "value of letters, digits and _.,:=+@%/[]|&!*-)"
               : "'" + option + "' is not an sbatch option (they start with '-')";
  }
  const std::string name = option.substr(0, option.find('='));
  for (const std::string& owned : kOwned) {
    if (name == owned) return "'" + name + "' is set by the sweep's job script itself";
  }
  return "";
}

std::string SlurmPathProblem(const std::string& path) {
  for (const char c : path) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return "'" + path + "' holds a control character (a newline, a tab), which a job script line cannot carry";
    }
  }
  return "";
}

std::string SbatchQuote(const std::string& value) {
  std::string quoted = "\"";
  for (const char c : value) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

std::string SlurmFolder(const std::string& sweep_dir) { return sweep_dir + "/_slurm"; }

std::string RenderSbatchScript(const SweepPlan& plan, const SbatchSettings& s) {
  std::string script = "#!/bin/bash\n";
  script += fmt::format("# Slurm job array of the OptionHER sweep '{}' in {}: one task per cell to run.\n", plan.name,
                        ShellQuote(plan.sweep_dir));
  script += "# Written by `optionher sweep --executor slurm`. Submitting it again is safe: each task resumes\n"
            "# its run from the last checkpoint, and a run that is already done returns at once.\n";
  std::vector<std::string> options = {"--job-name=" + s.job_name};
  const std::string last = std::to_string(plan.jobs.size() - 1);
  options.push_back("--array=0-" + last + (s.throttle > 0 ? "%" + std::to_string(s.throttle) : ""));
  options.push_back("--ntasks=1");
  options.push_back("--cpus-per-task=" + std::to_string(s.cpus_per_task));
  options.push_back("--time=" + s.time);
  const std::pair<const char*, std::string> left_out_when_empty[] = {
      {"partition", s.partition}, {"account", s.account}, {"qos", s.qos}, {"mem", s.mem}};
  for (const auto& [name, value] : left_out_when_empty) {
    if (!value.empty()) options.push_back(std::string("--") + name + "=" + value);
  }
  options.push_back("--requeue");
  if (s.signal_seconds > 0) options.push_back("--signal=B:TERM@" + std::to_string(s.signal_seconds));
  // A requeued task appends to its log instead of truncating what the earlier attempt wrote.
  options.push_back("--open-mode=append");
  // '%' starts a Slurm filename pattern: a literal one in the folder is written '%%'.
  std::string log_dir;
  for (const char c : s.log_dir) log_dir += c == '%' ? std::string("%%") : std::string(1, c);
  options.push_back("--output=" + SbatchQuote(log_dir + "/%A_%a.out"));
  options.insert(options.end(), s.extra.begin(), s.extra.end());
  for (const std::string& o : options) script += "#SBATCH " + o + "\n";

  script += "set -eu\n";
  script += "# One thread per run: the array is the parallelism.\n";
  std::string exports = "export";
  for (const auto& [key, value] : CellEnvironment()) exports += " " + key + "=" + value;
  script += exports + "\n";
  script += "case \"${SLURM_ARRAY_TASK_ID}\" in\n";
  for (size_t i = 0; i < plan.jobs.size(); ++i) {
    script += fmt::format("  {}) exec {} ;;\n", i, JobShellLine(plan.jobs[i]));
  }
  script += "  *) echo \"no cell for array task ${SLURM_ARRAY_TASK_ID}\" >&2; exit 2 ;;\n";
  script += "esac\n";
  return script;
}

}  // namespace optionher
