// The clipped PPO update of one option's policy and value heads, as the reference runs it: `epochs`
// passes over a dataset, each a fresh shuffle cut into floor(n / minibatch) minibatches of
// exactly `minibatch` rows (the remainder is dropped), one Adam step per minibatch.
#pragma once

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "plugins/option_critic/adam.h"
#include "plugins/option_critic/aligned_vector.h"
#include "plugins/option_critic/losses.h"
#include "plugins/option_critic/networks.h"
#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {

// Rows prepared for the update of one option: everything the loss needs, computed once.
struct PpoDataset {
  int size = 0;
  AlignedVector<float> z;        // normalised states, input × size (the post-update normaliser)
  std::vector<float> actions;    // size × actions
  std::vector<float> advantage;  // standardised Â of the executed option
  std::vector<float> target;     // λ-return G
  std::vector<float> logp_old;   // log π_old,o(a|s), the snapshot taken before the update
  std::vector<float> log_ratio;  // MOC importance log-ratio (0 for per-option updates)
  std::vector<float> weight;     // MOC occupancy weight (1 for per-option updates)
};

struct PpoSettings {
  int epochs = 10;
  int minibatch = 64;
  float clip = 0.2f;
  float entropy_coef = 0.0f;
  float lr = 1e-4f;
  float dual_clip = 0.0f;  // 0: off; see PpoKernel::LossAndGradient
};

// Losses summed over the minibatch steps taken (divide by `steps` for means), and extremes over
// those steps.
struct PpoStats {
  double policy = 0.0, value = 0.0, entropy = 0.0, mean_entropy = 0.0;
  long steps = 0;
  double max_value_loss = 0.0;          // largest minibatch value loss
  double max_grad_norm = 0.0;           // largest ‖∂loss/∂θ‖ of a minibatch step
  double max_log_ratio = -INFINITY;     // largest PPO log r of a weighted row (see PpoLosses)
  // Set when a minibatch's loss or gradient was not finite: the name of that quantity. The
  // update stops there, before the Adam step that would spread it into the parameters.
  const char* non_finite = nullptr;
};

class PpoUpdater {
 public:
  // `backend` computes each minibatch's losses and gradient; it must outlive the updater.
  PpoUpdater(const ParameterLayout& layout, UpdateBackend* backend);

  void Run(OptionCriticNetwork& net, FlatAdam& adam, const PpoDataset& data, int option, const PpoSettings& settings,
           Rng& shuffle, PpoStats* stats);

 private:
  UpdateBackend* backend_;
  AlignedVector<float> grad_, z_;
  std::vector<float> actions_, advantage_, target_, logp_old_, log_ratio_, weight_;
};

}  // namespace optionher::oc
