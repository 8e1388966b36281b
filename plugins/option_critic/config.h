// Hyper-parameters and fidelity switches shared by the option-critic learners (moc, ioc).
// Defaults are the reference code's; every switch that keeps a reference
// quirk defaults to the quirk and is documented in docs/FIDELITY.md.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/params.h"

namespace optionher::oc {

struct OptionCriticConfig {
  int options = 2;
  int hidden = 64;
  double lr = 1e-4;              // PPO policy + option value (mainlr)
  double termination_lr = 1e-4;  // piolr
  double interest_lr = 1e-4;     // intlr: interest and policy over options
  double entropy_coef = 0.0;     // intra-option policy entropy
  double option_entropy_coef = 0.01;  // policy-over-options entropy
  int epochs = 10;
  int minibatch = 64;
  double clip = 0.2;
  double gamma = 0.99;
  double lambda = 0.95;
  int horizon = 2001;
  bool interest = true;
  double adam_epsilon = 1e-5;
  std::string backend = "fused";  // update_backend.h: "fused" kernels or "torch" autograd

  // Fidelity switches (default: the reference's behaviour).
  bool normc_over_option_axis = true;
  bool shared_adam = true;
  bool normalise_relabelled_rows = true;
  bool option_losses_are_sums = true;
  bool omega_loss_uses_untrained_interest = true;
  bool stale_boundary_action = true;
  bool gae_across_sequences = true;

  // Divergence guards (docs/FIDELITY.md): 0 keeps the reference's behaviour.
  double ppo_dual_clip = 0.0;

  static OptionCriticConfig FromParams(const Params& params);
};

// The parameters every option-critic learner takes; `interest_default` differs between MOC
// (off, the reference's --nointfc) and IOC (on).
Schema OptionCriticSchema(bool interest_default);

}  // namespace optionher::oc
