// Goal-conditioned environment API, in the spirit of Gymnasium's GoalEnv.
//
// Observations come as three float64 parts; reward is computed from (achieved, desired) by a
// batched function so relabelling can recompute it. `terminated` and `truncated` stay distinct:
// Fetch tasks never terminate and truncate at the time limit.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/params.h"

namespace optionher {

struct GoalObs {
  std::vector<double> observation;
  std::vector<double> achieved_goal;
  std::vector<double> desired_goal;
};

struct StepResult {
  GoalObs obs;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool is_success = false;  // the env's own criterion (Fetch: d < distance_threshold)
};

// What a learner and the relabelling code need to know about an env, fixed at construction.
struct EnvSpec {
  std::string name;
  int obs_dim = 0;
  int goal_dim = 0;
  int action_dim = 0;
  int max_episode_steps = 50;
  bool has_object = false;
  double distance_threshold = 0.05;
  // Success threshold the paper reports (≤ 0.07 m; Slide ≤ 0.2 m). Defaults to distance_threshold.
  double paper_success_threshold = 0.05;
  // Where the gripper and object positions sit inside `observation` (offset of 3 values),
  // -1 when absent. Used by 2HER's observation overwrite and by the trajectory filter.
  int gripper_pos_offset = -1;
  int object_pos_offset = -1;
  int object_rel_pos_offset = -1;
  // Trajectory-filter tolerance δ: an episode counts as "object moved" when obs[object_pos]
  // differs by more than this between its first and last pre-action states.
  double object_moved_tolerance = 1e-4;
};

class GoalEnv {
 public:
  static constexpr const char* kKind = "env";
  using Factory = std::function<std::unique_ptr<GoalEnv>(const Params&)>;

  virtual ~GoalEnv() = default;
  virtual const EnvSpec& spec() const = 0;

  // Starts an episode. With a seed the env's random stream is re-seeded first (Gymnasium
  // semantics); without one it continues the stream.
  virtual GoalObs Reset(std::optional<uint64_t> seed = std::nullopt) = 0;

  // Advances one control step. Throws UserError (leaving the env untouched) on an action of the
  // wrong length or with NaN/Inf entries.
  virtual StepResult Step(const std::vector<double>& action) = 0;

  // Batched sparse reward: out[i] = reward(achieved[i*goal_dim..], desired[i*goal_dim..]).
  virtual void ComputeReward(const double* achieved, const double* desired, int n, double* out) const;

  // Exact state for checkpoints: Restore(Snapshot()) must continue bit-for-bit identically
  // (an env may implement it by replaying the episode's actions from its reset state).
  virtual nlohmann::json Snapshot() const = 0;
  virtual void Restore(const nlohmann::json& snapshot) = 0;

  // Steps taken in the current episode.
  virtual int elapsed_steps() const = 0;
};

// Sparse reward shared by the goal envs: 0 if ‖a − d‖ ≤ threshold, else −1.
double SparseReward(const double* achieved, const double* desired, int dim, double threshold);
double GoalDistance(const double* a, const double* b, int dim);

// Throws UserError unless `action` has `dim` finite entries.
void CheckAction(const std::vector<double>& action, int dim, const std::string& env_name);

// Builds an env from a registry name and parameter JSON (validated here).
std::unique_ptr<GoalEnv> MakeEnv(const std::string& name, const nlohmann::json& params = nlohmann::json::object());

}  // namespace optionher
