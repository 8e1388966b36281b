// A kinematic stand-in for a Fetch task, for the probe tests: the Fetch observation layout, and
// motion simple enough that every probe statistic has a value known in closed form.
//   - the grip site moves by travel × 0.05 × a[0:3] per step, clamped into a box whose floor is
//     the start height (so pressing down never slows it);
//   - the observed velocity is velocity_factor × the step's displacement / dt (× dt in the obs);
//   - the object (Push layout) never moves; the fingers (unblocked) move by 0.02 × a[3] in [0, 0.05].
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/goal_env.h"
#include "core/rng.h"

namespace optionher::parity::testing {

struct KinematicFetchOptions {
  std::string name = "FetchPush";  // FetchReach gives the 10-value layout, the others 25
  double travel = 0.6;
  double velocity_factor = 0.8;
  std::array<double, 3> start = {1.35, 0.75, 0.42};
  std::array<double, 3> box_min = {1.0, 0.4, 0.42};
  std::array<double, 3> box_max = {1.55, 1.1, 1.0};
  bool block_gripper = true;
};

class KinematicFetch : public GoalEnv {
 public:
  explicit KinematicFetch(KinematicFetchOptions options) : options_(std::move(options)) {
    spec_.name = options_.name;
    spec_.has_object = options_.name != "FetchReach";
    spec_.obs_dim = spec_.has_object ? 25 : 10;
    spec_.goal_dim = 3;
    spec_.action_dim = 4;
    spec_.paper_success_threshold = 0.07;
    spec_.gripper_pos_offset = 0;
    spec_.object_pos_offset = spec_.has_object ? 3 : -1;
    spec_.object_rel_pos_offset = spec_.has_object ? 6 : -1;
  }

  static constexpr std::array<double, 3> kObject = {1.2, 0.7, 0.425};

  const EnvSpec& spec() const override { return spec_; }

  GoalObs Reset(std::optional<uint64_t> seed) override {
    if (seed) rng_ = Rng::Stream(*seed, "kinematic_fetch");
    grip_ = options_.start;
    velocity_ = {0, 0, 0};
    fingers_ = 0.0;
    steps_ = 0;
    for (double& g : goal_) g = rng_.Uniform(-0.15, 0.15);
    for (int i = 0; i < 3; ++i) goal_[i] += options_.start[i];
    return Observe();
  }

  StepResult Step(const std::vector<double>& action) override {
    CheckAction(action, 4, spec_.name);
    for (int i = 0; i < 3; ++i) {
      const double a = std::clamp(action[i], -1.0, 1.0);
      const double next = std::clamp(grip_[i] + options_.travel * 0.05 * a, options_.box_min[i], options_.box_max[i]);
      velocity_[i] = options_.velocity_factor * (next - grip_[i]);
      grip_[i] = next;
    }
    if (!options_.block_gripper) fingers_ = std::clamp(fingers_ + 0.02 * std::clamp(action[3], -1.0, 1.0), 0.0, 0.05);
    ++steps_;
    StepResult r;
    r.obs = Observe();
    r.truncated = steps_ >= spec_.max_episode_steps;
    return r;
  }

  nlohmann::json Snapshot() const override { return nullptr; }
  void Restore(const nlohmann::json&) override {}
  int elapsed_steps() const override { return steps_; }

 private:
  GoalObs Observe() const {
    GoalObs obs;
    auto& o = obs.observation;
    o.insert(o.end(), grip_.begin(), grip_.end());
    if (spec_.has_object) {
      o.insert(o.end(), kObject.begin(), kObject.end());
      for (int i = 0; i < 3; ++i) o.push_back(kObject[i] - grip_[i]);
    }
    o.push_back(fingers_);
    o.push_back(fingers_);
    if (spec_.has_object) {
      for (int i = 0; i < 3; ++i) o.push_back(0.0);            // rotation
      for (int i = 0; i < 3; ++i) o.push_back(-velocity_[i]);  // object velocity relative to the grip
      for (int i = 0; i < 3; ++i) o.push_back(0.0);            // angular velocity
    }
    o.insert(o.end(), velocity_.begin(), velocity_.end());
    o.push_back(0.0);
    o.push_back(0.0);
    if (spec_.has_object) {
      obs.achieved_goal.assign(kObject.begin(), kObject.end());
    } else {
      obs.achieved_goal.assign(grip_.begin(), grip_.end());
    }
    obs.desired_goal.assign(goal_.begin(), goal_.end());
    return obs;
  }

  KinematicFetchOptions options_;
  EnvSpec spec_;
  Rng rng_;
  std::array<double, 3> grip_{}, velocity_{}, goal_{};
  double fingers_ = 0.0;
  int steps_ = 0;
};

}  // namespace optionher::parity::testing
