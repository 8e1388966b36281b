#include "plugins/her/her.h"

#include <memory>

#include "core/registry.h"

namespace optionher {

Her::Her(const Params& params, const EnvSpec& spec) : HindsightWrapper(ReadHindsightOptions(params), spec) {}

Schema Her::ParamSchema() { return HindsightSchema(); }

void Her::MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                   const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const {
  AppendGoalRows(ctx, piece, plan, out);
}

OPTIONHER_REGISTER(Wrapper,
                   PluginInfo{"wrapper", "her", "hindsight goal relabelling of every episode piece (HER)",
                              Her::ParamSchema(), /*conflicts=*/{"2her"}}
                       .WithConflictGroups({"goal_relabelling"})
                       .WithTestParams({{"k", 1}, {"filter", false}}),
                   [](const Params& params, const EnvSpec& spec) -> std::unique_ptr<Wrapper> {
                     return std::make_unique<Her>(params, spec);
                   });

}  // namespace optionher
