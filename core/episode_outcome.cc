#include "core/episode_outcome.h"

namespace optionher {

EpisodeOutcome ScoreEpisode(const EnvSpec& spec, const StepResult& last, double episode_return, int length) {
  EpisodeOutcome e;
  e.episode_return = episode_return;
  e.length = length;
  e.success_paper = GoalDistance(last.obs.desired_goal.data(), last.obs.achieved_goal.data(), spec.goal_dim) <=
                    spec.paper_success_threshold;
  e.success_env = last.is_success;
  return e;
}

void AddEpisodeMetrics(const std::vector<EpisodeOutcome>& episodes, const std::string& prefix,
                       const std::string& count_key, nlohmann::json* metrics) {
  const int n = static_cast<int>(episodes.size());
  if (!count_key.empty()) (*metrics)[count_key] = n;
  if (n == 0) return;
  double success_paper = 0.0, success_env = 0.0, episode_return = 0.0;
  for (const EpisodeOutcome& e : episodes) {
    success_paper += e.success_paper;
    success_env += e.success_env;
    episode_return += e.episode_return;
  }
  (*metrics)[prefix + "success_paper"] = success_paper / n;
  (*metrics)[prefix + "success_env"] = success_env / n;
  (*metrics)[prefix + "episode_return"] = episode_return / n;
}

}  // namespace optionher
