// Small helpers for the Fetch tests (test code only).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/goal_env.h"
#include "envs/fetch/fetch_env.h"
#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch::testing {

// The two timestep modes every physics test runs in.
struct TimestepMode {
  const char* label;
  int substeps;
  double dt;
};
inline const TimestepMode kTimestepModes[] = {{"default_10x4ms", 10, 0.004}, {"reference_20x2ms", 20, 0.002}};

inline nlohmann::json ModeParams(const TimestepMode& mode, nlohmann::json params = nlohmann::json::object()) {
  params["substeps"] = mode.substeps;
  params["dt"] = mode.dt;
  return params;
}

inline std::unique_ptr<FetchEnv> MakeFetch(const std::string& name,
                                           const nlohmann::json& params = nlohmann::json::object()) {
  std::unique_ptr<GoalEnv> env = MakeEnv(name, params);
  auto* fetch = dynamic_cast<FetchEnv*>(env.get());
  if (!fetch) ADD_FAILURE() << name << " is not a FetchEnv";
  env.release();
  return std::unique_ptr<FetchEnv>(fetch);
}

// Applies the same action `steps` times; returns the observation after each step.
inline std::vector<GoalObs> Hold(GoalEnv& env, const std::vector<double>& action, int steps) {
  std::vector<GoalObs> out;
  for (int i = 0; i < steps; ++i) out.push_back(env.Step(action).obs);
  return out;
}

// Moves the gripper to `target` with the proportional reach of the scripted controllers.
inline GoalObs MoveGripperTo(GoalEnv& env, GoalObs obs, const Vec3& target, int steps, double fingers = 0.0) {
  for (int i = 0; i < steps; ++i) {
    const auto a = MoveBy(Sub(target, ObsView(obs).grip));
    obs = env.Step({a[0], a[1], a[2], fingers}).obs;
  }
  return obs;
}

}  // namespace optionher::fetch::testing
