#include "plugins/relabel_episode/episode.h"

#include <memory>

#include "core/registry.h"
#include "plugins/hindsight_common/pick_range.h"

namespace optionher {

GoalPick EpisodeStrategy::Pick(int t, int length, Rng& rng) const {
  CheckPickArgs(t, length);
  const int e = static_cast<int>(rng.UniformInt(0, length));
  return {e, e};
}

OPTIONHER_REGISTER(RelabelStrategy,
                   PluginInfo{"relabel", "episode", "goal from a step drawn uniformly from the whole piece", {}},
                   [](const Params&) -> std::unique_ptr<RelabelStrategy> { return std::make_unique<EpisodeStrategy>(); });

}  // namespace optionher
