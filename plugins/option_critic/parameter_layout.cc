#include "plugins/option_critic/parameter_layout.h"

#include <stdexcept>

namespace optionher::oc {

namespace {
// Blocks start on a 16-float (64-byte) boundary so every tensor is as aligned as the buffer.
constexpr std::size_t kBlockAlignment = 16;
}  // namespace

const char* TrunkName(Trunk trunk) {
  switch (trunk) {
    case Trunk::kOptionValue: return "value";
    case Trunk::kTermination: return "termination";
    case Trunk::kPolicy: return "policy";
    case Trunk::kInterest: return "interest";
    case Trunk::kPolicyOverOptions: return "policy_over_options";
  }
  return "?";
}

ParameterLayout::ParameterLayout(const NetworkShape& shape) : shape_(shape) {
  if (shape.input <= 0 || shape.hidden <= 0 || shape.options <= 0 || shape.actions <= 0) {
    throw std::invalid_argument("ParameterLayout: every dimension must be positive");
  }
  const int in = shape.input, h = shape.hidden, o = shape.options, a = shape.actions;
  for (int t = 0; t < kTrunkCount; ++t) {
    const std::string name = TrunkName(static_cast<Trunk>(t));
    trunks_[t].w1 = Add(name + ".fc1.w", {in, h}, 1.0f);
    trunks_[t].b1 = Add(name + ".fc1.b", {h}, 0.0f);
    trunks_[t].w2 = Add(name + ".fc2.w", {h, h}, 1.0f);
    trunks_[t].b2 = Add(name + ".fc2.b", {h}, 0.0f);
  }
  value_w_ = Add("value.head.w", {o, h, 1}, 1.0f);
  value_b_ = Add("value.head.b", {o, 1}, 0.0f);
  term_w_ = Add("termination.head.w", {h, o}, 1.0f);
  term_b_ = Add("termination.head.b", {o}, 0.0f);
  mean_w_ = Add("policy.mean.w", {o, h, a}, 0.01f);
  mean_b_ = Add("policy.mean.b", {o, a}, 0.0f);
  log_std_ = Add("policy.log_std", {o, 1, a}, 0.0f);
  interest_w_ = Add("interest.head.w", {h, o}, 1.0f);
  interest_b_ = Add("interest.head.b", {o}, 0.0f);
  omega_w_ = Add("policy_over_options.head.w", {h, o}, 1.0f);
  omega_b_ = Add("policy_over_options.head.b", {o}, 0.0f);
}

std::size_t ParameterLayout::Add(const std::string& name, std::vector<int> shape, float normc_std) {
  ParamBlock block;
  block.name = name;
  block.size = 1;
  for (int d : shape) block.size *= static_cast<std::size_t>(d);
  block.shape = std::move(shape);
  block.offset = size_;
  block.normc_std = normc_std;
  size_ += (block.size + kBlockAlignment - 1) / kBlockAlignment * kBlockAlignment;
  blocks_.push_back(block);
  return block.offset;
}

std::size_t ParameterLayout::parameter_count() const {
  std::size_t n = 0;
  for (const auto& b : blocks_) n += b.size;
  return n;
}

std::string ParameterLayout::Signature() const {
  std::string s;
  for (const auto& b : blocks_) {
    if (!s.empty()) s += ' ';
    s += b.name + '[';
    for (size_t i = 0; i < b.shape.size(); ++i) s += (i ? "," : "") + std::to_string(b.shape[i]);
    s += ']';
  }
  return s;
}

}  // namespace optionher::oc
