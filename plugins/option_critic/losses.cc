#include "plugins/option_critic/losses.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "plugins/option_critic/dense_kernels.h"

namespace optionher::oc {

using namespace kernels;

namespace {
constexpr float kOptionProbClip = 1e-6f;  // clip of π_I in the interest / policy-over-options losses
constexpr float kLogClip = 1e-20f;        // clip inside the policy-over-options entropy's log

// TF's clip_by_value passes the gradient where lo ≤ x ≤ hi.
bool InsideClip(float x, float lo, float hi) { return x >= lo && x <= hi; }
}  // namespace

struct PpoKernel::Workspace {
  TrunkActivations policy, value;
  Matrix mean, d_mean, d_h2, scratch;
  RowVector q, d_q;
};

PpoKernel::PpoKernel() : ws_(std::make_unique<Workspace>()) {}
PpoKernel::~PpoKernel() = default;

PpoLosses PpoKernel::LossAndGradient(const OptionCriticNetwork& net, const PpoMinibatch& batch, int option,
                                     float clip, float entropy_coef, float* grad, float dual_clip) {
  const ParameterLayout& L = net.layout();
  const float* p = net.params();
  const int in = net.shape().input, hidden = net.shape().hidden, dims = net.shape().actions;
  const int n = batch.size;
  const float inv_n = 1.0f / static_cast<float>(n);
  Workspace& ws = *ws_;
  const ConstMatrixMap x(batch.z, in, n);
  PpoLosses losses;

  // Intra-option policy π_o: Gaussian with mean W_o h + b_o and state-independent log-std.
  const std::size_t mean_w = L.mean_w() + static_cast<std::size_t>(option) * hidden * dims;
  const std::size_t mean_b = L.mean_b() + static_cast<std::size_t>(option) * dims;
  const std::size_t log_std = L.log_std() + static_cast<std::size_t>(option) * dims;
  TrunkForward(L, p, Trunk::kPolicy, x, &ws.policy);
  ws.mean.noalias() = ConstMatrixMap(p + mean_w, dims, hidden) * ws.policy.h2;
  ws.mean.colwise() += ConstVectorMap(p + mean_b, dims);
  ws.d_mean.resize(dims, n);

  const float half_log_2pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
  float log_std_sum = 0.0f;
  std::vector<float> sigma(dims);
  for (int d = 0; d < dims; ++d) {
    log_std_sum += p[log_std + d];
    sigma[d] = std::exp(p[log_std + d]);
  }
  float* g_log_std = grad + log_std;
  const float lo = 1.0f - clip, hi = 1.0f + clip;
  const float log_dual_clip = dual_clip > 0.0f ? std::log(dual_clip) : 0.0f;
  for (int j = 0; j < n; ++j) {
    // A row of weight 0 (another option's row when the η coin is 0) contributes exactly 0; it is
    // skipped so that an importance ratio that overflows float32 cannot turn 0·∞ into NaN.
    if (batch.weight[j] == 0.0f) {
      ws.d_mean.col(j).setZero();
      continue;
    }
    const float* a = batch.actions + static_cast<std::size_t>(j) * dims;
    float sq = 0.0f;
    for (int d = 0; d < dims; ++d) {
      const float u = (a[d] - ws.mean(d, j)) / sigma[d];
      sq += u * u;
    }
    const float logp = -0.5f * sq - half_log_2pi * dims - log_std_sum;
    const float log_r = logp - batch.logp_old[j] + batch.log_ratio[j];
    losses.max_log_ratio = std::max(losses.max_log_ratio, static_cast<double>(log_r));
    const float adv = batch.advantage[j];
    // Dual clip: a row with Â < 0 whose ratio is beyond c contributes the constant −w·c·Â and no
    // gradient, tested on log r so that a ratio that would overflow float32 never forms.
    if (dual_clip > 0.0f && adv < 0.0f && log_r > log_dual_clip) {
      losses.policy -= static_cast<double>(batch.weight[j] * dual_clip * adv) * inv_n;
      ws.d_mean.col(j).setZero();
      continue;
    }
    const float ratio = std::exp(log_r);
    const float surr1 = ratio * adv;
    const float surr2 = std::clamp(ratio, lo, hi) * adv;
    losses.policy -= static_cast<double>(batch.weight[j] * std::min(surr1, surr2)) * inv_n;

    // min() sends the gradient to its first argument on ties (TF's Minimum), clip passes it
    // inside [lo, hi].
    // A clipped row has no gradient; testing for it first keeps an overflowed ratio from making
    // 0·∞ = NaN.
    const float d_surr_d_ratio = (surr1 <= surr2 || InsideClip(ratio, lo, hi)) ? adv : 0.0f;
    const float d_logp = d_surr_d_ratio == 0.0f ? 0.0f : -batch.weight[j] * inv_n * d_surr_d_ratio * ratio;
    for (int d = 0; d < dims; ++d) {
      const float u = (a[d] - ws.mean(d, j)) / sigma[d];
      ws.d_mean(d, j) = d_logp * u / sigma[d];
      g_log_std[d] += d_logp * (u * u - 1.0f);
    }
  }

  // Entropy of a Gaussian with state-independent log-std: Σ_d (log σ_d + ½ log(2πe)).
  const float entropy = log_std_sum + dims * 0.5f * std::log(2.0f * static_cast<float>(M_PI) * std::exp(1.0f));
  losses.mean_entropy = entropy;
  losses.entropy = -entropy_coef * entropy;
  for (int d = 0; d < dims; ++d) g_log_std[d] -= entropy_coef;

  MatrixMap(grad + mean_w, dims, hidden).noalias() += ws.d_mean * ws.policy.h2.transpose();
  VectorMap(grad + mean_b, dims) += ws.d_mean.rowwise().sum();
  ws.d_h2.noalias() = ConstMatrixMap(p + mean_w, dims, hidden).transpose() * ws.d_mean;
  TrunkBackward(L, p, Trunk::kPolicy, x, ws.policy, &ws.d_h2, &ws.scratch, grad);

  // Option value Q(s, o): per-option head [O, H, 1], the row for `option` is (1 × H).
  const std::size_t value_w = L.value_w() + static_cast<std::size_t>(option) * hidden;
  const float value_b = p[L.value_b() + option];
  TrunkForward(L, p, Trunk::kOptionValue, x, &ws.value);
  ws.q.noalias() = ConstVectorMap(p + value_w, hidden).transpose() * ws.value.h2;
  ws.d_q.resize(n);
  for (int j = 0; j < n; ++j) {
    if (batch.weight[j] == 0.0f) {
      ws.d_q(j) = 0.0f;
      continue;
    }
    const float error = ws.q(j) + value_b - batch.target[j];
    const float is_weight = std::exp(batch.log_ratio[j]) * batch.weight[j];
    losses.value += static_cast<double>(error * error * is_weight) * inv_n;
    ws.d_q(j) = 2.0f * error * is_weight * inv_n;
  }
  VectorMap(grad + value_w, hidden).noalias() += ws.value.h2 * ws.d_q.transpose();
  grad[L.value_b() + option] += ws.d_q.sum();
  ws.d_h2.noalias() = ConstVectorMap(p + value_w, hidden) * ws.d_q;
  TrunkBackward(L, p, Trunk::kOptionValue, x, ws.value, &ws.d_h2, &ws.scratch, grad);
  return losses;
}

namespace {

// Runs a Dense(H → O) head on top of `trunk` for all `count` states and back-propagates the
// logit gradient that `per_state` fills in (it returns the state's loss contribution).
template <class PerState>
double HeadLossAndGradient(const OptionCriticNetwork& net, Trunk trunk, std::size_t head_w, std::size_t head_b,
                           const float* z, int count, PerState per_state, float* grad) {
  const ParameterLayout& L = net.layout();
  const float* p = net.params();
  const int options = net.shape().options, hidden = net.shape().hidden, in = net.shape().input;
  const ConstMatrixMap x(z, in, count);
  TrunkActivations act;
  TrunkForward(L, p, trunk, x, &act);
  Matrix logits = ConstMatrixMap(p + head_w, options, hidden) * act.h2;
  logits.colwise() += ConstVectorMap(p + head_b, options);
  Matrix d_logits(options, count);
  double loss = 0.0;
  for (int j = 0; j < count; ++j) loss += per_state(j, logits.col(j).data(), d_logits.col(j).data());
  MatrixMap(grad + head_w, options, hidden).noalias() += d_logits * act.h2.transpose();
  VectorMap(grad + head_b, options) += d_logits.rowwise().sum();
  Matrix d_h2 = ConstMatrixMap(p + head_w, options, hidden).transpose() * d_logits;
  Matrix scratch;
  TrunkBackward(L, p, trunk, x, act, &d_h2, &scratch, grad);
  return loss;
}

// For π_I(o|s) = x_o / Σ_k x_k with x_k = f_k · g_k, the loss term −c·clip(π_I(o_t)) and its
// gradient with respect to every x_k: ∂π_I(o_t)/∂x_k = (δ_{k,o_t} − π_I(o_t)) / Σ x.
// Returns the loss term and writes ∂/∂x_k into d_x.
float SelectedOptionTerm(const float* f, const float* g, int options, int selected, float coefficient, float* d_x) {
  float total = 0.0f;
  for (int k = 0; k < options; ++k) total += f[k] * g[k];
  const float pi = f[selected] * g[selected] / total;
  const float clipped = std::clamp(pi, kOptionProbClip, 1.0f - kOptionProbClip);
  const float d_pi = InsideClip(pi, kOptionProbClip, 1.0f - kOptionProbClip) ? -coefficient : 0.0f;
  for (int k = 0; k < options; ++k) d_x[k] = d_pi * ((k == selected ? 1.0f : 0.0f) - pi) / total;
  return -coefficient * clipped;
}

}  // namespace

double TerminationLossAndGradient(const OptionCriticNetwork& net, const float* z, int count, const int* prev_option,
                                  const float* advantage, float* grad) {
  const int options = net.shape().options;
  const float inv_n = 1.0f / static_cast<float>(count);
  auto per_state = [&](int j, const float* logits, float* d_logits) {
    std::fill(d_logits, d_logits + options, 0.0f);
    const int o = prev_option[j];
    const float beta = Sigmoid(logits[o]);
    d_logits[o] = advantage[j] * inv_n * beta * (1.0f - beta);
    return static_cast<double>(beta * advantage[j]) * inv_n;
  };
  const ParameterLayout& L = net.layout();
  return HeadLossAndGradient(net, Trunk::kTermination, L.termination_w(), L.termination_b(), z, count, per_state, grad);
}

double InterestLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                               const float* omega_fixed, float* grad) {
  const int options = net.shape().options;
  std::vector<float> interest(options), d_x(options);
  auto per_state = [&](int j, const float* logits, float* d_logits) {
    for (int k = 0; k < options; ++k) interest[k] = Sigmoid(logits[k]);
    const float* omega = omega_fixed + static_cast<std::size_t>(j) * options;
    const float coefficient = batch.scale * batch.beta_prev[j] * batch.advantage[j];
    const float loss = SelectedOptionTerm(interest.data(), omega, options, batch.option[j], coefficient, d_x.data());
    for (int k = 0; k < options; ++k) d_logits[k] = d_x[k] * omega[k] * interest[k] * (1.0f - interest[k]);
    return static_cast<double>(loss);
  };
  const ParameterLayout& L = net.layout();
  return HeadLossAndGradient(net, Trunk::kInterest, L.interest_w(), L.interest_b(), batch.z, batch.count, per_state,
                             grad);
}

double PolicyOverOptionsLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& batch,
                                        const float* interest_fixed, float entropy_coef, float* grad) {
  const int options = net.shape().options;
  std::vector<float> omega(options), d_x(options), d_omega(options);
  auto per_state = [&](int j, const float* logits, float* d_logits) {
    float max = logits[0];
    for (int k = 1; k < options; ++k) max = std::max(max, logits[k]);
    float total = 0.0f;
    for (int k = 0; k < options; ++k) total += omega[k] = std::exp(logits[k] - max);
    for (int k = 0; k < options; ++k) omega[k] /= total;

    const float* interest = interest_fixed + static_cast<std::size_t>(j) * options;
    const float coefficient = batch.scale * batch.beta_prev[j] * batch.advantage[j];
    float loss = SelectedOptionTerm(omega.data(), interest, options, batch.option[j], coefficient, d_x.data());

    // −scale · entropy_coef · h, h = −(1/O) Σ π_Ω log clip(π_Ω, 1e−20, 1).
    const float entropy_weight = batch.scale * entropy_coef / static_cast<float>(options);
    for (int k = 0; k < options; ++k) {
      const float clipped = std::clamp(omega[k], kLogClip, 1.0f);
      const float d_log = InsideClip(omega[k], kLogClip, 1.0f) ? omega[k] / clipped : 0.0f;
      loss += entropy_weight * omega[k] * std::log(clipped);
      d_omega[k] = d_x[k] * interest[k] + entropy_weight * (std::log(clipped) + d_log);
    }
    // Softmax backward.
    float dot = 0.0f;
    for (int k = 0; k < options; ++k) dot += omega[k] * d_omega[k];
    for (int k = 0; k < options; ++k) d_logits[k] = omega[k] * (d_omega[k] - dot);
    return static_cast<double>(loss);
  };
  const ParameterLayout& L = net.layout();
  return HeadLossAndGradient(net, Trunk::kPolicyOverOptions, L.omega_w(), L.omega_b(), batch.z, batch.count,
                             per_state, grad);
}

}  // namespace optionher::oc
