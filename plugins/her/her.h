// The `her` wrapper: Hindsight Experience Replay as the reference applies it to each episode piece.
// Every relabelled row replaces the desired goal with a future achieved goal chosen by the relabel
// strategy and gets the env's reward for that goal; the observation itself is left unchanged.
#pragma once

#include "core/goal_env.h"
#include "core/params.h"
#include "plugins/hindsight_common/hindsight_wrapper.h"

namespace optionher {

class Her : public HindsightWrapper {
 public:
  Her(const Params& params, const EnvSpec& spec);
  static Schema ParamSchema();

  void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override;
};

}  // namespace optionher
