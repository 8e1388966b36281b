#include "plugins/option_critic/normaliser.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

TEST(RunningNormaliser, StartsAtMeanZeroStdOne) {
  RunningNormaliser n(2);
  EXPECT_FLOAT_EQ(n.mean()[0], 0.0f);
  EXPECT_FLOAT_EQ(n.std()[1], 1.0f);  // sqrt(0.01 / 0.01 − 0)
  const std::vector<double> x = {0.25, -3.0};
  std::vector<float> z(2);
  n.Normalise(x.data(), 1, z.data());
  EXPECT_FLOAT_EQ(z[0], 0.25f);
  EXPECT_FLOAT_EQ(z[1], -3.0f);
}

TEST(RunningNormaliser, UpdatesFloat64SumsFromTheirInitialValues) {
  RunningNormaliser n(1);
  const std::vector<double> rows = {1.0, 3.0};
  n.Update(rows.data(), 2);
  EXPECT_DOUBLE_EQ(n.sum()[0], 4.0);
  EXPECT_DOUBLE_EQ(n.sumsq()[0], 10.01);
  EXPECT_DOUBLE_EQ(n.count(), 2.01);
  const double mean = 4.0 / 2.01, var = 10.01 / 2.01 - mean * mean;
  EXPECT_NEAR(n.mean()[0], mean, 1e-6);
  EXPECT_NEAR(n.std()[0], std::sqrt(var), 1e-6);
  const std::vector<double> x = {2.5};
  float z;
  n.Normalise(x.data(), 1, &z);
  EXPECT_NEAR(z, (2.5 - mean) / std::sqrt(var), 1e-5);
}

TEST(RunningNormaliser, StdIsFlooredAtOneTenthAndOutputsClippedAtFive) {
  RunningNormaliser n(1);
  const std::vector<double> rows(1000, 7.0);
  n.Update(rows.data(), 1000);
  EXPECT_FLOAT_EQ(n.std()[0], 0.1f);
  const std::vector<double> x = {7.2, 9.0, 0.0};
  std::vector<float> z(3);
  n.Normalise(x.data(), 3, z.data());
  EXPECT_NEAR(z[0], 0.2 / 0.1, 1e-3);
  EXPECT_FLOAT_EQ(z[1], 5.0f);
  EXPECT_FLOAT_EQ(z[2], -5.0f);
}

TEST(RunningNormaliser, SetStateRestoresTheStatistics) {
  RunningNormaliser a(2), b(2);
  const std::vector<double> rows = {1, 2, 3, 5, -1, 0.5};
  a.Update(rows.data(), 3);
  b.SetState(a.sum(), a.sumsq(), a.count());
  EXPECT_EQ(a.mean(), b.mean());
  EXPECT_EQ(a.std(), b.std());
}

}  // namespace
}  // namespace optionher::oc
