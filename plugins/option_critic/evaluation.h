// Deterministic evaluation on separate episodes: the greedy option (argmax π_I) at episode
// starts and whenever β(s, o) > 0.5, and the mean action of the executing option.
#pragma once

#include <cstdint>

#include <vector>

#include "core/episode_outcome.h"
#include "core/goal_env.h"
#include "plugins/option_critic/rollout.h"

namespace optionher::oc {

// Runs `episodes` episodes on `env`, the first one reset with `seed`, the others continuing
// the env's random stream. Episodes end when the env terminates or truncates (or after
// max_episode_steps). Returns are env rewards, unshaped.
std::vector<EpisodeOutcome> EvaluateGreedy(GoalEnv& env, const PolicyView& policy, int episodes, uint64_t seed);

}  // namespace optionher::oc
