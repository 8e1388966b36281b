#include "envs/fetch/episode_sampling.h"

#include <cmath>

#include <gtest/gtest.h>

#include "envs/fetch_pick_and_place/fetch_pick_and_place.h"
#include "envs/fetch_push/fetch_push.h"
#include "envs/fetch_reach/fetch_reach.h"
#include "envs/fetch_slide/fetch_slide.h"

namespace optionher::fetch {
namespace {

constexpr int kDraws = 4000;

TEST(EpisodeSampling, ObjectStartsAroundTheGripperButNotUnderIt) {
  for (const FetchTask& task : {FetchPushTask(), FetchSlideTask(), FetchPickAndPlaceTask()}) {
    Rng rng(7);
    for (int i = 0; i < kDraws; ++i) {
      const auto xy = SampleObjectXY(rng, task);
      const double dx = xy[0] - task.initial_grip[0];
      const double dy = xy[1] - task.initial_grip[1];
      ASSERT_LE(std::fabs(dx), task.obj_range) << task.name;
      ASSERT_LE(std::fabs(dy), task.obj_range) << task.name;
      ASSERT_GE(std::hypot(dx, dy), kMinObjectGripperDistance) << task.name;
    }
  }
}

TEST(EpisodeSampling, ReachGoalsFillTheCubeAroundTheStart) {
  const FetchTask task = FetchReachTask();
  Rng rng(1);
  Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (int i = 0; i < kDraws; ++i) {
    const Vec3 g = SampleGoal(rng, task);
    for (int k = 0; k < 3; ++k) {
      ASSERT_LE(std::fabs(g[k] - task.initial_grip[k]), 0.15);
      lo[k] = std::min(lo[k], g[k]);
      hi[k] = std::max(hi[k], g[k]);
    }
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(lo[k], task.initial_grip[k] - 0.14);
    EXPECT_GT(hi[k], task.initial_grip[k] + 0.14);
  }
}

TEST(EpisodeSampling, PushAndSlideGoalsLieOnTheTable) {
  struct Case {
    FetchTask task;
    double x_lo, x_hi, y_lo, y_hi;  // the reference's goal ranges
  };
  for (const Case& c : {Case{FetchPushTask(), 1.198, 1.499, 0.598, 0.899},
                        Case{FetchSlideTask(), 1.096, 1.697, 0.448, 1.049}}) {
    Rng rng(3);
    for (int i = 0; i < kDraws; ++i) {
      const Vec3 g = SampleGoal(rng, c.task);
      ASSERT_GE(g[0], c.x_lo) << c.task.name;
      ASSERT_LE(g[0], c.x_hi) << c.task.name;
      ASSERT_GE(g[1], c.y_lo) << c.task.name;
      ASSERT_LE(g[1], c.y_hi) << c.task.name;
      ASSERT_EQ(g[2], c.task.object_rest_z) << c.task.name;
    }
  }
}

TEST(EpisodeSampling, HalfOfThePickAndPlaceGoalsAreInTheAir) {
  const FetchTask task = FetchPickAndPlaceTask();
  Rng rng(11);
  int in_air = 0;
  for (int i = 0; i < kDraws; ++i) {
    const Vec3 g = SampleGoal(rng, task);
    ASSERT_GE(g[2], task.object_rest_z);
    ASSERT_LE(g[2], task.object_rest_z + 0.45);
    in_air += g[2] > task.object_rest_z;
  }
  EXPECT_NEAR(static_cast<double>(in_air) / kDraws, 0.5, 0.03);
}

TEST(EpisodeSampling, SameStreamSameDraws) {
  Rng a = Rng::Stream(5, "fetch.episodes");
  Rng b = Rng::Stream(5, "fetch.episodes");
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(SampleObjectXY(a, FetchPushTask()), SampleObjectXY(b, FetchPushTask()));
    ASSERT_EQ(SampleGoal(a, FetchPickAndPlaceTask()), SampleGoal(b, FetchPickAndPlaceTask()));
  }
}

}  // namespace
}  // namespace optionher::fetch
