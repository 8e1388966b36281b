#include "plugins/two_her/two_her.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/registry.h"
#include "plugins/hindsight_common/testing/fake_object_env.h"

namespace optionher {
namespace {

using testing::FakeObjectEnv;
using testing::ObjectObs;
using testing::ObjectPiece;
using testing::ScriptedStrategy;
using testing::Vec3;

std::unique_ptr<Wrapper> MakeTwoHer(const Json& params, const EnvSpec& spec) {
  const auto& entry = Registry<Wrapper>::Get().Find("2her");
  return entry.factory(Params(ResolveParams(entry.info.schema, params, "wrapper")), spec);
}

// Pre-action gripper x: 1.0, 1.123456789, 1.2 (then 1.22); object x: 1.3, 1.3, 1.36, 1.42, so the
// achieved goals after each action are x = 1.3, 1.36, 1.42. y = 0.7 and z = 0.42 throughout.
std::vector<HindsightTransition> Piece() {
  const std::vector<Vec3> grippers = {{1.0, 0.7, 0.42}, {1.123456789, 0.7, 0.42}, {1.2, 0.7, 0.42}, {1.22, 0.7, 0.42}};
  const std::vector<Vec3> objects = {{1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}, {1.36, 0.7, 0.42}, {1.42, 0.7, 0.42}};
  return ObjectPiece(grippers, objects, {1.0, 1.0, 0.42});
}

std::vector<RelabelledRow> Relabel(const Wrapper& wrapper, const GoalEnv& env, int iteration,
                                   const std::vector<GoalPick>& picks) {
  const ScriptedStrategy strategy(picks);
  Rng rng(1);
  std::vector<RelabelledRow> rows;
  RelabelPiece(wrapper, {iteration, &env}, Piece(), strategy, rng, &rows);
  return rows;
}

StepResult Step(const Vec3& gripper, const Vec3& object, double reward) {
  StepResult step;
  step.obs.observation = ObjectObs(gripper, object);
  step.reward = reward;
  return step;
}

TEST(TwoHer, IsRegisteredWithReferenceDefaultsAndConflictsWithHer) {
  const auto& entry = Registry<Wrapper>::Get().Find("2her");
  EXPECT_EQ(entry.info.conflicts, std::vector<std::string>{"her"});
  const Json resolved = ResolveParams(entry.info.schema, Json::object(), "wrapper");
  EXPECT_EQ(resolved["k"], 4);
  EXPECT_EQ(resolved["filter"], true);
  EXPECT_EQ(resolved["cr"], 1.0);
  EXPECT_EQ(resolved["disable_after"], 150);
  EXPECT_EQ(resolved["shape_on_policy_reward"], true);
  EXPECT_EQ(resolved["object_reward_pre_action"], true);
}

TEST(TwoHer, RejectsBadParameters) {
  const FakeObjectEnv env;
  for (const Json& bad : {Json{{"cr", 1.5}}, Json{{"cr", -0.1}}, Json{{"disable_after", -2}},
                          Json{{"disable_after", 1.5}}, Json{{"k", -3}}, Json{{"objcoeff", 0.8}}}) {
    EXPECT_THROW(MakeTwoHer(bad, env.spec()), ValidationError) << bad.dump();
  }
}

TEST(TwoHer, RejectsAnObjectEnvWithoutPositionOffsets) {
  FakeObjectEnv env;
  env.mutable_spec().object_rel_pos_offset = -1;
  EXPECT_THROW(MakeTwoHer(Json::object(), env.spec()), std::logic_error);
  FakeObjectEnv wide;
  wide.mutable_spec().goal_dim = 6;
  EXPECT_THROW(MakeTwoHer(Json::object(), wide.spec()), std::logic_error);
}

TEST(TwoHer, OverwritesTheObjectWithTheVirtualObject) {
  const FakeObjectEnv env;
  const auto rows = Relabel(*MakeTwoHer({{"k", 1}}, env.spec()), env, 0, {{2, 1}, {2, 2}, {2, 2}});
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<double>& obs = rows[0].obs;
  // Gripper part untouched: grip(s_0).
  EXPECT_EQ(obs[0], 1.0);
  EXPECT_EQ(obs[1], 0.7);
  // Object := pre-action gripper position at object_step 1.
  EXPECT_EQ(obs[3], 1.123456789);
  EXPECT_EQ(obs[4], 0.7);
  EXPECT_EQ(obs[5], 0.42);
  // Object − gripper := (1.123456789 − 1.0, 0, 0) rounded to 8 decimals.
  EXPECT_DOUBLE_EQ(obs[6], 0.12345679);
  EXPECT_NE(obs[6], 1.123456789 - 1.0);
  EXPECT_EQ(obs[7], 0.0);
  EXPECT_EQ(obs[8], 0.0);
  // The rest of the observation (the object's rotation here) keeps the real values.
  EXPECT_EQ(obs[9], 0.5);
  EXPECT_EQ(obs[11], 0.5);
  // Goal slot: ag_3; achieved slot: the real ag_1.
  EXPECT_EQ(rows[0].desired, (std::vector<double>{1.42, 0.7, 0.42}));
  EXPECT_EQ(rows[0].achieved, (std::vector<double>{1.3, 0.7, 0.42}));
}

TEST(TwoHer, RewardsAreZeroMinusOneMinusCrOrMinusOne) {
  const FakeObjectEnv env;
  const auto two_her = MakeTwoHer({{"k", 1}, {"cr", 0.8}}, env.spec());
  // t = 0: goal reached (ag_1 = ag_1), gripper 0.2 from the virtual object: forced to 0, not −0.8.
  // t = 1: object_step = t puts the gripper on the virtual object; goal 0.06 away: −(1 − 0.8).
  // t = 2: goal 0.12 away (ag_1), gripper 0.2 from grip(s_0): −1.
  const auto rows = Relabel(*two_her, env, 0, {{0, 2}, {2, 1}, {0, 0}});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].reward, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].reward, -0.2);
  EXPECT_EQ(rows[2].reward, -1.0);
}

