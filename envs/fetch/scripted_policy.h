// Hand-written controllers for the Fetch tasks (the `oracle` command, tests, rollouts). They read
// only what a learner sees: the observation and the desired goal.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/goal_env.h"
#include "envs/fetch/fetch_task.h"
#include "envs/fetch/vec3.h"

namespace optionher::fetch {

class ScriptedPolicy {
 public:
  virtual ~ScriptedPolicy() = default;
  virtual void BeginEpisode() {}
  virtual std::vector<double> Act(const GoalObs& obs) = 0;
};

// The controller for a task: reach the goal; push the block; strike the puck; grasp, lift, carry.
std::unique_ptr<ScriptedPolicy> MakeScriptedPolicy(const FetchTask& task);

// --- shared by the controllers -----------------------------------------------------------

// The named parts of a Fetch observation (object fields are zero for Reach).
struct ObsView {
  Vec3 grip{}, object{}, goal{};
  std::array<double, 2> fingers{};
  Vec3 grip_velocity{};    // m/s
  Vec3 object_velocity{};  // m/s, absolute
  explicit ObsView(const GoalObs& obs);
};

// Gripper travel per step at |a| = 1 (the drive is calibrated to it).
inline constexpr double kTravelPerFullAction = 0.031;

// The action moving the gripper by `delta` in one step as far as |a| ≤ 1 allows.
std::array<double, 3> MoveBy(const Vec3& delta);

// Distance in xy from point p to the segment a–b (is the way from a to b clear of p?).
double SegmentDistanceXY(const Vec3& a, const Vec3& b, const Vec3& p);

std::unique_ptr<ScriptedPolicy> MakeReachScript();
std::unique_ptr<ScriptedPolicy> MakePushScript();
std::unique_ptr<ScriptedPolicy> MakeSlideScript();
std::unique_ptr<ScriptedPolicy> MakePickAndPlaceScript();

}  // namespace optionher::fetch
