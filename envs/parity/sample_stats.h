// The sample statistics of the parity probes, with the sampling errors the parity test allows
// for when it runs with cut episode counts.
#pragma once

#include <vector>

namespace optionher::parity {

// Mean and standard deviation of a stream of values (Welford; sample std with n − 1).
class RunningMoments {
 public:
  void Add(double x);
  long long count() const { return count_; }
  double mean() const { return mean_; }
  double stddev() const;  // 0 for fewer than two values

 private:
  long long count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
};

double Mean(const std::vector<double>& values);  // 0 for an empty sample

// The p-quantile (0 ≤ p ≤ 1) with linear interpolation between order statistics (numpy's
// default). Throws std::invalid_argument on an empty sample or p outside [0, 1].
double Quantile(std::vector<double> values, double p);

// Standard error of the p-quantile from the order statistics: the binomial spread of the rank,
// sqrt(p (1 − p) / n), mapped through the empirical quantile function, (Q(p + s) − Q(p − s)) / 2.
double QuantileStandardError(const std::vector<double>& values, double p);

// Binomial standard error of a fraction of `hits` in n trials, with the rule-of-succession
// estimate (hits + 1) / (n + 2) so that 0 of n still has a sampling error.
double FractionStandardError(long long hits, long long n);

}  // namespace optionher::parity
