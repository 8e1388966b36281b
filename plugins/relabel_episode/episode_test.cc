#include "plugins/relabel_episode/episode.h"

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

TEST(EpisodeStrategy, IsRegistered) {
  const auto& entry = Registry<RelabelStrategy>::Get().Find("episode");
  EXPECT_NE(dynamic_cast<EpisodeStrategy*>(entry.factory(Params()).get()), nullptr);
}

TEST(EpisodeStrategy, GoalIsUniformOverTheWholePieceWhateverT) {
  const EpisodeStrategy episode;
  const auto pmf = UniformPmf(0, 49, 50);
  for (const int t : {0, 30, 49}) {
    const auto counts = SamplePicks(episode, t, 50, kDraws, 31 + t);
    EXPECT_NEAR(MeanIndex(counts.goal), 24.5, 0.15) << "t = " << t;
    EXPECT_LT(ChiSquare(counts.goal, pmf), ChiSquareBound(pmf)) << "t = " << t;
    // Past steps are picked too: a future-only strategy would fail here.
    EXPECT_GT(counts.goal[0], 0) << "t = " << t;
  }
}

TEST(EpisodeStrategy, ObjectStepIsTheGoalStep) {
  const EpisodeStrategy episode;
  Rng rng(34);
  for (int i = 0; i < 1000; ++i) {
    const GoalPick pick = episode.Pick(i % 20, 20, rng);
    EXPECT_EQ(pick.object_step, pick.goal_step);
  }
}

TEST(EpisodeStrategy, RejectsTransitionsOutsideThePiece) {
  const EpisodeStrategy episode;
  Rng rng(35);
  EXPECT_THROW(episode.Pick(20, 20, rng), std::logic_error);
}

}  // namespace
}  // namespace optionher
