// The policy probe on the toy push env: the same seed gives the same episodes on separate envs,
// and what it counts agrees with what the toy's physics can do.
#include "plugins/option_critic/policy_probe.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "plugins/option_critic/testing/toy_push_env.h"

namespace optionher::oc {
namespace {

using optionher::testing::ToyPushEnv;
using optionher::testing::ToyPushSettings;

struct Policy {
  OptionCriticNetwork net{NetworkShape{15, 8, 2, 3}};
  RunningNormaliser normaliser{15};

  explicit Policy(bool still) {
    Rng init(5);
    net.Initialise(init, true);
    // All zeros: mean action 0, log-std 0 (noise of std 1), uniform option probabilities.
    if (still) std::fill(net.params(), net.params() + net.size(), 0.0f);
  }
  PolicyView view() const { return PolicyView{&net, &normaliser, false}; }
};

bool Same(const ProbedEpisode& a, const ProbedEpisode& b) {
  return a.success_paper == b.success_paper && a.steps == b.steps && a.option_steps == b.option_steps &&
         a.moved == b.moved && a.hit_steps == b.hit_steps && a.closest == b.closest &&
         a.mean_distance == b.mean_distance && a.displacement == b.displacement && a.grip_mean == b.grip_mean &&
         a.grip_end == b.grip_end;
}

TEST(PolicyProbe, TheSameSeedGivesTheSameEpisodesOnSeparateEnvs) {
  const Policy policy(false);
  for (bool greedy : {false, true}) {
    ToyPushEnv first(ToyPushSettings{true, 20, 0.15}), second(ToyPushSettings{true, 20, 0.15});
    const auto a = ProbePolicy(first, policy.view(), 6, 11, greedy);
    const auto b = ProbePolicy(second, policy.view(), 6, 11, greedy);
    ASSERT_EQ(a.size(), 6u);
    for (size_t e = 0; e < a.size(); ++e) EXPECT_TRUE(Same(a[e], b[e])) << "episode " << e << " greedy " << greedy;
    const auto other = ProbePolicy(first, policy.view(), 6, 12, greedy);
    EXPECT_FALSE(Same(a[0], other[0])) << "another seed, another start";
  }
}

// Greedy with zero mean actions, the gripper never moves: it ends where it started, the object
// stays put (the filter fails), and it is "near the object" on every step or on none.
TEST(PolicyProbe, AStillGripperMovesNothing) {
  const Policy policy(true);
  ToyPushEnv env(ToyPushSettings{true, 12, 0.15}), starts(ToyPushSettings{true, 12, 0.15});
  const auto episodes = ProbePolicy(env, policy.view(), 5, 3, true);
  for (size_t e = 0; e < episodes.size(); ++e) {
    const ProbedEpisode& ep = episodes[e];
    const GoalObs start = starts.Reset(3 + e);
    EXPECT_EQ(ep.steps, 12);
    EXPECT_FALSE(ep.moved);
    EXPECT_EQ(ep.displacement, 0.0);
    const double distance = std::hypot(start.observation[3] - start.observation[0],
                                       start.observation[4] - start.observation[1],
                                       start.observation[5] - start.observation[2]);
    EXPECT_NEAR(ep.closest, distance, 1e-12);
    EXPECT_NEAR(ep.mean_distance, distance, 1e-12);
    EXPECT_EQ(ep.hit_steps, distance <= 0.05 ? 12 : 0);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(ep.grip_end[i], start.observation[i]);
      EXPECT_NEAR(ep.grip_mean[i], start.observation[i], 1e-12);
    }
    EXPECT_EQ(ep.option_steps, (std::vector<int>{12, 0})) << "uniform π: the first option wins the argmax";
  }
}

// With noise the gripper wanders and now and then pushes the toy's object: some episodes pass the
// filter and some do not, an episode that passes it displaced the object, and the counts agree
// with each other.
TEST(PolicyProbe, TheCountsAgreeWithEachOther) {
  const Policy policy(true);
  ToyPushEnv env(ToyPushSettings{true, 30, 0.15});
  const auto episodes = ProbePolicy(env, policy.view(), 60, 0, false);
  int moved = 0;
  for (const ProbedEpisode& ep : episodes) {
    EXPECT_EQ(ep.steps, 30);
    EXPECT_LE(ep.hit_steps, ep.steps);
    EXPECT_EQ(ep.hit_steps > 0, ep.closest <= 0.05);
    EXPECT_LE(ep.closest, ep.mean_distance + 1e-12);
    EXPECT_EQ(ep.option_steps[0] + ep.option_steps[1], ep.steps);
    if (ep.moved) {
      ++moved;
      EXPECT_GT(ep.displacement, 0.0);
    }
  }
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, 60);
}

}  // namespace
}  // namespace optionher::oc
