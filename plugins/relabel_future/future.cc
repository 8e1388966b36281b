#include "plugins/relabel_future/future.h"

#include <memory>

#include "core/registry.h"
#include "plugins/hindsight_common/pick_range.h"

namespace optionher {

GoalPick FutureStrategy::Pick(int t, int length, Rng& rng) const {
  CheckPickArgs(t, length);
  const int f = static_cast<int>(rng.UniformInt(t, length));
  return {f, f};
}

OPTIONHER_REGISTER(RelabelStrategy,
                   PluginInfo{"relabel", "future", "goal from a future step drawn uniformly from t..L-1", {}},
                   [](const Params&) -> std::unique_ptr<RelabelStrategy> { return std::make_unique<FutureStrategy>(); });

}  // namespace optionher
