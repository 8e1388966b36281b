#include "plugins/relabel_future_paper/future_paper.h"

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

// Exact law of f2: P(f2 = j) = Σ_{f1 = t..j} 1/(L − t) · 1/(L − f1).
std::vector<double> DoubleFuturePmf(int t, int length) {
  std::vector<double> pmf(length, 0.0);
  for (int f1 = t; f1 < length; ++f1) {
    for (int j = f1; j < length; ++j) pmf[j] += 1.0 / (length - t) / (length - f1);
  }
  return pmf;
}

TEST(FuturePaperStrategy, IsRegistered) {
  const auto& entry = Registry<RelabelStrategy>::Get().Find("future_paper");
  EXPECT_NE(dynamic_cast<FuturePaperStrategy*>(entry.factory(Params()).get()), nullptr);
}

TEST(FuturePaperStrategy, ExactLawHasTheReferenceMeanAndLastStepMass) {
  const auto pmf = DoubleFuturePmf(0, 50);
  // E[f2] = (E[f1] + 49) / 2 = (24.5 + 49) / 2, and P(f2 = 49) = H_50 / 50.
  EXPECT_NEAR(MeanIndex(pmf), 36.75, 1e-12);
  EXPECT_NEAR(pmf[49], 4.499205338329423 / 50, 1e-12);
}

TEST(FuturePaperStrategy, MeanGoalIndexForTZeroLengthFiftyIs36Point75) {
  const FuturePaperStrategy paper;
  const auto counts = SamplePicks(paper, 0, 50, kDraws, 11);
  // Standard deviation of f2 is about 11.1, so the standard error is about 0.025; plain future gives 24.5.
  EXPECT_NEAR(MeanIndex(counts.goal), 36.75, 0.12);
  EXPECT_NEAR(static_cast<double>(counts.goal[49]) / kDraws, 0.0899841, 0.003);
}

TEST(FuturePaperStrategy, GoalFollowsTheDoubleFutureLaw) {
  const FuturePaperStrategy paper;
  for (const int t : {0, 17, 45}) {
    const auto counts = SamplePicks(paper, t, 50, kDraws, 12 + t);
    const auto pmf = DoubleFuturePmf(t, 50);
    EXPECT_LT(ChiSquare(counts.goal, pmf), ChiSquareBound(pmf)) << "t = " << t;
    // Uniform future fails the same comparison by far.
    EXPECT_GT(ChiSquare(counts.goal, UniformPmf(t, 49, 50)), 10 * ChiSquareBound(pmf)) << "t = " << t;
  }
}

TEST(FuturePaperStrategy, ObjectStepIsTheFirstDrawUniformOverTheFuture) {
  const FuturePaperStrategy paper;
  const auto counts = SamplePicks(paper, 10, 50, kDraws, 13);
  const auto pmf = UniformPmf(10, 49, 50);
  EXPECT_LT(ChiSquare(counts.object, pmf), ChiSquareBound(pmf));
  EXPECT_NEAR(MeanIndex(counts.object), 29.5, 0.1);
}

TEST(FuturePaperStrategy, DrawsF1ThenF2FromOneStream) {
  const FuturePaperStrategy paper;
  Rng rng(14), replay(14);
  for (int i = 0; i < 1000; ++i) {
    const int t = i % 50;
    const GoalPick pick = paper.Pick(t, 50, rng);
    const long long f1 = replay.UniformInt(t, 50);
    const long long f2 = replay.UniformInt(f1, 50);
    ASSERT_EQ(pick.object_step, f1);
    ASSERT_EQ(pick.goal_step, f2);
    ASSERT_LE(pick.object_step, pick.goal_step);
  }
}

TEST(FuturePaperStrategy, RejectsTransitionsOutsideThePiece) {
  const FuturePaperStrategy paper;
  Rng rng(15);
  EXPECT_THROW(paper.Pick(3, 3, rng), std::logic_error);
  EXPECT_THROW(paper.Pick(0, 0, rng), std::logic_error);
}

}  // namespace
}  // namespace optionher
