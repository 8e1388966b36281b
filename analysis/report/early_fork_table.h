// The reproduction page's "where a run is decided" table, for tasks with an object. On FetchPush
// with the trajectory filter on, a seed's fate shows by iteration 100: a seed whose filter passes
// fewer than half of the episode pieces over iterations 50–99 has stopped touching the block, and
// such seeds stay at chance. The table counts, per row and engine, the seeds that kept the block
// and what became of both groups, so that an engine or a setting can be judged by the share of
// seeds that keep the block, which 100 iterations measure, not only by final success.
#pragma once

#include <optional>
#include <string>

#include "analysis/report/run_selection.h"

namespace optionher::report {

// Iterations [kForkFrom, kForkTo) are where the fork is read.
inline constexpr long long kForkFrom = 50;
inline constexpr long long kForkTo = 100;
// A seed kept the block when its mean filter pass rate over those iterations is at least this.
inline constexpr double kKeptBlockPassRate = 0.5;
// A seed learned when its final value is above this (Push's chance success is about 0.1), counted
// only for runs that logged at least kOutcomeIterations iterations: by then relabelling has ended
// in the paper's settings (2HER off after 150, k = 0 at 296) and the agent stands on its own.
inline constexpr double kLearnedAbove = 0.2;
inline constexpr long long kOutcomeIterations = 300;

struct EarlyFork {
  double filter_pass = 0.0;  // mean filter_pass_rate over iterations [kForkFrom, kForkTo)
  bool kept_block() const { return filter_pass >= kKeptBlockPassRate; }
};

// The run's early fork, read from its metrics.jsonl; nothing when the run logs no
// filter_pass_rate or object_displacement (a task without an object) or has not logged every
// iteration of the window.
std::optional<EarlyFork> ReadEarlyFork(const std::string& metrics_jsonl);

// The Markdown section (heading included); empty when no run has an early fork.
std::string RenderEarlyForkTable(const std::string& root, const RunSelection& selection, const std::string& metric,
                                 int window);

}  // namespace optionher::report
