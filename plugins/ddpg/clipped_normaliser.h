// Running mean/std normaliser of observations or goals, as baselines' her/normalizer.py applies it:
// inputs are first clipped to [-clip_obs, clip_obs], statistics are plain sums over every value
// seen, std = sqrt(max(eps^2, E[x^2] - E[x]^2)), and normalised values are clipped to
// [-clip, clip]. Before the first update it is the identity (mean 0, std 1) up to the clips.
// LibTorch-free; statistics in double precision.
#pragma once

#include <vector>

namespace optionher::ddpg {

class ClippedNormaliser {
 public:
  ClippedNormaliser(int dim, double eps, double clip, double clip_input);

  int dim() const { return dim_; }
  // Adds `count` rows of `dim` values (clipped to ±clip_input first) to the statistics.
  void Update(const double* rows, int count);
  // out[i] = clip((clip_input(x[i]) - mean) / std, ±clip), `count` rows.
  void Normalise(const double* rows, int count, float* out) const;

  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& stddev() const { return std_; }

  // Checkpointing: the sums and the count (mean and std follow from them).
  const std::vector<double>& sum() const { return sum_; }
  const std::vector<double>& sumsq() const { return sumsq_; }
  double count() const { return count_; }
  // Returns false (and changes nothing) when the sizes do not fit or the count is negative.
  bool SetState(std::vector<double> sum, std::vector<double> sumsq, double count);

 private:
  double ClipInput(double x) const;
  void Recompute();

  int dim_;
  double eps_, clip_, clip_input_;
  std::vector<double> sum_, sumsq_, mean_, std_;
  double count_ = 0.0;
};

}  // namespace optionher::ddpg
