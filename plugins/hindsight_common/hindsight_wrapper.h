// What the HER and 2HER wrappers share: their common parameters, the k schedule and trajectory
// filter in force, the pass-by-pass planning of relabelled rows, and standard goal relabelling.
// A wrapper derived from HindsightWrapper only decides what its rows contain (MakeRows).
#pragma once

#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/params.h"
#include "core/rng.h"

namespace optionher {

struct HindsightOptions {
  int k = 4;
  int k_decay = 0;
  bool filter = true;
  bool relabel_boundary_pieces = true;
  bool post_action_achieved_slot = true;
  bool filter_last_pre_action = true;
};

// The parameter entries every hindsight wrapper declares, and their values.
Schema HindsightSchema();
HindsightOptions ReadHindsightOptions(const Params& params);

// One relabelled copy of transition `source` (an index into the piece), before its contents exist.
struct PlannedRow {
  int source = 0;
  GoalPick pick;
};

// The picks of `copies` passes over a piece of `length` transitions: pass by pass, each pass in time
// order, one strategy call per row, so the random draws come in the reference's order.
std::vector<PlannedRow> PlanPasses(int length, int copies, const RelabelStrategy& strategy, Rng& rng);

class HindsightWrapper : public Wrapper {
 public:
  int CopiesPerTransition(int iteration) const override;
  bool RelabelBoundaryPieces() const override { return options_.relabel_boundary_pieces; }

  // Makes k_eff copies of every transition of a piece that passes the filter (when it is on) and
  // nothing otherwise; no random number is drawn for a piece that makes no rows.
  void Relabel(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
               const RelabelStrategy& strategy, Rng& rng, std::vector<RelabelledRow>* out) const final;

 protected:
  HindsightWrapper(HindsightOptions options, EnvSpec spec);

  const HindsightOptions& options() const { return options_; }
  const EnvSpec& spec() const { return spec_; }

  // Appends the rows of `plan`, in its order, for a piece that passed the filter.
  virtual void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                        const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const = 0;

  // Standard HER rows: the observation of s_t, desired goal g' = ag_{goal_step+1}, the achieved-goal
  // slot ag_{t+1} (or ag_t without post_action_achieved_slot), and reward ComputeReward(ag_{t+1}, g')
  // from the env, in one batched call.
  void AppendGoalRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                      const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const;

 private:
  HindsightOptions options_;
  EnvSpec spec_;
};

}  // namespace optionher
