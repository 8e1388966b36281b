// Adam over one flat parameter vector, in the reference's form (baselines' MpiAdam):
//   t ← t + 1;  m ← β1 m + (1 − β1) g;  v ← β2 v + (1 − β2) g²
//   θ ← θ − lr · √(1 − β2^t)/(1 − β1^t) · m / (√v + ε)
// ε is added to √v, not to the bias-corrected √v̂ ("ε-hat"), and lr is given per call so one
// optimiser can serve losses with different step sizes. Every call advances t and decays the
// moments of *all* parameters: parameters a loss does not touch still move by their momentum.
#pragma once

#include <cstddef>
#include <cstdint>

#include "plugins/option_critic/aligned_vector.h"

namespace optionher::oc {

class FlatAdam {
 public:
  explicit FlatAdam(std::size_t size, double beta1 = 0.9, double beta2 = 0.999, double epsilon = 1e-5);

  void Step(float* params, const float* grad, float lr);

  std::size_t size() const { return m_.size(); }
  int64_t steps() const { return t_; }
  const AlignedVector<float>& m() const { return m_; }
  const AlignedVector<float>& v() const { return v_; }
  void SetState(int64_t steps, const float* m, const float* v);

 private:
  double beta1_, beta2_, epsilon_;
  int64_t t_ = 0;
  AlignedVector<float> m_, v_;
};

}  // namespace optionher::oc
