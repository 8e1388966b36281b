// The rollout: `horizon` env steps with the current policy, episodes that carry on across
// iterations, and each step handed to the core hindsight pipeline, whose relabelled pieces
// (finished episodes and the unfinished piece at the iteration boundary) become relabelled rows.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/episode_outcome.h"
#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/hindsight_pipeline.h"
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

// The learner's state for an observation: [observation, desired goal, achieved goal].
std::vector<double> FlatState(const GoalObs& obs);
// That state normalised with the policy's normaliser: what the policy's networks take.
std::vector<float> PolicyInput(const PolicyView& policy, const GoalObs& obs);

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
};

// Counts behind the object diagnostics (docs/METRICS.md): what the policy did with the object.
// Sums, so the learner forms the means.
struct RolloutDiagnostics {
  // Object envs only (all 0 otherwise): on-policy steps, post-action positions.
  int object_steps = 0;
  int object_hits = 0;                   // steps with ‖gripper − object‖ ≤ the env's distance threshold
  double gripper_object_distance = 0.0;  // Σ ‖gripper − object‖ over the steps
  double object_displacement = 0.0;      // Σ over ended episodes of ‖object at the end − object at the start‖
  int unmoved_successes = 0;             // ended episodes whose goal is within the paper threshold of the object's start
};

struct RolloutResult {
  RowBuffer on_policy;
  RowBuffer relabelled;
  BootstrapState bootstrap;
  std::vector<EpisodeOutcome> episodes;  // episodes that ended during this rollout
  std::vector<int> option_steps;         // on-policy steps per executing option
  int copies_per_transition = 0;         // k in force (summed over wrappers)
  RolloutDiagnostics diagnostics;
  HindsightCounts hindsight;             // what relabelling made of the pieces, and its wall time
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
  void BeginEpisode(const PolicyView& policy, RolloutRandom& random);
  std::vector<float> SampleAction(const PolicyView& policy, const std::vector<double>& state, int option,
                                  RolloutRandom& random) const;
  int SampleOption(const PolicyView& policy, const std::vector<double>& state, RolloutRandom& random) const;
  // Appends the rows of relabelled pieces to the batch, each with its source step's action and options.
  void AppendRelabelled(const std::vector<RelabelledPiece>& pieces, RolloutResult* out) const;
  // Object envs: the per-step and per-episode object diagnostics.
  void CountObjectStep(const GoalObs& next, RolloutDiagnostics* d) const;
  void CountObjectEpisode(const GoalObs& last, RolloutDiagnostics* d) const;

  std::unique_ptr<GoalEnv> env_;
  HindsightPipeline hindsight_;  // holds the running episode's steps some wrapper has not relabelled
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
};

}  // namespace optionher::oc
