// The torch backend: the option-critic network and its four losses written as LibTorch tensor
// code, straight from the formulas in losses.h, with gradients from autograd. To change a loss or
// the network, edit it here and run with `backend: torch`; kernels_test.cc checks that the fused
// kernels still compute the same values and gradients.
//
// Each weight is a leaf tensor over its block of the flat parameter vector, in the reference's
// shape (parameter_layout.h), so the gradients `backward()` leaves on them add up to a gradient
// in the layout the shared Adam steps on. (One leaf over the whole vector with a view per weight
// would make autograd write a full-size gradient for every view.)
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <ATen/ATen.h>

#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {

namespace {

// A view of caller memory as a tensor (no copy; only read).
at::Tensor View(const float* data, std::vector<int64_t> shape) {
  return at::from_blob(const_cast<float*>(data), shape, at::kFloat);
}

at::Tensor OneHot(const int* index, int count, int options) {
  const at::Tensor i = at::from_blob(const_cast<int*>(index), {count}, at::kInt).to(at::kLong);
  return at::one_hot(i, options).to(at::kFloat);
}

void CopyOut(const at::Tensor& t, float* out) {
  const at::Tensor c = t.detach().contiguous();
  std::copy(c.data_ptr<float>(), c.data_ptr<float>() + c.numel(), out);
}

// The network as functions of its parameter blocks.
struct Network {
  const ParameterLayout& layout;
  const float* params;
  bool trainable;
  mutable std::vector<std::pair<std::size_t, at::Tensor>> leaves;  // (offset, leaf) of each block used

  Network(const OptionCriticNetwork& net, bool trainable)
      : layout(net.layout()), params(net.params()), trainable(trainable) {}

  int64_t input() const { return layout.shape().input; }
  int64_t hidden() const { return layout.shape().hidden; }
  int64_t options() const { return layout.shape().options; }
  int64_t actions() const { return layout.shape().actions; }

  at::Tensor Block(std::size_t offset, std::vector<int64_t> shape) const {
    at::Tensor block = View(params + offset, shape);
    if (trainable) leaves.emplace_back(offset, block.requires_grad_(true));
    return block;
  }

  // Dense(in → H)-tanh-Dense(H → H)-tanh.
  at::Tensor Features(Trunk t, const at::Tensor& x) const {
    const TrunkOffsets& o = layout.trunk(t);
    const at::Tensor h1 = at::tanh(at::mm(x, Block(o.w1, {input(), hidden()})) + Block(o.b1, {hidden()}));
    return at::tanh(at::mm(h1, Block(o.w2, {hidden(), hidden()})) + Block(o.b2, {hidden()}));
  }

  // A Dense(H → O) head on its own trunk: logits [count, O].
  at::Tensor Head(Trunk t, std::size_t w, std::size_t b, const at::Tensor& x) const {
    return at::mm(Features(t, x), Block(w, {hidden(), options()})) + Block(b, {options()});
  }

  at::Tensor Q(const at::Tensor& x, int option) const {
    const at::Tensor w = Block(layout.value_w() + option * hidden(), {hidden(), 1});  // [O, H, 1][o]
    const at::Tensor b = Block(layout.value_b() + option, {1});
    return (at::mm(Features(Trunk::kOptionValue, x), w) + b).select(1, 0);
  }
  at::Tensor AllQ(const at::Tensor& x) const {  // [count, O]
    return at::mm(Features(Trunk::kOptionValue, x), Block(layout.value_w(), {options(), hidden()}).t()) +
           Block(layout.value_b(), {options()});
  }

  at::Tensor Beta(const at::Tensor& x) const {
    return at::sigmoid(Head(Trunk::kTermination, layout.termination_w(), layout.termination_b(), x));
  }
  at::Tensor Interest(const at::Tensor& x) const {
    return at::sigmoid(Head(Trunk::kInterest, layout.interest_w(), layout.interest_b(), x));
  }
  at::Tensor Omega(const at::Tensor& x) const {
    return at::softmax(Head(Trunk::kPolicyOverOptions, layout.omega_w(), layout.omega_b(), x), 1);
  }

  at::Tensor LogStd(int option) const { return Block(layout.log_std() + option * actions(), {1, actions()}); }

