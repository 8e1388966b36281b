// The rollout: `horizon` env steps with the current policy, episodes that carry on across
// iterations, and hindsight relabelling of each episode piece (finished episodes and the
// unfinished piece at the iteration boundary).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/rng.h"
#include "plugins/option_critic/batch.h"
#include "plugins/option_critic/checkpoint_io.h"
#include "plugins/option_critic/networks.h"
#include "plugins/option_critic/normaliser.h"

namespace optionher::oc {

// The acting policy: the network and normaliser as they are before this iteration's update.
struct PolicyView {
  const OptionCriticNetwork* net = nullptr;
  const RunningNormaliser* normaliser = nullptr;
  bool interest = false;  // options are drawn from π_I (interest on) or π_Ω
};

// The random streams the rollout draws from (each checkpointed).
struct RolloutRandom {
  Rng action;       // Gaussian exploration noise
  Rng option;       // option choice at episode starts and after terminations
  Rng termination;  // the termination coin u < β(s_{t+1}, o_t)
  Rng hindsight;    // relabelling draws
};

struct RolloutSettings {
  int horizon = 2001;
  // The first action of an iteration was drawn before the previous update (the reference draws
  // it before handing the batch over).
  bool stale_boundary_action = true;
  double paper_success_threshold = 0.05;
};

struct EpisodeOutcome {
  double episode_return = 0.0;  // the rewards the learner saw (wrapper-shaped)
  int length = 0;
  bool success_paper = false;   // final ‖desired − achieved‖ ≤ the paper's threshold
  bool success_env = false;     // the env's own is_success at the final step
};

// Counts behind the diagnostic metrics (docs/METRICS.md): what the policy did with the object and
// what relabelling made of the pieces. Sums, so the learner forms the means.
struct RolloutDiagnostics {
  // Object envs only (all 0 otherwise): on-policy steps, post-action positions.
  int object_steps = 0;
  int object_hits = 0;                   // steps with ‖gripper − object‖ ≤ the env's distance threshold
  double gripper_object_distance = 0.0;  // Σ ‖gripper − object‖ over the steps
  double object_displacement = 0.0;      // Σ over ended episodes of ‖object at the end − object at the start‖
  int unmoved_successes = 0;             // ended episodes whose goal is within the paper threshold of the object's start
  // Hindsight: pieces offered to a wrapper whose k_eff > 0, those that made rows (passed the filter),
  // and the relabelled rows by their reward parts.
  int pieces_offered = 0;
  int pieces_relabelled = 0;
  int rows = 0;
  int reward_zero = 0;         // the row's reward is 0
  int goal_reward_zero = 0;    // ‖ag_{t+1} − g'‖ ≤ threshold (the goal part)
  int object_reward_zero = 0;  // object envs: the row's gripper within the threshold of its (virtual) object
};

struct RolloutResult {
  RowBuffer on_policy;
  RowBuffer relabelled;
  BootstrapState bootstrap;
  std::vector<EpisodeOutcome> episodes;  // episodes that ended during this rollout
  std::vector<int> option_steps;         // on-policy steps per executing option
  int copies_per_transition = 0;         // k in force (summed over wrappers)
  double relabel_seconds = 0.0;
  RolloutDiagnostics diagnostics;
};

class RolloutCollector {
 public:
  // `wrappers` and `strategy` are borrowed and may be empty / null.
  RolloutCollector(std::unique_ptr<GoalEnv> env, const std::vector<std::unique_ptr<Wrapper>>* wrappers,
                   const RelabelStrategy* strategy, RolloutSettings settings, uint64_t env_seed);

  RolloutResult Collect(const PolicyView& policy, int iteration, RolloutRandom& random);

  const GoalEnv& env() const { return *env_; }
  void Save(CheckpointWriter& out) const;
  void Load(const CheckpointReader& in);

 private:
  struct PieceStep {
    HindsightTransition transition;
    RowMeta meta;
  };

  std::vector<double> FlatState(const GoalObs& obs) const;
  void BeginEpisode(const PolicyView& policy, RolloutRandom& random);
  std::vector<float> SampleAction(const PolicyView& policy, const std::vector<double>& state, int option,
                                  RolloutRandom& random) const;
  int SampleOption(const PolicyView& policy, const std::vector<double>& state, RolloutRandom& random) const;
  // Relabels, for every wrapper (or only those that relabel boundary pieces), the steps of the
  // running episode it has not relabelled yet; forgets the steps no wrapper still needs.
  void RelabelPieces(int iteration, bool at_boundary, RolloutRandom& random, RolloutResult* out);
  // Counts the reward parts of the rows a wrapper made from `transitions`.
  void CountRelabelledRewards(const std::vector<HindsightTransition>& transitions,
                              const std::vector<RelabelledRow>& rows, RolloutDiagnostics* d) const;
  // Object envs: the per-step and per-episode object diagnostics.
  void CountObjectStep(const GoalObs& next, RolloutDiagnostics* d) const;
  void CountObjectEpisode(const GoalObs& last, RolloutDiagnostics* d) const;

  std::unique_ptr<GoalEnv> env_;
  const std::vector<std::unique_ptr<Wrapper>>* wrappers_;
  const RelabelStrategy* strategy_;
  RolloutSettings settings_;
  uint64_t env_seed_;
  int state_dim_ = 0;
  int action_dim_ = 0;

  // State carried across iterations.
  bool started_ = false;
  GoalObs obs_;
  int option_ = 0;
  int prev_option_ = 0;
  bool episode_start_ = true;
  std::optional<std::vector<float>> pending_action_;
  double episode_return_ = 0.0;
  int episode_length_ = 0;
  std::vector<double> episode_object_start_;  // object envs: the object's position at the episode's reset
  std::vector<PieceStep> piece_;     // the running episode's steps some wrapper has not relabelled
  std::vector<int> relabelled_upto_; // per wrapper: piece_[0, relabelled_upto_[w]) is done
};

}  // namespace optionher::oc
