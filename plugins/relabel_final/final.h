// The `final` relabel strategy: the goal is what the piece finally achieved.
#pragma once

#include "core/hindsight.h"

namespace optionher {

// goal_step = object_step = L−1 for every t; draws no random number.
class FinalStrategy : public RelabelStrategy {
 public:
  GoalPick Pick(int t, int length, Rng& rng) const override;
};

}  // namespace optionher
