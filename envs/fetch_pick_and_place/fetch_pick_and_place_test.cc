// FetchPickAndPlace against the reference: start state, the finger actuators, and the scripted
// pick-and-place over 50 seeds (the reference's scripted pick succeeds on 50 of 50).
#include "envs/fetch_pick_and_place/fetch_pick_and_place.h"

#include <gtest/gtest.h>

#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/oracle_evaluation.h"

namespace optionher::fetch {
namespace {

using testing::Hold;
using testing::MakeFetch;
using testing::ModeParams;
using testing::TimestepMode;

class FetchPickAndPlacePhysics : public ::testing::TestWithParam<TimestepMode> {
 protected:
  std::unique_ptr<FetchEnv> env_ = MakeFetch("FetchPickAndPlace", ModeParams(GetParam()));
};

TEST_P(FetchPickAndPlacePhysics, StartsAboveTheTableWithClosedFingers) {
  const ObsView start(env_->Reset(1));
  EXPECT_NEAR(start.grip[0], 1.34196, 1e-3);
  EXPECT_NEAR(start.grip[1], 0.74910, 1e-3);
  EXPECT_NEAR(start.grip[2], 0.53471, 1e-3);
  EXPECT_EQ(start.fingers[0], 0.0);
  EXPECT_EQ(start.fingers[1], 0.0);
  EXPECT_NEAR(ObsView(Hold(*env_, {0, 0, 0, 0}, 10).back()).object[2], 0.425, 1e-3);
}

// Reference: opens to 0.0407 after one step and 0.05 after two; an empty gripper shuts in three.
TEST_P(FetchPickAndPlacePhysics, FingersOpenInTwoStepsAndCloseInThree) {
  env_->Reset(0);
  const auto opening = Hold(*env_, {0, 0, 0, 1}, 2);
  for (double q : ObsView(opening.back()).fingers) EXPECT_NEAR(q, 0.05, 0.001);
  const auto closing = Hold(*env_, {0, 0, 0, -1}, 3);
  for (double q : ObsView(closing.back()).fingers) EXPECT_LT(q, 0.002);
}

// The 5 cm block is held with each finger 2.41 cm open (its faces 0.9 mm off the centre line).
TEST_P(FetchPickAndPlacePhysics, HoldsTheBlockAtItsWidth) {
  GoalObs obs = env_->Reset(0);
  const Vec3 block = ObsView(obs).object;
  obs = testing::MoveGripperTo(*env_, obs, Add(block, {0, 0, 0.06}), 8, 1.0);
  obs = testing::MoveGripperTo(*env_, obs, block, 4, 1.0);
  obs = testing::MoveGripperTo(*env_, obs, block, 4, -1.0);
  obs = testing::MoveGripperTo(*env_, obs, Add(block, {0.05, 0.05, 0.15}), 10, -1.0);
  const ObsView lifted(obs);
  EXPECT_NEAR(lifted.object[2], block[2] + 0.15, 0.01) << "the block was not lifted";
  for (double q : lifted.fingers) EXPECT_NEAR(q, 0.0241, 0.0015);
}

INSTANTIATE_TEST_SUITE_P(BothTimesteps, FetchPickAndPlacePhysics, ::testing::ValuesIn(testing::kTimestepModes),
                         [](const auto& info) { return std::string(info.param.label); });

// A grasp that holds: the scripted pick-and-place succeeds on at least 95% of 50 seeds.
TEST(FetchPickAndPlaceOracle, PicksAndPlacesOverFiftySeeds) {
  const auto env = MakeFetch("FetchPickAndPlace", {{"object_placement", "per_episode"}});
  int successes = 0;
  for (uint64_t seed = 0; seed < 50; ++seed) successes += EvaluateOracle(*env, 1, seed).successes;
  EXPECT_GE(successes, 48);
}

TEST(FetchPickAndPlaceOracle, PaperPlacementToo) {
  const auto env = MakeFetch("FetchPickAndPlace");
  EXPECT_GE(EvaluateOracle(*env, 100, 0).success_rate(), 0.95);
}

}  // namespace
}  // namespace optionher::fetch
