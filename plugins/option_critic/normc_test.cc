#include "plugins/option_critic/normc.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

double Norm(const std::vector<float>& v, size_t start, size_t count, size_t stride) {
  double s = 0.0;
  for (size_t i = 0; i < count; ++i) s += double(v[start + i * stride]) * v[start + i * stride];
  return std::sqrt(s);
}

TEST(Normc, RescalesTheDrawsOfADenseWeightPerColumn) {
  // [in = 2, out = 1]: the two draws, in order, rescaled to norm 0.5.
  Rng rng(7), copy(7);
  std::vector<float> w(2);
  NormcInit({2, 1}, 0.5f, true, rng, w.data());
  const double a = static_cast<float>(copy.Normal()), b = static_cast<float>(copy.Normal());
  const double norm = std::sqrt(a * a + b * b);
  EXPECT_NEAR(w[0], 0.5 * a / norm, 1e-7);
  EXPECT_NEAR(w[1], 0.5 * b / norm, 1e-7);
}

TEST(Normc, EveryOutputColumnOfADenseWeightHasNormStd) {
  Rng rng(1);
  const int in = 31, out = 64;
  std::vector<float> w(in * out);
  NormcInit({in, out}, 1.0f, true, rng, w.data());
  for (int c = 0; c < out; ++c) EXPECT_NEAR(Norm(w, c, in, out), 1.0, 1e-5);
}

TEST(Normc, PerOptionHeadsAreNormalisedAcrossTheOptionAxis) {
  // [O, in, out]: every (in, out) entry's vector over the O options has norm std, so entries are
  // about std/√O in size — not std/√in.
  Rng rng(2);
  const int options = 2, in = 64, out = 4;
  std::vector<float> w(options * in * out);
  NormcInit({options, in, out}, 0.01f, true, rng, w.data());
  double mean_abs = 0.0;
  for (int e = 0; e < in * out; ++e) EXPECT_NEAR(Norm(w, e, options, in * out), 0.01, 1e-7);
  for (float x : w) mean_abs += std::fabs(x);
  mean_abs /= w.size();
  // E|w| for a coordinate of a random unit vector in 2-D scaled by 0.01 is 0.01·2/π ≈ 0.0064.
  EXPECT_NEAR(mean_abs, 0.01 * 2 / M_PI, 0.0008);
}

TEST(Normc, WithoutTheOptionAxisQuirkEachOptionsColumnsHaveNormStd) {
  Rng rng(3);
  const int options = 3, in = 64, out = 4;
  std::vector<float> w(options * in * out);
  NormcInit({options, in, out}, 1.0f, false, rng, w.data());
  for (int o = 0; o < options; ++o) {
    for (int c = 0; c < out; ++c) EXPECT_NEAR(Norm(w, o * in * out + c, in, out), 1.0, 1e-5);
  }
}

}  // namespace
}  // namespace optionher::oc
