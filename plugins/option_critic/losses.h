// The option-critic losses with hand-written gradients (checked against the torch backend's
// autograd in kernels_test.cc). Every function adds ∂loss/∂params into `grad`, a full-size flat
// gradient the caller zeroes, because the shared Adam steps on the whole parameter vector.
#pragma once

#include <cmath>
#include <memory>

#include "plugins/option_critic/networks.h"

namespace optionher::oc {

// One PPO minibatch for option `option`: normalised states (input × size), actions
// (size × actions, row-major), and per-row advantage Â, λ-return G, log π_old(a|s), the MOC
// importance log-ratio log ρ and occupancy weight w (log ρ = 0, w = 1 for per-option updates).
struct PpoMinibatch {
  int size = 0;
  const float* z = nullptr;
  const float* actions = nullptr;
  const float* advantage = nullptr;
  const float* target = nullptr;
  const float* logp_old = nullptr;
  const float* log_ratio = nullptr;
  const float* weight = nullptr;
};

struct PpoLosses {
  double policy = 0.0;   // −mean[w · min(r Â, clip(r, 1−ε, 1+ε) Â)], r = exp(log π − log π_old + log ρ)
                         // (with a dual clip c: max(that, c·Â) where Â < 0)
  double value = 0.0;    // mean[(Q(s, o) − G)² · exp(log ρ) · w]
  double entropy = 0.0;  // −entropy_coef · mean[H(π_o)]
  double mean_entropy = 0.0;
  // The largest log r = log π − log π_old + log ρ among rows of non-zero weight (−inf if none):
  // exp of it is the PPO ratio, which overflows float32 above ~88.
  double max_log_ratio = -INFINITY;
};

// Keeps the minibatch activations between calls so the update loop allocates nothing.
class PpoKernel {
 public:
  PpoKernel();
  ~PpoKernel();
  PpoKernel(const PpoKernel&) = delete;
  PpoKernel& operator=(const PpoKernel&) = delete;

  // `dual_clip` = c > 1 bounds the objective of rows with Â < 0 below by c·Â (dual-clip PPO, Ye et
  // al. 2020): such a row with r > c has no gradient; 0 is the plain clipped objective.
  PpoLosses LossAndGradient(const OptionCriticNetwork& net, const PpoMinibatch& batch, int option, float clip,
                            float entropy_coef, float* grad, float dual_clip = 0.0f);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> ws_;
};

// L_β = mean_t β(s_t, o_{t−1}) · A^β_t over `count` states (gradient descent raises β where
// Q < V).
double TerminationLossAndGradient(const OptionCriticNetwork& net, const float* z, int count, const int* prev_option,
                                  const float* advantage, float* grad);

// The interest and policy-over-options losses share their data: β_t = β(s_t, o_{t−1}) and A^Ω_t
// recorded at rollout time, and the executed option o_t. `scale` is 1 for the reference's sums
// and 1/count for means.
struct OptionPolicyBatch {
  int count = 0;
  const float* z = nullptr;
  const int* option = nullptr;
  const float* beta_prev = nullptr;
  const float* advantage = nullptr;
  float scale = 1.0f;
};

// L_I = −scale · Σ_t β_t · clip(π_I(o_t|s_t), 1e−6, 1 − 1e−6) · A^Ω_t, with π_I formed from the
// trainable interest head and the fixed π_Ω values `omega_fixed` (count × options).
double InterestLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                               const float* omega_fixed, float* grad);

// L_Ω = −scale · Σ_t [β_t · clip(π_I(o_t|s_t), 1e−6, 1 − 1e−6) · A^Ω_t + entropy_coef · h_t],
// with π_I formed from the trainable π_Ω and the fixed interest values `interest_fixed`, and
// h_t = −(1/O) Σ_o π_Ω log clip(π_Ω, 1e−20, 1).
double PolicyOverOptionsLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                        const float* interest_fixed, float entropy_coef, float* grad);

}  // namespace optionher::oc
