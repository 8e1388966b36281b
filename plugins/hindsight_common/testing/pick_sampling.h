// Test helpers for relabel strategies: empirical distributions of many picks, compared with exact
// probabilities by their mean and by Pearson's chi-square statistic.
#pragma once

#include <cmath>
#include <vector>

#include "core/hindsight.h"
#include "core/rng.h"

namespace optionher::testing {

struct PickCounts {
  std::vector<long long> goal;    // goal[s] = how often goal_step was s
  std::vector<long long> object;  // object[s] = how often object_step was s
};

inline PickCounts SamplePicks(const RelabelStrategy& strategy, int t, int length, int draws, uint64_t seed) {
  Rng rng(seed);
  PickCounts counts{std::vector<long long>(length, 0), std::vector<long long>(length, 0)};
  for (int i = 0; i < draws; ++i) {
    const GoalPick pick = strategy.Pick(t, length, rng);
    ++counts.goal.at(pick.goal_step);
    ++counts.object.at(pick.object_step);
  }
  return counts;
}

inline double MeanIndex(const std::vector<long long>& counts) {
  double sum = 0.0, total = 0.0;
  for (size_t s = 0; s < counts.size(); ++s) {
    sum += static_cast<double>(s) * counts[s];
    total += counts[s];
  }
  return sum / total;
}

inline double MeanIndex(const std::vector<double>& pmf) {
  double sum = 0.0;
  for (size_t s = 0; s < pmf.size(); ++s) sum += s * pmf[s];
  return sum;
}

// Pearson's statistic over the bins with positive probability; a count in a zero-probability bin
// makes it infinite.
inline double ChiSquare(const std::vector<long long>& counts, const std::vector<double>& pmf) {
  double total = 0.0;
  for (long long c : counts) total += c;
  double chi2 = 0.0;
  for (size_t s = 0; s < counts.size(); ++s) {
    if (pmf[s] == 0.0) {
      if (counts[s] > 0) return INFINITY;
      continue;
    }
    const double expected = total * pmf[s];
    chi2 += (counts[s] - expected) * (counts[s] - expected) / expected;
  }
  return chi2;
}

// A bound the statistic of a correct sampler stays under: mean df plus six standard deviations.
inline double ChiSquareBound(const std::vector<double>& pmf) {
  int bins = 0;
  for (double p : pmf) bins += p > 0.0;
  const double df = bins - 1;
  return df + 6.0 * std::sqrt(2.0 * df);
}

// Uniform probabilities over {lo..hi} inside `length` bins.
inline std::vector<double> UniformPmf(int lo, int hi, int length) {
  std::vector<double> pmf(length, 0.0);
  for (int s = lo; s <= hi; ++s) pmf[s] = 1.0 / (hi - lo + 1);
  return pmf;
}

}  // namespace optionher::testing
