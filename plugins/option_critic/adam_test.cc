#include "plugins/option_critic/adam.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

// One step in double precision, the reference's formula.
double ReferenceStep(double g, double lr) {
  const double m = 0.1 * g, v = 0.001 * g * g;
  const double a = lr * std::sqrt(1 - 0.999) / (1 - 0.9);
  return -a * m / (std::sqrt(v) + 1e-5);
}

TEST(FlatAdam, FirstStepMatchesTheHandComputedUpdate) {
  FlatAdam adam(1);
  float theta = 1.0f;
  const float g = 0.5f;
  adam.Step(&theta, &g, 0.1f);
  // m = 0.05, v = 0.00025, a = 0.1·√0.001/0.1; step = −a·m/(√v + 1e−5) ≈ −0.0999368.
  EXPECT_NEAR(theta - 1.0f, ReferenceStep(0.5, 0.1), 1e-6);
  EXPECT_NEAR(theta - 1.0f, -0.0999368, 1e-6);
  EXPECT_EQ(adam.steps(), 1);
}

TEST(FlatAdam, EpsilonIsAddedToTheUncorrectedRootOfV) {
  // For a tiny gradient ε dominates: with ε added to √v (not to √v̂) the first step is
  // lr·√(1−β2)/(1−β1)·m/(√v+ε) ≈ 0.00315·lr; the "ε on √v̂" form would give ≈ 0.0909·lr.
  FlatAdam adam(1);
  float theta = 0.0f;
  const float g = 1e-6f;
  adam.Step(&theta, &g, 1.0f);
  EXPECT_NEAR(theta, ReferenceStep(1e-6, 1.0), 1e-7);
  EXPECT_NEAR(theta, -0.0031523, 1e-6);
  const double torch_form = -1.0 * 1e-6 / (1e-6 + 1e-5);
  EXPECT_GT(std::fabs(theta - torch_form), 0.05);
}

TEST(FlatAdam, ParametersWithoutGradientStillMoveByTheirMomentum) {
  FlatAdam adam(2);
  std::vector<float> theta = {0.0f, 0.0f};
  const std::vector<float> first = {1.0f, 0.0f}, zero = {0.0f, 0.0f};
  adam.Step(theta.data(), first.data(), 1e-3f);
  const float after_first = theta[0];
  adam.Step(theta.data(), zero.data(), 1e-3f);
  EXPECT_LT(theta[0], after_first);  // moved again with a zero gradient
  EXPECT_EQ(theta[1], 0.0f);
  EXPECT_EQ(adam.steps(), 2);
}

TEST(FlatAdam, TheStepSizeIsGivenPerCall) {
  FlatAdam a(1), b(1);
  float ta = 0.0f, tb = 0.0f;
  const float g = 0.3f;
  a.Step(&ta, &g, 1e-4f);
  b.Step(&tb, &g, 2e-4f);
  EXPECT_NEAR(tb, 2 * ta, 1e-9);
}

TEST(FlatAdam, SetStateContinuesExactly) {
  FlatAdam a(3), b(3);
  std::vector<float> ta = {0.1f, -0.2f, 0.3f};
  const std::vector<float> g1 = {0.5f, -1.0f, 0.25f}, g2 = {-0.1f, 0.2f, 0.7f};
  a.Step(ta.data(), g1.data(), 1e-2f);
  b.SetState(a.steps(), a.m().data(), a.v().data());
  std::vector<float> tb = ta;
  a.Step(ta.data(), g2.data(), 1e-2f);
  b.Step(tb.data(), g2.data(), 1e-2f);
  EXPECT_EQ(ta, tb);
}

}  // namespace
}  // namespace optionher::oc
