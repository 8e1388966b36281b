#include "tests/conformance/env_conformance.h"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/goal_env.h"
#include "core/rng.h"

namespace optionher::conformance {
namespace {

using Json = nlohmann::json;

std::vector<double> RandomAction(Rng& rng, int dim) {
  std::vector<double> a(dim);
  for (double& x : a) x = rng.Uniform(-1.0, 1.0);
  return a;
}

void ExpectWellFormed(const GoalObs& obs, const EnvSpec& spec) {
  ASSERT_EQ(static_cast<int>(obs.observation.size()), spec.obs_dim) << "observation size is not spec.obs_dim";
  ASSERT_EQ(static_cast<int>(obs.achieved_goal.size()), spec.goal_dim) << "achieved_goal size is not spec.goal_dim";
  ASSERT_EQ(static_cast<int>(obs.desired_goal.size()), spec.goal_dim) << "desired_goal size is not spec.goal_dim";
  for (const auto* part : {&obs.observation, &obs.achieved_goal, &obs.desired_goal}) {
    for (double x : *part) ASSERT_TRUE(std::isfinite(x)) << "an observation value is not finite";
  }
}

void SpecIsConsistent(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, name) << "spec().name must be the name the env is registered under";
  EXPECT_GT(spec.obs_dim, 0);
  EXPECT_GT(spec.goal_dim, 0);
  EXPECT_GT(spec.action_dim, 0);
  EXPECT_GT(spec.max_episode_steps, 0);
  EXPECT_GE(spec.distance_threshold, 0.0);
  EXPECT_GE(spec.paper_success_threshold, 0.0);
  EXPECT_GE(spec.object_moved_tolerance, 0.0);
  for (int offset : {spec.gripper_pos_offset, spec.object_pos_offset, spec.object_rel_pos_offset}) {
    EXPECT_GE(offset, -1) << "a position offset is -1 (none) or an index into the observation";
    if (offset >= 0) {
      EXPECT_LE(offset + 3, spec.obs_dim) << "a position offset leaves no room for 3 coordinates";
    }
  }
  if (!spec.has_object) {
    EXPECT_EQ(spec.object_pos_offset, -1) << "an env without an object has object_pos_offset -1";
  }
}

void StepsAreWellFormedAndRewardsZeroOrMinusOne(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const EnvSpec& spec = env->spec();
  Rng rng(1);
  ExpectWellFormed(env->Reset(1), spec);
  for (int t = 0; t < 3 * spec.max_episode_steps; ++t) {
    const StepResult r = env->Step(RandomAction(rng, spec.action_dim));
    ExpectWellFormed(r.obs, spec);
    EXPECT_TRUE(r.reward == 0.0 || r.reward == -1.0) << "reward " << r.reward << " is neither 0 nor -1";
    double recomputed = 1.0;
    env->ComputeReward(r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 1, &recomputed);
    EXPECT_EQ(recomputed, r.reward) << "ComputeReward on the step's own goals disagrees with the step's reward";
    if (r.is_success) {
      EXPECT_EQ(r.reward, 0.0) << "a successful step has reward 0";
    }
    if (r.terminated || r.truncated) ExpectWellFormed(env->Reset(), spec);
  }
}

void ComputeRewardIsBatched(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const int g = env->spec().goal_dim;
  Rng rng(2);
  std::vector<double> achieved, desired;
  for (int i = 0; i < 8; ++i) {
    env->Reset(i);
    const GoalObs obs = env->Step(RandomAction(rng, env->spec().action_dim)).obs;
    achieved.insert(achieved.end(), obs.achieved_goal.begin(), obs.achieved_goal.end());
    // Pair half of them with their own achieved goal, which must count as reached.
    const auto& d = i % 2 ? obs.desired_goal : obs.achieved_goal;
    desired.insert(desired.end(), d.begin(), d.end());
  }
  std::vector<double> batch(8, 1.0);
  env->ComputeReward(achieved.data(), desired.data(), 8, batch.data());
  for (int i = 0; i < 8; ++i) {
    double single = 1.0;
    env->ComputeReward(achieved.data() + i * g, desired.data() + i * g, 1, &single);
    EXPECT_EQ(batch[i], single) << "row " << i << " of a batch differs from the same pair alone";
    if (i % 2 == 0) {
      EXPECT_EQ(batch[i], 0.0) << "an achieved goal paired with itself is not reached";
    }
  }
}

void EpisodesEndAndSteppingAfterTheEndThrows(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const EnvSpec& spec = env->spec();
  Rng rng(3);
  for (int episode = 0; episode < 3; ++episode) {
    env->Reset(episode);
    StepResult r;
    do {
      r = env->Step(RandomAction(rng, spec.action_dim));
      EXPECT_FALSE(r.terminated && r.truncated) << "a step is terminated or truncated, never both";
      EXPECT_EQ(r.truncated, !r.terminated && env->elapsed_steps() == spec.max_episode_steps)
          << "truncated must be set exactly at step max_episode_steps of an unterminated episode";
    } while (!r.terminated && !r.truncated);
    EXPECT_LE(env->elapsed_steps(), spec.max_episode_steps);
    EXPECT_THROW(env->Step(RandomAction(rng, spec.action_dim)), UserError)
        << "Step() on a finished episode (before Reset) must throw UserError";
  }
}

void BadActionsAreRejectedAndChangeNothing(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const auto twin = MakeEnv(name, params);
  const int dim = env->spec().action_dim;
  env->Reset(4);
  twin->Reset(4);
  Rng rng(4);
  std::vector<std::vector<double>> bad = {std::vector<double>(dim + 1, 0.0), std::vector<double>(dim - 1, 0.0)};
  const double inf = std::numeric_limits<double>::infinity();
  for (double poison : {std::nan(""), inf, -inf}) {
    std::vector<double> a(dim, 0.0);
    a[dim / 2] = poison;
    bad.push_back(a);
  }
  for (int t = 0; t < 5; ++t) {
    for (const auto& a : bad) {
      EXPECT_THROW(env->Step(a), UserError) << "an action of size " << a.size() << " or with NaN/Inf was accepted";
    }
    const auto good = RandomAction(rng, dim);
    const StepResult a = env->Step(good);
    const StepResult b = twin->Step(good);
    ASSERT_EQ(a.obs.observation, b.obs.observation) << "a rejected action changed the env";
    ASSERT_EQ(a.reward, b.reward) << "a rejected action changed the env";
    if (a.terminated || a.truncated) {
      env->Reset();
      twin->Reset();
    }
  }
}

// Runs seeded episodes with seeded random actions and returns every observation value.
std::vector<double> Trajectory(GoalEnv& env, uint64_t seed) {
  Rng rng(seed);
  std::vector<double> values;
  GoalObs obs = env.Reset(seed);
  for (int t = 0; t < 2 * env.spec().max_episode_steps; ++t) {
    values.insert(values.end(), obs.observation.begin(), obs.observation.end());
    values.insert(values.end(), obs.desired_goal.begin(), obs.desired_goal.end());
    const StepResult r = env.Step(RandomAction(rng, env.spec().action_dim));
    obs = r.terminated || r.truncated ? env.Reset() : r.obs;
  }
  return values;
}

void SameSeedSameObservations(const std::string& name, const Json& params) {
  const auto a = MakeEnv(name, params);
  const auto b = MakeEnv(name, params);
  const std::vector<double> first = Trajectory(*a, 5);
  EXPECT_EQ(Trajectory(*b, 5), first) << "two envs reset with one seed gave different observations";
  EXPECT_EQ(Trajectory(*a, 5), first) << "Reset(seed) again gave different observations";
}

void RestoreContinuesBitForBit(const std::string& name, const Json& params) {
  const auto env = MakeEnv(name, params);
  const int dim = env->spec().action_dim;
  Rng rng(6);
  env->Reset(6);
  for (int t = 0; t < env->spec().max_episode_steps / 2; ++t) {
    const StepResult r = env->Step(RandomAction(rng, dim));
    if (r.terminated || r.truncated) env->Reset();
  }
  const Json snapshot = Json::parse(env->Snapshot().dump());
  const auto restored = MakeEnv(name, params);
  restored->Restore(snapshot);
  EXPECT_EQ(restored->elapsed_steps(), env->elapsed_steps()) << "Restore did not bring back elapsed_steps()";
  for (int t = 0; t < env->spec().max_episode_steps; ++t) {
    const auto action = RandomAction(rng, dim);
    const StepResult expected = env->Step(action);
    const StepResult got = restored->Step(action);
    ASSERT_EQ(got.obs.observation, expected.obs.observation) << "step " << t << " after Restore differs";
    ASSERT_EQ(got.obs.desired_goal, expected.obs.desired_goal) << "step " << t << " after Restore differs";
    ASSERT_EQ(got.reward, expected.reward) << "step " << t << " after Restore differs";
    ASSERT_EQ(got.truncated, expected.truncated) << "step " << t << " after Restore differs";
    if (expected.terminated || expected.truncated) {
      ASSERT_EQ(restored->Reset().observation, env->Reset().observation) << "Reset after Restore differs";
    }
  }
}

}  // namespace

