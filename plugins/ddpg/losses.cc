#include "plugins/ddpg/losses.h"

#include <torch/csrc/autograd/grad_mode.h>

namespace optionher::ddpg {

torch::Tensor CriticTarget(const torch::Tensor& reward, const torch::Tensor& bootstrap, const torch::Tensor& q_next,
                           double gamma, bool clip, double clip_return) {
  torch::NoGradGuard no_grad;
  torch::Tensor y = reward + gamma * bootstrap * q_next;
  return clip ? y.clamp(-clip_return, 0.0) : y;
}

torch::Tensor CriticLoss(const torch::Tensor& q, const torch::Tensor& target) { return (target - q).pow(2).mean(); }

torch::Tensor ActorLoss(const torch::Tensor& q_pi, const torch::Tensor& pi, double action_l2, double max_u) {
  return -q_pi.mean() + action_l2 * (pi / max_u).pow(2).mean();
}

}  // namespace optionher::ddpg
