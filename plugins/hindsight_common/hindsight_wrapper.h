// What the HER and 2HER wrappers share: their common parameters, the k schedule and trajectory
// filter in force, and standard goal relabelling (AppendGoalRows). A wrapper derived from
// HindsightWrapper only decides what its rows contain (Wrapper::MakeRows), and may replace the
// filter (Accepts); planning the passes and checking them is the core's (core/hindsight.h).
#pragma once

#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"
#include "core/params.h"
#include "core/rng.h"

namespace optionher {

// The shared parameters' values; the schema (HindsightSchema) is their only source of defaults.
struct HindsightOptions {
  int k;
  int k_decay;
  bool filter;
  bool relabel_boundary_pieces;
  bool post_action_achieved_slot;
  bool filter_last_pre_action;
};

// The parameter entries every hindsight wrapper declares, and their values.
Schema HindsightSchema();
HindsightOptions ReadHindsightOptions(const Params& params);

class HindsightWrapper : public Wrapper {
 public:
  int CopiesPerTransition(int iteration) const override;
  bool RelabelBoundaryPieces() const override { return options_.relabel_boundary_pieces; }

  // The trajectory filter (when `filter` is on): the piece's object moved (PieceMoved). A variant
  // that wants another filter overrides this; the k schedule and the passes stay the core's.
  bool Accepts(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece) const override;

 protected:
  HindsightWrapper(HindsightOptions options, EnvSpec spec);

  const HindsightOptions& options() const { return options_; }
  const EnvSpec& spec() const { return spec_; }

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
