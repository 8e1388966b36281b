// The per-option training sets of the reference's non-multi (IOC-style) update, which persist
// across iterations under its `min_batch` rule. With m rows of option o
// this iteration and n stored rows:
//   m = 0                           → skip, store untouched
//   nothing stored yet              → store and train on the current rows
//   m < min and n > min             → store the current rows, skip
//   m + n < min                     → append them to the store, skip
//   n < min and (m + n > min or m > min) → train on store + current (stale rows keep their old
//                                     advantages and targets), or on the current rows if m > min
//   m > min and n > min             → train on the current rows
// When n = min, or m = min with n ≥ min, or m + n = min, no branch rebinds the training set and
// the reference trains on whatever set it bound last (possibly another option's). That quirk is
// kept unless `reuse_at_exact_min_batch` is false, in which case the bounds become inclusive.
#pragma once

#include <memory>
#include <vector>

#include "plugins/option_critic/checkpoint_io.h"

namespace optionher::ioc {

struct OptionRows {
  int state_dim = 0;
  int action_dim = 0;
  std::vector<double> states;
  std::vector<float> actions;
  std::vector<float> advantage;
  std::vector<float> target;

  int size() const { return static_cast<int>(advantage.size()); }
};

OptionRows Concatenate(const OptionRows& a, const OptionRows& b);

class OptionDatasets {
 public:
  OptionDatasets(int options, int min_batch, bool reuse_at_exact_min_batch);

  // What option `option` trains on, given its rows of this iteration; null to skip.
  std::shared_ptr<const OptionRows> Select(int option, OptionRows current);

  void Save(oc::CheckpointWriter& out) const;
  void Load(const oc::CheckpointReader& in, int state_dim, int action_dim);

 private:
  int min_batch_;
  bool reuse_at_exact_min_batch_;
  std::vector<std::shared_ptr<const OptionRows>> stored_;  // null: nothing stored yet
  std::shared_ptr<const OptionRows> last_bound_;          // the set trained on most recently
};

}  // namespace optionher::ioc
