// Tiny plugins that exist only inside the core test binary, so the registry, manifests and the
// runner are tested without any real env or learner.
#pragma once

#include "core/algorithm.h"
#include "core/goal_env.h"
#include "core/hindsight.h"

namespace optionher::testing {

// The rows of `plan` with the picked future achieved goal as desired goal and reward 0: enough for
// tests of who asks a wrapper for rows and how they travel, not of what a real wrapper computes.
void AppendPickedGoalRows(const std::vector<HindsightTransition>& piece, const std::vector<PlannedRow>& plan,
                          std::vector<RelabelledRow>* out);

// A point on a line: action[0] moves it by 0.1·clip(a), goal drawn in [-1, 1].
class LineEnv : public GoalEnv {
 public:
  explicit LineEnv(const Params& params);
  const EnvSpec& spec() const override { return spec_; }
  GoalObs Reset(std::optional<uint64_t> seed) override;
  StepResult Step(const std::vector<double>& action) override;
  nlohmann::json Snapshot() const override;
  void Restore(const nlohmann::json& snapshot) override;
  int elapsed_steps() const override { return steps_; }

 private:
  GoalObs Obs() const;
  EnvSpec spec_;
  Rng rng_;
  double x_ = 0.0, goal_ = 0.0;
  int steps_ = 0;
};

}  // namespace optionher::testing
