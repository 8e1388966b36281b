#include "plugins/executor_slurm/sbatch_script.h"

#include <climits>
#include <regex>

#include <fmt/format.h>

#include "plugins/sweep/shell_words.h"

namespace optionher {

std::optional<long long> SlurmTimeSeconds(const std::string& time) {
  if (time == "UNLIMITED" || time == "INFINITE") return LLONG_MAX;
  static const std::regex kDays(R"((\d+)-(\d+)(?::(\d+))?(?::(\d+))?)");
  static const std::regex kClock(R"((\d+)(?::(\d+))?(?::(\d+))?)");
  std::smatch m;
  const auto number = [&m](int i) { return m[i].matched ? std::stoll(m[i].str()) : 0LL; };
  if (time.size() > 20) return std::nullopt;  // no overflow below
  if (std::regex_match(time, m, kDays)) {
    return ((number(1) * 24 + number(2)) * 60 + number(3)) * 60 + number(4);
  }
  if (!std::regex_match(time, m, kClock)) return std::nullopt;
  if (m[3].matched) return (number(1) * 60 + number(2)) * 60 + number(3);  // hours:minutes:seconds
  return number(1) * 60 + number(2);                                       // minutes[:seconds]
}

std::string SlurmFolder(const std::string& sweep_dir) { return sweep_dir + "/_slurm"; }

std::string RenderSbatchScript(const SweepPlan& plan, const SbatchSettings& s) {
  std::string script = "#!/bin/bash\n";
  script += fmt::format("# Slurm job array of the OptionHER sweep '{}' in {}: one task per cell to run.\n", plan.name,
                        plan.sweep_dir);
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
  options.push_back("--output=" + s.log_dir + "/%A_%a.out");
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