const std::vector<EnvRule>& EnvRules() {
  static const std::vector<EnvRule> rules = {
      {"SpecIsConsistent",
       "spec().name is the registered name; obs_dim, goal_dim, action_dim and max_episode_steps are > 0; "
       "thresholds are >= 0; position offsets are -1 or leave 3 values inside the observation",
       SpecIsConsistent},
      {"StepsAreWellFormedAndRewardsZeroOrMinusOne",
       "observations have the spec's sizes and are finite; every reward is exactly 0 or -1, equals ComputeReward "
       "on the step's own goals, and is 0 on a success",
       StepsAreWellFormedAndRewardsZeroOrMinusOne},
      {"ComputeRewardIsBatched",
       "ComputeReward over n goal pairs equals n single calls, and an achieved goal paired with itself scores 0",
       ComputeRewardIsBatched},
      {"EpisodesEndAndSteppingAfterTheEndThrows",
       "truncated is set exactly at step max_episode_steps unless terminated, never both; Step() after the end "
       "(before Reset) throws UserError",
       EpisodesEndAndSteppingAfterTheEndThrows},
      {"BadActionsAreRejectedAndChangeNothing",
       "an action of the wrong size or with NaN/Inf throws UserError and leaves the env as it was",
       BadActionsAreRejectedAndChangeNothing},
      {"SameSeedSameObservations", "Reset(seed) with one seed gives the same observations, in this env and another",
       SameSeedSameObservations},
      {"RestoreContinuesBitForBit",
       "Restore(Snapshot()) after a JSON round trip, into a fresh env, continues bit for bit",
       RestoreContinuesBitForBit},
  };
  return rules;
}

void CheckEnvRule(const EnvRule& rule, const std::string& name, const Json& params) {
  SCOPED_TRACE("env conformance rule " + rule.id + " (docs/ADDING_A_PLUGIN.md): " + rule.statement + " [env '" +
               name + "', parameters " + params.dump() + "]");
  rule.check(name, params);
}

void CheckEnvConformance(const std::string& name, const Json& params) {
  for (const EnvRule& rule : EnvRules()) CheckEnvRule(rule, name, params);
}

}  // namespace optionher::conformance
