// FetchSlide against the reference: start state, the Slide robot's shorter reach, the puck's
// deceleration on the 0.1-friction table, and the scripted striker.
#include "envs/fetch_slide/fetch_slide.h"

#include <cmath>

#include <gtest/gtest.h>

#include "envs/fetch/fetch_geometry.h"
#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/oracle_evaluation.h"

namespace optionher::fetch {
namespace {

using testing::Hold;
using testing::MakeFetch;
using testing::ModeParams;
using testing::TimestepMode;

class FetchSlidePhysics : public ::testing::TestWithParam<TimestepMode> {};

TEST_P(FetchSlidePhysics, StartsWithThePuckResting) {
  const auto env = MakeFetch("FetchSlide", ModeParams(GetParam(), {{"object_placement", "per_episode"}}));
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const ObsView start(env->Reset(seed));
    EXPECT_NEAR(start.grip[0], 0.99612, 1e-3);
    EXPECT_NEAR(start.grip[1], 0.74891, 1e-3);
    EXPECT_NEAR(start.grip[2], 0.4185, 1e-3);
    EXPECT_GE(NormXY(Sub(start.object, start.grip)), 0.1);
    const ObsView rested(Hold(*env, {0, 0, 0, 0}, 10).back());
    EXPECT_NEAR(rested.object[2], 0.42, 1e-3);
    EXPECT_LT(NormXY(Sub(rested.object, start.object)), 1e-3);
  }
}

// The Slide robot stands 35.5 cm further back: +x stops at 1.19 (reference 1.193).
TEST_P(FetchSlidePhysics, ArmReachLimitsTheGripper) {
  const auto env = MakeFetch("FetchSlide", ModeParams(GetParam()));
  env->Reset(0);
  EXPECT_NEAR(ObsView(Hold(*env, {1, 0, 0, 0}, 49).back()).grip[0], 1.19, 0.01);
}

// Struck along +x with the flat of the fingers, the puck slows at μg ≈ 0.98 m/s² (reference 0.99).
TEST_P(FetchSlidePhysics, PuckDeceleratesAtTableFriction) {
  const auto env = MakeFetch("FetchSlide", ModeParams(GetParam()));
  const ObsView start(env->Reset(0));
  const Vec3 behind{start.object[0] - geometry::kPuckRadius - geometry::kFingerHalfExtents[2] - 0.004,
                    start.object[1], 0.422};
  // Come in along the strike line, so the fingers never brush the puck on the way.
  GoalObs obs = testing::MoveGripperTo(*env, env->Step({0, 0, 0, 0}).obs, Sub(behind, {0.05, 0, 0}), 8);
  testing::MoveGripperTo(*env, obs, behind, 8);
  env->Step({0.8, 0, 0, 0});
  std::vector<double> speeds;
  for (const GoalObs& obs : Hold(*env, {0, 0, 0, 0}, 25)) {
    const double speed = NormXY(ObsView(obs).object_velocity);
    if (speed > 0.1) speeds.push_back(speed);
  }
  // Skip the first sample, taken while puck and fingers may still touch.
  ASSERT_GE(speeds.size(), 8u) << "the strike was too weak to measure";
  const double deceleration = (speeds[1] - speeds.back()) / ((speeds.size() - 2) * geometry::kControlPeriod);
  EXPECT_NEAR(deceleration, 0.98, 0.1);
}

INSTANTIATE_TEST_SUITE_P(BothTimesteps, FetchSlidePhysics, ::testing::ValuesIn(testing::kTimestepModes),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(FetchSlideOracle, SlidesThePuckIntoThePaperRadius) {
  for (const char* placement : {"fixed", "per_episode"}) {
    const auto env = MakeFetch("FetchSlide", {{"object_placement", placement}});
    EXPECT_GE(EvaluateOracle(*env, 100, 0).paper_success_rate(), 0.8) << placement;
  }
}

}  // namespace
}  // namespace optionher::fetch
