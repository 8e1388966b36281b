// FetchReach against the reference's numbers: start pose, tracking of a held action, pressing
// onto the table, and the arm's reach limits.
#include "envs/fetch_reach/fetch_reach.h"

#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include "envs/fetch/fetch_test_support.h"
#include "envs/fetch/oracle_evaluation.h"

namespace optionher::fetch {
namespace {

using testing::Hold;
using testing::MakeFetch;
using testing::ModeParams;
using testing::TimestepMode;

Vec3 Grip(const GoalObs& obs) { return ObsView(obs).grip; }

class FetchReachPhysics : public ::testing::TestWithParam<TimestepMode> {
 protected:
  std::unique_ptr<FetchEnv> env_ = MakeFetch("FetchReach", ModeParams(GetParam()));
};

TEST_P(FetchReachPhysics, StartsAtTheReferenceGripSite) {
  const Vec3 grip = Grip(env_->Reset(3));
  EXPECT_NEAR(grip[0], 1.34186, 1e-3);
  EXPECT_NEAR(grip[1], 0.74910, 1e-3);
  EXPECT_NEAR(grip[2], 0.53471, 1e-3);
}

// The reference moves 0.0295, 0.0321, 0.0314, 0.0306, 0.0286 m per step and coasts ≈3 mm.
TEST_P(FetchReachPhysics, FullActionMovesThreeCentimetresPerStep) {
  Vec3 previous = Grip(env_->Reset(0));
  for (const GoalObs& obs : Hold(*env_, {1, 0, 0, 0}, 5)) {
    const Vec3 step = Sub(Grip(obs), previous);
    EXPECT_GE(step[0], 0.028);
    EXPECT_LE(step[0], 0.033);
    EXPECT_LT(std::fabs(step[1]), 0.001);
    EXPECT_LT(std::fabs(step[2]), 0.001);
    previous = Grip(obs);
  }
  const Vec3 coast = Sub(Grip(env_->Step({0, 0, 0, 0}).obs), previous);
  EXPECT_LT(std::fabs(coast[0]), 0.004);
  const Vec3 settled = Grip(Hold(*env_, {0, 0, 0, 0}, 3).back());
  EXPECT_LT(std::fabs(settled[0] - previous[0]), 0.004);
}

// Fingertips stop on the table top (grip site 1.85 cm above it, reference: 0.415).
TEST_P(FetchReachPhysics, PressingDownStopsOnTheTable) {
  env_->Reset(0);
  const auto path = Hold(*env_, {0, 0, -1, 0}, 15);
  const double z = Grip(path.back())[2];
  EXPECT_GE(z, 0.415);
  EXPECT_LE(z, 0.419);
  EXPECT_NEAR(Grip(path[path.size() - 2])[2], z, 5e-4);  // it has stopped
}

// Reference limits (base slide 0.405): +x stops at 1.548, +y at 1.41, +z at 1.02–1.035.
TEST_P(FetchReachPhysics, ArmReachLimitsTheGripper) {
  struct Limit {
    std::vector<double> action;
    int axis;
    double expected;
    double tolerance;
  };
  // +x: the stretched arm (reference 1.548); −x: the folded elbow (the reference's stop at table
  // height is x 1.034); +z: the height cap.
  for (const Limit& limit : {Limit{{1, 0, 0, 0}, 0, 1.548, 0.01}, Limit{{-1, 0, 0, 0}, 0, 1.031, 0.01},
                             Limit{{0, 0, 1, 0}, 2, 1.03, 0.006}}) {
    env_->Reset(0);
    const auto path = Hold(*env_, limit.action, 49);
    const Vec3 end = Grip(path.back());
    EXPECT_NEAR(end[limit.axis], limit.expected, limit.tolerance) << "axis " << limit.axis;
    // Pressed against the boundary it may still slide along it, but slowly (free motion: 31 mm).
    EXPECT_LT(Norm(Sub(end, Grip(path[path.size() - 2]))), 0.0015) << "axis " << limit.axis << " still moving";
  }
}

TEST_P(FetchReachPhysics, TheArmSwingsSidewaysAsFarAsTheReferences) {
  // The reference's grip site after a = ±y held 50 steps: (0.992, 1.506) and (0.912, −0.057).
  for (const auto& [a_y, x, y] : {std::tuple{1.0, 0.992, 1.506}, std::tuple{-1.0, 0.912, -0.057}}) {
    env_->Reset(0);
    const Vec3 end = Grip(Hold(*env_, {0, a_y, 0, 0}, 50).back());
    EXPECT_LT(std::hypot(end[0] - x, end[1] - y), 0.07) << "a_y " << a_y << ": (" << end[0] << ", " << end[1] << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(BothTimesteps, FetchReachPhysics, ::testing::ValuesIn(testing::kTimestepModes),
                         [](const auto& info) { return std::string(info.param.label); });

TEST(FetchReachOracle, ReachesAlmostEveryGoal) {
  const auto env = MakeFetch("FetchReach");
  const OracleStats stats = EvaluateOracle(*env, 100, 0);
  EXPECT_GE(stats.success_rate(), 0.95);
}

}  // namespace
}  // namespace optionher::fetch
