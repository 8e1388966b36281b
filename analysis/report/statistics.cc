#include "analysis/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace optionher::report {

double Mean(const Sample& x) {
  if (x.empty()) throw std::invalid_argument("Mean of an empty sample");
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double StdDev(const Sample& x) {
  const double m = Mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(x.size()));
}

double TrimmedMean(Sample x, double fraction) {
  if (x.empty()) throw std::invalid_argument("TrimmedMean of an empty sample");
  if (!(fraction >= 0.0 && fraction < 0.5)) throw std::invalid_argument("TrimmedMean: fraction must be in [0, 0.5)");
  std::sort(x.begin(), x.end());
  const size_t cut = static_cast<size_t>(fraction * static_cast<double>(x.size()));
  double sum = 0.0;
  for (size_t i = cut; i < x.size() - cut; ++i) sum += x[i];
  return sum / static_cast<double>(x.size() - 2 * cut);
}

double InterquartileMean(const TaskSamples& samples) {
  Sample pooled;
  for (const auto& task : samples) pooled.insert(pooled.end(), task.begin(), task.end());
  return TrimmedMean(std::move(pooled), 0.25);
}

double MeanOfTaskMeans(const TaskSamples& samples) {
  Sample means;
  for (const auto& task : samples) means.push_back(Mean(task));
  return Mean(means);
}

double Quantile(Sample x, double q) {
  if (x.empty()) throw std::invalid_argument("Quantile of an empty sample");
  std::sort(x.begin(), x.end());
  const double h = static_cast<double>(x.size() - 1) * q;
  const size_t below = static_cast<size_t>(std::floor(h));
  if (below + 1 >= x.size()) return x.back();
  return x[below] + (h - static_cast<double>(below)) * (x[below + 1] - x[below]);
}

Interval PercentileInterval(const Sample& replicates, double percent) {
  const double tail = (100.0 - percent) / 2.0;
  return {Quantile(replicates, tail / 100.0), Quantile(replicates, (100.0 - tail) / 100.0)};
}

namespace {

// Fills `out` (shaped like `samples`) with one stratified resample.
void Resample(const TaskSamples& samples, Rng& rng, TaskSamples& out) {
  for (size_t t = 0; t < samples.size(); ++t) {
    const long long n = static_cast<long long>(samples[t].size());
    for (long long i = 0; i < n; ++i) out[t][i] = samples[t][rng.UniformInt(0, n)];
  }
}

void CheckNonEmpty(const TaskSamples& samples, const char* what) {
  if (samples.empty()) throw std::invalid_argument(std::string(what) + ": no tasks");
  for (const auto& task : samples) {
    if (task.empty()) throw std::invalid_argument(std::string(what) + ": a task has no runs");
  }
}

}  // namespace

Sample StratifiedBootstrap(const TaskSamples& samples, const Statistic& statistic, int reps, Rng& rng) {
  CheckNonEmpty(samples, "StratifiedBootstrap");
  TaskSamples resampled = samples;
  Sample replicates;
  replicates.reserve(static_cast<size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    Resample(samples, rng, resampled);
    replicates.push_back(statistic(resampled));
  }
  return replicates;
}

double ProbabilityOfImprovement(const TaskSamples& x, const TaskSamples& y) {
  CheckNonEmpty(x, "ProbabilityOfImprovement");
  CheckNonEmpty(y, "ProbabilityOfImprovement");
  if (x.size() != y.size()) throw std::invalid_argument("ProbabilityOfImprovement: task counts differ");
  double sum = 0.0;
  for (size_t t = 0; t < x.size(); ++t) {
    double u = 0.0;
    for (double a : x[t]) {
      for (double b : y[t]) u += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
    }
    sum += u / static_cast<double>(x[t].size() * y[t].size());
  }
  return sum / static_cast<double>(x.size());
}

Sample ProbabilityOfImprovementBootstrap(const TaskSamples& x, const TaskSamples& y, int reps, Rng& rng) {
  CheckNonEmpty(x, "ProbabilityOfImprovementBootstrap");
  CheckNonEmpty(y, "ProbabilityOfImprovementBootstrap");
  if (x.size() != y.size()) throw std::invalid_argument("ProbabilityOfImprovementBootstrap: task counts differ");
  TaskSamples rx = x, ry = y;
  Sample replicates;
  replicates.reserve(static_cast<size_t>(reps));
  for (int r = 0; r < reps; ++r) {
    // Interleaved per task (x then y), as the header documents.
    for (size_t t = 0; t < x.size(); ++t) {
      const long long nx = static_cast<long long>(x[t].size()), ny = static_cast<long long>(y[t].size());
      for (long long i = 0; i < nx; ++i) rx[t][i] = x[t][rng.UniformInt(0, nx)];
      for (long long i = 0; i < ny; ++i) ry[t][i] = y[t][rng.UniformInt(0, ny)];
    }
    replicates.push_back(ProbabilityOfImprovement(rx, ry));
  }
  return replicates;
}

}  // namespace optionher::report
