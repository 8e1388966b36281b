// The trajectory filter of HER and 2HER: relabel a piece only if its object moved.
#pragma once

#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"

namespace optionher {

// numpy.allclose semantics: |a_i − b_i| ≤ atol + rtol·|b_i| for every i. A NaN is never close.
bool AllClose(const double* a, const double* b, int n, double atol, double rtol = 1e-5);

// Whether the tracked position differs (NOT AllClose, atol = spec.object_moved_tolerance) between the
// first and the last state of `piece`. The tracked position is the object position in the
// observation when the env has one, otherwise the achieved goal. With `last_pre_action` the last
// state is the pre-action state of the final transition, so movement caused by the final action is
// not counted and a one-step piece never passes (the reference); otherwise it is the state after the
// final action. An empty piece never passes.
bool PieceMoved(const std::vector<HindsightTransition>& piece, const EnvSpec& spec, bool last_pre_action);

}  // namespace optionher
