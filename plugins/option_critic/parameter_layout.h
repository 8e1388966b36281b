// Where every tensor of the option-critic network sits in one flat float vector.
//
// The network is five separate trunks (Dense(in→H)-tanh-Dense(H→H)-tanh), one per function of
// the option-critic: option values Q(s,·), terminations β(s,·), intra-option policies π_o(·|s),
// interest I(s,·) and the policy over options π_Ω(·|s), each with its own head. All parameters
// live in one vector because the reference trains them with one Adam over the flat vector.
//
// Tensors keep the reference's shapes and row-major order: a Dense weight is [in, out], a
// per-option head is [O, in, out]. Read as a column-major matrix, a row-major [in, out] block is
// W^T (out × in), which is what the kernels multiply with a features × samples batch.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace optionher::oc {

struct NetworkShape {
  int input = 0;    // observation + desired goal + achieved goal
  int hidden = 64;
  int options = 2;
  int actions = 0;

  bool operator==(const NetworkShape& o) const {
    return input == o.input && hidden == o.hidden && options == o.options && actions == o.actions;
  }
};

enum class Trunk : int { kOptionValue = 0, kTermination, kPolicy, kInterest, kPolicyOverOptions };
constexpr int kTrunkCount = 5;
const char* TrunkName(Trunk trunk);

struct TrunkOffsets {
  std::size_t w1 = 0, b1 = 0, w2 = 0, b2 = 0;
};

// One named tensor: its shape, where it starts and how it is initialised.
struct ParamBlock {
  std::string name;
  std::vector<int> shape;
  std::size_t offset = 0;
  std::size_t size = 0;
  float normc_std = 0.0f;  // 0: zero-initialised (biases, log-std)
};

class ParameterLayout {
 public:
  explicit ParameterLayout(const NetworkShape& shape);

  const NetworkShape& shape() const { return shape_; }
  std::size_t size() const { return size_; }  // floats, padding between blocks included
  const std::vector<ParamBlock>& blocks() const { return blocks_; }

  const TrunkOffsets& trunk(Trunk t) const { return trunks_[static_cast<int>(t)]; }
  // Heads. Per-option tensors ([O, H, out]) are indexed by option first.
  std::size_t value_w() const { return value_w_; }          // [O, H, 1]
  std::size_t value_b() const { return value_b_; }          // [O, 1]
  std::size_t termination_w() const { return term_w_; }     // [H, O]
  std::size_t termination_b() const { return term_b_; }     // [O]
  std::size_t mean_w() const { return mean_w_; }            // [O, H, A]
  std::size_t mean_b() const { return mean_b_; }            // [O, A]
  std::size_t log_std() const { return log_std_; }          // [O, 1, A]
  std::size_t interest_w() const { return interest_w_; }    // [H, O]
  std::size_t interest_b() const { return interest_b_; }    // [O]
  std::size_t omega_w() const { return omega_w_; }          // [H, O]
  std::size_t omega_b() const { return omega_b_; }          // [O]

  // Number of trainable values (padding excluded).
  std::size_t parameter_count() const;
  // "name[shape] name[shape] ..." — compared on checkpoint load.
  std::string Signature() const;

 private:
  std::size_t Add(const std::string& name, std::vector<int> shape, float normc_std);

  NetworkShape shape_;
  std::vector<ParamBlock> blocks_;
  std::size_t size_ = 0;
  TrunkOffsets trunks_[kTrunkCount];
  std::size_t value_w_ = 0, value_b_ = 0, term_w_ = 0, term_b_ = 0, mean_w_ = 0, mean_b_ = 0,
              log_std_ = 0, interest_w_ = 0, interest_b_ = 0, omega_w_ = 0, omega_b_ = 0;
};

}  // namespace optionher::oc
