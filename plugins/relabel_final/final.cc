#include "plugins/relabel_final/final.h"

#include <memory>

#include "core/registry.h"
#include "plugins/hindsight_common/pick_range.h"

namespace optionher {

GoalPick FinalStrategy::Pick(int t, int length, Rng&) const {
  CheckPickArgs(t, length);
  return {length - 1, length - 1};
}

OPTIONHER_REGISTER(RelabelStrategy,
                   PluginInfo{"relabel", "final", "goal from the last step of the piece", {}},
                   [](const Params&) -> std::unique_ptr<RelabelStrategy> { return std::make_unique<FinalStrategy>(); });

}  // namespace optionher
