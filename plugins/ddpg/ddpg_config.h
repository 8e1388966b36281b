// The `ddpg` learner's parameters: the schema every manifest is checked against (defaults follow
// OpenAI baselines' her/experiment/config.py for the Fetch tasks; docs/DDPG_HER.md gives each
// source) and the struct the learner reads them into. LibTorch-free.
#pragma once

#include "core/params.h"

namespace optionher::ddpg {

struct DdpgConfig {
  int cycles_per_iteration = 0;  // baselines cycles run by one Iterate() call
  int episodes_per_cycle = 0;    // full episodes collected per cycle (rollout_batch_size)
  int batches_per_cycle = 0;     // optimisation steps per cycle (n_batches)
  int minibatch = 0;             // rows per optimisation step (baselines batch_size)
  long long buffer_size = 0;     // replay capacity in transitions
  int hidden = 0;
  int layers = 0;
  double actor_lr = 0.0;
  double critic_lr = 0.0;
  double polyak = 0.0;
  double gamma = 0.0;
  double action_l2 = 0.0;
  double noise_eps = 0.0;
  double random_eps = 0.0;
  int replay_k = 0;              // future_p = 1 - 1 / (1 + replay_k)
  double norm_clip = 0.0;
  double norm_eps = 0.0;
  double clip_obs = 0.0;
  bool clip_target = true;       // clip targets to [-1/(1-gamma), 0]
  bool mask_terminal = true;     // no bootstrap after a terminating transition (original goal only)

  double future_p() const { return 1.0 - 1.0 / (1.0 + replay_k); }
  double clip_return() const { return 1.0 / (1.0 - gamma); }
};

Schema DdpgSchema();
DdpgConfig ReadDdpgConfig(const Params& params);

}  // namespace optionher::ddpg
