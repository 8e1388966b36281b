// Hyper-parameters and fidelity switches shared by the option-critic learners (moc, ioc).
// Their defaults live in one place, OptionCriticSchema (config.cc): they are the reference code's,
// and every switch that keeps a reference quirk defaults to the quirk (docs/FIDELITY.md). The
// fields below are only zero-initialised; FromParams fills every one of them from the resolved
// parameters (config_test.cc checks that each field follows its parameter).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/params.h"

namespace optionher::oc {

struct OptionCriticConfig {
  int options{};
  int hidden{};
  double lr{};                   // PPO policy + option value (mainlr)
  double termination_lr{};       // piolr
  double interest_lr{};          // intlr: interest and policy over options
  double entropy_coef{};         // intra-option policy entropy
  double option_entropy_coef{};  // policy-over-options entropy
  int epochs{};
  int minibatch{};
  double clip{};
  double gamma{};
  double lambda{};
  int horizon{};
  bool interest{};
  double adam_epsilon{};
  std::string backend;          // update_backend.h: "fused" kernels or "torch" autograd

  // Fidelity switches (default: the reference's behaviour).
  bool normc_over_option_axis{};
  bool shared_adam{};
  bool normalise_relabelled_rows{};
  bool option_losses_are_sums{};
  bool omega_loss_uses_untrained_interest{};
  bool stale_boundary_action{};
  bool gae_across_sequences{};

  // Divergence guards (docs/FIDELITY.md): 0 keeps the reference's behaviour.
  double ppo_dual_clip{};
  double max_log_std{};  // 0: off

  static OptionCriticConfig FromParams(const Params& params);
};

// The parameters every option-critic learner takes; `interest_default` differs between MOC
// (off, the reference's --nointfc) and IOC (on).
Schema OptionCriticSchema(bool interest_default);

}  // namespace optionher::oc
