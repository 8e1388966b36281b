#include "plugins/ddpg/ddpg_config.h"

#include <optional>

namespace optionher::ddpg {

Schema DdpgSchema() {
  const std::optional<double> open;
  return {
      Range(IntParam("cycles_per_iteration", 10,
                     "training cycles per iteration; a cycle collects episodes_per_cycle full episodes, stores them, "
                     "takes batches_per_cycle optimisation steps and updates the target networks once (baselines "
                     "runs 50 cycles per epoch)"),
            1, 1e6),
      Range(IntParam("episodes_per_cycle", 2, "full episodes collected per cycle (baselines rollout_batch_size)"), 1,
            1e6),
      Range(IntParam("batches_per_cycle", 40, "minibatch optimisation steps per cycle (baselines n_batches)"), 0, 1e6),
      Range(IntParam("minibatch", 256, "transitions per minibatch (baselines batch_size)"), 1, 1e6),
      Range(IntParam("buffer_size", 1000000,
                     "replay capacity in transitions; when full, random stored episodes are replaced (baselines "
                     "buffer_size)"),
            1, 1e9),
      Range(IntParam("hidden", 256, "units per hidden layer of the actor and the critic (baselines hidden)"), 1, 4096),
      Range(IntParam("layers", 3, "hidden layers of the actor and the critic, ReLU (baselines layers)"), 1, 16),
      Range(DoubleParam("actor_lr", 1e-3, "Adam step size of the actor (baselines pi_lr)"), 0.0, 1.0),
      Range(DoubleParam("critic_lr", 1e-3, "Adam step size of the critic (baselines Q_lr)"), 0.0, 1.0),
      Range(DoubleParam("polyak", 0.95,
                        "target networks move as target <- polyak*target + (1-polyak)*main once per cycle "
                        "(baselines polyak)"),
            0.0, 1.0),
      Range(DoubleParam("gamma", 0.98, "discount factor (baselines: 1 - 1/T for T = 50)"), 0.0, 0.999999),
      Range(DoubleParam("action_l2", 1.0,
                        "weight of the penalty mean((pi(s)/max_u)^2) in the actor loss (baselines action_l2)"),
            0.0, open),
      Range(DoubleParam("noise_eps", 0.2,
                        "std of the Gaussian noise added to exploring actions, in units of max_u (baselines "
                        "noise_eps)"),
            0.0, open),
      Range(DoubleParam("random_eps", 0.3,
                        "probability that an exploring action is replaced by a uniform random one (baselines "
                        "random_eps)"),
            0.0, 1.0),
      Range(IntParam("replay_k", 4,
                     "hindsight ratio k: a sampled transition is relabelled with probability 1 - 1/(1+k) (0.8 for "
                     "k = 4), through the manifest's wrapper and relabel strategy (baselines replay_k)"),
            0, 1e6),
      Range(DoubleParam("norm_clip", 5.0,
                        "normalised observations and goals are clipped to [-norm_clip, norm_clip] (baselines "
                        "norm_clip)"),
            0.0, open),
      Range(DoubleParam("norm_eps", 0.01, "floor of the normaliser's standard deviation (baselines norm_eps)"), 0.0,
            open),
      Range(DoubleParam("clip_obs", 200.0,
                        "observations and goals are clipped to [-clip_obs, clip_obs] before normalising (baselines "
                        "clip_obs)"),
            0.0, open),
      BoolParam("clip_target", true,
                "clip critic targets to [-1/(1-gamma), 0], the range of returns of rewards in [-1, 0] (baselines "
                "clip_return with clip_pos_returns)"),
      BoolParam("mask_terminal", true,
                "no bootstrap after a step that terminated the episode, for rows that keep the episode's own goal "
                "(baselines never masks: Fetch episodes never terminate, so this changes nothing there)"),
  };
}

DdpgConfig ReadDdpgConfig(const Params& params) {
  DdpgConfig c;
  c.cycles_per_iteration = static_cast<int>(params.Int("cycles_per_iteration"));
  c.episodes_per_cycle = static_cast<int>(params.Int("episodes_per_cycle"));
  c.batches_per_cycle = static_cast<int>(params.Int("batches_per_cycle"));
  c.minibatch = static_cast<int>(params.Int("minibatch"));
  c.buffer_size = params.Int("buffer_size");
  c.hidden = static_cast<int>(params.Int("hidden"));
  c.layers = static_cast<int>(params.Int("layers"));
  c.actor_lr = params.Double("actor_lr");
  c.critic_lr = params.Double("critic_lr");
  c.polyak = params.Double("polyak");
  c.gamma = params.Double("gamma");
  c.action_l2 = params.Double("action_l2");
  c.noise_eps = params.Double("noise_eps");
  c.random_eps = params.Double("random_eps");
  c.replay_k = static_cast<int>(params.Int("replay_k"));
  c.norm_clip = params.Double("norm_clip");
  c.norm_eps = params.Double("norm_eps");
  c.clip_obs = params.Double("clip_obs");
  c.clip_target = params.Bool("clip_target");
  c.mask_terminal = params.Bool("mask_terminal");
  return c;
}

}  // namespace optionher::ddpg
