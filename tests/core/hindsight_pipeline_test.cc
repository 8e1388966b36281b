// The hindsight pipeline as learners drive it: steps recorded as they happen, pieces relabelled
// at episode ends and iteration boundaries (or kept across a boundary), rows made at sampling time
// for a replay buffer, and the kept piece restored from a checkpoint.
#include "core/hindsight_pipeline.h"

#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "plugins/hindsight_common/testing/fake_object_env.h"

namespace optionher {
namespace {

using testing::FakeObjectEnv;
using testing::ObjectPiece;

// k copies of every step, goals from the strategy; rewards from the env; on-policy rewards shifted
// by `bonus` so chaining is visible.
class GoalWrapper : public Wrapper {
 public:
  GoalWrapper(int k, bool boundary, double bonus = 0.0) : k_(k), boundary_(boundary), bonus_(bonus) {}
  double OnPolicyReward(const HindsightContext&, const StepResult& step) const override { return step.reward + bonus_; }
  int CopiesPerTransition(int) const override { return k_; }
  bool RelabelBoundaryPieces() const override { return boundary_; }
  void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override {
    for (const PlannedRow& row : plan) {
      const HindsightTransition& tr = piece[row.source];
      const std::vector<double>& goal = piece[row.pick.goal_step].next_achieved;
      RelabelledRow r{row.source, tr.obs, goal, tr.next_achieved, 0.0};
      ctx.env->ComputeReward(tr.next_achieved.data(), goal.data(), 1, &r.reward);
      out->push_back(r);
    }
  }

 private:
  int k_;
  bool boundary_;
  double bonus_;
};

// The last step of the piece as the goal: the final transition's row always succeeds.
class FinalGoal : public RelabelStrategy {
 public:
  GoalPick Pick(int, int length, Rng&) const override { return {length - 1, length - 1}; }
};

std::vector<HindsightTransition> Episode() {
  auto piece = ObjectPiece({{1.0, 0.7, 0.42}, {1.1, 0.7, 0.42}, {1.2, 0.7, 0.42}, {1.25, 0.7, 0.42}},
                           {{1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}, {1.4, 0.7, 0.42}, {1.5, 0.7, 0.42}}, {1.0, 1.0, 0.42});
  for (size_t t = 0; t < piece.size(); ++t) {
    piece[t].action = {0.5 * t};
    piece[t].tags = {static_cast<int64_t>(t)};
  }
  return piece;
}

struct Rig {
  FakeObjectEnv env;
  FinalGoal strategy;
  std::vector<std::unique_ptr<Wrapper>> wrappers;
  Rng rng{7};
  HindsightCounts counts;
};

TEST(HindsightPipeline, RelabelsEachWrappersPieceWhenTheEpisodeEnds) {
  Rig r;
  r.wrappers.push_back(std::make_unique<GoalWrapper>(2, true));
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, true));
  HindsightPipeline pipeline(&r.wrappers, &r.strategy, &r.env);
  for (const auto& tr : Episode()) pipeline.Record(tr);
  const auto pieces = pipeline.EndEpisode(0, r.rng, &r.counts);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].wrapper, 0);
  EXPECT_EQ(pieces[1].wrapper, 1);
  ASSERT_EQ(pieces[0].rows.size(), 6u);
  ASSERT_EQ(pieces[1].rows.size(), 3u);
  // Two passes in time order: the first row of each pass starts it.
  std::vector<bool> starts;
  for (const auto& row : pieces[0].rows) starts.push_back(row.pass_start);
  EXPECT_EQ(starts, (std::vector<bool>{true, false, false, true, false, false}));
  // The learner's own per-step data comes back with the transitions.
  EXPECT_EQ(pieces[0].transitions[2].tags, (std::vector<int64_t>{2}));
  EXPECT_EQ(pieces[0].transitions[2].action, (std::vector<double>{1.0}));
  EXPECT_EQ(r.counts.pieces_offered, 2);
  EXPECT_EQ(r.counts.pieces_relabelled, 2);
  EXPECT_EQ(r.counts.rows, 9);
  EXPECT_EQ(r.counts.reward_zero, 3);  // the final step of each pass reaches its goal
  EXPECT_EQ(r.counts.goal_reward_zero, 3);
  EXPECT_TRUE(pipeline.pending().empty());
}

