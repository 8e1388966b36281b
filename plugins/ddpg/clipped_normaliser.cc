#include "plugins/ddpg/clipped_normaliser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace optionher::ddpg {

ClippedNormaliser::ClippedNormaliser(int dim, double eps, double clip, double clip_input)
    : dim_(dim), eps_(eps), clip_(clip), clip_input_(clip_input), sum_(dim, 0.0), sumsq_(dim, 0.0),
      mean_(dim, 0.0), std_(dim, 1.0) {
  if (dim < 0) throw std::logic_error("ClippedNormaliser: negative dimension");
}

double ClippedNormaliser::ClipInput(double x) const { return std::clamp(x, -clip_input_, clip_input_); }

void ClippedNormaliser::Update(const double* rows, int count) {
  for (int r = 0; r < count; ++r) {
    const double* x = rows + static_cast<size_t>(r) * dim_;
    for (int i = 0; i < dim_; ++i) {
      const double v = ClipInput(x[i]);
      sum_[i] += v;
      sumsq_[i] += v * v;
    }
  }
  count_ += count;
  Recompute();
}

void ClippedNormaliser::Recompute() {
  if (count_ <= 0.0) {
    std::fill(mean_.begin(), mean_.end(), 0.0);
    std::fill(std_.begin(), std_.end(), 1.0);
    return;
  }
  for (int i = 0; i < dim_; ++i) {
    mean_[i] = sum_[i] / count_;
    std_[i] = std::sqrt(std::max(eps_ * eps_, sumsq_[i] / count_ - mean_[i] * mean_[i]));
  }
}

void ClippedNormaliser::Normalise(const double* rows, int count, float* out) const {
  for (int r = 0; r < count; ++r) {
    const double* x = rows + static_cast<size_t>(r) * dim_;
    float* z = out + static_cast<size_t>(r) * dim_;
    for (int i = 0; i < dim_; ++i) {
      z[i] = static_cast<float>(std::clamp((ClipInput(x[i]) - mean_[i]) / std_[i], -clip_, clip_));
    }
  }
}

bool ClippedNormaliser::SetState(std::vector<double> sum, std::vector<double> sumsq, double count) {
  if (static_cast<int>(sum.size()) != dim_ || static_cast<int>(sumsq.size()) != dim_ || !(count >= 0.0)) return false;
  sum_ = std::move(sum);
  sumsq_ = std::move(sumsq);
  count_ = count;
  Recompute();
  return true;
}

}  // namespace optionher::ddpg
