// Running mean / standard deviation of the network inputs, as the reference's observation
// filter: float64 sums that start at sum = 0, sumsq = 0.01, count = 0.01, so μ = 0 and σ = 1
// before any data; σ = sqrt(max(E[x²] − μ², 0.01)) ≥ 0.1; inputs become clip((x − μ)/σ, ±5).
#pragma once

#include <vector>

namespace optionher::oc {

class RunningNormaliser {
 public:
  explicit RunningNormaliser(int dim);

  int dim() const { return dim_; }
  // Adds `count` rows of `dim` values (row-major).
  void Update(const double* rows, int count);
  // z (dim × count, column-major = row-major rows of floats) = clip((x − μ)/σ, −5, 5).
  void Normalise(const double* rows, int count, float* z) const;

  // μ and σ as float32, the precision the network sees them in.
  const std::vector<float>& mean() const { return mean_; }
  const std::vector<float>& std() const { return std_; }

  const std::vector<double>& sum() const { return sum_; }
  const std::vector<double>& sumsq() const { return sumsq_; }
  double count() const { return count_; }
  void SetState(std::vector<double> sum, std::vector<double> sumsq, double count);

 private:
  void Refresh();

  int dim_;
  std::vector<double> sum_, sumsq_;
  double count_;
  std::vector<float> mean_, std_;
};

}  // namespace optionher::oc
