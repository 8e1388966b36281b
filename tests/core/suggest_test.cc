#include "core/suggest.h"

#include <gtest/gtest.h>

namespace optionher {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("moc", "moc"), 0);
  EXPECT_EQ(EditDistance("FetchPush", "fetchpush"), 0);  // case-insensitive
}

TEST(NearestName, SuggestsTyposButNotUnrelatedNames) {
  const std::vector<std::string> names = {"FetchPush", "FetchReach", "FetchSlide", "FetchPickAndPlace"};
  EXPECT_EQ(NearestName("FetchPsuh", names), "FetchPush");
  EXPECT_EQ(NearestName("fetchreach", names), "FetchReach");
  EXPECT_EQ(NearestName("Humanoid", names), "");
  EXPECT_EQ(DidYouMean("mocc", {"moc", "ioc"}), " Did you mean 'moc'?");
  EXPECT_EQ(DidYouMean("zzzzzz", {"moc", "ioc"}), "");
}

}  // namespace
}  // namespace optionher
