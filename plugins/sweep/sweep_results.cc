#include "plugins/sweep/sweep_results.h"

#include <deque>
#include <fstream>

#include <fmt/format.h>

#include "core/atomic_file.h"

namespace optionher {

std::vector<CellJob> UnfinishedJobs(const std::vector<CellJob>& jobs) {
  std::vector<CellJob> unfinished;
  for (const CellJob& job : jobs) {
    if (!FileExists(job.run_dir + "/DONE")) unfinished.push_back(job);
  }
  return unfinished;
}

std::string TailLines(const std::string& path, int count) {
  std::ifstream in(path);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (static_cast<int>(last.size()) > count) last.pop_front();
  }
  std::string text;
  for (const auto& line : last) text += line + "\n";
  return text;
}

std::string UnfinishedReport(const std::vector<CellJob>& unfinished, int tail) {
  std::string report;
  for (const CellJob& job : unfinished) {
    report += fmt::format("  {} seed {}: {}\n", job.cell_id, job.seed, job.run_dir);
    const std::string lines = TailLines(job.stderr_path, tail);
    if (lines.empty()) {
      report += fmt::format("    (nothing on stderr: {})\n", job.stderr_path);
      continue;
    }
    report += fmt::format("    last lines of {}:\n", job.stderr_path);
    for (size_t start = 0; start < lines.size();) {
      const size_t end = lines.find('\n', start);
      report += "    | " + lines.substr(start, end - start) + "\n";
      start = end + 1;
    }
  }
  return report;
}

}  // namespace optionher
