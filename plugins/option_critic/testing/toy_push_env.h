// A tiny goal env for the learner tests: a point "gripper" in 3-D that pushes a point "object"
// towards a goal, with the Fetch observation layout the hindsight wrappers rely on
// ([gripper(3), object(3), object − gripper(3)]). Without an object it is a reach task (the
// achieved goal is the gripper). Steps cost nothing, so tests can run whole iterations.
//
// Test binaries that compile toy_push_env.cc also get it registered as the envs "ToyPush" and
// "ToyReach" (parameters max_episode_steps, goal_range), so a test builds a learner on it from a
// manifest: BuildAlgorithm({"name": "t", "env": "ToyPush", "algorithm": ...}, seed).
#pragma once

#include <optional>
#include <vector>

#include "core/goal_env.h"
#include "core/rng.h"

namespace optionher::testing {

struct ToyPushSettings {
  bool has_object = true;
  int max_episode_steps = 10;
  double goal_range = 0.15;
};

class ToyPushEnv : public GoalEnv {
 public:
  explicit ToyPushEnv(ToyPushSettings settings = {});
  // The registered form: max_episode_steps and goal_range from `params`.
  ToyPushEnv(bool has_object, const Params& params);

  const EnvSpec& spec() const override { return spec_; }
  GoalObs Reset(std::optional<uint64_t> seed = std::nullopt) override;
  StepResult Step(const std::vector<double>& action) override;
  nlohmann::json Snapshot() const override;
  void Restore(const nlohmann::json& snapshot) override;
  int elapsed_steps() const override { return steps_; }

 private:
  GoalObs Observe() const;

  ToyPushSettings settings_;
  EnvSpec spec_;
  Rng rng_;
  std::vector<double> gripper_, object_, goal_;
  int steps_ = 0;
};

}  // namespace optionher::testing
