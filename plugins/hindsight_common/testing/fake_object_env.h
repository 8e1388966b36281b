// Test helpers for the hindsight wrappers: a goal env with the Fetch object layout whose spec and
// reward function are real and whose dynamics are absent, and a builder for hand-made pieces.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/goal_env.h"
#include "core/hindsight.h"

namespace optionher::testing {

// Observation: gripper [0:3], object [3:6], object − gripper [6:9], three more values [9:12] that
// stand for the object's rotation. Goal: the object position. Threshold 0.05, as in Fetch.
class FakeObjectEnv : public GoalEnv {
 public:
  explicit FakeObjectEnv(bool has_object = true, bool dense_reward = false) : dense_reward_(dense_reward) {
    spec_.name = "FakeObject";
    spec_.obs_dim = 12;
    spec_.goal_dim = 3;
    spec_.action_dim = 4;
    spec_.has_object = has_object;
    spec_.distance_threshold = 0.05;
    spec_.gripper_pos_offset = 0;
    spec_.object_pos_offset = has_object ? 3 : -1;
    spec_.object_rel_pos_offset = has_object ? 6 : -1;
    spec_.object_moved_tolerance = 1e-4;
  }

  const EnvSpec& spec() const override { return spec_; }
  EnvSpec& mutable_spec() { return spec_; }

  // With dense_reward the reward is −distance, so a test can tell that this function was used.
  void ComputeReward(const double* achieved, const double* desired, int n, double* out) const override {
    ++reward_calls;
    if (!dense_reward_) return GoalEnv::ComputeReward(achieved, desired, n, out);
    for (int i = 0; i < n; ++i) out[i] = -GoalDistance(achieved + 3 * i, desired + 3 * i, 3);
  }

  GoalObs Reset(std::optional<uint64_t>) override { throw std::logic_error("FakeObjectEnv does not simulate"); }
  StepResult Step(const std::vector<double>&) override { throw std::logic_error("FakeObjectEnv does not simulate"); }
  nlohmann::json Snapshot() const override { return nlohmann::json::object(); }
  void Restore(const nlohmann::json&) override {}
  int elapsed_steps() const override { return 0; }

  mutable int reward_calls = 0;

 private:
  EnvSpec spec_;
  bool dense_reward_;
};

using Vec3 = std::array<double, 3>;

// An observation of FakeObjectEnv; `extra` fills [9:12].
inline std::vector<double> ObjectObs(const Vec3& gripper, const Vec3& object, double extra = 0.5) {
  std::vector<double> obs(12, extra);
  for (int j = 0; j < 3; ++j) {
    obs[j] = gripper[j];
    obs[3 + j] = object[j];
    obs[6 + j] = object[j] - gripper[j];
  }
  return obs;
}

// A piece from the pre-action gripper and object positions of its L + 1 states (the last one is the
// state after the final action), all with desired goal `goal`.
inline std::vector<HindsightTransition> ObjectPiece(const std::vector<Vec3>& grippers, const std::vector<Vec3>& objects,
                                                    const Vec3& goal) {
  if (grippers.size() != objects.size() || grippers.size() < 2) throw std::logic_error("ObjectPiece: bad states");
  std::vector<HindsightTransition> piece;
  for (size_t t = 0; t + 1 < grippers.size(); ++t) {
    HindsightTransition tr;
    tr.obs = ObjectObs(grippers[t], objects[t]);
    tr.achieved = {objects[t][0], objects[t][1], objects[t][2]};
    tr.desired = {goal[0], goal[1], goal[2]};
    tr.next_obs = ObjectObs(grippers[t + 1], objects[t + 1]);
    tr.next_achieved = {objects[t + 1][0], objects[t + 1][1], objects[t + 1][2]};
    tr.env_reward = GoalDistance(tr.next_achieved.data(), tr.desired.data(), 3) <= 0.05 ? 0.0 : -1.0;
    piece.push_back(tr);
  }
  return piece;
}

// A strategy that returns the given picks in order (and records what it was asked), so a test can
// hand-compute every row.
class ScriptedStrategy : public RelabelStrategy {
 public:
  explicit ScriptedStrategy(std::vector<GoalPick> picks) : picks_(std::move(picks)) {}
  GoalPick Pick(int t, int length, Rng&) const override {
    if (next_ >= picks_.size()) throw std::logic_error("ScriptedStrategy: out of picks");
    asked.push_back({t, length});
    return picks_[next_++];
  }
  mutable std::vector<std::pair<int, int>> asked;  // (t, length) of every call

 private:
  std::vector<GoalPick> picks_;
  mutable size_t next_ = 0;
};

}  // namespace optionher::testing
