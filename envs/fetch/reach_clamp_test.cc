#include "envs/fetch/reach_clamp.h"

#include <cmath>

#include <gtest/gtest.h>

namespace optionher::fetch {
namespace {

// The standard robot (base slide 0.405) and the Slide robot (base slide 0.05).
const ReachLimits kStandard = FetchReachLimits(0.2869 + 0.405);
const ReachLimits kSlide = FetchReachLimits(0.2869 + 0.05);

double WristDistance(const ReachLimits& l, const Vec3& p) {
  const double radius = std::hypot(p[0] - l.pan_axis_x, p[1] - l.pan_axis_y);
  return std::hypot(radius - l.shoulder_radius, p[2] + l.wrist_above_link - l.shoulder_z);
}

TEST(ReachClamp, PanAxisFollowsTheBase) {
  EXPECT_NEAR(kStandard.pan_axis_x, 0.7245, 1e-12);
  EXPECT_NEAR(kSlide.pan_axis_x, 0.3695, 1e-12);
}

TEST(ReachClamp, PointsInsideAreUntouched) {
  const Vec3 start{1.34186, 0.7491, 0.55471};  // FetchReach's gripper link at reset
  const Vec3 clamped = ClampToReach(kStandard, start);
  EXPECT_EQ(clamped, start);  // bit for bit
}

TEST(ReachClamp, FarPointsLandOnTheReachSphere) {
  for (const Vec3& far : {Vec3{2.0, 0.75, 0.5}, Vec3{1.5, 1.3, 0.45}, Vec3{1.9, 0.4, 0.7}}) {
    const Vec3 clamped = ClampToReach(kStandard, far);
    EXPECT_NEAR(WristDistance(kStandard, clamped), kStandard.reach, 1e-12);
  }
}

TEST(ReachClamp, HeightIsCapped) {
  const Vec3 clamped = ClampToReach(kStandard, {1.1, 0.75, 1.4});
  EXPECT_NEAR(clamped[2], kStandard.max_link_z, 1e-12);
  EXPECT_LE(WristDistance(kStandard, clamped), kStandard.reach + 1e-12);
}

TEST(ReachClamp, SidewaysSwingIsCapped) {
  const Vec3 clamped = ClampToReach(kStandard, {kStandard.pan_axis_x - 0.1, kStandard.pan_axis_y + 0.6, 0.6});
  EXPECT_NEAR(std::atan2(clamped[1] - kStandard.pan_axis_y, clamped[0] - kStandard.pan_axis_x), kStandard.max_pan,
              1e-12);
  const Vec3 mirrored = ClampToReach(kStandard, {kStandard.pan_axis_x - 0.1, kStandard.pan_axis_y - 0.6, 0.6});
  EXPECT_NEAR(std::atan2(mirrored[1] - kStandard.pan_axis_y, mirrored[0] - kStandard.pan_axis_x), -kStandard.max_pan,
              1e-12);
}

TEST(ReachClamp, TheFoldedElbowStopsTheGripperAtTheTablesNearEdge) {
  // FetchPush's gripper link at table height, driven towards the robot past the fold: it stops
  // where the wrist point is min_reach from the shoulder-lift joint, at its height and y.
  const Vec3 folded = ClampToReach(kStandard, {0.9, 0.76, 0.438});
  EXPECT_NEAR(WristDistance(kStandard, folded), kStandard.min_reach, 1e-12);
  EXPECT_NEAR(folded[0], 1.035, 0.005);  // the reference stops at x 1.034
  EXPECT_EQ(folded[1], 0.76);
  EXPECT_EQ(folded[2], 0.438);
  // Just outside the fold it is untouched; high above the shoulder nothing folds in the way.
  const Vec3 outside{1.05, 0.76, 0.438};
  EXPECT_EQ(ClampToReach(kStandard, outside), outside);
  const Vec3 high{0.9, 0.76, 0.75};
  EXPECT_EQ(ClampToReach(kStandard, high), high);
}

TEST(ReachClamp, WithoutAFoldAndWithTheNarrowSwingTheOldWorkspaceComesBack) {
  // arm_fold_reach 0 and arm_max_pan 0.95: what runs before those parameters used.
  const ReachLimits legacy = FetchReachLimits(0.2869 + 0.405, kLegacyArmFoldReach, kLegacyArmMaxPan);
  const Vec3 near_robot{0.9, 0.76, 0.438};
  EXPECT_EQ(ClampToReach(legacy, near_robot), near_robot);
  const Vec3 side = ClampToReach(legacy, {legacy.pan_axis_x + 0.2, legacy.pan_axis_y + 0.6, 0.6});
  EXPECT_NEAR(std::atan2(side[1] - legacy.pan_axis_y, side[0] - legacy.pan_axis_x), 0.95, 1e-12);
}

TEST(ReachClamp, ClampedPointsStayPut) {
  for (const Vec3& p : {Vec3{2.0, 0.75, 0.5}, Vec3{1.1, 0.75, 1.4}, Vec3{0.9, 1.6, 0.6}, Vec3{1.3, -0.2, 0.2},
                        Vec3{0.9, 0.8, 0.44}}) {
    const Vec3 once = ClampToReach(kSlide, p);
    const Vec3 twice = ClampToReach(kSlide, once);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(twice[i], once[i], 1e-12);
  }
}

}  // namespace
}  // namespace optionher::fetch
