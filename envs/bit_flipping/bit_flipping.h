// `BitFlipping`: the n-bit flipping goal env (Andrychowicz et al. 2017), a fast sparse-reward task
// for testing hindsight relabelling without physics.
//
// State and goal are n bits (float64 0/1). An action is a vector in R^n and flips the bit at its
// argmax (the lowest index on ties), one flip per step. Reward is 0 when every bit matches the goal
// and −1 otherwise; the episode terminates on success and is truncated after max_episode_steps.
// A uniformly random policy succeeds in about 3 % of episodes at n = 8 and under 0.1 % at n = 15, so
// learning it from the sparse reward alone is hard, while relabelling with achieved goals is not.
#pragma once

#include <optional>
#include <vector>

#include "core/goal_env.h"
#include "core/params.h"
#include "core/rng.h"

namespace optionher {

class BitFlipping : public GoalEnv {
 public:
  explicit BitFlipping(const Params& params);
  static Schema ParamSchema();

  const EnvSpec& spec() const override { return spec_; }
  GoalObs Reset(std::optional<uint64_t> seed = std::nullopt) override;
  StepResult Step(const std::vector<double>& action) override;
  nlohmann::json Snapshot() const override;
  void Restore(const nlohmann::json& snapshot) override;
  int elapsed_steps() const override { return steps_; }

 private:
  GoalObs Observe() const;

  EnvSpec spec_;
  Rng rng_;
  std::vector<double> bits_;
  std::vector<double> goal_;
  int steps_ = 0;
  bool started_ = false;  // Reset has been called
  bool over_ = false;     // the current episode terminated or was truncated
};

}  // namespace optionher
