#include "envs/bit_flipping/bit_flipping.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "core/registry.h"
#include "tests/conformance/env_conformance.h"

namespace optionher {
namespace {

std::vector<double> OneHot(int n, int bit) {
  std::vector<double> a(n, -0.5);
  a[bit] = 0.5;
  return a;
}

int Differences(const GoalObs& obs) {
  int d = 0;
  for (size_t i = 0; i < obs.achieved_goal.size(); ++i) d += obs.achieved_goal[i] != obs.desired_goal[i];
  return d;
}

TEST(BitFlipping, SpecFromDefaultsAndParameters) {
  const auto env = MakeEnv("BitFlipping");
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.name, "BitFlipping");
  EXPECT_EQ(s.obs_dim, 8);
  EXPECT_EQ(s.goal_dim, 8);
  EXPECT_EQ(s.action_dim, 8);
  EXPECT_EQ(s.max_episode_steps, 8);
  EXPECT_FALSE(s.has_object);
  EXPECT_EQ(s.gripper_pos_offset, -1);
  EXPECT_EQ(s.object_pos_offset, -1);
  EXPECT_EQ(s.object_rel_pos_offset, -1);
  EXPECT_EQ(s.distance_threshold, 0.5);
  EXPECT_EQ(s.paper_success_threshold, 0.5);
  const auto custom = MakeEnv("BitFlipping", {{"n", 5}, {"max_episode_steps", 12}});
  EXPECT_EQ(custom->spec().obs_dim, 5);
  EXPECT_EQ(custom->spec().max_episode_steps, 12);
}

TEST(BitFlipping, RejectsBadParameters) {
  for (const Json& bad : {Json{{"n", 0}}, Json{{"n", 65}}, Json{{"n", 2.5}}, Json{{"max_episode_steps", -1}},
                          Json{{"bits", 8}}}) {
    EXPECT_THROW(MakeEnv("BitFlipping", bad), ValidationError) << bad.dump();
  }
}

TEST(BitFlipping, ResetGivesBitsAndADifferentGoal) {
  const auto env = MakeEnv("BitFlipping", {{"n", 3}});
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const GoalObs obs = env->Reset(seed);
    EXPECT_EQ(obs.observation, obs.achieved_goal);
    EXPECT_GE(Differences(obs), 1);
    for (double b : obs.achieved_goal) EXPECT_TRUE(b == 0.0 || b == 1.0);
    for (double b : obs.desired_goal) EXPECT_TRUE(b == 0.0 || b == 1.0);
    EXPECT_EQ(env->elapsed_steps(), 0);
  }
}

TEST(BitFlipping, SeededResetRepeatsAndUnseededContinues) {
  const auto a = MakeEnv("BitFlipping", {{"n", 16}});
  const auto b = MakeEnv("BitFlipping", {{"n", 16}});
  const GoalObs first = a->Reset(7);
  const GoalObs again = b->Reset(7);
  EXPECT_EQ(first.observation, again.observation);
  EXPECT_EQ(first.desired_goal, again.desired_goal);
  const GoalObs next = a->Reset();
  EXPECT_TRUE(next.observation != first.observation || next.desired_goal != first.desired_goal);
  EXPECT_EQ(b->Reset().desired_goal, next.desired_goal);
}

