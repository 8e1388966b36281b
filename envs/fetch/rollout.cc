#include "envs/fetch/rollout.h"

#include <cstring>
#include <functional>
#include <memory>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/rng.h"
#include "envs/fetch/scripted_policy.h"

namespace optionher::fetch {

void ObservationDigest::AddValues(const std::vector<double>& values) {
  for (double x : values) {
    unsigned char bytes[sizeof x];
    std::memcpy(bytes, &x, sizeof x);
    for (unsigned char b : bytes) {
      hash_ ^= b;
      hash_ *= 0x100000001b3ULL;
    }
  }
}

void ObservationDigest::Add(const GoalObs& obs) {
  AddValues(obs.observation);
  AddValues(obs.achieved_goal);
  AddValues(obs.desired_goal);
}

std::string ObservationDigest::Hex() const { return fmt::format("{:016x}", hash_); }

namespace {

nlohmann::json StateRecord(const FetchEnv& env, int t) {
  const FetchPhysics& world = env.world();
  nlohmann::json record = {{"t", t}, {"gripper", world.GripSitePosition()}, {"fingers", world.FingerPositions()},
                           {"goal", env.goal()}};
  if (world.has_object()) record["object"] = world.ObjectPosition();
  return record;
}

const char* ObjectName(FetchObject object) {
  switch (object) {
    case FetchObject::kNone: return "none";
    case FetchObject::kBlock: return "block";
    case FetchObject::kPuck: return "puck";
  }
  return "?";
}

}  // namespace

nlohmann::json RecordRollout(FetchEnv& env, const std::string& policy, uint64_t seed) {
  std::function<std::vector<double>(const GoalObs&)> act;
  std::unique_ptr<ScriptedPolicy> script;
  Rng rng = Rng::Stream(seed, "rollout.random_policy");
  if (policy == "oracle") {
    script = MakeScriptedPolicy(env.task());
    script->BeginEpisode();
    act = [&script](const GoalObs& obs) { return script->Act(obs); };
  } else if (policy == "random") {
    act = [&rng, &env](const GoalObs&) {
      std::vector<double> a(env.spec().action_dim);
      for (double& x : a) x = rng.Uniform(-1.0, 1.0);
      return a;
    };
  } else {
    throw UserError(fmt::format("unknown policy '{}': choose oracle or random", policy));
  }

  ObservationDigest digest;
  GoalObs obs = env.Reset(seed);
  digest.Add(obs);
  nlohmann::json steps = nlohmann::json::array({StateRecord(env, 0)});
  StepResult step;
  for (bool over = false; !over;) {
    step = env.Step(act(obs));
    obs = step.obs;
    digest.Add(obs);
    nlohmann::json record = StateRecord(env, env.elapsed_steps());
    record["reward"] = step.reward;
    record["is_success"] = step.is_success;
    steps.push_back(std::move(record));
    over = step.terminated || step.truncated;
  }

  const FetchTask& task = env.task();
  const double d = GoalDistance(obs.achieved_goal.data(), obs.desired_goal.data(), env.spec().goal_dim);
  return {{"env", task.name},
          {"policy", policy},
          {"seed", seed},
          {"params", SettingsToJson(env.settings(), task)},
          {"object", ObjectName(task.object)},
          {"table", {{"centre", task.table.centre}, {"half_extents", task.table.half_extents}}},
          {"distance_threshold", env.spec().distance_threshold},
          {"paper_success_threshold", env.spec().paper_success_threshold},
          {"final_distance", d},
          {"success", d < env.spec().distance_threshold},
          {"success_paper", d <= env.spec().paper_success_threshold},
          {"observation_digest", digest.Hex()},
          {"steps", steps}};
}

}  // namespace optionher::fetch
