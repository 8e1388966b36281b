// `random`: uniform random actions in [-1, 1]. A baseline and a LibTorch-free end-to-end check
// of the pipeline (env, metrics, checkpoints, resume) that needs no learner.
#pragma once

#include <memory>

#include "core/algorithm.h"
#include "core/rng.h"

namespace optionher {

class RandomPolicy : public Algorithm {
 public:
  RandomPolicy(const Params& params, AlgorithmContext ctx);
  nlohmann::json Iterate() override;
  int iterations_done() const override { return iterations_; }
  long long env_steps() const override { return env_steps_; }
  void Save(const std::string& dir) const override;
  void Load(const std::string& dir) override;

 private:
  AlgorithmContext ctx_;
  long long horizon_;
  std::unique_ptr<GoalEnv> env_;
  Rng rng_;
  GoalObs obs_;
  int iterations_ = 0;
  long long env_steps_ = 0;
};

}  // namespace optionher
