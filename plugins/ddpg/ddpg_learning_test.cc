// Learning test (ctest label "learning"): DDPG with and without hindsight on bit flipping, where
// the actor's continuous action flips the bit at its argmax. HER solves it from the sparse
// reward; plain DDPG sees almost only −1 and stays near the random policy.
#include <algorithm>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/algorithm.h"
#include "core/manifest.h"
#include "core/runner.h"

namespace optionher::ddpg {
namespace {

constexpr int kBits = 8;

// The best deterministic-evaluation success (eval_success_paper) seen within `iterations`,
// stopping early once it reaches `stop_at`.
double BestEvalSuccess(const Json& manifest, long long seed, int iterations, double stop_at) {
  std::unique_ptr<Algorithm> learner = BuildAlgorithm(ResolveManifest(manifest), seed);
  double best = 0.0;
  for (int i = 0; i < iterations; ++i) {
    const Json m = learner->Iterate();
    if (m.contains("eval_success_paper")) best = std::max(best, m["eval_success_paper"].get<double>());
    if (best >= stop_at) break;
  }
  return best;
}

// baselines' learner with smaller networks and fewer, smaller minibatches (2 × 64 units, 10
// steps of 64 rows per cycle), so an iteration (10 cycles, ≈ 160 env steps) takes well under a
// second. The training success stays near 0.7 even once the task is solved: with random_eps 0.3
// about one step in three of an 8-step episode is random. The evaluation plays without noise.
Json BitFlippingManifest(bool her) {
  Json m = {{"name", "bits"},
            {"env", {{"name", "BitFlipping"}, {"n", kBits}}},
            {"algorithm",
             {{"name", "ddpg"}, {"hidden", 64}, {"layers", 2}, {"minibatch", 64}, {"batches_per_cycle", 10}}},
            {"run", {{"eval_every", 10}, {"eval_episodes", 20}}}};
  if (her) {
    m["wrappers"] = Json::array({{{"name", "her"}}});
    m["relabel"] = {{"name", "future"}};
  }
  return m;
}

// DDPG+HER evaluates at 1.0 from iteration 60 with seed 0 (0.75 at 40); plain DDPG stays at
// 0–0.05 over 80 iterations. Seeds are fixed in advance: the test takes the first that learns, so
// it fails only when none does.
TEST(DdpgLearning, HerSolvesBitFlippingAndPlainDdpgDoesNot) {
  double best = 0.0;
  for (long long seed : {0, 1, 2}) {
    best = std::max(best, BestEvalSuccess(BitFlippingManifest(true), seed, 100, 0.9));
    if (best >= 0.9) break;
  }
  EXPECT_GE(best, 0.9) << "DDPG+HER never solved " << kBits << "-bit flipping within 100 iterations";
  const double plain = BestEvalSuccess(BitFlippingManifest(false), 0, 80, 0.3);
  EXPECT_LT(plain, 0.3) << "plain DDPG learned " << kBits << "-bit flipping from the sparse reward";
}

}  // namespace
}  // namespace optionher::ddpg
