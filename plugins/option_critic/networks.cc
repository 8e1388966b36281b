#include "plugins/option_critic/networks.h"

#include <cmath>

#include "plugins/option_critic/dense_kernels.h"
#include "plugins/option_critic/normc.h"

namespace optionher::oc {

using namespace kernels;

void OptionCriticNetwork::Initialise(Rng& rng, bool normc_over_option_axis) {
  std::fill(params_.begin(), params_.end(), 0.0f);
  for (const ParamBlock& block : layout_.blocks()) {
    if (block.normc_std > 0.0f) {
      NormcInit(block.shape, block.normc_std, normc_over_option_axis, rng, params_.data() + block.offset);
    }
  }
}

namespace {

// Head logits (options × count) = W h + b for a Dense(H → O) head stored [H, O].
Matrix DenseHead(const OptionCriticNetwork& net, std::size_t w, std::size_t b, const Matrix& h) {
  const int options = net.shape().options, hidden = net.shape().hidden;
  Matrix logits = ConstMatrixMap(net.params() + w, options, hidden) * h;
  logits.colwise() += ConstVectorMap(net.params() + b, options);
  return logits;
}

// π_I from π_Ω and I (both options × count), written per state.
void CombineOptionPolicy(const float* omega, const float* interest, int options, bool use_interest, float* pi_i) {
  if (!use_interest) {
    for (int o = 0; o < options; ++o) pi_i[o] = omega[o];
    return;
  }
  float total = 0.0f;
  for (int o = 0; o < options; ++o) total += omega[o] * interest[o];
  for (int o = 0; o < options; ++o) pi_i[o] = omega[o] * interest[o] / total;
}

void Softmax(const float* logits, int n, float* out) {
  float max = logits[0];
  for (int i = 1; i < n; ++i) max = std::max(max, logits[i]);
  float total = 0.0f;
  for (int i = 0; i < n; ++i) total += out[i] = std::exp(logits[i] - max);
  for (int i = 0; i < n; ++i) out[i] /= total;
}

}  // namespace

void EvaluateStates(const OptionCriticNetwork& net, const float* z, int count, bool interest, StateValues* out) {
  const ParameterLayout& L = net.layout();
  const int options = net.shape().options, hidden = net.shape().hidden, in = net.shape().input;
  const ConstMatrixMap x(z, in, count);
  const size_t total = static_cast<size_t>(count) * options;
  out->count = count;
  out->options = options;
  TrunkActivations act;

  // Q(s, o): the per-option value head [O, H, 1] read as (H × O); Q = W^T h + b.
  TrunkForward(L, net.params(), Trunk::kOptionValue, x, &act);
  Matrix q = ConstMatrixMap(net.params() + L.value_w(), hidden, options).transpose() * act.h2;
  q.colwise() += ConstVectorMap(net.params() + L.value_b(), options);
  out->q.assign(q.data(), q.data() + total);

  TrunkForward(L, net.params(), Trunk::kTermination, x, &act);
  Matrix beta = DenseHead(net, L.termination_w(), L.termination_b(), act.h2);
  out->beta.resize(total);
  for (size_t i = 0; i < total; ++i) out->beta[i] = Sigmoid(beta.data()[i]);

  TrunkForward(L, net.params(), Trunk::kInterest, x, &act);
  Matrix interest_logits = DenseHead(net, L.interest_w(), L.interest_b(), act.h2);
  out->interest.resize(total);
  for (size_t i = 0; i < total; ++i) out->interest[i] = Sigmoid(interest_logits.data()[i]);

  TrunkForward(L, net.params(), Trunk::kPolicyOverOptions, x, &act);
  Matrix omega_logits = DenseHead(net, L.omega_w(), L.omega_b(), act.h2);
  out->omega.resize(total);
  out->pi_i.resize(total);
  out->value.resize(count);
  for (int j = 0; j < count; ++j) {
    const size_t row = static_cast<size_t>(j) * options;
    Softmax(omega_logits.data() + row, options, out->omega.data() + row);
    CombineOptionPolicy(out->omega.data() + row, out->interest.data() + row, options, interest, out->pi_i.data() + row);
    float v = 0.0f;
    for (int o = 0; o < options; ++o) v += out->pi_i[row + o] * out->q[row + o];
    out->value[j] = v;
  }
}

namespace {

// log N(a | mean, exp(log_std)²) summed over action dimensions, for every column.
void GaussianLogProb(const Matrix& mean, const float* log_std, const float* actions, int count, int stride,
                     float* out) {
  const int dims = static_cast<int>(mean.rows());
  const float half_log_2pi = 0.5f * std::log(2.0f * static_cast<float>(M_PI));
  float log_std_sum = 0.0f;
  for (int d = 0; d < dims; ++d) log_std_sum += log_std[d];
  for (int j = 0; j < count; ++j) {
    float sq = 0.0f;
    for (int d = 0; d < dims; ++d) {
      const float u = (actions[static_cast<size_t>(j) * dims + d] - mean(d, j)) / std::exp(log_std[d]);
      sq += u * u;
    }
    out[static_cast<size_t>(j) * stride] = -0.5f * sq - half_log_2pi * dims - log_std_sum;
  }
}

Matrix OptionMean(const OptionCriticNetwork& net, const Matrix& h2, int option) {
  const ParameterLayout& L = net.layout();
  const int hidden = net.shape().hidden, actions = net.shape().actions;
  Matrix mean = ConstMatrixMap(net.params() + L.mean_w() + static_cast<size_t>(option) * hidden * actions, actions,
                               hidden) * h2;
  mean.colwise() += ConstVectorMap(net.params() + L.mean_b() + static_cast<size_t>(option) * actions, actions);
  return mean;
}

}  // namespace

void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, float* out) {
  const int options = net.shape().options;
  TrunkActivations act;
  TrunkForward(net.layout(), net.params(), Trunk::kPolicy, ConstMatrixMap(z, net.shape().input, count), &act);
  for (int o = 0; o < options; ++o) {
    const float* log_std = net.params() + net.layout().log_std() + static_cast<size_t>(o) * net.shape().actions;
    GaussianLogProb(OptionMean(net, act.h2, o), log_std, actions, count, options, out + o);
  }
}

