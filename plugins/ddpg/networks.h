// The actor and the critic of DDPG+HER as LibTorch modules (baselines' her/actor_critic.py): the
// actor maps (o, g) to max_u·tanh(MLP(o, g)), the critic maps (o, g, u/max_u) to a scalar, both
// with `layers` ReLU hidden layers of `hidden` units. Weights start Xavier-uniform (baselines'
// xavier_initializer) drawn from the project's Rng, biases at zero, so the start is seeded by the
// run seed and not by LibTorch's global generator. Included only by the ddpg plugin's own files.
#pragma once

#include <vector>

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>

#include "core/rng.h"

namespace optionher::ddpg {

class MlpImpl : public torch::nn::Module {
 public:
  MlpImpl(int input, int hidden, int layers, int output);
  torch::Tensor forward(torch::Tensor x);
  // Xavier-uniform weights from `rng` (layer by layer, row-major), zero biases.
  void Initialise(Rng& rng);

 private:
  std::vector<torch::nn::Linear> linear_;
};
TORCH_MODULE(Mlp);

class ActorImpl : public torch::nn::Module {
 public:
  ActorImpl(int obs_goal_dim, int action_dim, int hidden, int layers, double max_u);
  // z: B × (obs_dim + goal_dim) normalised inputs; returns B × action_dim in [-max_u, max_u].
  torch::Tensor forward(torch::Tensor z);
  void Initialise(Rng& rng) { mlp_->Initialise(rng); }

 private:
  Mlp mlp_;
  double max_u_;
};
TORCH_MODULE(Actor);

class CriticImpl : public torch::nn::Module {
 public:
  CriticImpl(int obs_goal_dim, int action_dim, int hidden, int layers, double max_u);
  // Q(z, u): B × 1.
  torch::Tensor forward(torch::Tensor z, torch::Tensor u);
  void Initialise(Rng& rng) { mlp_->Initialise(rng); }

 private:
  Mlp mlp_;
  double max_u_;
};
TORCH_MODULE(Critic);

// target ← polyak·target + (1 − polyak)·source, parameter by parameter (same architecture).
void PolyakUpdate(torch::nn::Module& target, const torch::nn::Module& source, double polyak);
// target ← source, parameter by parameter.
void CopyParameters(torch::nn::Module& target, const torch::nn::Module& source);

}  // namespace optionher::ddpg
