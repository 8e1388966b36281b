// The statistics behind `optionher report`, following rliable's definitions (docs/REPORTS.md):
// interquartile mean, stratified bootstrap with percentile intervals, probability of improvement.
//
// Scores are grouped by task: a TaskSamples holds one vector of run scores per task. Bootstraps
// draw from an Rng the caller seeds, in a documented order, so every interval is reproducible
// from (seed, reps) alone.
#pragma once

#include <functional>
#include <vector>

#include "core/rng.h"

namespace optionher::report {

using Sample = std::vector<double>;
using TaskSamples = std::vector<Sample>;  // one sample of run scores per task

double Mean(const Sample& x);
// Standard deviation dividing by n (numpy's default, used for the paper's bands); 0 for one value.
double StdDev(const Sample& x);

// Mean after dropping int(fraction * n) values from each end of the sorted sample (scipy's
// trim_mean). Requires a non-empty sample and 0 <= fraction < 0.5.
double TrimmedMean(Sample x, double fraction);
// 25 % trimmed mean of every score of every task pooled (rliable's IQM).
double InterquartileMean(const TaskSamples& samples);
// Mean over tasks of each task's mean (rliable's "mean" aggregate).
double MeanOfTaskMeans(const TaskSamples& samples);

// The q-quantile (0 <= q <= 1) by linear interpolation between order statistics, numpy's default:
// h = (n - 1) q, value = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
double Quantile(Sample x, double q);

struct Interval {
  double low = 0.0;
  double high = 0.0;
};
// The central `percent` % interval of bootstrap replicates (percentile method). Percent, as
// numpy takes it, so that 95 gives exactly the 2.5 and 97.5 percentiles.
Interval PercentileInterval(const Sample& replicates, double percent);

using Statistic = std::function<double(const TaskSamples&)>;

// Stratified bootstrap: each of `reps` replicates resamples every task's runs with replacement,
// independently within the task, and evaluates `statistic` on the result. Draw order: for each
// replicate, for each task t in order, n_t indices rng.UniformInt(0, n_t).
Sample StratifiedBootstrap(const TaskSamples& samples, const Statistic& statistic, int reps, Rng& rng);

// P(X > Y): for each task, the Mann–Whitney U statistic of x over y divided by n_x n_y (a tie
// counts 1/2), averaged over tasks. x[t] and y[t] are the two algorithms' runs on task t.
double ProbabilityOfImprovement(const TaskSamples& x, const TaskSamples& y);

// Bootstrap of P(X > Y) resampling x's and y's runs independently within each task. Draw order:
// for each replicate, for each task t, n_x[t] indices for x, then n_y[t] indices for y.
Sample ProbabilityOfImprovementBootstrap(const TaskSamples& x, const TaskSamples& y, int reps, Rng& rng);

}  // namespace optionher::report
