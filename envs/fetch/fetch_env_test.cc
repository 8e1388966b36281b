// Semantics shared by the four Fetch tasks: spec, observation layout, reward and success,
// truncation, action checks and clipping, object placement, snapshots.
#include "envs/fetch/fetch_env.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/rng.h"
#include "envs/fetch/fetch_test_support.h"

namespace optionher::fetch {
namespace {

using testing::MakeFetch;

const std::vector<std::string> kFetchTasks = {"FetchReach", "FetchPush", "FetchSlide", "FetchPickAndPlace"};

std::vector<double> RandomAction(Rng& rng) {
  return {rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)};
}

class FetchTaskTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FetchTaskTest, SpecDescribesTheTask) {
  const auto env = MakeFetch(GetParam());
  const EnvSpec& spec = env->spec();
  const bool object = GetParam() != "FetchReach";
  EXPECT_EQ(spec.name, GetParam());
  EXPECT_EQ(spec.obs_dim, object ? 25 : 10);
  EXPECT_EQ(spec.goal_dim, 3);
  EXPECT_EQ(spec.action_dim, 4);
  EXPECT_EQ(spec.max_episode_steps, 50);
  EXPECT_EQ(spec.has_object, object);
  EXPECT_EQ(spec.distance_threshold, 0.05);
  EXPECT_EQ(spec.paper_success_threshold, GetParam() == "FetchSlide" ? 0.2 : 0.07);
  EXPECT_EQ(spec.object_moved_tolerance, GetParam() == "FetchSlide" ? 5e-3 : 1e-4);
  EXPECT_EQ(spec.gripper_pos_offset, 0);
  EXPECT_EQ(spec.object_pos_offset, object ? 3 : -1);
  EXPECT_EQ(spec.object_rel_pos_offset, object ? 6 : -1);
}

TEST_P(FetchTaskTest, ObservationLayout) {
  const auto env = MakeFetch(GetParam());
  Rng rng(4);
  GoalObs obs = env->Reset(4);
  for (int t = 0; t < 10; ++t) obs = env->Step(RandomAction(rng)).obs;
  const auto& o = obs.observation;
  ASSERT_EQ(static_cast<int>(o.size()), env->spec().obs_dim);
  const Vec3 grip = env->world().GripSitePosition();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(o[i], grip[i]);
  if (env->spec().has_object) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(obs.achieved_goal[i], o[3 + i]);       // achieved goal = object position
      EXPECT_EQ(o[6 + i], o[3 + i] - o[i]);             // relative position
      EXPECT_EQ(o[20 + i], env->world().GripSiteVelocity()[i] * 0.04);  // grip velocity × dt
    }
  } else {
    for (int i = 0; i < 3; ++i) EXPECT_EQ(obs.achieved_goal[i], o[i]);
  }
  for (int i = 0; i < 3; ++i) EXPECT_EQ(obs.desired_goal[i], env->goal()[i]);
}

TEST_P(FetchTaskTest, RewardAndSuccessFollowTheDistance) {
  const auto env = MakeFetch(GetParam());
  const auto policy = MakeScriptedPolicy(env->task());
  Rng rng(9);
  int successes = 0;
  for (int episode = 0; episode < 4; ++episode) {
    GoalObs obs = env->Reset(episode);
    policy->BeginEpisode();
    for (int t = 1; t <= 50; ++t) {
      // Half scripted (to reach the goal), half random.
      const StepResult r = env->Step(episode % 2 ? RandomAction(rng) : policy->Act(obs));
      const double d = GoalDistance(r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 3);
      EXPECT_EQ(r.reward, d <= 0.05 ? 0.0 : -1.0);
      EXPECT_EQ(r.is_success, d < 0.05);
      double recomputed = 1.0;
      env->ComputeReward(r.obs.achieved_goal.data(), r.obs.desired_goal.data(), 1, &recomputed);
      EXPECT_EQ(recomputed, r.reward);
      EXPECT_FALSE(r.terminated);
      EXPECT_EQ(r.truncated, t == 50);
      EXPECT_EQ(env->elapsed_steps(), t);
      successes += r.is_success;
      obs = r.obs;
    }
  }
  if (GetParam() != "FetchSlide") {
    EXPECT_GT(successes, 0) << "the success branch was never exercised";
  }
}