void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, int option,
                    float* out) {
  TrunkActivations act;
  TrunkForward(net.layout(), net.params(), Trunk::kPolicy, ConstMatrixMap(z, net.shape().input, count), &act);
  const float* log_std = net.params() + net.layout().log_std() + static_cast<size_t>(option) * net.shape().actions;
  GaussianLogProb(OptionMean(net, act.h2, option), log_std, actions, count, 1, out);
}

void ActingPolicy::OptionProbabilities(const OptionCriticNetwork& net, const float* z, bool interest, float* pi_i) {
  const ParameterLayout& L = net.layout();
  const int options = net.shape().options;
  const ConstMatrixMap x(z, net.shape().input, 1);
  TrunkActivations act;
  std::vector<float> omega(options), interest_values(options, 1.0f);
  TrunkForward(L, net.params(), Trunk::kPolicyOverOptions, x, &act);
  Matrix omega_logits = DenseHead(net, L.omega_w(), L.omega_b(), act.h2);
  Softmax(omega_logits.data(), options, omega.data());
  if (interest) {
    TrunkForward(L, net.params(), Trunk::kInterest, x, &act);
    Matrix logits = DenseHead(net, L.interest_w(), L.interest_b(), act.h2);
    for (int o = 0; o < options; ++o) interest_values[o] = Sigmoid(logits(o, 0));
  }
  CombineOptionPolicy(omega.data(), interest_values.data(), options, interest, pi_i);
}

float ActingPolicy::Termination(const OptionCriticNetwork& net, const float* z, int option) {
  const ParameterLayout& L = net.layout();
  TrunkActivations act;
  TrunkForward(L, net.params(), Trunk::kTermination, ConstMatrixMap(z, net.shape().input, 1), &act);
  const int hidden = net.shape().hidden, options = net.shape().options;
  float logit = net.params()[L.termination_b() + option];
  const float* w = net.params() + L.termination_w();
  for (int k = 0; k < hidden; ++k) logit += w[static_cast<size_t>(k) * options + option] * act.h2(k, 0);
  return Sigmoid(logit);
}

void ActingPolicy::ActionMean(const OptionCriticNetwork& net, const float* z, int option, float* mean) {
  TrunkActivations act;
  TrunkForward(net.layout(), net.params(), Trunk::kPolicy, ConstMatrixMap(z, net.shape().input, 1), &act);
  const Matrix m = OptionMean(net, act.h2, option);
  for (int d = 0; d < net.shape().actions; ++d) mean[d] = m(d, 0);
}

int SampleCategorical(const float* probs, int n, Rng& rng) {
  const double u = rng.Uniform();
  double cumulative = 0.0;
  for (int i = 0; i < n - 1; ++i) {
    cumulative += probs[i];
    if (u < cumulative) return i;
  }
  return n - 1;
}

int Argmax(const float* values, int n) {
  int best = 0;
  for (int i = 1; i < n; ++i) {
    if (values[i] > values[best]) best = i;
  }
  return best;
}

}  // namespace optionher::oc