TEST(TwoHer, ObjectRewardUsesPreActionGripperPositions) {
  const FakeObjectEnv env;
  // t = 0 with object_step 1: grip(s_0) is 0.123 from grip(s_1), but the action at t = 0 brought the
  // gripper exactly there. The goal (ag_3) is 0.12 away.
  const std::vector<GoalPick> picks = {{2, 1}, {2, 2}, {2, 2}};
  const auto pre = Relabel(*MakeTwoHer({{"k", 1}, {"cr", 0.8}}, env.spec()), env, 0, picks);
  const auto post =
      Relabel(*MakeTwoHer({{"k", 1}, {"cr", 0.8}, {"object_reward_pre_action", false}}, env.spec()), env, 0, picks);
  EXPECT_EQ(pre[0].reward, -1.0);
  EXPECT_DOUBLE_EQ(post[0].reward, -0.2);
  EXPECT_EQ(pre[0].obs, post[0].obs);
}

TEST(TwoHer, AppliesThroughDisableAfterInclusiveThenPlainHer) {
  const FakeObjectEnv env;
  const auto two_her = MakeTwoHer({{"k", 1}, {"cr", 0.8}, {"disable_after", 5}}, env.spec());
  const std::vector<GoalPick> picks = {{2, 1}, {2, 1}, {2, 2}};
  const auto on = Relabel(*two_her, env, 5, picks);
  EXPECT_EQ(on[0].obs[3], 1.123456789);
  EXPECT_DOUBLE_EQ(on[1].reward, -0.2);  // t = 1, object_step 1: on the virtual object, goal 0.06 away
  const auto off = Relabel(*two_her, env, 6, picks);
  const auto piece = Piece();
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(off[t].obs, piece[t].obs) << "t = " << t;
    EXPECT_EQ(off[t].desired, piece[2].next_achieved);
  }
  // Plain goal reward: −1, −1, 0.
  EXPECT_EQ(off[0].reward, -1.0);
  EXPECT_EQ(off[1].reward, -1.0);
  EXPECT_EQ(off[2].reward, 0.0);
}

