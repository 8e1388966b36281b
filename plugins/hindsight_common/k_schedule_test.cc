#include "plugins/hindsight_common/k_schedule.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace optionher {
namespace {

struct Block {
  int first, last, k;
};

void ExpectBlocks(int k, int k_decay, const std::vector<Block>& blocks) {
  for (const Block& b : blocks) {
    for (int n = b.first; n <= b.last; ++n) ASSERT_EQ(EffectiveK(k, k_decay, n), b.k) << "iteration " << n;
  }
}

TEST(KSchedule, ReadmeValuesKEightDecayThirtySeven) {
  ExpectBlocks(8, 37,
               {{0, 36, 8}, {37, 73, 7}, {74, 110, 6}, {111, 147, 5}, {148, 184, 4}, {185, 221, 3},
                {222, 258, 2}, {259, 295, 1}, {296, 2000, 0}});
}

TEST(KSchedule, ReferenceDefaultsKFourDecayFifty) {
  ExpectBlocks(4, 50, {{0, 49, 4}, {50, 99, 3}, {100, 149, 2}, {150, 199, 1}, {200, 500, 0}});
}

TEST(KSchedule, NoDecayKeepsKConstant) {
  for (const int n : {0, 1, 296, 1000000}) EXPECT_EQ(EffectiveK(4, 0, n), 4);
  EXPECT_EQ(EffectiveK(8, -3, 5000), 8);
}

TEST(KSchedule, ZeroKNeverRelabels) {
  EXPECT_EQ(EffectiveK(0, 0, 0), 0);
  EXPECT_EQ(EffectiveK(0, 37, 0), 0);
}

TEST(KSchedule, DecayOfOneDropsEveryIteration) { ExpectBlocks(3, 1, {{0, 0, 3}, {1, 1, 2}, {2, 2, 1}, {3, 9, 0}}); }

TEST(KSchedule, RejectsNegativeIteration) { EXPECT_THROW(EffectiveK(4, 0, -1), std::logic_error); }

}  // namespace
}  // namespace optionher
