// The "k decay" schedule of HER: how many relabelled copies of each transition an iteration makes.
#pragma once

namespace optionher {

// k_eff(n) = k − floor(n / k_decay), never below 0, for the 0-based iteration n; k_decay ≤ 0 keeps
// k constant. Relabelling stops for good once k_eff reaches 0, i.e. from iteration k·k_decay.
int EffectiveK(int k, int k_decay, int iteration);

}  // namespace optionher
