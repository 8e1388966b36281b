// The option-critic network's parameters and its inference (no gradients): full-batch
// evaluation of every option-level quantity, and single-state acting for the rollout.
#pragma once

#include <vector>

#include "core/rng.h"
#include "plugins/option_critic/aligned_vector.h"
#include "plugins/option_critic/parameter_layout.h"

namespace optionher::oc {

class OptionCriticNetwork {
 public:
  explicit OptionCriticNetwork(const NetworkShape& shape) : layout_(shape), params_(layout_.size(), 0.0f) {}

  // normc(1.0) trunks and heads, normc(0.01) policy means, zero biases and log-stds.
  void Initialise(Rng& rng, bool normc_over_option_axis);

  const ParameterLayout& layout() const { return layout_; }
  const NetworkShape& shape() const { return layout_.shape(); }
  float* params() { return params_.data(); }
  const float* params() const { return params_.data(); }
  std::size_t size() const { return params_.size(); }

 private:
  ParameterLayout layout_;
  AlignedVector<float> params_;
};

// Option-level quantities of `count` states; [j * options + o] is state j, option o.
struct StateValues {
  int count = 0;
  int options = 0;
  std::vector<float> q;         // Q(s, o)
  std::vector<float> beta;      // β(s, o)
  std::vector<float> omega;     // π_Ω(o|s)
  std::vector<float> interest;  // I(s, o), computed even when interest is off (see FIDELITY.md)
  std::vector<float> pi_i;      // π_I(o|s) = I·π_Ω / Σ I·π_Ω, or π_Ω without interest
  std::vector<float> value;     // V(s) = Σ_o π_I(o|s) Q(s, o); [j]

  float at(const std::vector<float>& v, int j, int o) const { return v[static_cast<size_t>(j) * options + o]; }
};

// Evaluates the value, termination, interest and policy-over-options trunks on the normalised
// states `z` (input × count, column-major).
void EvaluateStates(const OptionCriticNetwork& net, const float* z, int count, bool interest, StateValues* out);

// log π_o(a_j | s_j) for every option o: out[j * options + o].
void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, float* out);
// log π_o(a_j | s_j) for one option: out[j].
void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, int option,
                    float* out);

// Single-state inference for acting, on one normalised state `z`.
struct ActingPolicy {
  static void OptionProbabilities(const OptionCriticNetwork& net, const float* z, bool interest, float* pi_i);
  static float Termination(const OptionCriticNetwork& net, const float* z, int option);
  static void ActionMean(const OptionCriticNetwork& net, const float* z, int option, float* mean);
};

// Draws an index from the categorical distribution `probs` (they sum to ~1) with one uniform.
int SampleCategorical(const float* probs, int n, Rng& rng);
int Argmax(const float* values, int n);

}  // namespace optionher::oc
