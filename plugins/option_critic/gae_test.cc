#include "plugins/option_critic/gae.h"

#include <cmath>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

TEST(Gae, MatchesTheHandComputedRecursion) {
  // γ = 0.9, λ = 0.8, γλ = 0.72:
  //   δ2 = 2 + 0.9·3.0 − 0.2 = 4.5            A2 = 4.5
  //   δ1 = 0 + 0.9·0.2 − 1.0 = −0.82          A1 = −0.82 + 0.72·4.5 = 2.42
  //   δ0 = 1 + 0.9·1.0 − 0.5 = 1.4            A0 = 1.4 + 0.72·2.42 = 3.1424
  const auto a = Gae({1, 0, 2}, {0.5, 1.0, 0.2, 3.0}, {0, 0, 0, 0}, 0.9, 0.8);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR(a[2], 4.5, 1e-12);
  EXPECT_NEAR(a[1], 2.42, 1e-12);
  EXPECT_NEAR(a[0], 3.1424, 1e-12);
}

TEST(Gae, ACutStopsBothTheBootstrapAndTheTrace) {
  // Row 2 starts an episode: δ1 = 0 − 1.0 = −1.0 and A1 = δ1; A0 = 1.4 + 0.72·(−1.0) = 0.68.
  const auto a = Gae({1, 0, 2}, {0.5, 1.0, 0.2, 3.0}, {0, 0, 1, 0}, 0.9, 0.8);
  EXPECT_NEAR(a[2], 4.5, 1e-12);
  EXPECT_NEAR(a[1], -1.0, 1e-12);
  EXPECT_NEAR(a[0], 0.68, 1e-12);
}

TEST(Gae, ABootstrapStateThatStartsAnEpisodeIsNotBootstrapped) {
  const auto a = Gae({1, 0, 2}, {0.5, 1.0, 0.2, 3.0}, {0, 0, 0, 1}, 0.9, 0.8);
  EXPECT_NEAR(a[2], 1.8, 1e-12);  // 2 − 0.2
}

TEST(Gae, RejectsMismatchedLengths) { EXPECT_THROW(Gae({1, 2}, {0, 0}, {0, 0, 0}, 0.9, 0.9), std::invalid_argument); }

TEST(Standardise, UsesThePopulationStandardDeviation) {
  const auto z = Standardise({1, 2, 3});
  const double s = std::sqrt(2.0 / 3.0);
  EXPECT_NEAR(z[0], -1 / s, 1e-12);
  EXPECT_NEAR(z[1], 0.0, 1e-12);
  EXPECT_NEAR(z[2], 1 / s, 1e-12);
}

}  // namespace
}  // namespace optionher::oc
