#include "plugins/ddpg/losses.h"

#include <torch/nn/module.h>

#include <gtest/gtest.h>

#include "plugins/ddpg/networks.h"

namespace optionher::ddpg {
namespace {

TEST(CriticTarget, IsClippedToTheRangeOfReturnsOfNonPositiveRewards) {
  const double gamma = 0.98, clip = 1.0 / (1.0 - gamma);
  const torch::Tensor r = torch::tensor({{-1.0f}, {0.0f}, {-1.0f}, {-1.0f}});
  const torch::Tensor boot = torch::tensor({{1.0f}, {1.0f}, {1.0f}, {0.0f}});
  const torch::Tensor q_next = torch::tensor({{-10.0f}, {3.0f}, {-1000.0f}, {-1000.0f}});
  const torch::Tensor y = CriticTarget(r, boot, q_next, gamma, true, clip);
  EXPECT_NEAR(y[0].item<float>(), -1.0 - 0.98 * 10.0, 1e-5);
  EXPECT_EQ(y[1].item<float>(), 0.0f);                       // a positive target is cut to 0
  EXPECT_NEAR(y[2].item<float>(), -clip, 1e-4);              // and one below −1/(1−γ) to −50
  EXPECT_EQ(y[3].item<float>(), -1.0f);                      // no bootstrap after a terminal step
  EXPECT_FALSE(y.requires_grad());
  const torch::Tensor unclipped = CriticTarget(r, boot, q_next, gamma, false, clip);
  EXPECT_NEAR(unclipped[1].item<float>(), 0.98 * 3.0, 1e-5);
  EXPECT_NEAR(unclipped[2].item<float>(), -1.0 - 980.0, 1e-3);
}

TEST(ActorLoss, PenalisesTheSquaredScaledActions) {
  const torch::Tensor q_pi = torch::tensor({{-2.0f}, {-4.0f}});
  const torch::Tensor pi = torch::tensor({{0.5f, -1.0f}, {0.0f, 1.0f}});
  // −mean Q + l2 · mean (π/max_u)² = 3 + 1.0 · (0.25 + 1 + 0 + 1) / 4
  EXPECT_NEAR(ActorLoss(q_pi, pi, 1.0, 1.0).item<float>(), 3.0 + 2.25 / 4.0, 1e-6);
  EXPECT_NEAR(ActorLoss(q_pi, pi, 1.0, 2.0).item<float>(), 3.0 + 2.25 / 16.0, 1e-6);
  EXPECT_NEAR(CriticLoss(q_pi, torch::zeros({2, 1})).item<float>(), (4.0 + 16.0) / 2.0, 1e-6);
}

TEST(PolyakUpdate, MovesTargetsByOneMinusPolyakTowardsTheSource) {
  Rng rng(1);
  Actor source(5, 2, 4, 2, 1.0), target(5, 2, 4, 2, 1.0);
  source->Initialise(rng);
  target->Initialise(rng);
  std::vector<torch::Tensor> before;
  for (const torch::Tensor& p : target->parameters()) before.push_back(p.clone());
  PolyakUpdate(*target, *source, 0.95);
  const auto after = target->parameters(), from = source->parameters();
  for (size_t i = 0; i < after.size(); ++i) {
    EXPECT_TRUE(torch::allclose(after[i], 0.95 * before[i] + 0.05 * from[i], 1e-6, 1e-7)) << "parameter " << i;
  }
  CopyParameters(*target, *source);
  for (size_t i = 0; i < after.size(); ++i) EXPECT_TRUE(torch::equal(target->parameters()[i], from[i]));
}

TEST(Networks, StartXavierUniformFromTheRunSeedWithZeroBiases) {
  Rng a(7), b(7), c(8);
  Critic x(6, 2, 16, 3, 1.0), y(6, 2, 16, 3, 1.0), z(6, 2, 16, 3, 1.0);
  x->Initialise(a);
  y->Initialise(b);
  z->Initialise(c);
  const auto px = x->parameters(), py = y->parameters(), pz = z->parameters();
  ASSERT_EQ(px.size(), 8u);  // 4 linear layers
  bool differs = false;
  for (size_t i = 0; i < px.size(); ++i) {
    EXPECT_TRUE(torch::equal(px[i], py[i]));
    differs = differs || !torch::equal(px[i], pz[i]);
    if (px[i].dim() == 1) {
      EXPECT_EQ(px[i].abs().max().item<float>(), 0.0f);
    } else {
      const double bound = std::sqrt(6.0 / (px[i].size(0) + px[i].size(1)));
      EXPECT_LE(px[i].abs().max().item<float>(), bound);
      EXPECT_GT(px[i].abs().max().item<float>(), 0.5 * bound);
    }
  }
  EXPECT_TRUE(differs);
  // The first layer sees (o, g) and u: 6 + 2 inputs.
  EXPECT_EQ(px[0].size(1), 8);
  const torch::Tensor q = x->forward(torch::zeros({3, 6}), torch::zeros({3, 2}));
  EXPECT_EQ(q.size(0), 3);
  EXPECT_EQ(q.size(1), 1);
}

}  // namespace
}  // namespace optionher::ddpg
