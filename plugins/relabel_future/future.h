// The `future` relabel strategy: standard HER-future, one index uniform over the remaining steps.
#pragma once

#include "core/hindsight.h"

namespace optionher {

// goal_step = f ~ U{t..L−1} (inclusive of t, so the goal can be the outcome of transition t itself),
// and object_step = f: the virtual object is where the gripper was just before the step whose
// outcome becomes the goal.
class FutureStrategy : public RelabelStrategy {
 public:
  GoalPick Pick(int t, int length, Rng& rng) const override;
};

}  // namespace optionher