  // log N(a | W_o h + b_o, exp(log_std_o)²), summed over action dimensions: [count].
  at::Tensor LogProb(const at::Tensor& h, const at::Tensor& a, int option) const {
    const at::Tensor w = Block(layout.mean_w() + option * hidden() * actions(), {hidden(), actions()});
    const at::Tensor mean = at::mm(h, w) + Block(layout.mean_b() + option * actions(), {actions()});
    const at::Tensor log_std = LogStd(option);
    return -0.5 * at::sum(at::square((a - mean) / at::exp(log_std)), {1}) -
           0.5 * std::log(2.0 * M_PI) * static_cast<double>(actions()) - at::sum(log_std);
  }

  // ∂loss/∂params, added into the caller's flat gradient.
  void AddGradient(float* grad) const {
    for (const auto& [offset, leaf] : leaves) {
      if (leaf.grad().defined()) View(grad + offset, leaf.sizes().vec()).add_(leaf.grad());
    }
  }
};

// π_I = I·π_Ω / Σ_o I·π_Ω.
at::Tensor OptionPolicy(const at::Tensor& interest, const at::Tensor& omega) {
  return interest * omega / at::sum(interest * omega, {1}, true);
}

// −scale · Σ_t β_t · clip(π_I(o_t|s_t), 1e−6, 1 − 1e−6) · A^Ω_t.
at::Tensor SelectedOptionLoss(const at::Tensor& pi_i, const OptionPolicyBatch& in, int64_t options) {
  const at::Tensor selected = at::sum(at::clamp(pi_i, 1e-6, 1 - 1e-6) * OneHot(in.option, in.count, options), {1});
  return -in.scale * at::sum(View(in.beta_prev, {in.count}) * selected * View(in.advantage, {in.count}));
}

class TorchBackend final : public UpdateBackend {
 public:
  const char* name() const override { return "torch"; }

  void EvaluateStates(const OptionCriticNetwork& net, const float* z, int count, bool interest,
                      StateValues* out) override {
    const at::NoGradGuard no_grad;
    const Network p(net, false);
    const at::Tensor x = View(z, {count, p.input()});
    const at::Tensor q = p.AllQ(x), beta = p.Beta(x), omega = p.Omega(x), intr = p.Interest(x);
    const at::Tensor pi_i = interest ? OptionPolicy(intr, omega) : omega;
    const std::size_t total = static_cast<std::size_t>(count) * p.options();
    out->count = count;
    out->options = static_cast<int>(p.options());
    for (auto* v : {&out->q, &out->beta, &out->omega, &out->interest, &out->pi_i}) v->resize(total);
    out->value.resize(count);
    CopyOut(q, out->q.data());
    CopyOut(beta, out->beta.data());
    CopyOut(omega, out->omega.data());
    CopyOut(intr, out->interest.data());
    CopyOut(pi_i, out->pi_i.data());
    CopyOut(at::sum(pi_i * q, {1}), out->value.data());
  }

  void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count,
                      float* out) override {
    const at::NoGradGuard no_grad;
    const Network p(net, false);
    const at::Tensor h = p.Features(Trunk::kPolicy, View(z, {count, p.input()}));
    const at::Tensor a = View(actions, {count, p.actions()});
    std::vector<at::Tensor> per_option;
    for (int o = 0; o < p.options(); ++o) per_option.push_back(p.LogProb(h, a, o));
    CopyOut(at::stack(per_option, 1), out);
  }

  void ActionLogProbs(const OptionCriticNetwork& net, const float* z, const float* actions, int count, int option,
                      float* out) override {
    const at::NoGradGuard no_grad;
    const Network p(net, false);
    const at::Tensor h = p.Features(Trunk::kPolicy, View(z, {count, p.input()}));
    CopyOut(p.LogProb(h, View(actions, {count, p.actions()}), option), out);
  }

