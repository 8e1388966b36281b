// The report's statistics against hand-computed values and against straightforward
// re-implementations written here from the definitions (numpy's percentile, scipy's trim_mean,
// rliable's stratified bootstrap and probability of improvement).
#include "analysis/report/statistics.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "analysis/report/smoothing.h"

namespace optionher::report {
namespace {

TEST(Statistics, MeanAndPopulationStd) {
  EXPECT_DOUBLE_EQ(Mean({1, 2, 3, 4}), 2.5);
  EXPECT_DOUBLE_EQ(StdDev({1, 2, 3, 4}), std::sqrt(1.25));  // divides by n, not n - 1
  EXPECT_DOUBLE_EQ(StdDev({0.7}), 0.0);
  EXPECT_THROW(Mean({}), std::invalid_argument);
}

TEST(Statistics, TrimmedMeanCutsIntOfFractionTimesNFromEachEnd) {
  EXPECT_DOUBLE_EQ(TrimmedMean({0.9}, 0.25), 0.9);                  // n=1: cut 0
  EXPECT_DOUBLE_EQ(TrimmedMean({3, 1, 2}, 0.25), 2.0);              // n=3: cut int(0.75)=0
  EXPECT_DOUBLE_EQ(TrimmedMean({10, 1, 3, 2}, 0.25), 2.5);          // n=4: cut 1 -> mean(2, 3)
  EXPECT_DOUBLE_EQ(TrimmedMean({100, 4, 1, 3, 2}, 0.25), 3.0);      // n=5: cut 1 -> mean(2, 3, 4)
  EXPECT_DOUBLE_EQ(TrimmedMean({7, 6, 5, 4, 3, 2, 1}, 0.25), 4.0);  // n=7: cut 1 -> mean(2..6)
  EXPECT_DOUBLE_EQ(TrimmedMean({8, 1, 7, 2, 6, 3, 5, 4}, 0.25), 4.5);  // n=8: cut 2 -> mean(3..6)
  EXPECT_DOUBLE_EQ(TrimmedMean({1, 2, 30}, 0.0), 11.0);             // no trimming: the mean
  EXPECT_DOUBLE_EQ(TrimmedMean({5, 5, 5, 5}, 0.25), 5.0);           // ties
  EXPECT_THROW(TrimmedMean({}, 0.25), std::invalid_argument);
  EXPECT_THROW(TrimmedMean({1, 2}, 0.5), std::invalid_argument);
}

TEST(Statistics, InterquartileMeanPoolsEveryRunOfEveryTask) {
  // Pooled {1, 2, 3, 100}: cut 1 each side -> mean(2, 3). The mean of per-task IQMs would be 26.5.
  EXPECT_DOUBLE_EQ(InterquartileMean({{1, 2}, {3, 100}}), 2.5);
  // Pooled n=6: cut int(1.5)=1 -> mean(0.2, 0.3, 0.4, 0.5).
  EXPECT_DOUBLE_EQ(InterquartileMean({{0.0, 0.4}, {0.2, 0.3, 0.9}, {0.5}}), 0.35);
  EXPECT_DOUBLE_EQ(MeanOfTaskMeans({{1, 2}, {3, 100}}), (1.5 + 51.5) / 2);
}

TEST(Statistics, QuantileInterpolatesLinearlyLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [0, 25, 50, 90, 100]) == [1, 1.75, 2.5, 3.7, 4]
  EXPECT_DOUBLE_EQ(Quantile({4, 2, 3, 1}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile({4, 2, 3, 1}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile({4, 2, 3, 1}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({4, 2, 3, 1}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(Quantile({4, 2, 3, 1}, 1.0), 4.0);
  Sample grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(i);
  const Interval ci = PercentileInterval(grid, 95);
  EXPECT_DOUBLE_EQ(ci.low, 2.5);
  EXPECT_DOUBLE_EQ(ci.high, 97.5);
}

// --- Independent implementations, from the definitions -----------------------------------

double NaiveIqm(const TaskSamples& samples) {
  Sample all;
  for (const auto& t : samples) all.insert(all.end(), t.begin(), t.end());
  std::sort(all.begin(), all.end());
  const size_t cut = all.size() / 4;  // int(0.25 n)
  double sum = 0.0;
  for (size_t i = cut; i + cut < all.size(); ++i) sum += all[i];
  return sum / static_cast<double>(all.size() - 2 * cut);
}

double NaivePercentile(Sample x, double percent) {
  std::sort(x.begin(), x.end());
  const double pos = (static_cast<double>(x.size()) - 1.0) * percent / 100.0;
  const double lower = std::floor(pos), upper = std::ceil(pos);
  return x[static_cast<size_t>(lower)] + (pos - lower) * (x[static_cast<size_t>(upper)] - x[static_cast<size_t>(lower)]);
}

double NaivePoi(const TaskSamples& x, const TaskSamples& y) {
  double total = 0.0;
  for (size_t t = 0; t < x.size(); ++t) {
    double wins = 0.0;
    for (double a : x[t]) {
      for (double b : y[t]) {
        if (a > b) wins += 1.0;
        if (a == b) wins += 0.5;
      }
    }
    total += wins / (static_cast<double>(x[t].size()) * static_cast<double>(y[t].size()));
  }
  return total / static_cast<double>(x.size());
}

TEST(Bootstrap, StratifiedIqmMatchesAStraightforwardImplementation) {
  const TaskSamples samples = {{0.1, 0.4, 0.9}, {0.2, 0.3}, {0.5, 0.6, 0.7, 0.8}};
  const int reps = 2000;
  Rng rng = Rng::Stream(7, "test");
  const Sample replicates = StratifiedBootstrap(samples, InterquartileMean, reps, rng);

  Rng same = Rng::Stream(7, "test");
  Sample expected;
  for (int r = 0; r < reps; ++r) {
    TaskSamples resample;
    for (const auto& task : samples) {
      Sample drawn;
      for (size_t i = 0; i < task.size(); ++i) drawn.push_back(task[same.UniformInt(0, static_cast<long long>(task.size()))]);
      resample.push_back(drawn);
    }
    expected.push_back(NaiveIqm(resample));
  }
  ASSERT_EQ(replicates.size(), expected.size());
  for (int r = 0; r < reps; ++r) EXPECT_DOUBLE_EQ(replicates[r], expected[r]) << "replicate " << r;
  const Interval ci = PercentileInterval(replicates, 95);
  EXPECT_DOUBLE_EQ(ci.low, NaivePercentile(expected, 2.5));
  EXPECT_DOUBLE_EQ(ci.high, NaivePercentile(expected, 97.5));
  // The interval brackets the point estimate and lies within the data's range.
  const double point = InterquartileMean(samples);
  EXPECT_LT(ci.low, point);
  EXPECT_GT(ci.high, point);
  EXPECT_GE(ci.low, 0.1);
  EXPECT_LE(ci.high, 0.9);
}

TEST(Bootstrap, KnownIntervals) {
  // Two runs {0, 1}: a quarter of the resampled means are 0 and a quarter are 1, so the 2.5 %
  // and 97.5 % quantiles are exactly 0 and 1.
  Rng rng = Rng::Stream(0, "known");
  const Interval two = PercentileInterval(StratifiedBootstrap({{0, 1}}, MeanOfTaskMeans, 1000, rng), 95);
  EXPECT_EQ(two.low, 0.0);
  EXPECT_EQ(two.high, 1.0);
  // Identical runs: no spread at all.
  const Interval flat = PercentileInterval(StratifiedBootstrap({{0.4, 0.4, 0.4}}, MeanOfTaskMeans, 200, rng), 95);
  EXPECT_DOUBLE_EQ(flat.low, 0.4);
  EXPECT_DOUBLE_EQ(flat.high, 0.4);
  // Stratification: a task with one run contributes that run to every replicate, so with tasks
  // {0} and {1, 1} the mean of task means is always 0.5.
  const Sample fixed = StratifiedBootstrap({{0}, {1, 1}}, MeanOfTaskMeans, 100, rng);
  EXPECT_TRUE(std::all_of(fixed.begin(), fixed.end(), [](double v) { return v == 0.5; }));
}

TEST(Bootstrap, SameSeedSameReplicatesOtherSeedOthers) {
  const TaskSamples samples = {{0.1, 0.5, 0.8}, {0.3, 0.9}};
  Rng a = Rng::Stream(3, "s"), b = Rng::Stream(3, "s"), c = Rng::Stream(4, "s");
  const Sample ra = StratifiedBootstrap(samples, MeanOfTaskMeans, 300, a);
  EXPECT_EQ(ra, StratifiedBootstrap(samples, MeanOfTaskMeans, 300, b));
  EXPECT_NE(ra, StratifiedBootstrap(samples, MeanOfTaskMeans, 300, c));
}

TEST(ProbabilityOfImprovement, HandComputedWithTies) {
  // 1 vs {2, 2}: 0 + 0; 2 vs {2, 2}: 1/2 + 1/2; 3 vs {2, 2}: 1 + 1 -> U = 3 of 6 pairs.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({{1, 2, 3}}, {{2, 2}}), 0.5);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({{3, 4}}, {{1, 2}}), 1.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({{1, 2}}, {{3, 4}}), 0.0);
  // Averaged over tasks, each task weighted equally whatever its run counts.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({{1, 2, 3}, {3, 4}}, {{2, 2}, {1, 2}}), 0.75);
  // {0.125, 0.125, 0.25} vs {0.125, 0.125}: four ties (2) and two wins (2) -> 4 / 6.
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement({{0.125, 0.125, 0.25}}, {{0.125, 0.125}}), 4.0 / 6.0);
  // P(X > Y) + P(Y > X) = 1 on every task.
  const TaskSamples x = {{0.2, 0.7, 0.7, 0.1}, {0.5}}, y = {{0.7, 0.3}, {0.5, 0.6, 0.4}};
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(x, y) + ProbabilityOfImprovement(y, x), 1.0);
  EXPECT_DOUBLE_EQ(ProbabilityOfImprovement(x, y), NaivePoi(x, y));
  EXPECT_THROW(ProbabilityOfImprovement({{1}}, {{1}, {2}}), std::invalid_argument);
}

TEST(ProbabilityOfImprovement, BootstrapResamplesEachAlgorithmWithinEachTask) {
  const TaskSamples x = {{0.2, 0.7, 0.9}, {0.5, 0.6}}, y = {{0.4, 0.6}, {0.1, 0.5, 0.8}};
  const int reps = 500;
  Rng rng = Rng::Stream(11, "poi");
  const Sample replicates = ProbabilityOfImprovementBootstrap(x, y, reps, rng);
  Rng same = Rng::Stream(11, "poi");
  const auto draw = [&](const Sample& s) {
    Sample out;
    for (size_t i = 0; i < s.size(); ++i) out.push_back(s[same.UniformInt(0, static_cast<long long>(s.size()))]);
    return out;
  };
  for (int r = 0; r < reps; ++r) {
    TaskSamples rx, ry;
    for (size_t t = 0; t < x.size(); ++t) {
      rx.push_back(draw(x[t]));
      ry.push_back(draw(y[t]));
    }
    EXPECT_DOUBLE_EQ(replicates[r], NaivePoi(rx, ry)) << "replicate " << r;
  }
}

TEST(Smoothing, TrailingMeanAveragesWhatExistsThenTheLastWindow) {
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_EQ(TrailingMean(v, 2), (std::vector<double>{1, 1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(TrailingMean(v, 1), v);
  EXPECT_EQ(TrailingMean(v, 20), (std::vector<double>{1, 1.5, 2, 2.5, 3}));
  EXPECT_DOUBLE_EQ(FinalValue(v, 2), 4.5);
  EXPECT_DOUBLE_EQ(FinalValue(v, 20), 3.0);
  const std::vector<double> noisy = {0.1, 0.7, 0.3, 0.9, 0.2, 0.6, 0.4, 0.8};
  for (int window : {1, 3, 5, 8, 9}) EXPECT_EQ(FinalValue(noisy, window), TrailingMean(noisy, window).back());
  EXPECT_THROW(TrailingMean(v, 0), std::invalid_argument);
  EXPECT_THROW(FinalValue({}, 3), std::invalid_argument);
}

}  // namespace
}  // namespace optionher::report
