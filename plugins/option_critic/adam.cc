#include "plugins/option_critic/adam.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace optionher::oc {

FlatAdam::FlatAdam(std::size_t size, double beta1, double beta2, double epsilon)
    : beta1_(beta1), beta2_(beta2), epsilon_(epsilon), m_(size, 0.0f), v_(size, 0.0f) {}

void FlatAdam::Step(float* params, const float* grad, float lr) {
  ++t_;
  // Scalars are float64 in the reference and meet the float32 vectors as float32.
  const double t = static_cast<double>(t_);
  const float a = static_cast<float>(lr * std::sqrt(1.0 - std::pow(beta2_, t)) / (1.0 - std::pow(beta1_, t)));
  const float b1 = static_cast<float>(beta1_), c1 = static_cast<float>(1.0 - beta1_);
  const float b2 = static_cast<float>(beta2_), c2 = static_cast<float>(1.0 - beta2_);
  const float eps = static_cast<float>(epsilon_);
  // Eigen's array expressions vectorise the square root and division, which a plain loop over
  // std::sqrt does not (errno semantics).
  using Array = Eigen::Map<Eigen::ArrayXf>;
  const Eigen::Index n = static_cast<Eigen::Index>(m_.size());
  Array m(m_.data(), n), v(v_.data(), n), theta(params, n);
  const Eigen::Map<const Eigen::ArrayXf> g(grad, n);
  m = b1 * m + c1 * g;
  v = b2 * v + c2 * g.square();
  theta += (-a * m) / (v.sqrt() + eps);
}

void FlatAdam::SetState(int64_t steps, const float* m, const float* v) {
  t_ = steps;
  std::copy(m, m + m_.size(), m_.begin());
  std::copy(v, v + v_.size(), v_.begin());
}

}  // namespace optionher::oc
