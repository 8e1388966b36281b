// Learning test (ctest label "learning"): DDPG with and without hindsight on bit flipping, where
// the actor's continuous action flips the bit at its argmax. HER solves it from the sparse
// reward; plain DDPG sees almost only −1 and stays near the random policy.
#include <algorithm>
#include <memory>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "core/algorithm.h"
#include "core/manifest.h"
#include "core/runner.h"

namespace optionher::ddpg {
namespace {

constexpr int kBits = 8;

// The best trailing mean of the training success over `window` iterations, stopping early once it
// reaches `stop_at`.
double BestTrailingSuccess(const Json& manifest, long long seed, int iterations, int window, double stop_at) {
  std::unique_ptr<Algorithm> learner = BuildAlgorithm(ResolveManifest(manifest), seed);
  std::vector<double> values;
  double best = 0.0;
  for (int i = 0; i < iterations; ++i) {
    values.push_back(learner->Iterate().value("success_paper", 0.0));
    const size_t n = std::min<size_t>(values.size(), window);
    best = std::max(best, std::accumulate(values.end() - n, values.end(), 0.0) / n);
    if (best >= stop_at) break;
  }
  return best;
}

Json BitFlippingManifest(bool her) {
  Json m = {{"name", "bits"},
            {"env", {{"name", "BitFlipping"}, {"n", kBits}}},
            {"algorithm", {{"name", "ddpg"}, {"cycles_per_iteration", 10}}}};
  if (her) {
    m["wrappers"] = Json::array({{{"name", "her"}}});
    m["relabel"] = {{"name", "future"}};
  }
  return m;
}

// Seeds fixed in advance: the test takes the first that learns, so it fails only when none does.
TEST(DdpgLearning, HerSolvesBitFlippingAndPlainDdpgDoesNot) {
  double best = 0.0;
  for (long long seed : {0, 1, 2}) {
    best = std::max(best, BestTrailingSuccess(BitFlippingManifest(true), seed, 60, 5, 0.9));
    if (best >= 0.9) break;
  }
  EXPECT_GE(best, 0.9) << "DDPG+HER never solved " << kBits << "-bit flipping";
  const double plain = BestTrailingSuccess(BitFlippingManifest(false), 0, 60, 5, 0.3);
  EXPECT_LT(plain, 0.3) << "plain DDPG learned " << kBits << "-bit flipping from the sparse reward";
}

}  // namespace
}  // namespace optionher::ddpg
