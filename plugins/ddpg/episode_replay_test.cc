#include "plugins/ddpg/episode_replay.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/registry.h"
#include "plugins/option_critic/testing/toy_push_env.h"

namespace optionher::ddpg {
namespace {

using optionher::testing::ToyPushEnv;
using optionher::testing::ToyPushSettings;

// A random-action episode of the toy push env, stored as the learner stores it.
StoredEpisode RandomEpisode(GoalEnv& env, uint64_t seed, double reward_offset = 0.0) {
  Rng rng(seed);
  GoalObs obs = env.Reset(seed);
  StoredEpisode e;
  for (int t = 0; t < env.spec().max_episode_steps; ++t) {
    std::vector<double> action(env.spec().action_dim);
    for (double& a : action) a = rng.Uniform(-1.0, 1.0);
    const StepResult step = env.Step(action);
    HindsightTransition tr = TransitionOf(obs, step);
    tr.action = action;
    e.steps.push_back(tr);
    e.rewards.push_back(step.reward + reward_offset);
    e.terminated.push_back(step.terminated);
    if (step.terminated || step.truncated) break;
    obs = step.obs;
  }
  AddSentinel(&e, env.spec().action_dim);
  return e;
}

struct Hindsight {
  std::vector<std::unique_ptr<Wrapper>> wrappers;
  std::unique_ptr<RelabelStrategy> strategy;
};

Hindsight Make(const std::string& wrapper, const EnvSpec& spec) {
  Hindsight h;
  const auto& w = Registry<Wrapper>::Get().Find(wrapper);
  h.wrappers.push_back(w.factory(Params(ResolveParams(w.info.schema, Json::object(), "wrapper")), spec));
  const auto& r = Registry<RelabelStrategy>::Get().Find("future");
  h.strategy = r.factory(Params(ResolveParams(r.info.schema, Json::object(), "relabel")));
  return h;
}

bool Same(const double* a, const std::vector<double>& b) {
  for (size_t i = 0; i < b.size(); ++i) {
    if (a[i] != b[i]) return false;
  }
  return true;
}

class ReplaySampling : public ::testing::Test {
 protected:
  ReplaySampling() : env_(ToyPushSettings{true, 10, 0.15}), replay_(env_.spec(), 1000) {
    Rng store(1);
    // The on-policy rewards are offset so the test can tell them from recomputed ones.
    for (uint64_t s = 0; s < 20; ++s) replay_.Store(RandomEpisode(env_, s, -0.25), store);
  }
  ToyPushEnv env_;
  EpisodeReplay replay_;
};

TEST_F(ReplaySampling, RelabelsAboutFuturePOfTheRowsWithFutureAchievedGoals) {
  Hindsight h = Make("her", env_.spec());
  HindsightPipeline pipeline(&h.wrappers, h.strategy.get(), &env_);
  const HindsightSampler sampler(&pipeline, 0.8, true);
  Rng rng(3);
  ReplayBatch batch;
  const int n = 4000;
  sampler.Sample(replay_, n, 0, rng, &batch);
  ASSERT_EQ(batch.size, n);
  // Binomial(4000, 0.8): sd ≈ 25 rows; 5 sd either way.
  EXPECT_NEAR(batch.relabelled, 0.8 * n, 130);
  const int o = env_.spec().obs_dim, g = env_.spec().goal_dim;
  int matched_relabelled = 0, matched_original = 0;
  for (int i = 0; i < n; ++i) {
    // Find the stored step this row came from: its observation and action.
    bool found = false;
    for (int e = 0; e < replay_.episodes() && !found; ++e) {
      const StoredEpisode& ep = replay_.episode(e);
      for (int t = 0; t < ep.length() && !found; ++t) {
        const HindsightTransition& s = ep.steps[t];
        if (!Same(&batch.obs[i * o], s.obs) || !Same(&batch.action[i * 3], s.action)) continue;
        found = true;
        EXPECT_TRUE(Same(&batch.next_obs[i * o], s.next_obs)) << "row " << i;  // HER leaves observations alone
        if (Same(&batch.goal[i * g], s.desired) && batch.reward[i] == static_cast<float>(ep.rewards[t])) {
          ++matched_original;  // the on-policy reward, never recomputed
          continue;
        }
        // A relabelled goal is an achieved goal ag_{f+1} with f >= t, and the reward is the env's
        // for the real outcome ag_{t+1} against it.
        bool future = false;
        for (int f = t; f < ep.length(); ++f) future = future || Same(&batch.goal[i * g], ep.steps[f].next_achieved);
        EXPECT_TRUE(future) << "row " << i;
        double reward = 0.0;
        env_.ComputeReward(s.next_achieved.data(), &batch.goal[i * g], 1, &reward);
        EXPECT_EQ(batch.reward[i], static_cast<float>(reward));
        EXPECT_EQ(batch.bootstrap[i], 1.0f);
        ++matched_relabelled;
      }
    }
    ASSERT_TRUE(found) << "row " << i << " comes from no stored step";
  }
  EXPECT_EQ(matched_relabelled + matched_original, n);
  // On-policy rewards are offset by −0.25, so no relabelled row passes for an original one.
  EXPECT_EQ(matched_relabelled, batch.relabelled);
}

TEST_F(ReplaySampling, WithoutAWrapperRowsAreTheStepsAsTheyHappened) {
  HindsightPipeline pipeline(nullptr, nullptr, &env_);
  const HindsightSampler sampler(&pipeline, 0.8, true);
  Rng rng(4);
  ReplayBatch batch;
  sampler.Sample(replay_, 500, 0, rng, &batch);
  EXPECT_EQ(batch.relabelled, 0);
  for (int i = 0; i < 500; ++i) EXPECT_TRUE(batch.reward[i] == -1.25f || batch.reward[i] == -0.25f) << batch.reward[i];
}

TEST_F(ReplaySampling, SameStreamSameRows) {
  Hindsight h = Make("her", env_.spec());
  HindsightPipeline pipeline(&h.wrappers, h.strategy.get(), &env_);
  const HindsightSampler sampler(&pipeline, 0.8, true);
  Rng a(9), b(9);
  ReplayBatch x, y;
  sampler.Sample(replay_, 300, 0, a, &x);
  sampler.Sample(replay_, 300, 0, b, &y);
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(x.goal, y.goal);
  EXPECT_EQ(x.reward, y.reward);
  EXPECT_EQ(x.next_obs, y.next_obs);
}

// 2HER writes a virtual object into the observation: the next state of a relabelled row carries
// the same virtual object, with the object-relative part taken from the next gripper position.
TEST_F(ReplaySampling, TwoHerRewritesTheNextStateLikeTheState) {
  Hindsight h = Make("2her", env_.spec());
  HindsightPipeline pipeline(&h.wrappers, h.strategy.get(), &env_);
  const HindsightSampler sampler(&pipeline, 1.0, true);
  Rng rng(5);
  ReplayBatch batch;
  sampler.Sample(replay_, 200, 0, rng, &batch);
  ASSERT_EQ(batch.relabelled, 200);
  const int o = env_.spec().obs_dim;
  for (int i = 0; i < 200; ++i) {
    const double* s = &batch.obs[i * o];
    const double* next = &batch.next_obs[i * o];
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(next[3 + j], s[3 + j]) << "row " << i;                     // the same virtual object
      EXPECT_NEAR(next[6 + j], next[3 + j] - next[j], 1e-7) << "row " << i;  // relative to the next gripper
    }
  }
}

TEST(EpisodeReplay, DropsRandomEpisodesToStayWithinItsCapacity) {
  ToyPushEnv env(ToyPushSettings{true, 10, 0.15});
  EpisodeReplay replay(env.spec(), 35);
  Rng rng(2);
  for (uint64_t s = 0; s < 8; ++s) {
    replay.Store(RandomEpisode(env, s), rng);
    EXPECT_LE(replay.transitions(), 35);
  }
  EXPECT_EQ(replay.transitions(), 30);
  EXPECT_EQ(replay.episodes(), 3);
  StoredEpisode bad = RandomEpisode(env, 1);
  bad.rewards.pop_back();
  EXPECT_THROW(replay.Store(bad, rng), std::logic_error);
}

}  // namespace
}  // namespace optionher::ddpg
