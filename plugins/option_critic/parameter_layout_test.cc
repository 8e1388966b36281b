#include "plugins/option_critic/parameter_layout.h"

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

TEST(ParameterLayout, HasTheReferencesParameterCount) {
  // FetchPush (31 inputs), 2 options, 4 action dims: five trunks of 31·64 + 64 + 64·64 + 64 =
  // 6 208 parameters and 1 048 in the heads.
  const ParameterLayout layout(NetworkShape{31, 64, 2, 4});
  EXPECT_EQ(layout.parameter_count(), 32088u);
  EXPECT_GE(layout.size(), layout.parameter_count());
}

TEST(ParameterLayout, BlocksAreDisjointAndAligned) {
  const ParameterLayout layout(NetworkShape{16, 64, 3, 4});
  std::size_t end = 0;
  for (const ParamBlock& b : layout.blocks()) {
    EXPECT_GE(b.offset, end) << b.name;
    EXPECT_EQ(b.offset % 16, 0u) << b.name;
    end = b.offset + b.size;
  }
  EXPECT_LE(end, layout.size());
  EXPECT_EQ(layout.blocks().size(), 5u * 4 + 11);
}

TEST(ParameterLayout, SignatureNamesEveryTensorWithItsShape) {
  const std::string s = ParameterLayout(NetworkShape{10, 8, 2, 3}).Signature();
  EXPECT_NE(s.find("policy.mean.w[2,8,3]"), std::string::npos);
  EXPECT_NE(s.find("value.fc1.w[10,8]"), std::string::npos);
  EXPECT_NE(s, ParameterLayout(NetworkShape{10, 8, 3, 3}).Signature());
}

}  // namespace
}  // namespace optionher::oc
