// The rows one iteration learns from. Relabelled (hindsight) rows come first, then the
// on-policy rows, then the bootstrap state s_N — the order in which the reference concatenates
// them, so GAE runs over the hindsight rows and then the on-policy rows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace optionher::oc {

// What a row keeps from the transition it was taken (or relabelled) from.
struct RowMeta {
  std::vector<float> action;  // the executed, unclipped action a_t
  int option = 0;             // o_t, the option executing at s_t
  int prev_option = 0;        // o_{t−1}, the option that arrived at s_t (= o_t at an episode start)
  bool episode_start = false; // s_t is the first state of an episode
};

// Rows of flat states [observation, desired goal, achieved goal], column-aligned arrays.
struct RowBuffer {
  int state_dim = 0;
  int action_dim = 0;
  std::vector<double> states;  // size() × state_dim
  std::vector<float> actions;  // size() × action_dim
  std::vector<int> option, prev_option;
  std::vector<uint8_t> episode_start;
  // The row begins a new relabelled pass (or, in a batch, is the first on-policy row after
  // relabelled ones): the previous row is not its predecessor in time.
  std::vector<uint8_t> sequence_start;
  std::vector<double> reward;

  RowBuffer() = default;
  RowBuffer(int state_dim, int action_dim) : state_dim(state_dim), action_dim(action_dim) {}
  int size() const { return static_cast<int>(option.size()); }
  void Append(const double* state, const RowMeta& meta, bool sequence_start, double reward);
  void AppendAll(const RowBuffer& other);
  const double* state(int i) const { return states.data() + static_cast<std::size_t>(i) * state_dim; }
};

struct BootstrapState {
  std::vector<double> state;  // s_N, the env state after the last rollout step
  int option = 0;             // o_N
  int prev_option = 0;        // o_{N−1} (= o_N when s_N starts an episode)
  bool episode_start = false; // the last step ended an episode: s_N's value is not bootstrapped
};

struct Batch {
  RowBuffer rows;   // relabelled rows [0, relabelled), then on-policy rows
  int relabelled = 0;
  BootstrapState bootstrap;

  int size() const { return rows.size(); }
  // The N rows and the bootstrap state, row-major (N + 1) × state_dim, for full-batch inference.
  std::vector<double> StatesWithBootstrap() const;
};

Batch AssembleBatch(const RowBuffer& relabelled, const RowBuffer& on_policy, BootstrapState bootstrap);

}  // namespace optionher::oc
