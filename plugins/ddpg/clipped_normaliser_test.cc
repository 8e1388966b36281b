#include "plugins/ddpg/clipped_normaliser.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace optionher::ddpg {
namespace {

TEST(ClippedNormaliser, IsTheIdentityUpToTheClipsBeforeAnyUpdate) {
  ClippedNormaliser n(3, 0.01, 5.0, 200.0);
  const std::vector<double> x = {0.5, -7.0, 300.0};
  std::vector<float> z(3);
  n.Normalise(x.data(), 1, z.data());
  EXPECT_FLOAT_EQ(z[0], 0.5f);
  EXPECT_FLOAT_EQ(z[1], -5.0f);  // the normalised clip
  EXPECT_FLOAT_EQ(z[2], 5.0f);
}

TEST(ClippedNormaliser, UsesPlainSumsAndClipsInputsBeforeTheStatistics) {
  ClippedNormaliser n(1, 0.01, 5.0, 200.0);
  const std::vector<double> x = {1.0, 3.0, 1000.0};  // 1000 counts as 200
  n.Update(x.data(), 3);
  const double mean = (1.0 + 3.0 + 200.0) / 3.0;
  const double var = (1.0 + 9.0 + 40000.0) / 3.0 - mean * mean;
  EXPECT_NEAR(n.mean()[0], mean, 1e-12);
  EXPECT_NEAR(n.stddev()[0], std::sqrt(var), 1e-9);
  const std::vector<double> probe = {mean + std::sqrt(var), 1e9};
  std::vector<float> z(2);
  n.Normalise(probe.data(), 2, z.data());
  EXPECT_NEAR(z[0], 1.0f, 1e-5);
  EXPECT_NEAR(z[1], (200.0 - mean) / std::sqrt(var), 1e-5);  // clipped at 200 first, within ±5 after
}

TEST(ClippedNormaliser, FloorsTheStandardDeviationAtEps) {
  ClippedNormaliser n(2, 0.01, 5.0, 200.0);
  const std::vector<double> x = {2.0, 0.0, 2.0, 0.0};
  n.Update(x.data(), 2);
  EXPECT_DOUBLE_EQ(n.stddev()[0], 0.01);
  const std::vector<double> probe = {2.03, 1.0};
  std::vector<float> z(2);
  n.Normalise(probe.data(), 1, z.data());
  EXPECT_NEAR(z[0], 3.0f, 1e-4);
  EXPECT_FLOAT_EQ(z[1], 5.0f);  // 1 / 0.01 = 100, clipped to 5
}

TEST(ClippedNormaliser, RestoresItsStateAndRefusesAStateOfAnotherSize) {
  ClippedNormaliser a(2, 0.01, 5.0, 200.0), b(2, 0.01, 5.0, 200.0);
  const std::vector<double> x = {1.0, 2.0, 4.0, -1.0};
  a.Update(x.data(), 2);
  ASSERT_TRUE(b.SetState(a.sum(), a.sumsq(), a.count()));
  EXPECT_EQ(b.mean(), a.mean());
  EXPECT_EQ(b.stddev(), a.stddev());
  EXPECT_FALSE(b.SetState({1.0}, {1.0}, 1.0));
  EXPECT_FALSE(b.SetState({1.0, 1.0}, {1.0, 1.0}, -1.0));
  EXPECT_EQ(b.mean(), a.mean());
}

}  // namespace
}  // namespace optionher::ddpg
