#include "envs/parity/sample_stats.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace optionher::parity {
namespace {

TEST(SampleStats, QuantileInterpolatesBetweenOrderStatisticsAsNumpy) {
  // numpy.quantile([4, 1, 3, 2, 5], [0, 0.25, 0.9, 1]) = 1, 2, 4.6, 5
  const std::vector<double> v = {4, 1, 3, 2, 5};
  EXPECT_DOUBLE_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.9), 4.6);
  EXPECT_DOUBLE_EQ(Quantile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(Quantile({7.0}, 0.99), 7.0);
  EXPECT_THROW(Quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(Quantile(v, 1.5), std::invalid_argument);
}

TEST(SampleStats, QuantileStandardErrorShrinksWithTheSample) {
  // Uniform grid on [0, 1]: Q(p) = p, so the error is sqrt(p (1 − p) / n).
  for (int n : {100, 10000}) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i) v.push_back(static_cast<double>(i) / (n - 1));
    EXPECT_NEAR(QuantileStandardError(v, 0.9), std::sqrt(0.09 / n), 0.05 * std::sqrt(0.09 / n)) << n;
  }
  EXPECT_EQ(QuantileStandardError({1.0}, 0.9), 0.0);
}

TEST(SampleStats, RunningMomentsMatchTheTwoPassFormulas) {
  const std::vector<double> v = {0.3, -1.2, 4.5, 2.25, 0.0, 1e-3};
  RunningMoments m;
  for (double x : v) m.Add(x);
  const double mean = Mean(v);
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  EXPECT_EQ(m.count(), 6);
  EXPECT_NEAR(m.mean(), mean, 1e-12);
  EXPECT_NEAR(m.stddev(), std::sqrt(ss / 5), 1e-12);
  RunningMoments one;
  one.Add(3.0);
  EXPECT_EQ(one.stddev(), 0.0);
  EXPECT_EQ(Mean({}), 0.0);
}

TEST(SampleStats, FractionErrorIsNeverZeroForAFiniteSample) {
  EXPECT_NEAR(FractionStandardError(140, 1000), std::sqrt(0.1407 * 0.8593 / 1000), 1e-4);
  EXPECT_GT(FractionStandardError(0, 100), 0.0);
  EXPECT_EQ(FractionStandardError(0, 0), 0.0);
}

}  // namespace
}  // namespace optionher::parity
