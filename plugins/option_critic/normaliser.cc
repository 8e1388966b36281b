#include "plugins/option_critic/normaliser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace optionher::oc {

namespace {
constexpr double kInitialSumSq = 1e-2;
constexpr double kInitialCount = 1e-2;
constexpr float kMinVariance = 1e-2f;
constexpr float kClip = 5.0f;
}  // namespace

RunningNormaliser::RunningNormaliser(int dim)
    : dim_(dim), sum_(dim, 0.0), sumsq_(dim, kInitialSumSq), count_(kInitialCount), mean_(dim), std_(dim) {
  Refresh();
}

void RunningNormaliser::Update(const double* rows, int count) {
  for (int i = 0; i < count; ++i) {
    const double* x = rows + static_cast<size_t>(i) * dim_;
    for (int d = 0; d < dim_; ++d) {
      sum_[d] += x[d];
      sumsq_[d] += x[d] * x[d];
    }
  }
  count_ += count;
  Refresh();
}

// The reference forms μ = sum/count in float64, casts it to float32, and takes
// σ = sqrt(max(float32(sumsq/count) − μ², 0.01)) in float32.
void RunningNormaliser::Refresh() {
  for (int d = 0; d < dim_; ++d) {
    mean_[d] = static_cast<float>(sum_[d] / count_);
    const float second_moment = static_cast<float>(sumsq_[d] / count_);
    std_[d] = std::sqrt(std::max(second_moment - mean_[d] * mean_[d], kMinVariance));
  }
}

void RunningNormaliser::Normalise(const double* rows, int count, float* z) const {
  for (int i = 0; i < count; ++i) {
    const double* x = rows + static_cast<size_t>(i) * dim_;
    float* out = z + static_cast<size_t>(i) * dim_;
    for (int d = 0; d < dim_; ++d) {
      out[d] = std::clamp((static_cast<float>(x[d]) - mean_[d]) / std_[d], -kClip, kClip);
    }
  }
}

void RunningNormaliser::SetState(std::vector<double> sum, std::vector<double> sumsq, double count) {
  if (static_cast<int>(sum.size()) != dim_ || static_cast<int>(sumsq.size()) != dim_) {
    throw std::invalid_argument("RunningNormaliser::SetState: wrong dimension");
  }
  sum_ = std::move(sum);
  sumsq_ = std::move(sumsq);
  count_ = count;
  Refresh();
}

}  // namespace optionher::oc
