// The ddpg learner end to end on the toy env: metrics, determinism, exact resumption from a
// checkpoint (replay buffer included), the errors of a bad checkpoint or manifest, divergence.
#include "plugins/ddpg/ddpg.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/registry.h"
#include "plugins/option_critic/testing/toy_push_env.h"
#include "tests/support/run_metrics.h"

namespace optionher::ddpg {
namespace {

using optionher::testing::ReadBytes;
using optionher::testing::WithoutTimings;

using optionher::testing::ToyPushEnv;
using optionher::testing::ToyPushSettings;

struct Spec {
  Json params = Json::object();
  std::vector<std::string> wrappers = {"her"};
  uint64_t seed = 3;
};

Json Small(Json extra = Json::object()) {
  Json p = {{"cycles_per_iteration", 2}, {"episodes_per_cycle", 2}, {"batches_per_cycle", 5},
            {"minibatch", 16},           {"hidden", 16},              {"layers", 2}};
  p.update(extra);
  return p;
}

std::unique_ptr<Algorithm> Build(const Spec& spec) {
  AlgorithmContext ctx;
  ctx.make_env = [] { return std::make_unique<ToyPushEnv>(ToyPushSettings{true, 10, 0.15}); };
  ctx.env_spec = ctx.make_env()->spec();
  for (const std::string& name : spec.wrappers) {
    const auto& w = Registry<Wrapper>::Get().Find(name);
    ctx.wrappers.push_back(w.factory(Params(ResolveParams(w.info.schema, Json::object(), "wrapper")), ctx.env_spec));
  }
  if (!spec.wrappers.empty()) {
    const auto& r = Registry<RelabelStrategy>::Get().Find("future");
    ctx.relabel = r.factory(Params(ResolveParams(r.info.schema, Json::object(), "relabel")));
  }
  ctx.seed = spec.seed;
  ctx.eval_every = 2;
  ctx.eval_episodes = 3;
  const auto& a = Registry<Algorithm>::Get().Find("ddpg");
  return a.factory(Params(ResolveParams(a.info.schema, spec.params, "algorithm")), std::move(ctx));
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("optionher_ddpg_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

TEST(Ddpg, ReportsItsMetrics) {
  auto learner = Build({Small()});
  const Json first = learner->Iterate();
  const Json m = learner->Iterate();  // iteration 2: an evaluation iteration
  for (const char* key : {"success_paper", "success_env", "episode_return", "episodes", "loss_actor", "loss_critic",
                          "q_mean", "her_share", "updates", "buffer_transitions", "buffer_episodes", "time_rollout",
                          "time_relabel", "time_update", "eval_success_paper", "eval_success_env",
                          "eval_episode_return"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_FALSE(first.contains("eval_success_paper"));
  EXPECT_EQ(m["episodes"], 4);
  EXPECT_EQ(m["updates"], 10);
  EXPECT_EQ(m["buffer_transitions"], 80);
  EXPECT_EQ(learner->env_steps(), 80);
  EXPECT_GT(m["her_share"].get<double>(), 0.6);
  EXPECT_LT(m["her_share"].get<double>(), 0.95);
  EXPECT_EQ(Build({Small(), {}})->Iterate()["her_share"], 0.0);
}

TEST(Ddpg, SameSeedSameRunDifferentSeedDifferentRun) {
  auto a = Build({Small(), {"her"}, 5}), b = Build({Small(), {"her"}, 5}), c = Build({Small(), {"her"}, 6});
  for (int i = 0; i < 2; ++i) {
    const Json ma = WithoutTimings(a->Iterate()), mb = WithoutTimings(b->Iterate()), mc = WithoutTimings(c->Iterate());
    EXPECT_EQ(ma, mb) << "iteration " << i;
    EXPECT_NE(ma, mc) << "iteration " << i;
  }
}

class DdpgResume : public ::testing::TestWithParam<Spec> {};

// A run stopped after iteration 2 and resumed into a fresh learner ends exactly like one that never
// stopped: same metrics (timings aside), the same networks and the same replay buffer.
TEST_P(DdpgResume, ResumedRunEqualsUninterruptedRun) {
  const Spec spec = GetParam();
  const std::string dir = TempDir("resume");
  auto straight = Build(spec);
  std::vector<Json> expected;
  for (int i = 0; i < 4; ++i) expected.push_back(WithoutTimings(straight->Iterate()));

  auto first = Build(spec);
  std::vector<Json> got;
  for (int i = 0; i < 2; ++i) got.push_back(WithoutTimings(first->Iterate()));
  first->Save(dir);
  first.reset();
  auto resumed = Build(spec);
  resumed->Load(dir);
  EXPECT_EQ(resumed->iterations_done(), 2);
  for (int i = 0; i < 2; ++i) got.push_back(WithoutTimings(resumed->Iterate()));
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "iteration " << i;
  EXPECT_EQ(resumed->env_steps(), straight->env_steps());

  auto& a = dynamic_cast<DdpgLearner&>(*straight);
  auto& b = dynamic_cast<DdpgLearner&>(*resumed);
  const auto pa = a.critic()->parameters(), pb = b.critic()->parameters();
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(torch::equal(pa[i], pb[i])) << "critic parameter " << i;
  const auto qa = a.actor()->parameters(), qb = b.actor()->parameters();
  for (size_t i = 0; i < qa.size(); ++i) EXPECT_TRUE(torch::equal(qa[i], qb[i])) << "actor parameter " << i;
  ASSERT_EQ(a.replay().episodes(), b.replay().episodes());
  for (int e = 0; e < a.replay().episodes(); ++e) {
    const StoredEpisode &x = a.replay().episode(e), &y = b.replay().episode(e);
    ASSERT_EQ(x.length(), y.length());
    EXPECT_EQ(x.rewards, y.rewards);
    EXPECT_EQ(x.terminated, y.terminated);
    for (int t = 0; t <= x.length(); ++t) {
      EXPECT_EQ(x.steps[t].obs, y.steps[t].obs);
      EXPECT_EQ(x.steps[t].next_obs, y.steps[t].next_obs);
      EXPECT_EQ(x.steps[t].next_achieved, y.steps[t].next_achieved);
      EXPECT_EQ(x.steps[t].desired, y.steps[t].desired);
      EXPECT_EQ(x.steps[t].action, y.steps[t].action);
    }
  }
  // And they go on alike.
  EXPECT_EQ(WithoutTimings(resumed->Iterate()), WithoutTimings(straight->Iterate()));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Configurations, DdpgResume,
                         ::testing::Values(Spec{Small(), {"her"}}, Spec{Small(), {}},
                                           Spec{Small(), {"2her"}},
                                           // A full buffer: episodes are replaced from the first cycle on.
                                           Spec{Small({{"buffer_size", 25}}), {"her"}}),
                         [](const ::testing::TestParamInfo<Spec>& info) { return "case" + std::to_string(info.index); });

TEST(Ddpg, ACorruptOrForeignCheckpointIsAUserErrorNamingTheFile) {
  const std::string dir = TempDir("corrupt");
  auto learner = Build({Small()});
  learner->Iterate();
  learner->Save(dir);
  const std::string path = dir + "/ddpg.ckpt";
  const std::string good = ReadBytes(path);
  const auto expect_refused = [&](const std::string& bytes, const std::string& what) {
    WriteBytes(path, bytes);
    auto fresh = Build({Small()});
    try {
      fresh->Load(dir);
      ADD_FAILURE() << what << ": no error";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << what << ": " << e.what();
    }
    EXPECT_EQ(fresh->iterations_done(), 0) << what;
  };
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  expect_refused(flipped, "a flipped byte");
  expect_refused(good.substr(0, good.size() - 100), "a truncated file");
  expect_refused("not a checkpoint", "another file");
  std::filesystem::remove(path);
  expect_refused("", "an empty file");

  // A checkpoint of another network shape.
  auto other = Build({Small({{"hidden", 8}})});
  other->Iterate();
  other->Save(dir);
  auto fresh = Build({Small()});
  EXPECT_THROW(fresh->Load(dir), UserError);
  std::filesystem::remove_all(dir);
}

TEST(Ddpg, DrivesAtMostOneWrapper) {
  try {
    Build({Small(), {"her", "2her"}});
    ADD_FAILURE() << "two wrappers accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("at most one"), std::string::npos) << e.what();
  }
}

TEST(Ddpg, ANonFiniteNetworkIsADivergence) {
  auto learner = Build({Small()});
  learner->Iterate();
  auto* ddpg = dynamic_cast<DdpgLearner*>(learner.get());
  ASSERT_NE(ddpg, nullptr);
  {
    torch::NoGradGuard no_grad;
    ddpg->critic()->parameters()[0].fill_(std::numeric_limits<float>::quiet_NaN());
  }
  EXPECT_THROW(learner->Iterate(), DivergenceError);
}

}  // namespace
}  // namespace optionher::ddpg
