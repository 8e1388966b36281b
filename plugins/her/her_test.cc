#include "plugins/her/her.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/registry.h"
#include "plugins/hindsight_common/testing/fake_object_env.h"
#include "plugins/relabel_final/final.h"
#include "plugins/relabel_future_paper/future_paper.h"

namespace optionher {
namespace {

using testing::FakeObjectEnv;
using testing::ObjectPiece;
using testing::ScriptedStrategy;
using testing::Vec3;

std::unique_ptr<Wrapper> MakeHer(const Json& params, const EnvSpec& spec) {
  const auto& entry = Registry<Wrapper>::Get().Find("her");
  return entry.factory(Params(ResolveParams(entry.info.schema, params, "wrapper")), spec);
}

// Gripper fixed; the object slides along x by 0.06 per step from 1.2, so ag_{t+1}.x = 1.2 + 0.06 (t + 1)
// and two achieved goals one step apart are farther apart than the 0.05 threshold.
std::vector<HindsightTransition> SlidingPiece(int length = 3) {
  std::vector<Vec3> grippers(length + 1, Vec3{1.3, 0.7, 0.42}), objects;
  for (int s = 0; s <= length; ++s) objects.push_back({1.2 + 0.06 * s, 0.69, 0.42});
  return ObjectPiece(grippers, objects, {1.0, 1.0, 0.42});
}

// The object does not move before the last action.
std::vector<HindsightTransition> StillPiece() {
  return ObjectPiece(std::vector<Vec3>(4, Vec3{1.3, 0.7, 0.42}),
                     {{1.2, 0.69, 0.42}, {1.2, 0.69, 0.42}, {1.2, 0.69, 0.42}, {1.25, 0.69, 0.42}},
                     {1.0, 1.0, 0.42});
}

TEST(Her, IsRegisteredWithReferenceDefaultsAndConflictsWith2her) {
  const auto& entry = Registry<Wrapper>::Get().Find("her");
  EXPECT_EQ(entry.info.conflicts, std::vector<std::string>{"2her"});
  const Json resolved = ResolveParams(entry.info.schema, Json::object(), "wrapper");
  EXPECT_EQ(resolved["k"], 4);
  EXPECT_EQ(resolved["k_decay"], 0);
  EXPECT_EQ(resolved["filter"], true);
  EXPECT_EQ(resolved["relabel_boundary_pieces"], true);
  EXPECT_EQ(resolved["post_action_achieved_slot"], true);
  EXPECT_EQ(resolved["filter_last_pre_action"], true);
}

TEST(Her, RejectsBadParameters) {
  const FakeObjectEnv env;
  for (const Json& bad : {Json{{"k", -1}}, Json{{"k_decay", -1}}, Json{{"k", 1.5}}, Json{{"filter", "on"}},
                          Json{{"cr", 0.8}}}) {
    EXPECT_THROW(MakeHer(bad, env.spec()), ValidationError) << bad.dump();
  }
}

TEST(Her, RowsCarryTheVirtualGoalAndTheRecomputedRewardPassByPass) {
  const FakeObjectEnv env;
  const auto her = MakeHer({{"k", 2}}, env.spec());
  const auto piece = SlidingPiece();
  // Pass 1 then pass 2, each over t = 0, 1, 2.
  const ScriptedStrategy strategy({{0, 0}, {2, 2}, {2, 2}, {2, 2}, {1, 1}, {2, 2}});
  Rng rng(1);
  std::vector<RelabelledRow> rows;
  RelabelPiece(*her, {0, &env}, piece, strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 6u);
  const std::vector<int> goal_steps = {0, 2, 2, 2, 1, 2};
  // Outcome x 1.26, 1.32, 1.38 against goal x 1.26 + 0.06 · goal_step: reward 0 only when equal.
  const std::vector<double> rewards = {0.0, -1.0, 0.0, -1.0, 0.0, 0.0};
  for (int i = 0; i < 6; ++i) {
    const int t = i % 3;
    EXPECT_EQ(rows[i].source, t);
    EXPECT_EQ(rows[i].obs, piece[t].obs);  // HER leaves the observation alone
    EXPECT_EQ(rows[i].desired, piece[goal_steps[i]].next_achieved);
    EXPECT_EQ(rows[i].achieved, piece[t].next_achieved);
    EXPECT_EQ(rows[i].reward, rewards[i]) << "row " << i;
  }
}

TEST(Her, RewardComesFromTheEnvsComputeRewardInOneBatch) {
  const FakeObjectEnv env(/*has_object=*/true, /*dense_reward=*/true);
  const auto her = MakeHer({{"k", 1}}, env.spec());
  const ScriptedStrategy strategy({{2, 2}, {2, 2}, {2, 2}});
  Rng rng(2);
  std::vector<RelabelledRow> rows;
  RelabelPiece(*her, {0, &env}, SlidingPiece(), strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 3u);
  // Dense reward −|ag_{t+1}.x − 1.38|.
  EXPECT_NEAR(rows[0].reward, -0.12, 1e-12);
  EXPECT_NEAR(rows[1].reward, -0.06, 1e-12);
  EXPECT_NEAR(rows[2].reward, 0.0, 1e-12);
  EXPECT_EQ(env.reward_calls, 1);
}

TEST(Her, PreActionAchievedSlotKeepsTheRewardOfTheOutcome) {
  const FakeObjectEnv env;
  const auto her = MakeHer({{"k", 1}, {"post_action_achieved_slot", false}}, env.spec());
  const auto piece = SlidingPiece();
  const ScriptedStrategy strategy({{0, 0}, {0, 0}, {0, 0}});
  Rng rng(3);
  std::vector<RelabelledRow> rows;
  RelabelPiece(*her, {0, &env}, piece, strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 3u);
  for (int t = 0; t < 3; ++t) EXPECT_EQ(rows[t].achieved, piece[t].achieved);
  // Goal ag_1.x = 1.26 against outcomes 1.26, 1.32, 1.38.
  EXPECT_EQ(rows[0].reward, 0.0);
  EXPECT_EQ(rows[1].reward, -1.0);
  EXPECT_EQ(rows[2].reward, -1.0);
}

TEST(Her, FilteredPieceMakesNoRowsAndDrawsNothing) {
  const FakeObjectEnv env;
  const FuturePaperStrategy strategy;
  Rng rng(4);
  const auto before = rng.State();
  std::vector<RelabelledRow> rows;
  RelabelPiece(*MakeHer({{"k", 3}}, env.spec()), {0, &env}, StillPiece(), strategy, rng, &rows);
  EXPECT_TRUE(rows.empty());
  EXPECT_EQ(rng.State(), before);
  // The same piece is relabelled with the filter off, or when the last state is taken after the last action.
  RelabelPiece(*MakeHer({{"k", 3}, {"filter", false}}, env.spec()), {0, &env}, StillPiece(), strategy, rng, &rows);
  EXPECT_EQ(rows.size(), 9u);
  rows.clear();
  RelabelPiece(*MakeHer({{"k", 3}, {"filter_last_pre_action", false}}, env.spec()), {0, &env}, StillPiece(), strategy,
               rng, &rows);
  EXPECT_EQ(rows.size(), 9u);
}

TEST(Her, CopiesFollowTheKSchedule) {
  const FakeObjectEnv env;
  const auto her = MakeHer({{"k", 2}, {"k_decay", 10}}, env.spec());
  const FuturePaperStrategy strategy;
  const std::vector<std::pair<int, size_t>> expected = {{0, 6}, {9, 6}, {10, 3}, {19, 3}, {20, 0}, {500, 0}};
  for (const auto& [iteration, count] : expected) {
    Rng rng(5);
    std::vector<RelabelledRow> rows;
    RelabelPiece(*her, {iteration, &env}, SlidingPiece(), strategy, rng, &rows);
    EXPECT_EQ(rows.size(), count) << "iteration " << iteration;
    EXPECT_EQ(her->CopiesPerTransition(iteration) * 3u, count);
  }
  EXPECT_EQ(MakeHer({{"k", 0}}, env.spec())->CopiesPerTransition(0), 0);
}

TEST(Her, DrawsFollowTheStrategyPassByPass) {
  const FakeObjectEnv env;
  const auto her = MakeHer({{"k", 3}}, env.spec());
  const FuturePaperStrategy strategy;
  const auto piece = SlidingPiece(20);
  Rng rng(6), replay(6);
  std::vector<RelabelledRow> rows;
  RelabelPiece(*her, {0, &env}, piece, strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 60u);
  for (int i = 0; i < 60; ++i) {
    const int t = i % 20;
    const GoalPick pick = strategy.Pick(t, 20, replay);
    ASSERT_EQ(rows[i].source, t);
    ASSERT_EQ(rows[i].desired, piece[pick.goal_step].next_achieved) << "row " << i;
  }
  EXPECT_EQ(rng.State(), replay.State());
}

TEST(Her, AppendsToExistingRows) {
  const FakeObjectEnv env;
  std::vector<RelabelledRow> rows(1);
  rows[0].source = 42;
  const FinalStrategy strategy;
  Rng rng(7);
  RelabelPiece(*MakeHer({{"k", 1}}, env.spec()), {0, &env}, SlidingPiece(), strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].source, 42);
}

TEST(Her, OnPolicyRewardIsTheEnvReward) {
  const FakeObjectEnv env;
  const auto her = MakeHer(Json::object(), env.spec());
  StepResult step;
  step.obs.observation = testing::ObjectObs({1.2, 0.7, 0.42}, {1.2, 0.7, 0.42});
  step.reward = -1.0;
  EXPECT_EQ(her->OnPolicyReward({0, &env}, step), -1.0);
}

TEST(Her, ReportsWhetherBoundaryPiecesAreRelabelled) {
  const FakeObjectEnv env;
  EXPECT_TRUE(MakeHer(Json::object(), env.spec())->RelabelBoundaryPieces());
  EXPECT_FALSE(MakeHer({{"relabel_boundary_pieces", false}}, env.spec())->RelabelBoundaryPieces());
}

TEST(Her, RejectsMalformedPiecesAndAMissingEnv) {
  const FakeObjectEnv env;
  const auto her = MakeHer(Json::object(), env.spec());
  const FinalStrategy strategy;
  Rng rng(8);
  std::vector<RelabelledRow> rows;
  auto piece = SlidingPiece();
  EXPECT_THROW(RelabelPiece(*her, {0, nullptr}, piece, strategy, rng, &rows), std::logic_error);
  piece[1].next_achieved.pop_back();
  EXPECT_THROW(RelabelPiece(*her, {0, &env}, piece, strategy, rng, &rows), std::logic_error);
}

// On the bit-flipping env, relabelling with the final achieved goal turns the last transition of an
// episode into a success and leaves the others failures.
TEST(Her, FinalGoalsMakeTheLastBitFlippingStepASuccess) {
  const auto env = MakeEnv("BitFlipping", {{"n", 6}});
  const auto her = MakeHer({{"k", 1}, {"filter", false}}, env->spec());
  const FinalStrategy strategy;
  Rng rng(10);
  GoalObs obs = env->Reset(11);
  std::vector<HindsightTransition> piece;
  // Flip bits 0, 1, 2, ... once each: every state differs from every other.
  for (int bit = 0; bit < 6; ++bit) {
    std::vector<double> action(6, 0.0);
    action[bit] = 1.0;
    const StepResult r = env->Step(action);
    piece.push_back({obs.observation, obs.achieved_goal, obs.desired_goal, r.obs.observation, r.obs.achieved_goal,
                     r.reward});
    obs = r.obs;
    if (r.terminated || r.truncated) break;
  }
  std::vector<RelabelledRow> rows;
  RelabelPiece(*her, {0, env.get()}, piece, strategy, rng, &rows);
  ASSERT_EQ(rows.size(), piece.size());
  for (size_t t = 0; t < rows.size(); ++t) {
    EXPECT_EQ(rows[t].desired, piece.back().next_achieved);
    EXPECT_EQ(rows[t].reward, t + 1 == rows.size() ? 0.0 : -1.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace optionher
