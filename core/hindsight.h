// Hindsight relabelling interfaces: `wrapper` plugins (HER, 2HER) and `relabel` plugins
// (goal-selection strategies). Both are LibTorch-free: they turn an episode piece into
// relabelled rows, and the learner recomputes every network quantity on those rows.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/goal_env.h"
#include "core/params.h"
#include "core/rng.h"

namespace optionher {

// One transition of an episode piece as the rollout stores it.
struct HindsightTransition {
  std::vector<double> obs;            // pre-action observation part of s_t
  std::vector<double> achieved;       // pre-action achieved goal ag_t
  std::vector<double> desired;        // the episode's goal g
  std::vector<double> next_obs;       // post-action observation
  std::vector<double> next_achieved;  // post-action achieved goal ag_{t+1}
  double env_reward = 0.0;            // the env's sparse reward for this step
};

// A relabelled copy of transition `source`. The learner keeps the source's action, option,
// previous option and episode-start flag, and recomputes everything else from these parts.
struct RelabelledRow {
  int source = 0;
  std::vector<double> obs;
  std::vector<double> desired;
  std::vector<double> achieved;
  double reward = 0.0;
};

// Which future steps a relabelled copy of transition t (of a piece of length L) uses.
struct GoalPick {
  int goal_step = 0;    // the virtual goal is ag_{goal_step + 1}, i.e. next_achieved[goal_step]
  int object_step = 0;  // 2HER: the virtual object is the pre-action gripper position at this step
};

class RelabelStrategy {
 public:
  static constexpr const char* kKind = "relabel";
  using Factory = std::function<std::unique_ptr<RelabelStrategy>(const Params&)>;
  virtual ~RelabelStrategy() = default;
  virtual GoalPick Pick(int t, int length, Rng& rng) const = 0;
};

struct HindsightContext {
  int iteration = 0;       // 0-based iteration index n
  const GoalEnv* env = nullptr;  // spec, batched ComputeReward, position accessors
};

class Wrapper {
 public:
  static constexpr const char* kKind = "wrapper";
  using Factory = std::function<std::unique_ptr<Wrapper>(const Params&, const EnvSpec&)>;
  virtual ~Wrapper() = default;

  // Reward the learner sees for an on-policy step whose post-action observation is `next`
  // (2HER's shaping); the default is the env's own reward.
  virtual double OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const {
    (void)ctx;
    return step.reward;
  }

  // Relabelled copies per transition in force at this iteration (k_eff; 0 = no relabelling).
  virtual int CopiesPerTransition(int iteration) const = 0;

  // Whether the unfinished episode piece at an iteration boundary is relabelled on its own, into
  // this iteration's batch (the reference). When false, the learner keeps that piece and passes it
  // to Relabel together with the rest of its episode when the episode ends.
  virtual bool RelabelBoundaryPieces() const { return true; }

  // Appends the relabelled rows of one episode piece (a finished episode, or the unfinished
  // piece at an iteration boundary) to `out`.
  virtual void Relabel(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                       const RelabelStrategy& strategy, Rng& rng, std::vector<RelabelledRow>* out) const = 0;
};

}  // namespace optionher
