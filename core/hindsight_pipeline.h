// The hindsight pipeline every learner drives: the manifest's wrappers, its relabel strategy and
// the env, behind one object, so a learner gets HER and 2HER by calling it rather than by copying
// the option-critic rollout.
//
// On-policy learners (the option-critic family) use it as transitions happen:
//   reward = pipeline.OnPolicyReward(iteration, step);   // the reward the learner learns from
//   pipeline.Record(transition);                         // every step of the running episode
//   pipeline.EndEpisode(iteration, rng, &out);           // when the episode ends
//   pipeline.EndIteration(iteration, rng, &out);         // at the iteration boundary
// and get back the relabelled pieces (each wrapper's rows with the transitions they come from).
// A piece a wrapper keeps across the boundary (relabel_boundary_pieces = false) stays inside the
// pipeline; checkpoint it through pending() / relabelled_upto() and RestorePending().
//
// Off-policy learners (replay buffers) store whole episodes themselves and call ReplayRows at
// sampling time with the transitions they sampled and the strategy's picks.
#pragma once

#include <memory>
#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/rng.h"

namespace optionher {

// What relabelling made of the pieces offered in one call (sums; the learner forms the shares).
struct HindsightCounts {
  int pieces_offered = 0;      // pieces offered to a wrapper whose k_eff > 0
  int pieces_relabelled = 0;   // of those, the pieces that made rows (passed the filter)
  int rows = 0;
  int reward_zero = 0;         // the row's reward is 0
  int goal_reward_zero = 0;    // ‖ag_{t+1} − g'‖ within the env's threshold (the goal part)
  int object_reward_zero = 0;  // object envs: the row's gripper within the threshold of its (virtual) object
  double seconds = 0.0;        // wall time spent relabelling

  void Add(const HindsightCounts& other);
};

// One wrapper's rows for one piece; rows[i].source indexes `transitions`.
struct RelabelledPiece {
  int wrapper = 0;  // index in manifest order
  std::vector<HindsightTransition> transitions;
  std::vector<RelabelledRow> rows;
};

class HindsightPipeline {
 public:
  // `wrappers`, `strategy` and `env` are borrowed; `wrappers` may be null or empty (no hindsight),
  // and then `strategy` may be null.
  HindsightPipeline(const std::vector<std::unique_ptr<Wrapper>>* wrappers, const RelabelStrategy* strategy,
                    const GoalEnv* env);

  bool enabled() const { return wrapper_count() > 0; }
  int wrapper_count() const { return wrappers_ == nullptr ? 0 : static_cast<int>(wrappers_->size()); }
  const Wrapper& wrapper(int w) const { return *(*wrappers_)[w]; }
  const RelabelStrategy& strategy() const { return *strategy_; }

  // The on-policy reward of a step: the env's reward passed through every wrapper in order.
  double OnPolicyReward(int iteration, const StepResult& step) const;
  // k_eff summed over the wrappers.
  int CopiesPerTransition(int iteration) const;

  // On-policy case. Record keeps the step (a no-op without wrappers). EndEpisode relabels, for every
  // wrapper, the steps of the running episode it has not relabelled yet; EndIteration does so for the
  // wrappers that relabel boundary pieces. Pieces come back in wrapper order; steps no wrapper still
  // needs are forgotten.
  void Record(HindsightTransition transition);
  std::vector<RelabelledPiece> EndEpisode(int iteration, Rng& rng, HindsightCounts* counts);
  std::vector<RelabelledPiece> EndIteration(int iteration, Rng& rng, HindsightCounts* counts);

  // Replay case: wrapper `w`'s rows for `plan` over a stored episode (no k schedule, no filter: the
  // learner decides which transitions are relabelled). Rows are checked like the on-policy ones.
  void ReplayRows(int iteration, int w, const std::vector<HindsightTransition>& episode,
                  const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out,
                  HindsightCounts* counts = nullptr) const;

  // The steps of the running episode some wrapper still has to relabel, and per wrapper how many of
  // them it has relabelled already: the state a checkpoint must keep.
  const std::vector<HindsightTransition>& pending() const { return pending_; }
  const std::vector<int>& relabelled_upto() const { return relabelled_upto_; }
  // Throws UserError when the state does not fit this pipeline (another wrapper count, sizes).
  void RestorePending(std::vector<HindsightTransition> pending, std::vector<int> relabelled_upto,
                      const std::string& source);

 private:
  std::vector<RelabelledPiece> Relabel(int iteration, bool at_boundary, Rng& rng, HindsightCounts* counts);
  void CheckRows(const std::vector<HindsightTransition>& piece, std::vector<RelabelledRow>* rows) const;
  void CountRows(const std::vector<HindsightTransition>& piece, const std::vector<RelabelledRow>& rows,
                 HindsightCounts* counts) const;

  const std::vector<std::unique_ptr<Wrapper>>* wrappers_;
  const RelabelStrategy* strategy_;
  const GoalEnv* env_;
  std::vector<HindsightTransition> pending_;
  std::vector<int> relabelled_upto_;  // per wrapper: pending_[0, relabelled_upto_[w]) is done
};

}  // namespace optionher
