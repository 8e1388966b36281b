// Advantages and targets of one batch, from the pre-update network's values
// on the N rows and the bootstrap state.
#pragma once

#include <vector>

#include "plugins/option_critic/batch.h"
#include "plugins/option_critic/networks.h"

namespace optionher::oc {

struct Advantages {
  // Option-value GAE, δ_t = r_t + γ·Q(s_{t+1}, o_{t+1}) − Q(s_t, o_t) (SARSA-like over the
  // executed options): Â_t standardised over the N rows, and the λ-return G_t = A_t + Q(s_t, o_t).
  std::vector<double> option;
  std::vector<double> target;
  // Policy-over-options GAE, δ_t = r_t + γ·U(s_{t+1}, o_{t+1 prev}) − U(s_t, o_{t−1}) with
  // U(s, o) = (1 − β(s, o))·Q(s, o) + β(s, o)·V(s); not standardised.
  std::vector<double> omega;
  // Termination advantage A^β(s_t, o_{t−1}) = Q(s_t, o_{t−1}) − V(s_t) (no deliberation cost).
  std::vector<double> termination;
  // β(s_t, o_{t−1}), the weight of the interest and policy-over-options losses.
  std::vector<double> beta_prev;
};

// `values` holds N + 1 states (the rows, then the bootstrap). Both GAEs are cut at episode
// starts; with `cut_at_sequence_starts` they are also cut where a relabelled pass begins and
// where the on-policy rows follow the relabelled ones (the reference runs across both).
Advantages ComputeAdvantages(const Batch& batch, const StateValues& values, double gamma, double lambda,
                             bool cut_at_sequence_starts);

}  // namespace optionher::oc
