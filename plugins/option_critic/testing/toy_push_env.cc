#include "plugins/option_critic/testing/toy_push_env.h"

#include <algorithm>
#include <array>

#include "core/errors.h"
#include "core/registry.h"

namespace optionher::testing {

namespace {
constexpr double kStep = 0.05;  // metres per unit action, as Fetch scales its xyz actions
}

ToyPushEnv::ToyPushEnv(ToyPushSettings settings) : settings_(settings) {
  spec_.name = settings.has_object ? "ToyPush" : "ToyReach";
  spec_.obs_dim = 9;
  spec_.goal_dim = 3;
  spec_.action_dim = 3;
  spec_.max_episode_steps = settings.max_episode_steps;
  spec_.has_object = settings.has_object;
  spec_.distance_threshold = 0.05;
  spec_.paper_success_threshold = 0.07;
  spec_.gripper_pos_offset = 0;
  if (settings.has_object) {
    spec_.object_pos_offset = 3;
    spec_.object_rel_pos_offset = 6;
  }
  gripper_.assign(3, 0.0);
  object_.assign(3, 0.0);
  goal_.assign(3, 0.0);
}

ToyPushEnv::ToyPushEnv(bool has_object, const Params& params)
    : ToyPushEnv(ToyPushSettings{has_object, static_cast<int>(params.Int("max_episode_steps")),
                                 params.Double("goal_range")}) {}

GoalObs ToyPushEnv::Observe() const {
  GoalObs obs;
  obs.observation = gripper_;
  obs.observation.insert(obs.observation.end(), object_.begin(), object_.end());
  for (int i = 0; i < 3; ++i) obs.observation.push_back(object_[i] - gripper_[i]);
  obs.achieved_goal = settings_.has_object ? object_ : gripper_;
  obs.desired_goal = goal_;
  return obs;
}

GoalObs ToyPushEnv::Reset(std::optional<uint64_t> seed) {
  if (seed) rng_.Seed(*seed);
  for (int i = 0; i < 3; ++i) gripper_[i] = rng_.Uniform(-0.05, 0.05);
  object_ = {0.08, 0.0, 0.0};
  const std::vector<double>& centre = settings_.has_object ? object_ : gripper_;
  for (int i = 0; i < 3; ++i) goal_[i] = centre[i] + rng_.Uniform(-settings_.goal_range, settings_.goal_range);
  steps_ = 0;
  return Observe();
}

StepResult ToyPushEnv::Step(const std::vector<double>& action) {
  CheckAction(action, spec_.action_dim, spec_.name);
  if (steps_ >= settings_.max_episode_steps) {
    throw UserError(spec_.name + ": the episode has ended; call Reset() before stepping again");
  }
  std::array<double, 3> move;
  for (int i = 0; i < 3; ++i) move[i] = kStep * std::clamp(action[i], -1.0, 1.0);
  for (int i = 0; i < 3; ++i) gripper_[i] += move[i];
  if (settings_.has_object && GoalDistance(gripper_.data(), object_.data(), 3) < 0.05) {
    for (int i = 0; i < 3; ++i) object_[i] += move[i];
  }
  ++steps_;
  StepResult r;
  r.obs = Observe();
  r.reward = SparseReward(r.obs.achieved_goal.data(), goal_.data(), 3, spec_.distance_threshold);
  r.is_success = r.reward == 0.0;
  r.truncated = steps_ >= settings_.max_episode_steps;
  return r;
}

nlohmann::json ToyPushEnv::Snapshot() const {
  return {{"gripper", gripper_}, {"object", object_}, {"goal", goal_}, {"steps", steps_}, {"rng", RngToJson(rng_)}};
}

void ToyPushEnv::Restore(const nlohmann::json& s) {
  gripper_ = s.at("gripper").get<std::vector<double>>();
  object_ = s.at("object").get<std::vector<double>>();
  goal_ = s.at("goal").get<std::vector<double>>();
  steps_ = s.at("steps").get<int>();
  rng_ = RngFromJson(s.at("rng"), "ToyPush snapshot 'rng'");
}

namespace {

Schema ToySchema() {
  return {Range(IntParam("max_episode_steps", 10, "steps before truncation"), 1, 10000),
          Range(DoubleParam("goal_range", 0.15, "half-width of the box the goal is drawn in around the start"), 0,
                1, Open::kMin)};
}

}  // namespace

OPTIONHER_REGISTER(GoalEnv, PluginInfo{"env", "ToyPush", "a point gripper pushes a point object (tests only)", ToySchema()},
                   [](const Params& p) { return std::make_unique<ToyPushEnv>(true, p); });
OPTIONHER_REGISTER(GoalEnv, PluginInfo{"env", "ToyReach", "a point gripper reaches a goal (tests only)", ToySchema()},
                   [](const Params& p) { return std::make_unique<ToyPushEnv>(false, p); });

}  // namespace optionher::testing
