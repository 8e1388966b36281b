// The contract every registered env must keep (GoalEnv in core/goal_env.h). Runs over the whole
// catalogue, so a new env is checked as soon as it registers, and over every physics engine an
// env offers (its `engine` parameter): the MuJoCo cases skip when the model files are missing.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/goal_env.h"
#include "core/registry.h"
#include "core/rng.h"
#include "envs/fetch/mujoco_test_support.h"

namespace optionher {
namespace {

std::vector<double> RandomAction(Rng& rng, int dim) {
  std::vector<double> a(dim);
  for (double& x : a) x = rng.Uniform(-1.0, 1.0);
  return a;
}

void ExpectWellFormed(const GoalObs& obs, const EnvSpec& spec) {
  ASSERT_EQ(static_cast<int>(obs.observation.size()), spec.obs_dim);
  ASSERT_EQ(static_cast<int>(obs.achieved_goal.size()), spec.goal_dim);
  ASSERT_EQ(static_cast<int>(obs.desired_goal.size()), spec.goal_dim);
  for (const auto* part : {&obs.observation, &obs.achieved_goal, &obs.desired_goal}) {
    for (double x : *part) ASSERT_TRUE(std::isfinite(x));
  }
}

// One registered env on one of its engines.
struct EnvCase {
  std::string name;
  std::string engine;  // "" = the env has no engine choice
  std::string label;
};

class EnvConformance : public ::testing::TestWithParam<EnvCase> {
 protected:
  void SetUp() override {
    if (GetParam().engine == "mujoco" && fetch::testing::MujocoTestAssets().empty()) {
      GTEST_SKIP() << fetch::testing::kNoMujocoAssets;
    }
  }
  std::unique_ptr<GoalEnv> Make() const {
    if (GetParam().engine == "mujoco") return MakeEnv(GetParam().name, fetch::testing::MujocoParams());
    if (!GetParam().engine.empty()) return MakeEnv(GetParam().name, {{"engine", GetParam().engine}});
    return MakeEnv(GetParam().name);
  }
};

TEST_P(EnvConformance, SpecIsConsistent) {
  const auto env = Make();
  const EnvSpec& spec = env->spec();
  EXPECT_EQ(spec.name, GetParam().name);
  EXPECT_GT(spec.obs_dim, 0);
  EXPECT_GT(spec.goal_dim, 0);
  EXPECT_GT(spec.action_dim, 0);
  EXPECT_GT(spec.max_episode_steps, 0);
  EXPECT_GE(spec.distance_threshold, 0.0);
  EXPECT_GE(spec.paper_success_threshold, 0.0);
  EXPECT_GE(spec.object_moved_tolerance, 0.0);
  for (int offset : {spec.gripper_pos_offset, spec.object_pos_offset, spec.object_rel_pos_offset}) {
    EXPECT_GE(offset, -1);
    EXPECT_LE(offset + 3, spec.obs_dim);
  }
  if (!spec.has_object) {
    EXPECT_EQ(spec.object_pos_offset, -1);
  }
}

TEST_P(EnvConformance, StepsGiveWellFormedResults) {
  const auto env = Make();
  const EnvSpec& spec = env->spec();
  Rng rng(1);
  ExpectWellFormed(env->Reset(1), spec);
  for (int t = 0; t < 3 * spec.max_episode_steps; ++t) {
    const StepResult r = env->Step(RandomAction(rng, spec.action_dim));
    ExpectWellFormed(r.obs, spec);
    EXPECT_TRUE(r.reward == 0.0 || r.reward == -1.0) << r.reward;
    double recomputed = 1.0;
    env->ComputeReward(r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 1, &recomputed);
    EXPECT_EQ(recomputed, r.reward);
    if (r.is_success) {
      EXPECT_EQ(r.reward, 0.0);
    }
    if (r.terminated || r.truncated) ExpectWellFormed(env->Reset(), spec);
  }
}

TEST_P(EnvConformance, ComputeRewardIsBatched) {
  const auto env = Make();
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
    EXPECT_EQ(batch[i], single);
    if (i % 2 == 0) {
      EXPECT_EQ(batch[i], 0.0);
    }
  }
}

TEST_P(EnvConformance, EpisodesEndByTheTimeLimitAndTerminationStaysDistinct) {
  const auto env = Make();
  const EnvSpec& spec = env->spec();
  Rng rng(3);
  for (int episode = 0; episode < 3; ++episode) {
    env->Reset(episode);
    StepResult r;
    do {
      r = env->Step(RandomAction(rng, spec.action_dim));
      EXPECT_FALSE(r.terminated && r.truncated);
      EXPECT_EQ(r.truncated, !r.terminated && env->elapsed_steps() == spec.max_episode_steps);
    } while (!r.terminated && !r.truncated);
    EXPECT_LE(env->elapsed_steps(), spec.max_episode_steps);
    EXPECT_THROW(env->Step(RandomAction(rng, spec.action_dim)), UserError) << "stepping a finished episode";
  }
}

TEST_P(EnvConformance, BadActionsAreRejectedAndChangeNothing) {
  const auto env = Make();
  const auto twin = Make();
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
    for (const auto& a : bad) EXPECT_THROW(env->Step(a), UserError);
    const auto good = RandomAction(rng, dim);
    const StepResult a = env->Step(good);
    const StepResult b = twin->Step(good);
    ASSERT_EQ(a.obs.observation, b.obs.observation);
    ASSERT_EQ(a.reward, b.reward);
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

TEST_P(EnvConformance, SameSeedSameObservations) {
  const auto a = Make();
  const auto b = Make();
  const std::vector<double> first = Trajectory(*a, 5);
  EXPECT_EQ(Trajectory(*b, 5), first);
  EXPECT_EQ(Trajectory(*a, 5), first);
}

TEST_P(EnvConformance, RestoreContinuesBitForBit) {
  const auto env = Make();
  const int dim = env->spec().action_dim;
  Rng rng(6);
  env->Reset(6);
  StepResult r;
  for (int t = 0; t < env->spec().max_episode_steps / 2; ++t) {
    r = env->Step(RandomAction(rng, dim));
    if (r.terminated || r.truncated) env->Reset();
  }
  const nlohmann::json snapshot = nlohmann::json::parse(env->Snapshot().dump());
  const auto restored = Make();
  restored->Restore(snapshot);
  EXPECT_EQ(restored->elapsed_steps(), env->elapsed_steps());
  for (int t = 0; t < env->spec().max_episode_steps; ++t) {
    const auto action = RandomAction(rng, dim);
    const StepResult expected = env->Step(action);
    const StepResult got = restored->Step(action);
    ASSERT_EQ(got.obs.observation, expected.obs.observation) << "step " << t;
    ASSERT_EQ(got.obs.desired_goal, expected.obs.desired_goal);
    ASSERT_EQ(got.reward, expected.reward);
    ASSERT_EQ(got.truncated, expected.truncated);
    if (expected.terminated || expected.truncated) {
      ASSERT_EQ(restored->Reset().observation, env->Reset().observation);
    }
  }
}

std::vector<std::string> RegisteredEnvs() { return Registry<GoalEnv>::Get().Names(); }

// Every registered env, once per value of its `engine` parameter if it has one.
std::vector<EnvCase> EnvCases() {
  std::vector<EnvCase> cases;
  for (const std::string& name : RegisteredEnvs()) {
    std::vector<std::string> engines;
    for (const ParamSpec& spec : Registry<GoalEnv>::Get().Find(name).info.schema) {
      if (spec.name == "engine") engines = spec.choices;
    }
    if (engines.empty()) cases.push_back({name, "", name});
    for (const std::string& engine : engines) cases.push_back({name, engine, name + "_" + engine});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, EnvConformance, ::testing::ValuesIn(EnvCases()),
                         [](const auto& info) { return info.param.label; });

TEST(EnvCatalogue, HasEnvs) { EXPECT_FALSE(RegisteredEnvs().empty()); }

}  // namespace
}  // namespace optionher
