#include "plugins/option_critic/ppo_update.h"

#include <algorithm>
#include <cmath>

#include "plugins/option_critic/divergence.h"

namespace optionher::oc {

PpoUpdater::PpoUpdater(const ParameterLayout& layout, UpdateBackend* backend)
    : backend_(backend), grad_(layout.size(), 0.0f) {}

void PpoUpdater::Run(OptionCriticNetwork& net, FlatAdam& adam, const PpoDataset& data, int option,
                     const PpoSettings& settings, Rng& shuffle, PpoStats* stats) {
  const int in = net.shape().input, dims = net.shape().actions, m = settings.minibatch;
  z_.resize(static_cast<size_t>(in) * m);
  actions_.resize(static_cast<size_t>(dims) * m);
  for (auto* v : {&advantage_, &target_, &logp_old_, &log_ratio_, &weight_}) v->resize(m);

  for (int epoch = 0; epoch < settings.epochs; ++epoch) {
    const std::vector<int> order = shuffle.Permutation(data.size);
    for (int start = 0; start + m <= data.size; start += m) {
      for (int i = 0; i < m; ++i) {
        const int row = order[start + i];
        std::copy_n(data.z.begin() + static_cast<long>(row) * in, in, z_.begin() + static_cast<long>(i) * in);
        std::copy_n(data.actions.begin() + static_cast<long>(row) * dims, dims,
                    actions_.begin() + static_cast<long>(i) * dims);
        advantage_[i] = data.advantage[row];
        target_[i] = data.target[row];
        logp_old_[i] = data.logp_old[row];
        log_ratio_[i] = data.log_ratio[row];
        weight_[i] = data.weight[row];
      }
      const PpoMinibatch batch{m, z_.data(), actions_.data(), advantage_.data(), target_.data(),
                               logp_old_.data(), log_ratio_.data(), weight_.data()};
      std::fill(grad_.begin(), grad_.end(), 0.0f);
      const PpoLosses losses = backend_->PpoLossAndGradient(net, batch, option, settings.clip, settings.entropy_coef,
                                                            grad_.data(), settings.dual_clip);
      const double grad_norm = GradientNorm(grad_.data(), grad_.size());
      // The loss named is the first one that broke; a non-finite loss makes the gradient so too.
      if (!std::isfinite(losses.value)) {
        stats->non_finite = "value loss";
      } else if (!std::isfinite(losses.policy)) {
        stats->non_finite = "policy loss";
      } else if (!std::isfinite(grad_norm)) {
        stats->non_finite = "policy/value gradient";
      }
      stats->max_log_ratio = std::max(stats->max_log_ratio, losses.max_log_ratio);
      if (stats->non_finite != nullptr) return;
      adam.Step(net.params(), grad_.data(), settings.lr);
      stats->max_value_loss = std::max(stats->max_value_loss, losses.value);
      stats->max_grad_norm = std::max(stats->max_grad_norm, grad_norm);
      stats->policy += losses.policy;
      stats->value += losses.value;
      stats->entropy += losses.entropy;
      stats->mean_entropy += losses.mean_entropy;
      ++stats->steps;
    }
  }
}

}  // namespace optionher::oc
