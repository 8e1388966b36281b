#include "plugins/relabel_future/future.h"

#include <gtest/gtest.h>

#include "core/registry.h"
#include "plugins/hindsight_common/testing/pick_sampling.h"

namespace optionher {
namespace {

using testing::ChiSquare;
using testing::ChiSquareBound;
using testing::MeanIndex;
using testing::SamplePicks;
using testing::UniformPmf;

constexpr int kDraws = 200000;

TEST(FutureStrategy, IsRegistered) {
  const auto& entry = Registry<RelabelStrategy>::Get().Find("future");
  EXPECT_NE(dynamic_cast<FutureStrategy*>(entry.factory(Params()).get()), nullptr);
}

TEST(FutureStrategy, GoalIsUniformOverRemainingStepsWithMean24Point5) {
  const FutureStrategy future;
  const auto counts = SamplePicks(future, 0, 50, kDraws, 1);
  // Uniform over 0..49 has mean 24.5 and standard error 14.4 / sqrt(200000) = 0.032.
  EXPECT_NEAR(MeanIndex(counts.goal), 24.5, 0.15);
  const auto pmf = UniformPmf(0, 49, 50);
  EXPECT_LT(ChiSquare(counts.goal, pmf), ChiSquareBound(pmf));
}

TEST(FutureStrategy, NeverPicksThePastAndIncludesT) {
  const FutureStrategy future;
  const auto counts = SamplePicks(future, 30, 50, kDraws, 2);
  const auto pmf = UniformPmf(30, 49, 50);  // zero below t: any past pick fails the test
  EXPECT_LT(ChiSquare(counts.goal, pmf), ChiSquareBound(pmf));
  EXPECT_GT(counts.goal[30], 0);
  EXPECT_NEAR(MeanIndex(counts.goal), 39.5, 0.1);
}

TEST(FutureStrategy, ObjectStepIsTheGoalStep) {
  const FutureStrategy future;
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const GoalPick pick = future.Pick(i % 50, 50, rng);
    EXPECT_EQ(pick.object_step, pick.goal_step);
  }
}

TEST(FutureStrategy, LastTransitionCanOnlyUseItself) {
  const FutureStrategy future;
  Rng rng(4);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(future.Pick(49, 50, rng).goal_step, 49);
}

TEST(FutureStrategy, RejectsTransitionsOutsideThePiece) {
  const FutureStrategy future;
  Rng rng(5);
  EXPECT_THROW(future.Pick(50, 50, rng), std::logic_error);
  EXPECT_THROW(future.Pick(-1, 50, rng), std::logic_error);
}

}  // namespace
}  // namespace optionher
