#include "envs/fetch/oracle_evaluation.h"

#include <algorithm>

#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

nlohmann::json OracleStats::ToJson() const {
  return {{"episodes", episodes},
          {"successes", successes},
          {"success_rate", success_rate()},
          {"paper_successes", paper_successes},
          {"success_rate_paper", paper_success_rate()},
          {"mean_final_distance", mean_final_distance},
          {"max_final_distance", max_final_distance},
          {"mean_peak_object_speed", mean_peak_object_speed}};
}

OracleStats EvaluateOracle(FetchEnv& env, int episodes, uint64_t seed) {
  const auto policy = MakeScriptedPolicy(env.task());
  const EnvSpec& spec = env.spec();
  OracleStats stats;
  for (int episode = 0; episode < episodes; ++episode) {
    GoalObs obs = episode == 0 ? env.Reset(seed) : env.Reset();
    policy->BeginEpisode();
    double peak_speed = 0.0;
    for (bool over = false; !over;) {
      const StepResult step = env.Step(policy->Act(obs));
      obs = step.obs;
      over = step.terminated || step.truncated;
      if (spec.has_object) peak_speed = std::max(peak_speed, Norm(ObsView(obs).object_velocity));
    }
    const double d = GoalDistance(obs.achieved_goal.data(), obs.desired_goal.data(), spec.goal_dim);
    ++stats.episodes;
    stats.successes += d < spec.distance_threshold;
    stats.paper_successes += d <= spec.paper_success_threshold;
    stats.mean_final_distance += d / episodes;
    stats.max_final_distance = std::max(stats.max_final_distance, d);
    stats.mean_peak_object_speed += peak_speed / episodes;
  }
  return stats;
}

}  // namespace optionher::fetch
