// FetchPush against the reference: start state, reach limit, and the scripted pusher.
#include "envs/fetch_push/fetch_push.h"

#include <cmath>

#include <gtest/gtest.h>

#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/oracle_evaluation.h"

namespace optionher::fetch {
namespace {

using testing::Hold;
using testing::MakeFetch;
using testing::ModeParams;
using testing::TimestepMode;

class FetchPushPhysics : public ::testing::TestWithParam<TimestepMode> {};

TEST_P(FetchPushPhysics, StartsWithTheBlockRestingAwayFromTheGripper) {
  const auto env = MakeFetch("FetchPush", ModeParams(GetParam(), {{"object_placement", "per_episode"}}));
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const ObsView start(env->Reset(seed));
    // The fingertips touch the table (the reference presses them 5 mm in: grip z 0.4136).
    EXPECT_NEAR(start.grip[0], 1.34821, 1e-3);
    EXPECT_NEAR(start.grip[1], 0.74895, 1e-3);
    EXPECT_NEAR(start.grip[2], 0.4185, 1e-3);
    EXPECT_GE(NormXY(Sub(start.object, start.grip)), 0.1);
    const ObsView rested(Hold(*env, {0, 0, 0, 0}, 10).back());
    EXPECT_NEAR(rested.object[2], 0.425, 1e-3);
    EXPECT_LT(NormXY(Sub(rested.object, start.object)), 1e-4);
  }
}

TEST_P(FetchPushPhysics, ArmReachLimitsTheGripper) {
  const auto env = MakeFetch("FetchPush", ModeParams(GetParam()));
  env->Reset(0);
  EXPECT_NEAR(ObsView(Hold(*env, {1, 0, 0, 0}, 49).back()).grip[0], 1.548, 0.01);
}

INSTANTIATE_TEST_SUITE_P(BothTimesteps, FetchPushPhysics, ::testing::ValuesIn(testing::kTimestepModes),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(FetchPushOracle, PushesTheBlockToTheGoal) {
  for (const auto& params : {nlohmann::json{{"object_placement", "fixed"}},
                             nlohmann::json{{"object_placement", "per_episode"}},
                             ModeParams(testing::kTimestepModes[1], {{"object_placement", "per_episode"}})}) {
    const auto env = MakeFetch("FetchPush", params);
    EXPECT_GE(EvaluateOracle(*env, 100, 0).success_rate(), 0.95) << params.dump();
  }
}

}  // namespace
}  // namespace optionher::fetch
