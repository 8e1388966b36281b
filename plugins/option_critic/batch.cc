#include "plugins/option_critic/batch.h"

#include <stdexcept>

namespace optionher::oc {

void RowBuffer::Append(const double* state, const RowMeta& meta, bool starts_sequence, double r) {
  if (static_cast<int>(meta.action.size()) != action_dim) throw std::logic_error("RowBuffer: action size mismatch");
  states.insert(states.end(), state, state + state_dim);
  actions.insert(actions.end(), meta.action.begin(), meta.action.end());
  option.push_back(meta.option);
  prev_option.push_back(meta.prev_option);
  episode_start.push_back(meta.episode_start ? 1 : 0);
  sequence_start.push_back(starts_sequence ? 1 : 0);
  reward.push_back(r);
}

void RowBuffer::AppendAll(const RowBuffer& other) {
  if (other.state_dim != state_dim || other.action_dim != action_dim) {
    throw std::logic_error("RowBuffer: appending rows of another shape");
  }
  states.insert(states.end(), other.states.begin(), other.states.end());
  actions.insert(actions.end(), other.actions.begin(), other.actions.end());
  option.insert(option.end(), other.option.begin(), other.option.end());
  prev_option.insert(prev_option.end(), other.prev_option.begin(), other.prev_option.end());
  episode_start.insert(episode_start.end(), other.episode_start.begin(), other.episode_start.end());
  sequence_start.insert(sequence_start.end(), other.sequence_start.begin(), other.sequence_start.end());
  reward.insert(reward.end(), other.reward.begin(), other.reward.end());
}

std::vector<double> Batch::StatesWithBootstrap() const {
  std::vector<double> out(rows.states);
  out.insert(out.end(), bootstrap.state.begin(), bootstrap.state.end());
  return out;
}

Batch AssembleBatch(const RowBuffer& relabelled, const RowBuffer& on_policy, BootstrapState bootstrap) {
  Batch batch;
  batch.rows = RowBuffer(on_policy.state_dim, on_policy.action_dim);
  batch.rows.AppendAll(relabelled);
  batch.rows.AppendAll(on_policy);
  batch.relabelled = relabelled.size();
  // The first on-policy row does not follow the last relabelled row in time.
  if (batch.relabelled > 0 && on_policy.size() > 0) batch.rows.sequence_start[batch.relabelled] = 1;
  batch.bootstrap = std::move(bootstrap);
  return batch;
}

}  // namespace optionher::oc
