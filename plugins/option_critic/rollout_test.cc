#include "plugins/option_critic/rollout.h"

#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/registry.h"
#include "plugins/option_critic/testing/toy_push_env.h"

namespace optionher::oc {
namespace {

using optionher::testing::ToyPushEnv;
using optionher::testing::ToyPushSettings;

std::unique_ptr<Wrapper> MakeWrapper(const std::string& name, const Json& params, const EnvSpec& spec) {
  const auto& entry = Registry<Wrapper>::Get().Find(name);
  return entry.factory(Params(ResolveParams(entry.info.schema, params, name)), spec);
}

std::unique_ptr<RelabelStrategy> MakeStrategy(const std::string& name) {
  return Registry<RelabelStrategy>::Get().Find(name).factory(Params());
}

// A rollout over 5-step episodes with `horizon` steps per iteration and an optional `her`.
struct RolloutRig {
  OptionCriticNetwork net{NetworkShape{15, 8, 2, 3}};
  RunningNormaliser normaliser{15};
  std::vector<std::unique_ptr<Wrapper>> wrappers;
  std::unique_ptr<RelabelStrategy> strategy = MakeStrategy("future");
  RolloutRandom random{Rng(1), Rng(2), Rng(3), Rng(4)};
  std::unique_ptr<RolloutCollector> collector;

