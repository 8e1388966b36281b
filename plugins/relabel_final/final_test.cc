#include "plugins/relabel_final/final.h"

#include <gtest/gtest.h>

#include "core/registry.h"

namespace optionher {
namespace {

TEST(FinalStrategy, IsRegistered) {
  const auto& entry = Registry<RelabelStrategy>::Get().Find("final");
  EXPECT_NE(dynamic_cast<FinalStrategy*>(entry.factory(Params()).get()), nullptr);
}

TEST(FinalStrategy, AlwaysPicksTheLastStepAndDrawsNothing) {
  const FinalStrategy final_strategy;
  Rng rng(21);
  const auto before = rng.State();
  for (const int length : {1, 7, 50}) {
    for (int t = 0; t < length; ++t) {
      const GoalPick pick = final_strategy.Pick(t, length, rng);
      EXPECT_EQ(pick.goal_step, length - 1);
      EXPECT_EQ(pick.object_step, length - 1);
    }
  }
  EXPECT_EQ(rng.State(), before);
}

TEST(FinalStrategy, RejectsTransitionsOutsideThePiece) {
  const FinalStrategy final_strategy;
  Rng rng(22);
  EXPECT_THROW(final_strategy.Pick(5, 5, rng), std::logic_error);
  EXPECT_THROW(final_strategy.Pick(-1, 5, rng), std::logic_error);
}

}  // namespace
}  // namespace optionher