TEST(TwoHer, DisableAfterMinusOneIsPlainHerFromTheStart) {
  const FakeObjectEnv env;
  const auto two_her = MakeTwoHer({{"k", 1}, {"disable_after", -1}}, env.spec());
  const auto rows = Relabel(*two_her, env, 0, {{2, 1}, {2, 1}, {2, 2}});
  EXPECT_EQ(rows[0].obs, Piece()[0].obs);
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step({1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}, -1.0)), -1.0);
}

TEST(TwoHer, EnvWithoutAnObjectGetsPlainHer) {
  const FakeObjectEnv env(/*has_object=*/false);
  const auto two_her = MakeTwoHer({{"k", 1}, {"cr", 0.8}}, env.spec());
  const auto rows = Relabel(*two_her, env, 0, {{2, 1}, {2, 1}, {2, 2}});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].obs, Piece()[0].obs);
  EXPECT_EQ(rows[1].reward, -1.0);
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step({1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}, -1.0)), -1.0);
}

TEST(TwoHer, ShapesOnPolicyRewardFromPostActionPositions) {
  const FakeObjectEnv env;
  const auto two_her = MakeTwoHer({{"cr", 0.8}, {"disable_after", 150}}, env.spec());
  const Vec3 object = {1.3, 0.7, 0.42};
  const Vec3 near = {1.33, 0.72, 0.42};  // 0.036 from the object
  const Vec3 far = {1.4, 0.7, 0.42};
  EXPECT_DOUBLE_EQ(two_her->OnPolicyReward({0, &env}, Step(near, object, -1.0)), -0.2);
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step(far, object, -1.0)), -1.0);
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step(far, object, 0.0)), 0.0);
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step(near, object, 0.0)), 0.0);
  EXPECT_DOUBLE_EQ(two_her->OnPolicyReward({150, &env}, Step(near, object, -1.0)), -0.2);
  EXPECT_EQ(two_her->OnPolicyReward({151, &env}, Step(near, object, -1.0)), -1.0);
  // With the default Cr = 1 only the object term counts until the goal is reached.
  EXPECT_EQ(MakeTwoHer(Json::object(), env.spec())->OnPolicyReward({0, &env}, Step(near, object, -1.0)), 0.0);
}

TEST(TwoHer, OnPolicyShapingCanBeSwitchedOff) {
  const FakeObjectEnv env;
  const auto two_her = MakeTwoHer({{"k", 1}, {"cr", 0.8}, {"shape_on_policy_reward", false}}, env.spec());
  EXPECT_EQ(two_her->OnPolicyReward({0, &env}, Step({1.33, 0.72, 0.42}, {1.3, 0.7, 0.42}, -1.0)), -1.0);
  // The relabelled rows are still 2HER rows.
  const auto rows = Relabel(*two_her, env, 0, {{2, 1}, {2, 1}, {2, 2}});
  EXPECT_EQ(rows[0].obs[3], 1.123456789);
}

TEST(TwoHer, FilteredPieceMakesNoRows) {
  const FakeObjectEnv env;
  auto piece = Piece();
  for (auto& tr : piece) {
    for (int j = 3; j < 6; ++j) tr.obs[j] = 1.3;  // the object never moves before the last action
  }
  const ScriptedStrategy strategy({});
  Rng rng(2);
  std::vector<RelabelledRow> rows;
  RelabelPiece(*MakeTwoHer(Json::object(), env.spec()), {0, &env}, piece, strategy, rng, &rows);
  EXPECT_TRUE(rows.empty());
}

}  // namespace
}  // namespace optionher
