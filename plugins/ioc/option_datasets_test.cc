#include "plugins/ioc/option_datasets.h"

#include <gtest/gtest.h>

namespace optionher::ioc {
namespace {

// `count` rows whose advantage is `tag` (to tell datasets apart).
OptionRows Rows(int count, float tag) {
  OptionRows r;
  r.state_dim = 1;
  r.action_dim = 1;
  r.states.assign(count, 0.0);
  r.actions.assign(count, 0.0f);
  r.advantage.assign(count, tag);
  r.target.assign(count, tag);
  return r;
}

float Tag(const std::shared_ptr<const OptionRows>& r) { return r->advantage.front(); }

TEST(OptionDatasets, FirstTimeTrainsOnTheCurrentRows) {
  OptionDatasets d(2, 160, true);
  const auto s = d.Select(0, Rows(50, 1));
  ASSERT_TRUE(s);
  EXPECT_EQ(s->size(), 50);
  EXPECT_FALSE(d.Select(1, Rows(0, 2)));  // no rows: skip
}

TEST(OptionDatasets, FewRowsAccumulateUntilThereAreEnough) {
  OptionDatasets d(1, 160, true);
  d.Select(0, Rows(50, 1));                    // first time: trains, stores 50
  EXPECT_FALSE(d.Select(0, Rows(60, 2)));      // 60 + 50 < 160: append (110), skip
  const auto s = d.Select(0, Rows(70, 3));     // 70 + 110 > 160, stored < 160: train on both
  ASSERT_TRUE(s);
  EXPECT_EQ(s->size(), 180);
  EXPECT_EQ(s->advantage[0], 1.0f);            // stale rows keep their old advantages
  EXPECT_EQ(s->advantage[179], 3.0f);
  EXPECT_FALSE(d.Select(0, Rows(20, 4)));      // 20 < 160 and stored 180 > 160: store 20, skip
  const auto big = d.Select(0, Rows(200, 5));  // 200 > 160, stored 20 < 160: concat (220) then current only
  ASSERT_TRUE(big);
  EXPECT_EQ(big->size(), 200);
  EXPECT_EQ(Tag(big), 5.0f);
  const auto both_big = d.Select(0, Rows(170, 6));  // both > 160: current
  EXPECT_EQ(both_big->size(), 170);
}

TEST(OptionDatasets, ExactlyMinBatchReusesTheLastBoundSetAsTheReferenceDoes) {
  OptionDatasets d(2, 160, true);
  d.Select(1, Rows(300, 9));                  // option 1 binds its 300 rows last
  d.Select(0, Rows(50, 1));
  d.Select(0, Rows(60, 2));                   // option 0 now stores 110 rows
  const auto s = d.Select(0, Rows(50, 3));    // 110 + 50 = 160 exactly: nothing rebinds
  ASSERT_TRUE(s);
  EXPECT_EQ(Tag(s), 1.0f);                    // the set option 0 bound first (50 rows of tag 1)
  EXPECT_EQ(s->size(), 50);

  OptionDatasets e(2, 160, true);
  e.Select(0, Rows(10, 1));
  e.Select(1, Rows(500, 7));                        // the last set bound is option 1's
  const auto reused = e.Select(0, Rows(150, 2));    // 10 + 150 = 160: option 0 trains on option 1's rows
  ASSERT_TRUE(reused);
  EXPECT_EQ(Tag(reused), 7.0f);
  EXPECT_EQ(reused->size(), 500);
}

TEST(OptionDatasets, TheFixedRuleMakesTheBoundsInclusive) {
  OptionDatasets d(1, 160, false);
  d.Select(0, Rows(50, 1));
  d.Select(0, Rows(60, 2));
  const auto s = d.Select(0, Rows(50, 3));    // 160 rows together: train on the concatenation
  ASSERT_TRUE(s);
  EXPECT_EQ(s->size(), 160);
  const auto exact = d.Select(0, Rows(160, 4));  // m = 160 and n = 160: current rows
  ASSERT_TRUE(exact);
  EXPECT_EQ(Tag(exact), 4.0f);
}

}  // namespace
}  // namespace optionher::ioc
