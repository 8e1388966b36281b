#include "analysis/report/early_fork_table.h"

#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/report/format_common.h"
#include "analysis/report/smoothing.h"
#include "analysis/report/statistics.h"
#include "core/atomic_file.h"

namespace optionher::report {

namespace fs = std::filesystem;

std::optional<EarlyFork> ReadEarlyFork(const std::string& metrics_jsonl) {
  double sum = 0.0;
  std::set<long long> seen;
  bool has_object = false;
  for (const std::string& line : ReadCompleteLines(metrics_jsonl)) {
    const nlohmann::json m = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!m.is_object() || !m.contains("iteration") || !m["iteration"].is_number_integer()) continue;
    has_object = has_object || (m.contains("object_displacement") && m["object_displacement"].is_number());
    const long long it = m["iteration"].get<long long>();
    if (it < kForkFrom || it >= kForkTo || !m.contains("filter_pass_rate") || !m["filter_pass_rate"].is_number()) {
      continue;
    }
    if (seen.insert(it).second) sum += m["filter_pass_rate"].get<double>();
  }
  if (!has_object || static_cast<long long>(seen.size()) != kForkTo - kForkFrom) return std::nullopt;
  return EarlyFork{sum / static_cast<double>(kForkTo - kForkFrom)};
}

namespace {

// Runs of one group whose outcome counts (they ran long enough), and how many of them learned.
struct Outcomes {
  int counted = 0;
  int learned = 0;
  void Add(const SelectedRun& run, int window) {
    const Series& s = run.metrics.metric;
    if (s.iterations.empty() || s.iterations.back() + 1 < kOutcomeIterations) return;
    ++counted;
    learned += FinalValue(s.values, window) > kLearnedAbove ? 1 : 0;
  }
  Outcomes& operator+=(const Outcomes& other) {
    counted += other.counted;
    learned += other.learned;
    return *this;
  }
  std::string Text() const { return counted == 0 ? "–" : fmt::format("{} of {}", learned, counted); }
};

bool IsTwoHer(const RowKey& row) {
  const std::string suffix = "-2HER";
  return row.algorithm.size() >= suffix.size() &&
         row.algorithm.compare(row.algorithm.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string RenderEarlyForkTable(const std::string& root, const RunSelection& selection, const std::string& metric,
                                 int window) {
  std::string body;
  int two_her_runs = 0, two_her_kept = 0;
  Outcomes two_her_kept_outcomes, two_her_lost_outcomes;
  for (const auto& [i, j] : RowGroups(selection.runs)) {
    int n = 0, kept = 0;
    Outcomes kept_outcomes, lost_outcomes;
    std::set<std::string> engines;
    std::string per_seed;
    Sample passes;
    for (size_t r = i; r < j; ++r) {
      const SelectedRun& run = selection.runs[r];
      const auto fork = ReadEarlyFork((fs::path(root) / run.info.path / "metrics.jsonl").string());
      if (!fork) continue;
      ++n;
      passes.push_back(fork->filter_pass);
      kept += fork->kept_block() ? 1 : 0;
      (fork->kept_block() ? kept_outcomes : lost_outcomes).Add(run, window);
      engines.insert(RunEngine(run));
      // Three decimals, so that a seed next to the threshold reads on the side it was counted.
      per_seed += fmt::format("{}s{} {:.3f}", per_seed.empty() ? "" : ", ", run.info.seed, fork->filter_pass);
    }
    if (n > 0) {
      const SelectedRun& first = selection.runs[i];
      std::string engine_text;
      for (const std::string& e : engines) engine_text += (engine_text.empty() ? "" : ", ") + e;
      body += fmt::format("| {} | {} | {} | {} | {} | {} of {} | {:.3f} ({:.3f}) | {} | {} | {} |\n", first.task,
                          MarkdownCell(first.row.Label()),
                          first.row.options ? std::to_string(*first.row.options) : "–", engine_text, n, kept, n,
                          Mean(passes), StdDev(passes), kept_outcomes.Text(), lost_outcomes.Text(), per_seed);
      if (IsTwoHer(first.row)) {
        two_her_runs += n;
        two_her_kept += kept;
        two_her_kept_outcomes += kept_outcomes;
        two_her_lost_outcomes += lost_outcomes;
      }
    }
  }
  if (body.empty()) return "";
  std::string total;
  if (two_her_runs > 0) {
    total = fmt::format(
        "Over every 2HER row: {} of {} runs kept the block; of the runs that went on to {} iterations, {} of those "
        "that kept it learned and {} of those that lost it.\n\n",
        two_her_kept, two_her_runs, kOutcomeIterations, two_her_kept_outcomes.Text(), two_her_lost_outcomes.Text());
  }
  return fmt::format(
             "\n## Where a run is decided\n\nEvery row of a task with an object whose runs log the trajectory filter: "
             "a run **kept the block** when its filter passed at least {} of the episode pieces on average over "
             "iterations {}–{} (below that the gripper has stopped touching the object). **Learned** counts the runs "
             "whose final `{}` (mean of the last {} logged iterations) is above {}, among the runs of each group "
             "that logged at least {} iterations (–: none did). Diverged runs are left out.\n\n",
             Fixed(kKeptBlockPassRate), kForkFrom, kForkTo - 1, metric, window, Fixed(kLearnedAbove),
             kOutcomeIterations) +
         total +
         fmt::format("| task | algorithm | options | engine | n | kept the block | filter pass, mean (std) over seeds | "
                     "learned, of those that kept it | learned, of those that lost it | filter pass over iterations "
                     "{}–{}, per seed |\n"
                     "|---|---|---|---|---|---|---|---|---|---|\n",
                     kForkFrom, kForkTo - 1) +
         body;
}

}  // namespace optionher::report
