// How an episode ended, and the metrics every learner derives from its episodes: one success test
// and one place that turns outcomes into `success_paper`, `success_env` and `episode_return`.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/goal_env.h"

namespace optionher {

struct EpisodeOutcome {
  double episode_return = 0.0;  // the rewards the learner saw (a wrapper may have shaped them)
  int length = 0;
  bool success_paper = false;   // final ‖desired − achieved‖ ≤ the env's paper_success_threshold
  bool success_env = false;     // the env's own is_success at the final step
};

// The outcome of an episode whose final step is `last`.
EpisodeOutcome ScoreEpisode(const EnvSpec& spec, const StepResult& last, double episode_return, int length);

// Writes `<prefix>success_paper`, `<prefix>success_env` and `<prefix>episode_return` (means over
// `episodes`) into `metrics`, and, when `count_key` is not empty, the number of episodes under it.
// With no episode the means are left out, never written as 0 (docs/METRICS.md).
void AddEpisodeMetrics(const std::vector<EpisodeOutcome>& episodes, const std::string& prefix,
                       const std::string& count_key, nlohmann::json* metrics);

}  // namespace optionher
