// The replay buffer of whole episodes and the hindsight sampler over it. Sampling follows
// baselines' her/her_sampler.py: an episode uniformly, a step t uniformly in it, and with
// probability future_p a relabelled row — the goal picked by the manifest's relabel strategy and
// the row (observation, goal, reward) made by the manifest's wrapper through the core hindsight
// pipeline; otherwise the step as it happened, with the reward the learner saw on-policy.
// LibTorch-free.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/hindsight_pipeline.h"
#include "core/rng.h"

namespace optionher::ddpg {

struct StoredEpisode {
  // The episode's L transitions, then one sentinel transition whose observation is the final state
  // s_L: the relabelled next state of step t is the wrapper's row for step t + 1 under the same pick.
  std::vector<HindsightTransition> steps;
  std::vector<double> rewards;      // per step: the reward the learner saw (the pipeline's on-policy reward)
  std::vector<uint8_t> terminated;  // per step: the env terminated the episode there
  int length() const { return static_cast<int>(rewards.size()); }
};

// Appends the sentinel to `episode.steps` (which must hold exactly its L >= 1 transitions).
void AddSentinel(StoredEpisode* episode, int action_dim);

// A minibatch, row-major: `size` rows of each part.
struct ReplayBatch {
  int size = 0;
  std::vector<double> obs, goal, next_obs, action;  // obs_dim, goal_dim, obs_dim, action_dim per row
  std::vector<float> reward;
  std::vector<float> bootstrap;  // 1, or 0 after a terminating step whose own goal the row keeps
  int relabelled = 0;            // rows whose goal came from the relabel strategy
  void Clear();
};

class EpisodeReplay {
 public:
  EpisodeReplay(EnvSpec spec, long long capacity);

  // Stores a finished episode (with its sentinel). While the buffer would exceed its capacity in
  // transitions, a stored episode drawn uniformly with `rng` is dropped first (baselines replaces
  // random episodes of a full buffer). Returns the index the episode now has.
  int Store(StoredEpisode episode, Rng& rng);

  int episodes() const { return static_cast<int>(episodes_.size()); }
  long long transitions() const { return transitions_; }
  long long capacity() const { return capacity_; }
  const StoredEpisode& episode(int i) const { return episodes_[i]; }
  const EnvSpec& spec() const { return spec_; }

  // Replaces the contents (checkpoints); throws std::logic_error when they do not fit the spec.
  void Restore(std::vector<StoredEpisode> episodes);

 private:
  EnvSpec spec_;
  long long capacity_;
  std::vector<StoredEpisode> episodes_;
  long long transitions_ = 0;
};

class HindsightSampler {
 public:
  // `pipeline` is borrowed; without a wrapper (or with future_p = 0) no row is relabelled.
  HindsightSampler(const HindsightPipeline* pipeline, double future_p, bool mask_terminal);

  // Appends `count` rows to `out`, drawn from the `choices` episodes `episode(i)` returns.
  // Throws std::logic_error when there is none.
  void Sample(int choices, const std::function<const StoredEpisode&(int)>& episode, int count, int iteration,
              Rng& rng, ReplayBatch* out) const;
  // The same over every episode of `replay`.
  void Sample(const EpisodeReplay& replay, int count, int iteration, Rng& rng, ReplayBatch* out) const;

 private:
  const HindsightPipeline* pipeline_;
  double future_p_;
  bool mask_terminal_;
};

}  // namespace optionher::ddpg