  RolloutRig(int horizon, const Json* her_params, bool stale_action = true) {
    Rng init(5);
    net.Initialise(init, true);
    auto env = std::make_unique<ToyPushEnv>(ToyPushSettings{true, 5, 0.15});
    if (her_params) wrappers.push_back(MakeWrapper("her", *her_params, env->spec()));
    RolloutSettings settings;
    settings.horizon = horizon;
    settings.stale_boundary_action = stale_action;
    collector = std::make_unique<RolloutCollector>(std::move(env), &wrappers, strategy.get(), settings, 99);
  }
  RolloutResult Collect(int iteration) { return collector->Collect(PolicyView{&net, &normaliser, false}, iteration, random); }
};

TEST(Rollout, EpisodesCarryOnAcrossIterations) {
  RolloutRig s(7, nullptr);
  const RolloutResult first = s.Collect(0);
  ASSERT_EQ(first.on_policy.size(), 7);
  EXPECT_EQ(first.episodes.size(), 1u);  // steps 0–4, then 2 steps of the next episode
  EXPECT_EQ(first.on_policy.episode_start, (std::vector<uint8_t>{1, 0, 0, 0, 0, 1, 0}));
  EXPECT_FALSE(first.bootstrap.episode_start);
  const RolloutResult second = s.Collect(1);
  // The second episode ends after three more steps; the env was not reset at the boundary.
  EXPECT_EQ(second.on_policy.episode_start, (std::vector<uint8_t>{0, 0, 0, 1, 0, 0, 0}));
  ASSERT_EQ(second.episodes.size(), 1u);
  EXPECT_EQ(second.episodes[0].length, 5);
  int usage = 0;
  for (int steps : second.option_steps) usage += steps;
  EXPECT_EQ(usage, 7);
}

TEST(Rollout, ABootstrapAfterAnEpisodeEndStartsTheNextEpisode) {
  RolloutRig s(5, nullptr);
  const RolloutResult r = s.Collect(0);
  EXPECT_TRUE(r.bootstrap.episode_start);
  EXPECT_EQ(r.bootstrap.option, r.bootstrap.prev_option);
}

TEST(Rollout, PrevOptionIsTheOptionOfThePreviousStepWithinAnEpisode) {
  RolloutRig s(40, nullptr);
  const RolloutResult r = s.Collect(0);
  for (int t = 0; t < r.on_policy.size(); ++t) {
    if (r.on_policy.episode_start[t]) {
      EXPECT_EQ(r.on_policy.prev_option[t], r.on_policy.option[t]);
    } else {
      EXPECT_EQ(r.on_policy.prev_option[t], r.on_policy.option[t - 1]);
    }
  }
}

TEST(Rollout, BoundaryPiecesAreRelabelledOnTheirOwn) {
  const Json her = {{"k", 1}, {"filter", false}};
  RolloutRig s(7, &her);
  // Iteration 0: the finished episode (5 steps) and the 2-step boundary piece.
  const RolloutResult first = s.Collect(0);
  EXPECT_EQ(first.relabelled.size(), 7);
  EXPECT_EQ(first.copies_per_transition, 1);
  // Iteration 1: the rest of that episode (3 steps) and the next boundary piece (4 steps).
  const RolloutResult second = s.Collect(1);
  EXPECT_EQ(second.relabelled.size(), 7);
  EXPECT_EQ(second.relabelled.sequence_start, (std::vector<uint8_t>{1, 0, 0, 1, 0, 0, 0}));
}

TEST(Rollout, WithoutBoundaryRelabellingWholeEpisodesAreRelabelledWhenTheyEnd) {
  const Json her = {{"k", 1}, {"filter", false}, {"relabel_boundary_pieces", false}};
  RolloutRig s(7, &her);
  EXPECT_EQ(s.Collect(0).relabelled.size(), 5);
  const RolloutResult second = s.Collect(1);
  ASSERT_EQ(second.relabelled.size(), 5);  // 2 steps from iteration 0 and 3 from iteration 1
  EXPECT_TRUE(second.relabelled.episode_start[0]);
}

TEST(Rollout, RelabelledRowsKeepTheirSourcesActionOptionAndFlags) {
  const Json her = {{"k", 2}, {"filter", false}};
  RolloutRig s(5, &her);
  const RolloutResult r = s.Collect(0);
  ASSERT_EQ(r.relabelled.size(), 10);  // two passes over the one episode
  const int dims = r.on_policy.action_dim;
  for (int i = 0; i < 10; ++i) {
    const int t = i % 5;
    EXPECT_EQ(r.relabelled.option[i], r.on_policy.option[t]);
    EXPECT_EQ(r.relabelled.prev_option[i], r.on_policy.prev_option[t]);
    EXPECT_EQ(r.relabelled.episode_start[i], r.on_policy.episode_start[t]);
    for (int d = 0; d < dims; ++d) EXPECT_EQ(r.relabelled.actions[i * dims + d], r.on_policy.actions[t * dims + d]);
    // Same observation part, new goal.
    for (int d = 0; d < 9; ++d) EXPECT_EQ(r.relabelled.state(i)[d], r.on_policy.state(t)[d]);
  }
  EXPECT_EQ(r.relabelled.sequence_start[0], 1);
  EXPECT_EQ(r.relabelled.sequence_start[5], 1);
}

// Moves every option's mean far away, so actions show which network drew them.
void ShiftMeans(OptionCriticNetwork& net, float by) {
  const int n = net.shape().options * net.shape().actions;
  for (int i = 0; i < n; ++i) net.params()[net.layout().mean_b() + i] += by;
}

TEST(Rollout, TheFirstActionOfAnIterationWasDrawnBeforeTheUpdate) {
  for (bool stale : {true, false}) {
    RolloutRig s(4, nullptr, stale);
    s.Collect(0);
    ShiftMeans(s.net, 100.0f);
    const RolloutResult r = s.Collect(1);
    EXPECT_EQ(std::fabs(r.on_policy.actions[0]) < 50.0f, stale) << "stale = " << stale;
    EXPECT_GT(r.on_policy.actions[3], 50.0f);
  }
}

TEST(Rollout, SaveAndLoadContinueTheSameTrajectory) {
  const Json her = {{"k", 1}, {"filter", false}, {"relabel_boundary_pieces", false}};
  RolloutRig a(7, &her), b(7, &her);
  a.Collect(0);
  CheckpointWriter w;
  a.collector->Save(w);
  const std::string path = ::testing::TempDir() + "/rollout.ckpt";
  w.WriteFile(path);
  b.Collect(0);  // b's own first iteration is overwritten by the load
  b.collector->Load(CheckpointReader(path));
  b.random = a.random;
  const RolloutResult ra = a.Collect(1), rb = b.Collect(1);
  EXPECT_EQ(ra.on_policy.states, rb.on_policy.states);
  EXPECT_EQ(ra.on_policy.actions, rb.on_policy.actions);
  EXPECT_EQ(ra.relabelled.states, rb.relabelled.states);
  EXPECT_EQ(ra.relabelled.size(), 5);
}

}  // namespace
}  // namespace optionher::oc
