// Deterministic evaluation on separate episodes: the greedy option (argmax π_I) at episode
// starts and whenever β(s, o) > 0.5, and the mean action of the executing option.
#pragma once

#include <cstdint>

#include "core/goal_env.h"
#include "plugins/option_critic/rollout.h"

namespace optionher::oc {

struct EvaluationResult {
  int episodes = 0;
  double success_paper = 0.0;  // share of episodes whose final ‖desired − achieved‖ ≤ the paper's threshold
  double success_env = 0.0;    // share with the env's is_success at the final step
  double episode_return = 0.0; // mean env reward sum (unshaped)
};

// Runs `episodes` episodes on `env`, the first one reset with `seed`, the others continuing
// the env's random stream. Episodes end when the env terminates or truncates (or after
// max_episode_steps).
EvaluationResult EvaluateGreedy(GoalEnv& env, const PolicyView& policy, int episodes, uint64_t seed,
                                double paper_success_threshold);

}  // namespace optionher::oc
