// The core half of on-policy relabelling: planning the passes over a piece, and RelabelPiece's
// order of k schedule, checks, filter and rows.
#include "core/hindsight.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "plugins/hindsight_common/testing/fake_object_env.h"
#include "tests/core/test_plugins.h"

namespace optionher {
namespace {

using testing::FakeObjectEnv;
using testing::ObjectPiece;
using testing::ScriptedStrategy;

TEST(PlanPasses, PassByPassEachInTimeOrder) {
  std::vector<GoalPick> picks;
  for (int i = 0; i < 6; ++i) picks.push_back({i, 0});
  const ScriptedStrategy strategy(picks);
  Rng rng(1);
  const std::vector<PlannedRow> plan = PlanPasses(3, 2, strategy, rng);
  ASSERT_EQ(plan.size(), 6u);
  const std::vector<std::pair<int, int>> asked = {{0, 3}, {1, 3}, {2, 3}, {0, 3}, {1, 3}, {2, 3}};
  EXPECT_EQ(strategy.asked, asked);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(plan[i].source, i % 3);
    EXPECT_EQ(plan[i].pick.goal_step, i);  // the strategy's answers, in the order they were given
  }
}

TEST(PlanPasses, NoCopiesNoCalls) {
  const ScriptedStrategy strategy({});
  Rng rng(2);
  EXPECT_TRUE(PlanPasses(5, 0, strategy, rng).empty());
  EXPECT_TRUE(strategy.asked.empty());
}

// Rows copy the goal of their pick; `accept` and `copies` stand for a filter and a k schedule.
class PickGoalWrapper : public Wrapper {
 public:
  PickGoalWrapper(int copies, bool accept) : copies_(copies), accept_(accept) {}
  int CopiesPerTransition(int) const override { return copies_; }
  bool Accepts(const HindsightContext&, const std::vector<HindsightTransition>&) const override { return accept_; }
  void MakeRows(const HindsightContext&, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override {
    testing::AppendPickedGoalRows(piece, plan, out);
  }

 private:
  int copies_;
  bool accept_;
};

std::vector<HindsightTransition> Piece() {
  return ObjectPiece({{1.0, 0.7, 0.42}, {1.1, 0.7, 0.42}, {1.2, 0.7, 0.42}},
                     {{1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}, {1.4, 0.7, 0.42}}, {1.0, 1.0, 0.42});
}

TEST(RelabelPiece, MakesKPassesOfAnAcceptedPiece) {
  const FakeObjectEnv env;
  const ScriptedStrategy strategy({{1, 0}, {1, 0}, {0, 0}, {0, 0}});
  Rng rng(3);
  std::vector<RelabelledRow> rows;
  RelabelPiece(PickGoalWrapper(2, true), {0, &env}, Piece(), strategy, rng, &rows);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].desired, Piece()[1].next_achieved);
  EXPECT_EQ(rows[3].desired, Piece()[0].next_achieved);
}

TEST(RelabelPiece, DrawsNothingForAPieceItMakesNoRowsOf) {
  const FakeObjectEnv env;
  const ScriptedStrategy strategy({});
  Rng rng(4);
  std::vector<RelabelledRow> rows;
  RelabelPiece(PickGoalWrapper(2, false), {0, &env}, Piece(), strategy, rng, &rows);
  RelabelPiece(PickGoalWrapper(0, true), {0, &env}, Piece(), strategy, rng, &rows);
  RelabelPiece(PickGoalWrapper(2, true), {0, &env}, {}, strategy, rng, &rows);
  EXPECT_TRUE(rows.empty());
  EXPECT_TRUE(strategy.asked.empty());
  EXPECT_EQ(rng.NextU64(), Rng(4).NextU64());
}

TEST(RelabelPiece, RejectsPicksOutsideThePieceMalformedPiecesAndNoEnv) {
  const FakeObjectEnv env;
  std::vector<RelabelledRow> rows;
  Rng rng(5);
  const ScriptedStrategy outside({{2, 0}, {2, 0}});
  EXPECT_THROW(RelabelPiece(PickGoalWrapper(1, true), {0, &env}, Piece(), outside, rng, &rows), std::logic_error);
  const ScriptedStrategy fine({{1, 1}, {1, 1}});
  auto piece = Piece();
  piece[1].next_obs.pop_back();
  EXPECT_THROW(RelabelPiece(PickGoalWrapper(1, true), {0, &env}, piece, fine, rng, &rows), std::logic_error);
  EXPECT_THROW(RelabelPiece(PickGoalWrapper(1, true), {0, nullptr}, Piece(), fine, rng, &rows), std::logic_error);
}

TEST(TransitionOf, TakesThePreActionStateAndTheStepsOutcome) {
  const GoalObs before{{1.0, 2.0}, {0.1}, {0.9}};
  StepResult step;
  step.obs = GoalObs{{1.5, 2.5}, {0.2}, {0.9}};
  step.reward = -1.0;
  const HindsightTransition tr = TransitionOf(before, step);
  EXPECT_EQ(tr.obs, before.observation);
  EXPECT_EQ(tr.achieved, before.achieved_goal);
  EXPECT_EQ(tr.desired, before.desired_goal);
  EXPECT_EQ(tr.next_obs, step.obs.observation);
  EXPECT_EQ(tr.next_achieved, step.obs.achieved_goal);
  EXPECT_EQ(tr.env_reward, -1.0);
  EXPECT_TRUE(tr.action.empty());
  EXPECT_TRUE(tr.tags.empty());
}

}  // namespace
}  // namespace optionher
