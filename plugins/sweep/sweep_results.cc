#include "plugins/sweep/sweep_results.h"

#include <deque>
#include <fstream>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/run_folder.h"

namespace optionher {

std::vector<CellJob> UnfinishedJobs(const std::vector<CellJob>& jobs) {
  std::vector<CellJob> unfinished;
  for (const CellJob& job : jobs) {
    const RunStatus status = InspectRunFolder(job.run_dir).status;
    if (status != RunStatus::kCompleted && status != RunStatus::kDiverged) unfinished.push_back(job);
  }
  return unfinished;
}

std::vector<CellJob> DivergedJobs(const std::vector<CellJob>& jobs) {
  std::vector<CellJob> diverged;
  for (const CellJob& job : jobs) {
    if (InspectRunFolder(job.run_dir).status == RunStatus::kDiverged) diverged.push_back(job);
  }
  return diverged;
}

std::string DivergedReport(const std::vector<CellJob>& all, const std::vector<CellJob>& diverged) {
  std::string report;
  std::vector<std::string> order;  // configurations in sweep order
  std::map<std::string, int> runs;
  std::map<std::string, std::string> seeds;
  for (const CellJob& job : all) {
    if (runs[job.cell_id]++ == 0) order.push_back(job.cell_id);
  }
  std::map<std::string, int> count;
  for (const CellJob& job : diverged) {
    ++count[job.cell_id];
    seeds[job.cell_id] += (seeds[job.cell_id].empty() ? "" : ", ") + std::to_string(job.seed);
  }
  for (const std::string& id : order) {
    if (count[id] == 0) continue;
    report += fmt::format("  {}: n = {}, {} diverged (seed{} {})\n", id, runs[id], count[id], count[id] == 1 ? "" : "s",
                          seeds[id]);
  }
  return report;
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

std::string UnfinishedReport(const std::vector<CellJob>& unfinished, const std::map<std::string, std::string>& endings,
                             int tail) {
  std::string report;
  for (const CellJob& job : unfinished) {
    report += fmt::format("  {} seed {}: {}\n", job.cell_id, job.seed, job.run_dir);
    const auto ending = endings.find(job.run_dir);
    if (ending != endings.end() && !ending->second.empty()) report += "    ended: " + ending->second + "\n";
    const RunFolderState state = InspectRunFolder(job.run_dir);
    if (state.status == RunStatus::kDamaged) report += "    its DONE cannot be trusted: " + state.problem + "\n";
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
