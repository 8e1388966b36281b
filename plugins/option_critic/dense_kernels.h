// Eigen building blocks shared by the inference and training kernels. Internal to the
// option-critic sources: it is the only header that includes Eigen, and every file including it
// is compiled with the same vectorisation flags (see CMakeLists.txt).
//
// Batches are features × samples, column-major (sample j's features are contiguous, i.e. a
// row-major [samples, features] array). A row-major [in, out] weight block is read as the
// column-major (out × in) matrix W^T, so a layer is `W * x + b`.
#pragma once

#include <Eigen/Core>

#include "plugins/option_critic/parameter_layout.h"

namespace optionher::oc::kernels {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;
using RowVector = Eigen::Matrix<float, 1, Eigen::Dynamic>;
using ConstMatrixMap = Eigen::Map<const Matrix>;
using MatrixMap = Eigen::Map<Matrix>;
using ConstVectorMap = Eigen::Map<const Vector>;
using VectorMap = Eigen::Map<Vector>;

struct TrunkActivations {
  Matrix h1, h2;  // hidden × samples, after tanh
};

// h1 = tanh(W1 x + b1), h2 = tanh(W2 h1 + b2).
template <class Input>
void TrunkForward(const ParameterLayout& layout, const float* params, Trunk trunk, const Input& x,
                  TrunkActivations* act) {
  const TrunkOffsets& o = layout.trunk(trunk);
  const int in = layout.shape().input, h = layout.shape().hidden;
  act->h1.noalias() = ConstMatrixMap(params + o.w1, h, in) * x;
  act->h1.colwise() += ConstVectorMap(params + o.b1, h);
  act->h1 = act->h1.array().tanh();
  act->h2.noalias() = ConstMatrixMap(params + o.w2, h, h) * act->h1;
  act->h2.colwise() += ConstVectorMap(params + o.b2, h);
  act->h2 = act->h2.array().tanh();
}

// Back-propagates dL/dh2 (overwritten as scratch) through the trunk and adds the weight and
// bias gradients into `grad` (the full flat gradient). The input gets no gradient.
template <class Input>
void TrunkBackward(const ParameterLayout& layout, const float* params, Trunk trunk, const Input& x,
                   const TrunkActivations& act, Matrix* d_h2, Matrix* scratch, float* grad) {
  const TrunkOffsets& o = layout.trunk(trunk);
  const int in = layout.shape().input, h = layout.shape().hidden;
  Matrix& d_pre2 = *d_h2;
  d_pre2.array() *= 1.0f - act.h2.array().square();
  MatrixMap(grad + o.w2, h, h).noalias() += d_pre2 * act.h1.transpose();
  VectorMap(grad + o.b2, h) += d_pre2.rowwise().sum();
  Matrix& d_pre1 = *scratch;
  d_pre1.noalias() = ConstMatrixMap(params + o.w2, h, h).transpose() * d_pre2;
  d_pre1.array() *= 1.0f - act.h1.array().square();
  MatrixMap(grad + o.w1, h, in).noalias() += d_pre1 * x.transpose();
  VectorMap(grad + o.b1, h) += d_pre1.rowwise().sum();
}

inline float Sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

}  // namespace optionher::oc::kernels