TEST(HindsightPipeline, AWrapperThatKeepsBoundaryPiecesGetsTheWholeEpisode) {
  Rig r;
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, true));
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, false));
  HindsightPipeline pipeline(&r.wrappers, &r.strategy, &r.env);
  const auto episode = Episode();
  pipeline.Record(episode[0]);
  pipeline.Record(episode[1]);
  const auto boundary = pipeline.EndIteration(0, r.rng, &r.counts);
  ASSERT_EQ(boundary.size(), 1u);
  EXPECT_EQ(boundary[0].wrapper, 0);
  EXPECT_EQ(boundary[0].transitions.size(), 2u);
  EXPECT_EQ(pipeline.pending().size(), 2u);
  EXPECT_EQ(pipeline.relabelled_upto(), (std::vector<int>{2, 0}));
  pipeline.Record(episode[2]);
  const auto end = pipeline.EndEpisode(1, r.rng, &r.counts);
  ASSERT_EQ(end.size(), 2u);
  EXPECT_EQ(end[0].transitions.size(), 1u);  // what wrapper 0 had not seen
  EXPECT_EQ(end[1].transitions.size(), 3u);  // the whole episode
  EXPECT_TRUE(pipeline.pending().empty());
}

TEST(HindsightPipeline, OnPolicyRewardsPassThroughEveryWrapperInOrder) {
  Rig r;
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, true, 0.25));
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, true, 0.5));
  HindsightPipeline pipeline(&r.wrappers, &r.strategy, &r.env);
  StepResult step;
  step.reward = -1.0;
  EXPECT_EQ(pipeline.OnPolicyReward(0, step), -0.25);
  EXPECT_EQ(pipeline.CopiesPerTransition(0), 2);
}

TEST(HindsightPipeline, WithoutWrappersItKeepsNothing) {
  FakeObjectEnv env;
  HindsightPipeline pipeline(nullptr, nullptr, &env);
  EXPECT_FALSE(pipeline.enabled());
  for (const auto& tr : Episode()) pipeline.Record(tr);
  Rng rng(1);
  HindsightCounts counts;
  EXPECT_TRUE(pipeline.EndEpisode(0, rng, &counts).empty());
  EXPECT_TRUE(pipeline.pending().empty());
  StepResult step;
  step.reward = -1.0;
  EXPECT_EQ(pipeline.OnPolicyReward(0, step), -1.0);
}

TEST(HindsightPipeline, ReplayRowsFollowThePlanWithoutFilterOrSchedule) {
  Rig r;
  r.wrappers.push_back(std::make_unique<GoalWrapper>(0, true));  // k = 0 matters only on-policy
  const HindsightPipeline pipeline(&r.wrappers, &r.strategy, &r.env);
  const auto episode = Episode();
  std::vector<RelabelledRow> rows;
  pipeline.ReplayRows(3, 0, episode, {{0, {2, 2}}, {2, {2, 2}}, {1, {1, 1}}}, &rows, &r.counts);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].desired, episode[2].next_achieved);
  EXPECT_EQ(rows[1].reward, 0.0);
  EXPECT_EQ(rows[2].reward, 0.0);
  EXPECT_EQ(rows[0].reward, -1.0);
  EXPECT_EQ(r.counts.rows, 3);
  EXPECT_THROW(pipeline.ReplayRows(0, 0, episode, {{0, {3, 0}}}, &rows), std::logic_error);
  EXPECT_THROW(pipeline.ReplayRows(0, 1, episode, {{0, {1, 0}}}, &rows), std::logic_error);
}

TEST(HindsightPipeline, RestoresAKeptPieceAndRejectsOneThatDoesNotFit) {
  Rig r;
  r.wrappers.push_back(std::make_unique<GoalWrapper>(1, false));
  HindsightPipeline pipeline(&r.wrappers, &r.strategy, &r.env);
  auto episode = Episode();
  EXPECT_THROW(pipeline.RestorePending(episode, {0, 0}, "ckpt"), UserError);
  EXPECT_THROW(pipeline.RestorePending(episode, {4}, "ckpt"), UserError);
  auto short_obs = episode;
  short_obs[0].obs.pop_back();
  EXPECT_THROW(pipeline.RestorePending(short_obs, {0}, "ckpt"), UserError);
  EXPECT_TRUE(pipeline.pending().empty());
  pipeline.RestorePending(episode, {1}, "ckpt");
  const auto pieces = pipeline.EndEpisode(0, r.rng, &r.counts);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0].transitions.size(), 2u);
}

}  // namespace
}  // namespace optionher
