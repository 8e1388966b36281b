#include "plugins/ioc/option_datasets.h"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher::ioc {

OptionRows Concatenate(const OptionRows& a, const OptionRows& b) {
  OptionRows out = a;
  out.states.insert(out.states.end(), b.states.begin(), b.states.end());
  out.actions.insert(out.actions.end(), b.actions.begin(), b.actions.end());
  out.advantage.insert(out.advantage.end(), b.advantage.begin(), b.advantage.end());
  out.target.insert(out.target.end(), b.target.begin(), b.target.end());
  return out;
}

OptionDatasets::OptionDatasets(int options, int min_batch, bool reuse_at_exact_min_batch)
    : min_batch_(min_batch), reuse_at_exact_min_batch_(reuse_at_exact_min_batch), stored_(options) {}

std::shared_ptr<const OptionRows> OptionDatasets::Select(int option, OptionRows current) {
  const int m = current.size();
  if (m == 0) return nullptr;
  auto& stored = stored_[option];
  auto bind = [&](OptionRows rows) {
    stored = last_bound_ = std::make_shared<const OptionRows>(std::move(rows));
  };
  if (!stored) {
    bind(std::move(current));
    return last_bound_;
  }
  const int n = stored->size(), min = min_batch_;
  // The reference's comparisons are strict; the fixed rule makes the "enough rows" side inclusive.
  const bool exact = reuse_at_exact_min_batch_;
  const bool stored_enough = exact ? n > min : n >= min;
  const bool current_enough = exact ? m > min : m >= min;
  if (m < min && stored_enough) {
    stored = std::make_shared<const OptionRows>(std::move(current));
    return nullptr;
  }
  if (m + n < min) {
    stored = std::make_shared<const OptionRows>(Concatenate(*stored, current));
    return nullptr;
  }
  const bool together_enough = exact ? m + n > min : m + n >= min;
  if (n < min && (together_enough || current_enough)) bind(Concatenate(*stored, current));
  const bool now_stored_enough = exact ? stored->size() > min : stored->size() >= min;
  if (current_enough && now_stored_enough) bind(std::move(current));
  return last_bound_;
}

namespace {

void SaveRows(oc::CheckpointWriter& out, const std::string& prefix, const std::shared_ptr<const OptionRows>& rows) {
  out.Int(prefix + ".present", rows ? 1 : 0);
  if (!rows) return;
  out.Int(prefix + ".size", rows->size());
  out.Doubles(prefix + ".states", rows->states);
  out.Floats(prefix + ".actions", rows->actions);
  out.Floats(prefix + ".advantage", rows->advantage);
  out.Floats(prefix + ".target", rows->target);
}

std::shared_ptr<const OptionRows> LoadRows(const oc::CheckpointReader& in, const std::string& prefix, int state_dim,
                                           int action_dim) {
  if (in.Int(prefix + ".present") == 0) return nullptr;
  const int64_t size = in.Int(prefix + ".size");
  if (size < 0) throw UserError(fmt::format("checkpoint '{}': negative size of '{}'", in.path(), prefix));
  auto rows = std::make_shared<OptionRows>();
  rows->state_dim = state_dim;
  rows->action_dim = action_dim;
  rows->states.resize(static_cast<size_t>(size) * state_dim);
  rows->actions.resize(static_cast<size_t>(size) * action_dim);
  rows->advantage.resize(size);
  rows->target.resize(size);
  in.Doubles(prefix + ".states", rows->states.data(), rows->states.size());
  in.Floats(prefix + ".actions", rows->actions.data(), rows->actions.size());
  in.Floats(prefix + ".advantage", rows->advantage.data(), rows->advantage.size());
  in.Floats(prefix + ".target", rows->target.data(), rows->target.size());
  return rows;
}

}  // namespace

void OptionDatasets::Save(oc::CheckpointWriter& out) const {
  out.Int("ioc.options", static_cast<int64_t>(stored_.size()));
  for (size_t o = 0; o < stored_.size(); ++o) SaveRows(out, "ioc.stored." + std::to_string(o), stored_[o]);
  SaveRows(out, "ioc.last_bound", last_bound_);
}

void OptionDatasets::Load(const oc::CheckpointReader& in, int state_dim, int action_dim) {
  if (in.Int("ioc.options") != static_cast<int64_t>(stored_.size())) {
    throw UserError(fmt::format("checkpoint '{}' holds datasets for {} options, this run has {}", in.path(),
                                in.Int("ioc.options"), stored_.size()));
  }
  for (size_t o = 0; o < stored_.size(); ++o) {
    stored_[o] = LoadRows(in, "ioc.stored." + std::to_string(o), state_dim, action_dim);
  }
  last_bound_ = LoadRows(in, "ioc.last_bound", state_dim, action_dim);
}

}  // namespace optionher::ioc
