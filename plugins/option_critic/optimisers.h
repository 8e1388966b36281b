// The Adam instances behind the four option-critic losses. The reference shares one Adam (one
// step counter, one pair of moment vectors) between the PPO, termination, interest and
// policy-over-options gradients; `shared = false` gives each loss its own.
#pragma once

#include <vector>

#include "plugins/option_critic/adam.h"
#include "plugins/option_critic/checkpoint_io.h"

namespace optionher::oc {

class Optimisers {
 public:
  Optimisers(std::size_t size, bool shared, double epsilon);

  FlatAdam& ppo() { return adams_[0]; }
  FlatAdam& termination() { return adams_[Index(1)]; }
  FlatAdam& interest() { return adams_[Index(2)]; }
  FlatAdam& policy_over_options() { return adams_[Index(3)]; }

  void Save(CheckpointWriter& out) const;
  void Load(const CheckpointReader& in);

 private:
  std::size_t Index(std::size_t i) const { return adams_.size() == 1 ? 0 : i; }
  std::vector<FlatAdam> adams_;
};

}  // namespace optionher::oc
