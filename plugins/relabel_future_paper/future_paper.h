// The `future_paper` relabel strategy: the reference's double-sampled future.
#pragma once

#include "core/hindsight.h"

namespace optionher {

// f1 ~ U{t..L−1}, then f2 ~ U{f1..L−1} (two draws, in that order); goal_step = f2 and
// object_step = f1. So the virtual object (2HER) is a gripper position no later than the step whose
// outcome becomes the goal, and goals lean towards the end of the piece: for t = 0 and L = 50 the
// mean goal_step is 36.75, where `future` gives 24.5.
class FuturePaperStrategy : public RelabelStrategy {
 public:
  GoalPick Pick(int t, int length, Rng& rng) const override;
};

}  // namespace optionher
