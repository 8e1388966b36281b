#include "core/rng.h"

#include <gtest/gtest.h>

namespace optionher {
namespace {

TEST(Rng, SameSeedSameSequenceAndNamedStreamsDiffer) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.NextU64(), b.NextU64());
  Rng s1 = Rng::Stream(1, "env"), s2 = Rng::Stream(1, "policy"), s3 = Rng::Stream(2, "env");
  const uint64_t x = s1.NextU64();
  EXPECT_NE(x, s2.NextU64());
  EXPECT_NE(x, s3.NextU64());
}

TEST(Rng, KnownAnswerKeepsResultsPortable) {
  // Changing the generator would silently change every published number: pin it.
  Rng r(0);
  EXPECT_EQ(r.NextU64(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, UniformIntExcludesUpperBoundAndIsUniform) {
  Rng r(7);
  std::vector<int> counts(5, 0);
  for (int i = 0; i < 50000; ++i) {
    const auto v = r.UniformInt(3, 8);
    ASSERT_GE(v, 3);
    ASSERT_LT(v, 8);
    ++counts[v - 3];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
  EXPECT_THROW(r.UniformInt(2, 2), std::invalid_argument);
}

TEST(Rng, NormalMomentsAndStateRoundTrip) {
  Rng r(3);
  double s = 0, s2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = r.Normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.02);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
  r.Normal();  // leaves a cached value: the state must carry it
  const auto state = r.State();
  const double next = r.Normal(), after = r.Normal();
  Rng q;
  q.SetState(state);
  EXPECT_EQ(q.Normal(), next);
  EXPECT_EQ(q.Normal(), after);
}

TEST(Rng, PermutationIsAPermutation) {
  Rng r(5);
  auto p = r.Permutation(100);
  std::sort(p.begin(), p.end());
  for (int i = 0; i < 100; ++i) EXPECT_EQ(p[i], i);
}

}  // namespace
}  // namespace optionher
