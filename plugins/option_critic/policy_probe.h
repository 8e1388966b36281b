// What a trained policy does with the object, episode by episode: the rollout's object
// diagnostics (docs/METRICS.md) without any learning, so one policy can be run on several envs —
// the same checkpoint on both physics engines, say — and the behaviours compared directly.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/goal_env.h"
#include "plugins/option_critic/rollout.h"

namespace optionher::oc {

struct ProbedEpisode {
  bool success_paper = false;  // final ‖desired − achieved‖ ≤ the paper's threshold
  int steps = 0;
  std::vector<int> option_steps;  // steps per executing option
  // Object envs only (zeros otherwise), from post-action observations.
  bool moved = false;          // the trajectory filter: first vs last pre-action object position, ±δ
  int hit_steps = 0;           // steps with ‖gripper − object‖ ≤ the env's distance threshold
  double closest = 0.0;        // smallest ‖gripper − object‖ of the episode
  double mean_distance = 0.0;  // mean ‖gripper − object‖ over the steps
  double displacement = 0.0;   // ‖object at the end − object at the reset‖
  std::array<double, 3> grip_mean{};  // mean gripper position over the steps
  std::array<double, 3> grip_end{};   // gripper position after the last step
};

// Runs `episodes` episodes of `policy` on `env`. Episode e is reset with seed + e and draws its
// options, terminations and action noise from streams of (seed, e) alone, so two envs that share
// the task logic see the same goals, the same starts and the same noise. Stochastic (the
// rollout's behaviour: options from π_I or π_Ω, the termination coin, Gaussian action noise) or,
// with `greedy`, the evaluation's behaviour (greedy options, re-chosen when β > 0.5, mean actions).
std::vector<ProbedEpisode> ProbePolicy(GoalEnv& env, const PolicyView& policy, int episodes, uint64_t seed,
                                       bool greedy);

}  // namespace optionher::oc
