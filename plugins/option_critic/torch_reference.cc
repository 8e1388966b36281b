#include "plugins/option_critic/torch_reference.h"

#include <cmath>

#include <ATen/ATen.h>

namespace optionher::oc::reference {

namespace {

at::Tensor FromVector(const std::vector<float>& v, std::vector<int64_t> shape) {
  return at::tensor(v, at::kFloat).view(shape);
}

std::vector<float> ToVector(const at::Tensor& t) {
  const at::Tensor c = t.detach().contiguous().to(at::kFloat);
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

// The flat parameters as one leaf tensor, with views of each block in the reference's shapes.
struct Params {
  at::Tensor flat;
  const ParameterLayout& layout;

  Params(const ParameterLayout& l, const std::vector<float>& values)
      : flat(at::tensor(values, at::kFloat).requires_grad_(true)), layout(l) {}

  at::Tensor Block(std::size_t offset, std::vector<int64_t> shape) const {
    int64_t n = 1;
    for (int64_t d : shape) n *= d;
    return flat.narrow(0, static_cast<int64_t>(offset), n).view(shape);
  }

  at::Tensor Features(Trunk t, const at::Tensor& x) const {
    const int64_t in = layout.shape().input, h = layout.shape().hidden;
    const TrunkOffsets& o = layout.trunk(t);
    at::Tensor h1 = at::tanh(at::mm(x, Block(o.w1, {in, h})) + Block(o.b1, {h}));
    return at::tanh(at::mm(h1, Block(o.w2, {h, h})) + Block(o.b2, {h}));
  }

  at::Tensor Dense(Trunk t, std::size_t w, std::size_t b, const at::Tensor& x) const {
    const int64_t h = layout.shape().hidden, options = layout.shape().options;
    return at::mm(Features(t, x), Block(w, {h, options})) + Block(b, {options});
  }

  at::Tensor Q(const at::Tensor& x, int option) const {
    const int64_t h = layout.shape().hidden, options = layout.shape().options;
    const at::Tensor w = Block(layout.value_w(), {options, h, 1})[option];
    const at::Tensor b = Block(layout.value_b(), {options, 1})[option];
    return (at::mm(Features(Trunk::kOptionValue, x), w) + b).select(1, 0);
  }

  at::Tensor LogStd(int option) const {
    const int64_t options = layout.shape().options, a = layout.shape().actions;
    return Block(layout.log_std(), {options, 1, a})[option];  // [1, A]
  }

  at::Tensor LogProb(const at::Tensor& x, const at::Tensor& actions, int option) const {
    const int64_t h = layout.shape().hidden, options = layout.shape().options, a = layout.shape().actions;
    const at::Tensor mean = at::mm(Features(Trunk::kPolicy, x), Block(layout.mean_w(), {options, h, a})[option]) +
                            Block(layout.mean_b(), {options, a})[option];
    const at::Tensor log_std = LogStd(option);
    return -0.5 * at::sum(at::square((actions - mean) / at::exp(log_std)), {1}) - 0.5 * std::log(2.0 * M_PI) * a -
           at::sum(log_std);
  }

  std::vector<float> Grad() const { return ToVector(flat.grad()); }
};

}  // namespace

Outputs Evaluate(const ParameterLayout& layout, const std::vector<float>& values, const std::vector<float>& z,
                 int count, bool interest) {
  const Params p(layout, values);
  const at::Tensor x = FromVector(z, {count, layout.shape().input});
  std::vector<at::Tensor> qs;
  for (int o = 0; o < layout.shape().options; ++o) qs.push_back(p.Q(x, o));
  const at::Tensor q = at::stack(qs, 1);
  const at::Tensor beta = at::sigmoid(p.Dense(Trunk::kTermination, layout.termination_w(), layout.termination_b(), x));
  const at::Tensor omega =
      at::softmax(p.Dense(Trunk::kPolicyOverOptions, layout.omega_w(), layout.omega_b(), x), 1);
  const at::Tensor intr = at::sigmoid(p.Dense(Trunk::kInterest, layout.interest_w(), layout.interest_b(), x));
  const at::Tensor pi_i = interest ? omega * intr / at::sum(omega * intr, {1}, true) : omega;
  Outputs out;
  out.q = ToVector(q);
  out.beta = ToVector(beta);
  out.omega = ToVector(omega);
  out.interest = ToVector(intr);
  out.pi_i = ToVector(pi_i);
  out.value = ToVector(at::sum(pi_i * q, {1}));
  return out;
}

std::vector<float> LogProbs(const ParameterLayout& layout, const std::vector<float>& values,
                            const std::vector<float>& z, const std::vector<float>& actions, int count, int option) {
  const Params p(layout, values);
  const at::Tensor x = FromVector(z, {count, layout.shape().input});
  return ToVector(p.LogProb(x, FromVector(actions, {count, layout.shape().actions}), option));
}

LossAndGradient Ppo(const ParameterLayout& layout, const std::vector<float>& values, const PpoInputs& in, int option,
                    float clip, float entropy_coef, double* policy, double* value, double* entropy) {
  const Params p(layout, values);
  const int n = in.count;
  const at::Tensor x = FromVector(in.z, {n, layout.shape().input});
  const at::Tensor adv = FromVector(in.advantage, {n}), ret = FromVector(in.target, {n});
  const at::Tensor log_ratio = FromVector(in.log_ratio, {n}), weight = FromVector(in.weight, {n});
  const at::Tensor ratio =
      at::exp(p.LogProb(x, FromVector(in.actions, {n, layout.shape().actions}), option) - FromVector(in.logp_old, {n}) +
              log_ratio);
  const at::Tensor surr1 = ratio * adv;
  const at::Tensor surr2 = at::clamp(ratio, 1.0 - clip, 1.0 + clip) * adv;
  const at::Tensor pol = -at::mean(at::minimum(surr1, surr2) * weight);
  const at::Tensor ent =
      at::sum(p.LogStd(option) + 0.5 * std::log(2.0 * M_PI * std::exp(1.0)));  // the same for every row
  const at::Tensor ent_pen = -entropy_coef * ent;
  const at::Tensor vf = at::mean(at::square(p.Q(x, option) - ret) * at::exp(log_ratio) * weight);
  const at::Tensor total = pol + ent_pen + vf;
  total.backward();
  *policy = pol.item<double>();
  *value = vf.item<double>();
  *entropy = ent_pen.item<double>();
  return {total.item<double>(), p.Grad()};
}

LossAndGradient Termination(const ParameterLayout& layout, const std::vector<float>& values,
                            const std::vector<float>& z, int count, const std::vector<int>& prev_option,
                            const std::vector<float>& advantage) {
  const Params p(layout, values);
  const at::Tensor x = FromVector(z, {count, layout.shape().input});
  const at::Tensor beta = at::sigmoid(p.Dense(Trunk::kTermination, layout.termination_w(), layout.termination_b(), x));
  const at::Tensor hot =
      at::one_hot(at::tensor(std::vector<int64_t>(prev_option.begin(), prev_option.end()), at::kLong),
                  layout.shape().options)
          .to(at::kFloat);
  const at::Tensor loss = at::mean(at::sum(beta * hot, {1}) * FromVector(advantage, {count}));
  loss.backward();
  return {loss.item<double>(), p.Grad()};
}

namespace {

at::Tensor SelectedOptionLoss(const at::Tensor& pi_i, const OptionPolicyInputs& in, int options) {
  const at::Tensor hot =
      at::one_hot(at::tensor(std::vector<int64_t>(in.option.begin(), in.option.end()), at::kLong), options)
          .to(at::kFloat);
  const at::Tensor clipped = at::clamp(pi_i, 1e-6, 1 - 1e-6);
  return -in.scale * at::sum(FromVector(in.beta_prev, {in.count}) * at::sum(clipped * hot, {1}) *
                             FromVector(in.advantage, {in.count}));
}

}  // namespace

LossAndGradient Interest(const ParameterLayout& layout, const std::vector<float>& values,
                         const OptionPolicyInputs& in) {
  const Params p(layout, values);
  const int options = layout.shape().options;
  const at::Tensor x = FromVector(in.z, {in.count, layout.shape().input});
  const at::Tensor intr = at::sigmoid(p.Dense(Trunk::kInterest, layout.interest_w(), layout.interest_b(), x));
  const at::Tensor omega = FromVector(in.fixed, {in.count, options});
  const at::Tensor loss = SelectedOptionLoss(intr * omega / at::sum(intr * omega, {1}, true), in, options);
  loss.backward();
  return {loss.item<double>(), p.Grad()};
}

LossAndGradient PolicyOverOptions(const ParameterLayout& layout, const std::vector<float>& values,
                                  const OptionPolicyInputs& in, float entropy_coef) {
  const Params p(layout, values);
  const int options = layout.shape().options;
  const at::Tensor x = FromVector(in.z, {in.count, layout.shape().input});
  const at::Tensor omega =
      at::softmax(p.Dense(Trunk::kPolicyOverOptions, layout.omega_w(), layout.omega_b(), x), 1);
  const at::Tensor intr = FromVector(in.fixed, {in.count, options});
  at::Tensor loss = SelectedOptionLoss(intr * omega / at::sum(intr * omega, {1}, true), in, options);
  const at::Tensor entropy = -at::mean(omega * at::log(at::clamp(omega, 1e-20, 1.0)), {1});
  loss = loss - in.scale * entropy_coef * at::sum(entropy);
  loss.backward();
  return {loss.item<double>(), p.Grad()};
}

}  // namespace optionher::oc::reference
