#include "plugins/option_critic/config.h"

#include <string>

#include "core/errors.h"
#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {

Schema OptionCriticSchema(bool interest_default) {
  return {
      Range(IntParam("options", 2, "number of options O"), 1, 64),
      Range(IntParam("hidden", 64, "units in each of the two tanh layers of every trunk"), 1, 4096),
      Range(DoubleParam("lr", 1e-4, "Adam step size of the PPO policy and option-value updates (mainlr)"), 0, 1,
            Open::kMin),
      Range(DoubleParam("termination_lr", 1e-4, "Adam step size of the termination update (piolr)"), 0, 1),
      Range(DoubleParam("interest_lr", 1e-4, "Adam step size of the interest and policy-over-options updates (intlr)"),
            0, 1),
      Range(DoubleParam("entropy_coef", 0.0, "entropy bonus of the intra-option policies (entcoeff)"), 0, 10),
      Range(DoubleParam("option_entropy_coef", 0.01, "entropy bonus of the policy over options"), 0, 10),
      Range(IntParam("epochs", 10, "PPO epochs per option and iteration"), 0, 1000),
      Range(IntParam("minibatch", 64, "PPO minibatch size (the remainder of each epoch is dropped)"), 1, 1 << 20),
      Range(DoubleParam("clip", 0.2, "PPO clip range ε"), 0, 1),
      Range(DoubleParam("gamma", 0.99, "discount γ"), 0, 1),
      Range(DoubleParam("lambda", 0.95, "GAE λ"), 0, 1),
      Range(IntParam("horizon", 2001, "env steps per iteration (episodes carry on across iterations)"), 1, 1 << 24),
      BoolParam("interest", interest_default, "interest functions on: options are drawn from π_I ∝ I·π_Ω"),
      Range(DoubleParam("adam_epsilon", 1e-5, "Adam ε, added to √v"), 0, 1, Open::kMin),
      ChoiceParam("backend", UpdateBackendNames().front(), UpdateBackendNames(),
                  "what computes the update: the hand-written kernels (fused, fast) or LibTorch autograd (torch, "
                  "the one to edit; docs/LEARNER_BACKENDS.md)"),
      BoolParam("normc_over_option_axis", true,
                "fidelity: normc of per-option heads [O,in,out] normalises across options (axis 0)"),
      BoolParam("shared_adam", true, "fidelity: one Adam state shared by the PPO, termination, interest and "
                                     "policy-over-options steps"),
      BoolParam("normalise_relabelled_rows", true,
                "fidelity: the input normaliser is updated with relabelled rows too"),
      BoolParam("option_losses_are_sums", true,
                "fidelity: interest and policy-over-options losses are sums over rows, not means"),
      BoolParam("omega_loss_uses_untrained_interest", true,
                "fidelity: with interest off, the policy-over-options loss still weights π_Ω by the untrained "
                "interest head"),
      BoolParam("stale_boundary_action", true,
                "fidelity: an iteration's first action was drawn by the policy before the previous update"),
      BoolParam("gae_across_sequences", true,
                "fidelity: GAE runs across relabelled passes and from the last relabelled row into the on-policy rows"),
      Range(DoubleParam("ppo_dual_clip", 0.0,
                        "divergence guard: c > 1 bounds the PPO objective of rows with negative advantage below by "
                        "c·Â (dual-clip PPO), so a ratio far beyond 1 (a relabelled row in the tails of π_old while "
                        "σ grows) cannot overflow; 0 is the reference's plain clipped objective"),
            0, 1e6),
      Range(DoubleParam("max_log_std", 0.0,
                        "divergence guard: caps every intra-option log-std at this value after each PPO step. The "
                        "entropy bonus is unweighted, so the log-std of an option the policy over options no longer "
                        "picks climbs every iteration until its samples overflow float32; 0 is the reference's "
                        "uncapped log-std"),
            0, 50),
  };
}

OptionCriticConfig OptionCriticConfig::FromParams(const Params& p) {
  OptionCriticConfig c;
  c.options = static_cast<int>(p.Int("options"));
  c.hidden = static_cast<int>(p.Int("hidden"));
  c.lr = p.Double("lr");
  c.termination_lr = p.Double("termination_lr");
  c.interest_lr = p.Double("interest_lr");
  c.entropy_coef = p.Double("entropy_coef");
  c.option_entropy_coef = p.Double("option_entropy_coef");
  c.epochs = static_cast<int>(p.Int("epochs"));
  c.minibatch = static_cast<int>(p.Int("minibatch"));
  c.clip = p.Double("clip");
  c.gamma = p.Double("gamma");
  c.lambda = p.Double("lambda");
  c.horizon = static_cast<int>(p.Int("horizon"));
  c.interest = p.Bool("interest");
  c.adam_epsilon = p.Double("adam_epsilon");
  c.backend = p.String("backend");
  c.normc_over_option_axis = p.Bool("normc_over_option_axis");
  c.shared_adam = p.Bool("shared_adam");
  c.normalise_relabelled_rows = p.Bool("normalise_relabelled_rows");
  c.option_losses_are_sums = p.Bool("option_losses_are_sums");
  c.omega_loss_uses_untrained_interest = p.Bool("omega_loss_uses_untrained_interest");
  c.stale_boundary_action = p.Bool("stale_boundary_action");
  c.gae_across_sequences = p.Bool("gae_across_sequences");
  c.ppo_dual_clip = p.Double("ppo_dual_clip");
  c.max_log_std = p.Double("max_log_std");
  if (c.ppo_dual_clip != 0.0 && c.ppo_dual_clip <= 1.0 + c.clip) {
    throw ValidationError("algorithm.ppo_dual_clip", "must be 0 (off) or above 1 + clip, got " +
                                                         std::to_string(c.ppo_dual_clip));
  }
  return c;
}

}  // namespace optionher::oc
