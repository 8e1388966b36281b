#include "plugins/hindsight_common/trajectory_filter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plugins/hindsight_common/testing/fake_object_env.h"

namespace optionher {
namespace {

using testing::FakeObjectEnv;
using testing::ObjectPiece;
using testing::Vec3;

TEST(AllClose, AbsoluteToleranceAlone) {
  const double a[] = {0.0, 0.0, 0.0};
  const double near[] = {1e-4, -1e-4, 0.0};
  const double far[] = {0.0, 1.5e-4, 0.0};
  EXPECT_TRUE(AllClose(a, near, 3, 1e-4));
  EXPECT_FALSE(AllClose(a, far, 3, 1e-4));
}

TEST(AllClose, RelativeTermScalesWithTheSecondArgument) {
  // At 1000 the tolerance is 1e-4 + 1e-5 · 1000.005 ≈ 0.0101: 0.005 apart is close, 0.02 is not.
  const double a[] = {1000.0};
  const double b_near[] = {1000.005};
  const double b_far[] = {1000.02};
  EXPECT_TRUE(AllClose(a, b_near, 1, 1e-4));
  EXPECT_FALSE(AllClose(a, b_far, 1, 1e-4));
  EXPECT_FALSE(AllClose(a, b_near, 1, 1e-4, /*rtol=*/0.0));
}

TEST(AllClose, NaNIsNeverClose) {
  const double a[] = {1.0, NAN};
  const double b[] = {1.0, NAN};
  EXPECT_FALSE(AllClose(a, b, 2, 1.0));
}

// Three transitions; the object sits at 1.2 and moves by `dx` during the transition `when` (0-based).
std::vector<HindsightTransition> MovingPiece(double dx, int when) {
  std::vector<Vec3> grippers, objects;
  double x = 1.2;
  for (int s = 0; s <= 3; ++s) {
    if (s == when + 1) x += dx;
    grippers.push_back({1.3, 0.7, 0.42});
    objects.push_back({x, 0.69, 0.42});
  }
  return ObjectPiece(grippers, objects, {1.0, 1.0, 0.42});
}

TEST(PieceMoved, ObjectMovedBeyondToleranceBetweenFirstAndLastPreActionStates) {
  const FakeObjectEnv env;
  EXPECT_TRUE(PieceMoved(MovingPiece(2e-4, 0), env.spec(), true));
  // Tolerance at x ≈ 1.2 is 1e-4 + 1.2e-5: 1.1e-4 still counts as not moved.
  EXPECT_FALSE(PieceMoved(MovingPiece(1.1e-4, 0), env.spec(), true));
  EXPECT_FALSE(PieceMoved(MovingPiece(0.0, 0), env.spec(), true));
}

TEST(PieceMoved, MovementByTheFinalActionCountsOnlyWithPostActionLastState) {
  const FakeObjectEnv env;
  const auto piece = MovingPiece(0.01, 2);  // moves during the last transition
  EXPECT_FALSE(PieceMoved(piece, env.spec(), /*last_pre_action=*/true));
  EXPECT_TRUE(PieceMoved(piece, env.spec(), /*last_pre_action=*/false));
}

TEST(PieceMoved, OneStepPieceNeverPassesWithPreActionLastState) {
  const FakeObjectEnv env;
  const auto piece = ObjectPiece({{1.3, 0.7, 0.42}, {1.3, 0.7, 0.42}}, {{1.2, 0.69, 0.42}, {1.25, 0.69, 0.42}},
                                 {1.0, 1.0, 0.42});
  EXPECT_FALSE(PieceMoved(piece, env.spec(), true));
  EXPECT_TRUE(PieceMoved(piece, env.spec(), false));
}

TEST(PieceMoved, EmptyPieceNeverPasses) {
  const FakeObjectEnv env;
  EXPECT_FALSE(PieceMoved({}, env.spec(), true));
  EXPECT_FALSE(PieceMoved({}, env.spec(), false));
}

TEST(PieceMoved, ToleranceComesFromTheEnvSpec) {
  FakeObjectEnv env;
  const auto piece = MovingPiece(2e-3, 0);
  EXPECT_TRUE(PieceMoved(piece, env.spec(), true));
  env.mutable_spec().object_moved_tolerance = 5e-3;  // FetchSlide's δ
  EXPECT_FALSE(PieceMoved(piece, env.spec(), true));
}

TEST(PieceMoved, ReadsTheObjectPositionNotTheAchievedGoal) {
  const FakeObjectEnv env;
  auto piece = MovingPiece(0.0, 0);
  piece.back().achieved = {5.0, 5.0, 5.0};  // only the observation's object position counts
  EXPECT_FALSE(PieceMoved(piece, env.spec(), true));
  piece.back().obs[3] += 1e-3;
  EXPECT_TRUE(PieceMoved(piece, env.spec(), true));
}

TEST(PieceMoved, WithoutAnObjectTheAchievedGoalIsTracked) {
  const FakeObjectEnv env(/*has_object=*/false);
  auto piece = MovingPiece(0.0, 0);
  EXPECT_FALSE(PieceMoved(piece, env.spec(), true));
  piece.back().achieved[1] += 1e-3;
  EXPECT_TRUE(PieceMoved(piece, env.spec(), true));
}

}  // namespace
}  // namespace optionher
