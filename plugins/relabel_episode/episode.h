// The `episode` relabel strategy: the goal comes from any step of the piece, past ones included.
#pragma once

#include "core/hindsight.h"

namespace optionher {

// goal_step = e ~ U{0..L−1} whatever t is, and object_step = e, as for `future`.
class EpisodeStrategy : public RelabelStrategy {
 public:
  GoalPick Pick(int t, int length, Rng& rng) const override;
};

}  // namespace optionher