TEST_P(FetchTaskTest, SteppingPastTheTimeLimitIsAnError) {
  const auto env = MakeFetch(GetParam());
  EXPECT_THROW(env->Step({0, 0, 0, 0}), UserError);  // before any Reset
  env->Reset(1);
  testing::Hold(*env, {0, 0, 0, 0}, 50);
  try {
    env->Step({0, 0, 0, 0});
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("Reset"), std::string::npos) << e.what();
  }
  env->Reset();
  EXPECT_NO_THROW(env->Step({0, 0, 0, 0}));
}

TEST_P(FetchTaskTest, BadActionsAreRejectedAndChangeNothing) {
  const auto env = MakeFetch(GetParam());
  const auto twin = MakeFetch(GetParam());
  env->Reset(2);
  twin->Reset(2);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> bad = {
      {}, {0, 0, 0}, {0, 0, 0, 0, 0}, {std::nan(""), 0, 0, 0}, {0, inf, 0, 0}, {0, 0, -inf, 0}, {0, 0, 0, std::nan("")}};
  Rng rng(5);
  for (int t = 0; t < 10; ++t) {
    for (const auto& action : bad) EXPECT_THROW(env->Step(action), UserError);
    const std::vector<double> good = RandomAction(rng);
    const StepResult a = env->Step(good);
    const StepResult b = twin->Step(good);
    ASSERT_EQ(a.obs.observation, b.obs.observation);
    ASSERT_EQ(env->elapsed_steps(), twin->elapsed_steps());
  }
}

TEST_P(FetchTaskTest, ActionsAreClippedToTheUnitBox) {
  const auto env = MakeFetch(GetParam());
  const auto twin = MakeFetch(GetParam());
  env->Reset(3);
  twin->Reset(3);
  for (int t = 0; t < 5; ++t) {
    EXPECT_EQ(env->Step({5.0, -7.0, 2.0, 3.0}).obs.observation,
              twin->Step({1.0, -1.0, 1.0, 1.0}).obs.observation);
  }
}

TEST_P(FetchTaskTest, SnapshotRestoreContinuesBitForBit) {
  // Objects drawn per episode, so the restored episode must also reproduce the object's start.
  const nlohmann::json params =
      GetParam() == "FetchReach" ? nlohmann::json::object() : nlohmann::json{{"object_placement", "per_episode"}};
  const auto env = MakeFetch(GetParam(), params);
  Rng rng(6);
  env->Reset(6);
  env->Reset();  // a second episode: the snapshot must not depend on being the first
  for (int t = 0; t < 17; ++t) env->Step(RandomAction(rng));
  const nlohmann::json snapshot = nlohmann::json::parse(env->Snapshot().dump());

  std::vector<std::vector<double>> actions;
  for (int t = 0; t < 33; ++t) actions.push_back(RandomAction(rng));
  std::vector<GoalObs> expected;
  for (const auto& a : actions) expected.push_back(env->Step(a).obs);
  const GoalObs next_episode = env->Reset();

  const auto restored = MakeFetch(GetParam(), params);
  restored->Restore(snapshot);
  EXPECT_EQ(restored->elapsed_steps(), 17);
  for (size_t t = 0; t < actions.size(); ++t) {
    ASSERT_EQ(restored->Step(actions[t]).obs.observation, expected[t].observation) << "step " << t;
  }
  // The random stream continues too: the next episode draws the same goal.
  EXPECT_EQ(restored->Reset().desired_goal, next_episode.desired_goal);
}

