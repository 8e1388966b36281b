#include "plugins/hindsight_common/hindsight_wrapper.h"

#include <gtest/gtest.h>

#include "core/errors.h"
#include "plugins/hindsight_common/testing/fake_object_env.h"

namespace optionher {
namespace {

using testing::ScriptedStrategy;

TEST(PlanPasses, PassByPassEachInTimeOrder) {
  std::vector<GoalPick> picks;
  for (int i = 0; i < 6; ++i) picks.push_back({i, 0});
  const ScriptedStrategy strategy(picks);
  Rng rng(1);
  const std::vector<PlannedRow> plan = PlanPasses(3, 2, strategy, rng);
  ASSERT_EQ(plan.size(), 6u);
  const std::vector<std::pair<int, int>> asked = {{0, 3}, {1, 3}, {2, 3}, {0, 3}, {1, 3}, {2, 3}};
  EXPECT_EQ(strategy.asked, asked);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(plan[i].source, i % 3);
    EXPECT_EQ(plan[i].pick.goal_step, i);  // the strategy's answers, in the order they were given
  }
}

TEST(PlanPasses, NoCopiesNoCalls) {
  const ScriptedStrategy strategy({});
  Rng rng(2);
  EXPECT_TRUE(PlanPasses(5, 0, strategy, rng).empty());
  EXPECT_TRUE(strategy.asked.empty());
}

TEST(HindsightSchema, DefaultsAreTheReferenceBehaviour) {
  const Params p(ResolveParams(HindsightSchema(), Json::object(), "wrapper"));
  const HindsightOptions o = ReadHindsightOptions(p);
  EXPECT_EQ(o.k, 4);
  EXPECT_EQ(o.k_decay, 0);
  EXPECT_TRUE(o.filter);
  EXPECT_TRUE(o.relabel_boundary_pieces);
  EXPECT_TRUE(o.post_action_achieved_slot);
  EXPECT_TRUE(o.filter_last_pre_action);
}

TEST(HindsightSchema, RejectsBadValues) {
  const Schema schema = HindsightSchema();
  for (const Json& bad : {Json{{"k", -1}}, Json{{"k", 2.5}}, Json{{"k", "8"}}, Json{{"k_decay", -37}},
                          Json{{"filter", 1}}, Json{{"relabel_boundary_pieces", "no"}}, Json{{"kher", 8}}}) {
    EXPECT_THROW(ResolveParams(schema, bad, "wrapper"), ValidationError) << bad.dump();
  }
  EXPECT_NO_THROW(ResolveParams(schema, Json{{"k", 8}, {"k_decay", 37}, {"filter", false}}, "wrapper"));
}

}  // namespace
}  // namespace optionher
