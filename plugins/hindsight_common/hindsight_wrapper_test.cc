#include "plugins/hindsight_common/hindsight_wrapper.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher {
namespace {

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
