// VecGoalEnv (core) driving Fetch envs: N independent envs stepped in one call.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/goal_env.h"
#include "core/rng.h"

namespace optionher {
namespace {

constexpr int kEnvs = 3;

std::vector<std::unique_ptr<GoalEnv>> MakePushEnvs() {
  std::vector<std::unique_ptr<GoalEnv>> envs;
  for (int i = 0; i < kEnvs; ++i) envs.push_back(MakeEnv("FetchPush", {{"object_placement", "per_episode"}}));
  return envs;
}

TEST(FetchVecEnv, StepsEachEnvAsIfAlone) {
  VecGoalEnv vec(MakePushEnvs());
  auto singles = MakePushEnvs();
  ASSERT_EQ(vec.size(), kEnvs);
  EXPECT_EQ(vec.spec().name, "FetchPush");

  const auto first = vec.Reset(100);
  for (int i = 0; i < kEnvs; ++i) EXPECT_EQ(first[i].observation, singles[i]->Reset(100 + i).observation);
  EXPECT_NE(first[0].desired_goal, first[1].desired_goal);  // seeds differ per env

  Rng rng(1);
  for (int t = 1; t <= 120; ++t) {
    std::vector<double> actions(kEnvs * 4);
    for (double& a : actions) a = rng.Uniform(-1, 1);
    const auto results = vec.Step(actions);
    ASSERT_EQ(static_cast<int>(results.size()), kEnvs);
    for (int i = 0; i < kEnvs; ++i) {
      StepResult alone = singles[i]->Step(std::vector<double>(actions.begin() + 4 * i, actions.begin() + 4 * i + 4));
      ASSERT_EQ(results[i].reward, alone.reward);
      ASSERT_EQ(results[i].truncated, t % 50 == 0);
      if (alone.truncated) {
        // Auto-reset: the final observation is kept aside, obs starts the next episode.
        ASSERT_EQ(vec.final_obs()[i].observation, alone.obs.observation);
        alone.obs = singles[i]->Reset();
      }
      ASSERT_EQ(results[i].obs.observation, alone.obs.observation) << "env " << i << " step " << t;
    }
  }
}

TEST(FetchVecEnv, ABadActionLeavesEveryEnvUntouched) {
  VecGoalEnv vec(MakePushEnvs());
  VecGoalEnv twin(MakePushEnvs());
  vec.Reset(7);
  twin.Reset(7);
  std::vector<double> actions(kEnvs * 4, 0.5);
  actions[9] = std::nan("");
  EXPECT_THROW(vec.Step(actions), UserError);
  EXPECT_THROW(vec.Step(std::vector<double>(5, 0.0)), UserError);
  actions[9] = 0.5;
  const auto a = vec.Step(actions);
  const auto b = twin.Step(actions);
  for (int i = 0; i < kEnvs; ++i) EXPECT_EQ(a[i].obs.observation, b[i].obs.observation);
  EXPECT_EQ(vec.env(0).elapsed_steps(), 1);
}

}  // namespace
}  // namespace optionher
