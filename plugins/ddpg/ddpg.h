// The `ddpg` learner: off-policy DDPG with hindsight replay (Andrychowicz et al. 2017, in the
// form of OpenAI baselines' her/ddpg.py that Plappert et al. 2018 report on Fetch), written on
// LibTorch modules, autograd and torch::optim::Adam. One Iterate() runs cycles_per_iteration
// baselines cycles: collect full episodes with exploration noise, store them, update the
// normalisers, take batches_per_cycle minibatch steps of critic and actor, move the targets.
// Hindsight goes through core: rows of relabelled transitions come from the manifest's wrapper via
// HindsightPipeline::ReplayRows at sampling time (plugins/ddpg/episode_replay.h). docs/DDPG_HER.md.
//
// Includes LibTorch: only the ddpg plugin's own sources and tests include this header.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <torch/optim/adam.h>

#include "core/algorithm.h"
#include "core/episode_outcome.h"
#include "core/hindsight_pipeline.h"
#include "plugins/ddpg/clipped_normaliser.h"
#include "plugins/ddpg/ddpg_config.h"
#include "plugins/ddpg/episode_replay.h"
#include "plugins/ddpg/networks.h"

namespace optionher::ddpg {

class DdpgLearner : public Algorithm {
 public:
  DdpgLearner(DdpgConfig config, AlgorithmContext context);
  ~DdpgLearner() override;

  nlohmann::json Iterate() override;
  int iterations_done() const override { return iterations_; }
  long long env_steps() const override { return env_steps_; }
  void Save(const std::string& dir) const override;
  void Load(const std::string& dir) override;

  const EpisodeReplay& replay() const { return replay_; }
  Actor& actor() { return actor_; }
  Critic& critic() { return critic_; }

 private:
  struct IterationStats {
    double actor_loss = 0.0, critic_loss = 0.0, q = 0.0;
    int steps = 0;
    long long rows = 0, relabelled = 0;
    double seconds_rollout = 0.0, seconds_sample = 0.0, seconds_update = 0.0;
  };

  StoredEpisode CollectEpisode(int iteration, std::vector<EpisodeOutcome>* outcomes);
  std::vector<double> Act(const GoalObs& obs, bool explore);
  void UpdateNormalisers(const std::vector<StoredEpisode>& episodes, int iteration);
  void TrainStep(int iteration, IterationStats* stats);
  // B × (obs_dim + goal_dim) normalised network inputs.
  torch::Tensor Inputs(const double* obs, const double* goal, int rows) const;
  void Evaluate(nlohmann::json* metrics);
  std::string ConfigFingerprint() const;

  DdpgConfig config_;
  AlgorithmContext context_;
  double max_u_ = 1.0;
  std::unique_ptr<GoalEnv> env_;
  std::unique_ptr<GoalEnv> eval_env_;
  HindsightPipeline pipeline_;
  HindsightSampler sampler_;
  EpisodeReplay replay_;
  ClippedNormaliser obs_norm_, goal_norm_;
  Actor actor_{nullptr}, target_actor_{nullptr};
  Critic critic_{nullptr}, target_critic_{nullptr};
  std::unique_ptr<torch::optim::Adam> actor_adam_, critic_adam_;
  Rng explore_random_, replay_random_, normaliser_random_, buffer_random_;
  uint64_t env_seed_ = 0;
  bool env_started_ = false;
  int iterations_ = 0;
  long long env_steps_ = 0;
  ReplayBatch batch_;  // reused across steps
};

}  // namespace optionher::ddpg
