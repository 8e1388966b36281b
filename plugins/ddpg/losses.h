// The DDPG losses as tensor code (baselines' her/ddpg.py _create_network). Included only by the
// ddpg plugin's own files.
#pragma once

#include <torch/types.h>

namespace optionher::ddpg {

// y = r + γ·bootstrap·Q'(s', π'(s')), clipped to [−clip_return, 0] when `clip` (rewards lie in
// [−1, 0], so every return does). All B × 1; the result carries no gradient.
torch::Tensor CriticTarget(const torch::Tensor& reward, const torch::Tensor& bootstrap, const torch::Tensor& q_next,
                           double gamma, bool clip, double clip_return);

// mean (y − Q(s, u))².
torch::Tensor CriticLoss(const torch::Tensor& q, const torch::Tensor& target);

// −mean Q(s, π(s)) + action_l2 · mean (π(s)/max_u)².
torch::Tensor ActorLoss(const torch::Tensor& q_pi, const torch::Tensor& pi, double action_l2, double max_u);

}  // namespace optionher::ddpg
