// The precondition every relabel strategy shares.
#pragma once

namespace optionher {

// Throws std::logic_error unless 0 ≤ t < length: a strategy is only asked about a transition of
// the piece it relabels.
void CheckPickArgs(int t, int length);

}  // namespace optionher
