// Hindsight relabelling interfaces: `wrapper` plugins (HER, 2HER) and `relabel` plugins
// (goal-selection strategies). Both are LibTorch-free: a wrapper turns the transitions of an
// episode piece into relabelled rows, and the learner recomputes every network quantity on them.
// Learners do not drive wrappers directly: core/hindsight_pipeline.h does, for the on-policy case
// (pieces relabelled as episodes end) and for the replay case (rows made at sampling time).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/goal_env.h"
#include "core/params.h"
#include "core/rng.h"

namespace optionher {

// One transition of an episode piece, as a learner records it.
struct HindsightTransition {
  std::vector<double> obs;            // pre-action observation part of s_t
  std::vector<double> achieved;       // pre-action achieved goal ag_t
  std::vector<double> desired;        // the episode's goal g
  std::vector<double> next_obs;       // post-action observation
  std::vector<double> next_achieved;  // post-action achieved goal ag_{t+1}
  double env_reward = 0.0;            // the env's sparse reward for this step
  // The learner's own per-step data, carried untouched (and checkpointed with a kept piece): the
  // executed action, and integers such as the executing option.
  std::vector<double> action;
  std::vector<int64_t> tags;
};

// The transition of a step taken from the state whose observation was `before` (action and tags empty).
HindsightTransition TransitionOf(const GoalObs& before, const StepResult& step);

// A relabelled copy of transition `source` of its piece. The learner keeps the source's action
// and its own per-step data, and recomputes everything else from these parts.
struct RelabelledRow {
  int source = 0;
  std::vector<double> obs;
  std::vector<double> desired;
  std::vector<double> achieved;
  double reward = 0.0;
  // The row starts a pass over its piece (the on-policy case makes pass after pass, each in the
  // piece's time order); set by the pipeline.
  bool pass_start = false;
};

// Which future steps a relabelled copy of transition t (of a piece of length L) uses.
struct GoalPick {
  int goal_step = 0;    // the virtual goal is ag_{goal_step + 1}, i.e. next_achieved[goal_step]
  int object_step = 0;  // 2HER: the virtual object is the pre-action gripper position at this step
};

// One relabelled copy of transition `source` (an index into the piece), before its contents exist.
struct PlannedRow {
  int source = 0;
  GoalPick pick;
};

class RelabelStrategy {
 public:
  static constexpr const char* kKind = "relabel";
  using Factory = std::function<std::unique_ptr<RelabelStrategy>(const Params&)>;
  virtual ~RelabelStrategy() = default;
  virtual GoalPick Pick(int t, int length, Rng& rng) const = 0;
};

struct HindsightContext {
  int iteration = 0;             // 0-based iteration index n
  const GoalEnv* env = nullptr;  // spec, batched ComputeReward
};

class Wrapper {
 public:
  static constexpr const char* kKind = "wrapper";
  using Factory = std::function<std::unique_ptr<Wrapper>(const Params&, const EnvSpec&)>;
  virtual ~Wrapper() = default;

  // Reward the learner sees for an on-policy step (2HER's shaping); the default is the env's own.
  virtual double OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const {
    (void)ctx;
    return step.reward;
  }

  // On-policy case: relabelled copies per transition in force at this iteration (k_eff; 0 = none).
  virtual int CopiesPerTransition(int iteration) const = 0;

  // On-policy case: whether the unfinished episode piece at an iteration boundary is relabelled on
  // its own, into this iteration's batch (the reference). When false, the pipeline keeps that piece
  // and relabels it together with the rest of its episode when the episode ends.
  virtual bool RelabelBoundaryPieces() const { return true; }

  // On-policy case: whether a (non-empty) piece is relabelled at all (HER's trajectory filter).
  virtual bool Accepts(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece) const {
    (void)ctx;
    (void)piece;
    return true;
  }

  // Both cases: appends the rows of `plan`, in its order, to `out`. Every pick lies inside the
  // piece. The on-policy case calls it with k_eff passes over an accepted piece; the replay case
  // with the transitions it sampled from a stored episode.
  virtual void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                        const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const = 0;
};

// The picks of `copies` passes over a piece of `length` transitions: pass by pass, each pass in time
// order, one strategy call per row, so the random draws come in the reference's order.
std::vector<PlannedRow> PlanPasses(int length, int copies, const RelabelStrategy& strategy, Rng& rng);

// Throws std::logic_error unless every transition of `piece` has the env's sizes and every row of
// `plan` (source and picks) lies inside the piece: a learner or strategy bug, not a user error.
void CheckPlan(const EnvSpec& spec, const std::vector<HindsightTransition>& piece, const std::vector<PlannedRow>& plan);

// The on-policy relabelling of one piece by one wrapper: nothing when k_eff is 0, the piece is
// empty or the wrapper does not accept it (no random number is drawn then); otherwise k_eff passes
// (PlanPasses) made into rows by the wrapper. Throws std::logic_error on a malformed piece, a pick
// outside it, or a context without an env (learner or strategy bugs).
void RelabelPiece(const Wrapper& wrapper, const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                  const RelabelStrategy& strategy, Rng& rng, std::vector<RelabelledRow>* out);

}  // namespace optionher
