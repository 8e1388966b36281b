// Runs a task's scripted controller for a number of episodes and scores the final states, at the
// env's threshold (d < 0.05) and at the paper's (d ≤ 0.07 m; Slide ≤ 0.2 m).
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

struct OracleStats {
  int episodes = 0;
  int successes = 0;        // final d < distance_threshold
  int paper_successes = 0;  // final d ≤ paper_success_threshold
  double mean_final_distance = 0.0;
  double max_final_distance = 0.0;
  // Object tasks: the object's top speed in an episode, averaged (how hard Slide's puck is hit).
  double mean_peak_object_speed = 0.0;

  double success_rate() const { return episodes ? static_cast<double>(successes) / episodes : 0.0; }
  double paper_success_rate() const { return episodes ? static_cast<double>(paper_successes) / episodes : 0.0; }
  nlohmann::json ToJson() const;
};

// Episode 0 is reset with `seed`, the following ones continue the env's random stream.
OracleStats EvaluateOracle(FetchEnv& env, int episodes, uint64_t seed);

}  // namespace optionher::fetch
