#include "plugins/ddpg/networks.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <torch/nn/functional/activation.h>

namespace optionher::ddpg {

MlpImpl::MlpImpl(int input, int hidden, int layers, int output) {
  int in = input;
  for (int l = 0; l <= layers; ++l) {
    const int out = l == layers ? output : hidden;
    linear_.push_back(register_module("linear" + std::to_string(l), torch::nn::Linear(in, out)));
    in = out;
  }
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (size_t l = 0; l < linear_.size(); ++l) {
    x = linear_[l]->forward(x);
    if (l + 1 < linear_.size()) x = torch::relu(x);
  }
  return x;
}

void MlpImpl::Initialise(Rng& rng) {
  torch::NoGradGuard no_grad;
  for (torch::nn::Linear& layer : linear_) {
    torch::Tensor w = layer->weight;  // out × in, contiguous float
    const double fan_out = static_cast<double>(w.size(0)), fan_in = static_cast<double>(w.size(1));
    const double bound = std::sqrt(6.0 / (fan_in + fan_out));
    float* p = w.data_ptr<float>();
    for (int64_t i = 0; i < w.numel(); ++i) p[i] = static_cast<float>(rng.Uniform(-bound, bound));
    layer->bias.zero_();
  }
}

ActorImpl::ActorImpl(int obs_goal_dim, int action_dim, int hidden, int layers, double max_u)
    : mlp_(register_module("mlp", Mlp(obs_goal_dim, hidden, layers, action_dim))), max_u_(max_u) {}

torch::Tensor ActorImpl::forward(torch::Tensor z) { return max_u_ * torch::tanh(mlp_->forward(z)); }

CriticImpl::CriticImpl(int obs_goal_dim, int action_dim, int hidden, int layers, double max_u)
    : mlp_(register_module("mlp", Mlp(obs_goal_dim + action_dim, hidden, layers, 1))), max_u_(max_u) {}

torch::Tensor CriticImpl::forward(torch::Tensor z, torch::Tensor u) {
  return mlp_->forward(torch::cat({z, u / max_u_}, 1));
}

namespace {

template <class Apply>
void ForEachPair(torch::nn::Module& target, const torch::nn::Module& source, Apply apply) {
  const std::vector<torch::Tensor> to = target.parameters(), from = source.parameters();
  if (to.size() != from.size()) throw std::logic_error("ddpg: target and source networks differ in layout");
  torch::NoGradGuard no_grad;
  for (size_t i = 0; i < to.size(); ++i) {
    if (!to[i].sizes().equals(from[i].sizes())) throw std::logic_error("ddpg: target and source networks differ in shape");
    apply(to[i], from[i]);
  }
}

}  // namespace

void PolyakUpdate(torch::nn::Module& target, const torch::nn::Module& source, double polyak) {
  ForEachPair(target, source, [polyak](torch::Tensor t, const torch::Tensor& s) { t.mul_(polyak).add_(s, 1.0 - polyak); });
}

void CopyParameters(torch::nn::Module& target, const torch::nn::Module& source) {
  ForEachPair(target, source, [](torch::Tensor t, const torch::Tensor& s) { t.copy_(s); });
}

}  // namespace optionher::ddpg
