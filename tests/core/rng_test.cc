#include "core/rng.h"

#include <cstring>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/errors.h"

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


TEST(RngJson, RoundTripResumesTheStreamExactlyCachedNormalIncluded) {
  Rng r(11);
  r.Normal();  // leaves a cached normal
  const nlohmann::json saved = RngToJson(r);
  ASSERT_TRUE(saved.is_array());
  ASSERT_EQ(saved.size(), 6u);
  // Through text, as checkpoints and snapshots travel.
  Rng q = RngFromJson(nlohmann::json::parse(saved.dump()), "test");
  EXPECT_EQ(q.State(), r.State());
  EXPECT_EQ(q.Normal(), r.Normal());
  EXPECT_EQ(q.NextU64(), r.NextU64());
  const auto words = r.State();
  EXPECT_EQ(RngFromState(std::vector<uint64_t>(words.begin(), words.end()), "test").State(), words);
}

// The message names what was read and why it is corrupt.
void ExpectCorrupt(const nlohmann::json& state, const std::string& why) {
  try {
    RngFromJson(state, "run/learner.ckpt: 'rng'");
    ADD_FAILURE() << "accepted " << state.dump();
  } catch (const UserError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("run/learner.ckpt: 'rng': corrupt random state"), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
  }
}

TEST(RngJson, CorruptStatesAreUserErrorsNamingWhatIsWrong) {
  const nlohmann::json good = RngToJson(Rng(5));
  ExpectCorrupt(nlohmann::json::object(), "not a list");
  ExpectCorrupt("12345", "not a list");
  nlohmann::json short_state = good;
  short_state.erase(5);
  ExpectCorrupt(short_state, "5 integers, expected 6");
  nlohmann::json long_state = good;
  long_state.push_back(1);  // signed in memory, still a non-negative integer
  ExpectCorrupt(long_state, "7 integers, expected 6");
  nlohmann::json negative = good;
  negative[2] = -3;
  ExpectCorrupt(negative, "-3 is not an unsigned integer");
  nlohmann::json fractional = good;
  fractional[0] = 1.5;
  ExpectCorrupt(fractional, "1.5 is not an unsigned integer");
  nlohmann::json text = good;
  text[1] = "7";
  ExpectCorrupt(text, "is not an unsigned integer");
  ExpectCorrupt(nlohmann::json::array({0u, 0u, 0u, 0u, 0u, 0u}), "all zero");
  nlohmann::json flag = good;
  flag[4] = 2u;
  ExpectCorrupt(flag, "flag is 2");
  nlohmann::json cached = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  uint64_t nan_bits;
  std::memcpy(&nan_bits, &nan, sizeof nan_bits);
  cached[4] = 1u;
  cached[5] = nan_bits;
  ExpectCorrupt(cached, "cached normal is not finite");
  // A NaN left behind by an already used cached normal is harmless: flag 0 ignores it.
  cached[4] = 0u;
  EXPECT_NO_THROW(RngFromJson(cached, "test"));
}

}  // namespace
}  // namespace optionher