TEST(BitFlipping, ActionFlipsTheBitAtItsArgmax) {
  const auto env = MakeEnv("BitFlipping", {{"n", 4}});
  env->Reset(3);
  // Start from 0000 with goal 1111, so three flips cannot end the episode.
  nlohmann::json state = env->Snapshot();
  state["bits"] = {0, 0, 0, 0};
  state["goal"] = {1, 1, 1, 1};
  env->Restore(state);
  EXPECT_EQ(env->Step({-3.0, -2.0, 2.5, -4.0}).obs.observation, (std::vector<double>{0, 0, 1, 0}));
  // Ties go to the lowest index.
  EXPECT_EQ(env->Step({0.25, 0.25, 0.25, 0.25}).obs.observation, (std::vector<double>{1, 0, 1, 0}));
  const StepResult r = env->Step({0.0, 0.9, 0.1, 0.9});
  EXPECT_EQ(r.obs.observation, (std::vector<double>{1, 1, 1, 0}));
  EXPECT_EQ(r.obs.achieved_goal, r.obs.observation);
  EXPECT_EQ(r.obs.desired_goal, (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(r.reward, -1.0);
  EXPECT_EQ(env->elapsed_steps(), 3);
  // The fourth flip reaches the goal.
  const StepResult done = env->Step({0.0, 0.0, 0.0, 1.0});
  EXPECT_EQ(done.reward, 0.0);
  EXPECT_TRUE(done.is_success);
  EXPECT_TRUE(done.terminated);
}

TEST(BitFlipping, FlippingTheWrongBitsSolvesTheEpisode) {
  const auto env = MakeEnv("BitFlipping", {{"n", 10}});
  const GoalObs start = env->Reset(11);
  std::vector<int> wrong;
  for (int i = 0; i < 10; ++i) {
    if (start.achieved_goal[i] != start.desired_goal[i]) wrong.push_back(i);
  }
  for (size_t j = 0; j < wrong.size(); ++j) {
    const StepResult r = env->Step(OneHot(10, wrong[j]));
    const bool last = j + 1 == wrong.size();
    EXPECT_EQ(r.reward, last ? 0.0 : -1.0);
    EXPECT_EQ(r.is_success, last);
    EXPECT_EQ(r.terminated, last);
    EXPECT_FALSE(r.truncated);
    EXPECT_EQ(Differences(r.obs), static_cast<int>(wrong.size() - j - 1));
  }
  EXPECT_THROW(env->Step(OneHot(10, 0)), UserError);
}

TEST(BitFlipping, TruncatesAtMaxEpisodeStepsWithoutTerminating) {
  const auto env = MakeEnv("BitFlipping", {{"n", 6}, {"max_episode_steps", 7}});
  const GoalObs start = env->Reset(5);
  int matching = 0;
  while (matching < 6 && start.achieved_goal[matching] != start.desired_goal[matching]) ++matching;
  ASSERT_LT(matching, 6) << "seed 5 starts with every bit wrong; pick another seed";
  // Toggling one correct bit keeps at least one bit wrong at every step.
  for (int step = 1; step <= 7; ++step) {
    const StepResult r = env->Step(OneHot(6, matching));
    EXPECT_EQ(r.reward, -1.0);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, step == 7);
    EXPECT_EQ(env->elapsed_steps(), step);
  }
  EXPECT_THROW(env->Step(OneHot(6, 0)), UserError);
}

TEST(BitFlipping, RejectsBadActionsAndLeavesTheEnvUnchanged) {
  const auto env = MakeEnv("BitFlipping", {{"n", 4}});
  EXPECT_THROW(env->Step(OneHot(4, 0)), UserError);  // before Reset
  env->Reset(1);
  const nlohmann::json before = env->Snapshot();
  EXPECT_THROW(env->Step({1.0, 0.0, 0.0}), UserError);
  EXPECT_THROW(env->Step({1.0, NAN, 0.0, 0.0}), UserError);
  EXPECT_THROW(env->Step({1.0, INFINITY, 0.0, 0.0}), UserError);
  EXPECT_EQ(env->Snapshot(), before);
}

TEST(BitFlipping, RestoreContinuesBitForBit) {
  const auto env = MakeEnv("BitFlipping", {{"n", 12}, {"max_episode_steps", 30}});
  env->Reset(21);
  Rng actions(22);
  const auto random_action = [&] {
    std::vector<double> a(12);
    for (double& x : a) x = actions.Uniform();
    return a;
  };
  for (int i = 0; i < 3; ++i) env->Step(random_action());
  const nlohmann::json snapshot = nlohmann::json::parse(env->Snapshot().dump());  // through text, as a checkpoint
  const Rng actions_at_snapshot = actions;

  const auto play = [&](GoalEnv& e, Rng& acts) {
    std::vector<std::vector<double>> seen;
    for (int i = 0; i < 60; ++i) {
      std::vector<double> a(12);
      for (double& x : a) x = acts.Uniform();
      const StepResult r = e.Step(a);
      seen.push_back(r.obs.observation);
      seen.push_back(r.obs.desired_goal);
      if (r.terminated || r.truncated) seen.push_back(e.Reset().desired_goal);
    }
    return seen;
  };
  const auto original = play(*env, actions);
  const auto restored_env = MakeEnv("BitFlipping", {{"n", 12}, {"max_episode_steps", 30}});
  restored_env->Restore(snapshot);
  EXPECT_EQ(restored_env->elapsed_steps(), 3);
  Rng replay = actions_at_snapshot;
  EXPECT_EQ(play(*restored_env, replay), original);
}

TEST(BitFlipping, RejectsCorruptSnapshots) {
  const auto env = MakeEnv("BitFlipping", {{"n", 4}});
  env->Reset(1);
  const nlohmann::json good = env->Snapshot();
  const nlohmann::json before = env->Snapshot();
  std::vector<nlohmann::json> bad(6, good);
  bad[0]["bits"] = {1, 0, 1};
  bad[1]["goal"] = {1, 0, 2, 0};
  bad[2]["steps"] = 99;
  bad[3].erase("rng");
  bad[4]["over"] = "no";
  bad[5] = nlohmann::json::array();
  for (const auto& b : bad) EXPECT_THROW(env->Restore(b), UserError) << b.dump();
  EXPECT_EQ(env->Snapshot(), before);
  const auto other = MakeEnv("BitFlipping", {{"n", 5}});
  EXPECT_THROW(other->Restore(good), UserError);
}

// The catalogue suite checks the default 8 bits; the contract holds for other sizes and for an
// episode longer than n too.
TEST(BitFlipping, KeepsTheEnvContractWithOtherParameters) {
  conformance::CheckEnvConformance("BitFlipping", {{"n", 3}});
  conformance::CheckEnvConformance("BitFlipping", {{"n", 17}, {"max_episode_steps", 40}});
}

}  // namespace
}  // namespace optionher
