#include "envs/parity/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace optionher::parity {

void RunningMoments::Add(double x) {
  ++count_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (x - mean_);
}

double RunningMoments::stddev() const {
  return count_ < 2 ? 0.0 : std::sqrt(m2_ / static_cast<double>(count_ - 1));
}

double Mean(const std::vector<double>& values) {
  if (values.empty()) return 0.0;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

namespace {

double SortedQuantile(const std::vector<double>& sorted, double p) {
  const double rank = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double w = rank - static_cast<double>(below);
  return sorted[below] + w * (sorted[above] - sorted[below]);
}

}  // namespace

double Quantile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("Quantile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("Quantile: p must lie in [0, 1]");
  std::sort(values.begin(), values.end());
  return SortedQuantile(values, p);
}

double QuantileStandardError(const std::vector<double>& values, double p) {
  if (values.size() < 2) return 0.0;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double s = std::sqrt(p * (1.0 - p) / static_cast<double>(sorted.size()));
  const double lo = SortedQuantile(sorted, std::max(0.0, p - s));
  const double hi = SortedQuantile(sorted, std::min(1.0, p + s));
  return 0.5 * (hi - lo);
}

double FractionStandardError(long long hits, long long n) {
  if (n <= 0) return 0.0;
  const double p = (static_cast<double>(hits) + 1.0) / (static_cast<double>(n) + 2.0);
  return std::sqrt(p * (1.0 - p) / static_cast<double>(n));
}

}  // namespace optionher::parity