TEST_P(FetchTaskTest, MalformedSnapshotsAreRejectedWithoutHarm) {
  const auto env = MakeFetch(GetParam());
  env->Reset(8);
  env->Step({0.3, 0.2, -0.1, 0.5});
  nlohmann::json snapshot = env->Snapshot();
  const std::vector<double> before = env->Step({0, 0, 0, 0}).obs.observation;

  nlohmann::json tampered = snapshot;
  tampered["actions"][0][1] = 0x7ff8000000000000ULL;  // NaN bits
  EXPECT_THROW(env->Restore(tampered), UserError);
  tampered = snapshot;
  tampered["env"] = GetParam() == "FetchPush" ? "FetchSlide" : "FetchPush";
  EXPECT_THROW(env->Restore(tampered), UserError);
  tampered = snapshot;
  tampered["settings"]["substeps"] = 20;
  EXPECT_THROW(env->Restore(tampered), UserError);
  tampered = snapshot;
  tampered["rng"][0] = 12345;  // not where the episode's draws leave the stream
  EXPECT_THROW(env->Restore(tampered), UserError);
  EXPECT_THROW(env->Restore(nlohmann::json::array()), UserError);

  // Still the same episode, two steps in.
  EXPECT_EQ(env->elapsed_steps(), 2);
  const auto twin = MakeFetch(GetParam());
  twin->Restore(snapshot);
  EXPECT_EQ(twin->Step({0, 0, 0, 0}).obs.observation, before);
}

INSTANTIATE_TEST_SUITE_P(AllTasks, FetchTaskTest, ::testing::ValuesIn(kFetchTasks));

TEST(FetchBlockedGripper, FingersStayShutWhateverTheCommand) {
  for (const char* name : {"FetchReach", "FetchPush", "FetchSlide"}) {
    const auto env = MakeFetch(name);
    GoalObs obs = env->Reset(1);
    for (int t = 0; t < 20; ++t) obs = env->Step({0.5, -0.5, 0.2, t % 2 ? 1.0 : -1.0}).obs;
    const int at = env->spec().has_object ? 9 : 3;
    const int vel_at = env->spec().has_object ? 23 : 8;
    EXPECT_EQ(obs.observation[at], 0.0) << name;
    EXPECT_EQ(obs.observation[at + 1], 0.0) << name;
    EXPECT_EQ(obs.observation[vel_at], 0.0) << name;
    EXPECT_EQ(obs.observation[vel_at + 1], 0.0) << name;
  }
}

TEST(FetchObjectPlacement, FixedUsesThePapersConstantStart) {
  for (const char* name : {"FetchPush", "FetchSlide", "FetchPickAndPlace"}) {
    const auto env = MakeFetch(name, {{"object_placement", "fixed"}});
    const auto xy = env->task().fixed_object_xy;
    for (uint64_t seed : {0, 1, 2}) {
      const GoalObs obs = env->Reset(seed);
      EXPECT_NEAR(obs.observation[3], xy[0], 1e-6) << name;
      EXPECT_NEAR(obs.observation[4], xy[1], 1e-6) << name;
      EXPECT_NEAR(obs.observation[5], env->task().object_rest_z, 1e-6) << name;
    }
  }
  const auto push = MakeFetch("FetchPush");
  EXPECT_NEAR(push->task().fixed_object_xy[0], 1.21251978, 1e-12);
  EXPECT_NEAR(MakeFetch("FetchSlide")->task().fixed_object_xy[1], 0.67469755, 1e-12);
}

TEST(FetchObjectPlacement, PerRunIsDrawnOncePerSeed) {
  const auto env = MakeFetch("FetchPush", {{"object_placement", "per_run"}});
  const GoalObs first = env->Reset(10);
  const GoalObs again = env->Reset();
  EXPECT_EQ(first.observation[3], again.observation[3]);
  EXPECT_EQ(first.observation[4], again.observation[4]);
  EXPECT_NE(first.desired_goal, again.desired_goal);  // goals are still drawn every episode
  const GoalObs other_run = env->Reset(11);
  EXPECT_NE(first.observation[3], other_run.observation[3]);
  EXPECT_EQ(env->Reset(10).observation[3], first.observation[3]);
}

TEST(FetchObjectPlacement, PerEpisodeDrawsEveryReset) {
  const auto env = MakeFetch("FetchPickAndPlace", {{"object_placement", "per_episode"}});
  GoalObs obs = env->Reset(12);
  for (int i = 0; i < 20; ++i) {
    const GoalObs next = env->Reset();
    EXPECT_NE(next.observation[3], obs.observation[3]);
    EXPECT_GE(std::hypot(next.observation[6], next.observation[7]), 0.1);  // object–gripper xy distance
    obs = next;
  }
}

}  // namespace
}  // namespace optionher::fetch