  PpoLosses PpoLossAndGradient(const OptionCriticNetwork& net, const PpoMinibatch& batch, int option, float clip,
                               float entropy_coef, float* grad, float dual_clip) override {
    const Network p(net, true);
    const int n = batch.size;
    const at::Tensor x = View(batch.z, {n, p.input()});
    const at::Tensor adv = View(batch.advantage, {n}), weight = View(batch.weight, {n});
    const at::Tensor log_ratio = View(batch.log_ratio, {n});
    const at::Tensor log_r = p.LogProb(p.Features(Trunk::kPolicy, x), View(batch.actions, {n, p.actions()}), option) -
                             View(batch.logp_old, {n}) + log_ratio;

    // Rows whose objective is a constant, decided on values (no gradient flows through a mask):
    // weight 0 (exactly 0), clipped (min picks the clipped side, which is outside [1 − ε, 1 + ε]),
    // and beyond the dual clip c (Â < 0, r > c: the constant c·Â). They take their ratio from a
    // detached copy of log r, so a ratio beyond float range cannot turn 0·∞ into NaN in backward().
    const float lo = 1.0f - clip, hi = 1.0f + clip;
    const at::Tensor log_r_value = log_r.detach(), r_value = at::exp(log_r_value);
    const at::Tensor active = weight != 0;
    at::Tensor constant = ~active | (r_value * adv > at::clamp(r_value, lo, hi) * adv);
    at::Tensor dual;
    if (dual_clip > 0.0f) {
      dual = active & (adv < 0) & (log_r_value > std::log(dual_clip));
      constant = constant | dual;
    }
    const at::Tensor ratio = at::exp(at::where(constant, log_r_value, log_r));

    // Policy: −mean[w · min(r Â, clip(r, 1−ε, 1+ε) Â)], dual-clipped rows at c·Â.
    at::Tensor objective = at::minimum(ratio * adv, at::clamp(ratio, lo, hi) * adv);
    if (dual_clip > 0.0f) objective = at::where(dual, dual_clip * adv, objective);
    const at::Tensor policy = -at::mean(at::where(active, weight * objective, 0.0));
    // Entropy of a Gaussian with state-independent log-std, the same for every row.
    const at::Tensor entropy = at::sum(p.LogStd(option) + 0.5 * std::log(2.0 * M_PI * std::exp(1.0)));
    const at::Tensor entropy_loss = -entropy_coef * entropy;
    // Value: mean[(Q(s, o) − G)² · exp(log ρ) · w].
    const at::Tensor is_weight = at::where(active, at::exp(log_ratio) * weight, 0.0);
    const at::Tensor value = at::mean(at::square(p.Q(x, option) - View(batch.target, {n})) * is_weight);

    (policy + entropy_loss + value).backward();
    p.AddGradient(grad);
    PpoLosses out;
    out.policy = policy.item<double>();
    out.value = value.item<double>();
    out.entropy = entropy_loss.item<double>();
    out.mean_entropy = entropy.item<double>();
    out.max_log_ratio = at::where(active, log_r_value, -INFINITY).max().item<double>();
    return out;
  }

  // L_β = mean_t β(s_t, o_{t−1}) · A^β_t.
  double TerminationLossAndGradient(const OptionCriticNetwork& net, const float* z, int count, const int* prev_option,
                                    const float* advantage, float* grad) override {
    const Network p(net, true);
    const at::Tensor beta = p.Beta(View(z, {count, p.input()}));
    const at::Tensor loss =
        at::mean(at::sum(beta * OneHot(prev_option, count, p.options()), {1}) * View(advantage, {count}));
    loss.backward();
    p.AddGradient(grad);
    return loss.item<double>();
  }

  // L_I with π_Ω fixed at the recorded values.
  double InterestLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& in, const float* omega_fixed,
                                 float* grad) override {
    const Network p(net, true);
    const at::Tensor intr = p.Interest(View(in.z, {in.count, p.input()}));
    const at::Tensor loss = SelectedOptionLoss(OptionPolicy(intr, View(omega_fixed, {in.count, p.options()})), in,
                                               p.options());
    loss.backward();
    p.AddGradient(grad);
    return loss.item<double>();
  }

  // L_Ω with the interest fixed at the recorded values, and the entropy bonus
  // h_t = −(1/O) Σ_o π_Ω log clip(π_Ω, 1e−20, 1).
  double PolicyOverOptionsLossAndGradient(const OptionCriticNetwork& net, const OptionPolicyBatch& in,
                                          const float* interest_fixed, float entropy_coef, float* grad) override {
    const Network p(net, true);
    const at::Tensor omega = p.Omega(View(in.z, {in.count, p.input()}));
    const at::Tensor intr = View(interest_fixed, {in.count, p.options()});
    const at::Tensor entropy = -at::mean(omega * at::log(at::clamp(omega, 1e-20, 1.0)), {1});
    const at::Tensor loss =
        SelectedOptionLoss(OptionPolicy(intr, omega), in, p.options()) - in.scale * entropy_coef * at::sum(entropy);
    loss.backward();
    p.AddGradient(grad);
    return loss.item<double>();
  }
};

}  // namespace

std::unique_ptr<UpdateBackend> MakeTorchBackend() { return std::make_unique<TorchBackend>(); }

}  // namespace optionher::oc
