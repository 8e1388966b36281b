#include "plugins/relabel_future_paper/future_paper.h"

#include <memory>

#include "core/registry.h"
#include "plugins/hindsight_common/pick_range.h"

namespace optionher {

GoalPick FuturePaperStrategy::Pick(int t, int length, Rng& rng) const {
  CheckPickArgs(t, length);
  const int f1 = static_cast<int>(rng.UniformInt(t, length));
  const int f2 = static_cast<int>(rng.UniformInt(f1, length));
  return {f2, f1};
}

OPTIONHER_REGISTER(RelabelStrategy,
                   PluginInfo{"relabel", "future_paper",
                              "the reference's double-sampled future: f1 ~ U{t..L-1}, goal from f2 ~ U{f1..L-1}", {}},
                   [](const Params&) -> std::unique_ptr<RelabelStrategy> {
                     return std::make_unique<FuturePaperStrategy>();
                   });

}  // namespace optionher
