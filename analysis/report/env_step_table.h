// The reproduction page's "success against env steps" table: every row that ran (the paper's
// algorithms and learners outside its table, such as a flat DDPG-HER baseline), per task and
// engine, with the reported metric at fixed env-step marks. Learners whose iterations differ in
// length (an option-critic iteration is 2,001 steps, a DDPG cycle 100) meet on one axis here, next
// to their wall time.
#pragma once

#include <string>
#include <vector>

#include "analysis/report/run_selection.h"

namespace optionher::report {

// The marks, in env steps.
const std::vector<long long>& EnvStepMarks();

// A run's value at `mark`: the mean of `metric` over its last `window` logged iterations whose
// env_steps ≤ mark, or nothing when the run has not reached the mark (its last env_steps < mark).
struct MetricAtSteps {
  bool reached = false;
  double value = 0.0;
};
std::vector<MetricAtSteps> ValuesAtMarks(const std::string& metrics_jsonl, const std::string& metric, int window,
                                         const std::vector<long long>& marks);

// Σ wall_time over a run's metrics lines, in seconds.
double RunWallSeconds(const std::string& metrics_jsonl);

// The Markdown section (heading included); empty when no run logs env_steps.
std::string RenderEnvStepTable(const std::string& root, const RunSelection& selection, const std::string& metric,
                               int window);

}  // namespace optionher::report
