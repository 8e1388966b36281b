// The option-critic learners end to end on the toy env: metric names, exact resumption from a
// checkpoint, and the errors a bad checkpoint gives.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/algorithm.h"
#include "core/errors.h"
#include "core/runner.h"
#include "plugins/option_critic/option_critic.h"
#include "plugins/option_critic/policy_probe.h"
#include "plugins/option_critic/testing/toy_push_env.h"
#include "tests/support/run_metrics.h"

namespace optionher::oc {
namespace {

using optionher::testing::ReadBytes;
using optionher::testing::WithoutTimings;

struct LearnerSpec {
  std::string algorithm;
  Json params;
  std::string wrapper;  // "" for none
  Json wrapper_params = Json::object();
  std::string relabel = "future_paper";
};

std::unique_ptr<Algorithm> Build(const LearnerSpec& spec, uint64_t seed = 3) {
  Json algorithm = spec.params;
  algorithm["name"] = spec.algorithm;
  Json manifest = {{"name", "learner_test"},
                   {"env", "ToyPush"},
                   {"algorithm", algorithm},
                   {"run", {{"eval_every", 2}, {"eval_episodes", 3}}}};
  if (!spec.wrapper.empty()) {
    Json wrapper = spec.wrapper_params;
    wrapper["name"] = spec.wrapper;
    manifest["wrappers"] = Json::array({wrapper});
    manifest["relabel"] = spec.relabel;
  }
  return BuildAlgorithm(manifest, static_cast<long long>(seed));
}

Json Small(Json extra = Json::object()) {
  Json p = {{"horizon", 53}, {"epochs", 2}, {"minibatch", 16}, {"hidden", 16}};
  p.update(extra);
  return p;
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("optionher_learner_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void PrintTo(const LearnerSpec& s, std::ostream* os) {
  *os << s.algorithm << " " << s.params.dump() << " " << s.wrapper << " " << s.wrapper_params.dump();
}

class ResumeTest : public ::testing::TestWithParam<LearnerSpec> {};

// A run killed after iteration 2 and resumed into a fresh learner ends exactly like one that
// never stopped: same metrics (timings aside) and the same final state, byte for byte.
TEST_P(ResumeTest, ResumedRunEqualsUninterruptedRun) {
  const LearnerSpec spec = GetParam();
  const std::string dir = TempDir(spec.algorithm + spec.wrapper + "_resume");
  auto straight = Build(spec);
  std::vector<Json> expected;
  for (int i = 0; i < 4; ++i) expected.push_back(WithoutTimings(straight->Iterate()));

  auto first = Build(spec);
  std::vector<Json> got;
  for (int i = 0; i < 2; ++i) got.push_back(WithoutTimings(first->Iterate()));
  std::filesystem::create_directories(dir + "/a");
  first->Save(dir + "/a");
  first.reset();
  auto resumed = Build(spec);
  resumed->Load(dir + "/a");
  EXPECT_EQ(resumed->iterations_done(), 2);
  for (int i = 0; i < 2; ++i) got.push_back(WithoutTimings(resumed->Iterate()));

  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "iteration " << i;
  EXPECT_EQ(resumed->env_steps(), straight->env_steps());
  std::filesystem::create_directories(dir + "/b");
  std::filesystem::create_directories(dir + "/c");
  straight->Save(dir + "/b");
  resumed->Save(dir + "/c");
  EXPECT_EQ(ReadBytes(dir + "/b/learner.ckpt"), ReadBytes(dir + "/c/learner.ckpt"));
}

INSTANTIATE_TEST_SUITE_P(
    Learners, ResumeTest,
    ::testing::Values(LearnerSpec{"moc", Small(), ""}, LearnerSpec{"moc", Small({{"eta", 0.5}}), "her", {{"k", 2}}},
                      LearnerSpec{"moc", Small({{"shared_adam", false}}), "2her", {{"k", 1}}},
                      LearnerSpec{"ioc", Small({{"min_batch", 40}}), "her",
                                  {{"k", 1}, {"filter", false}, {"relabel_boundary_pieces", false}}},
                      LearnerSpec{"ioc", Small(), ""},
                      LearnerSpec{"moc", Small({{"backend", "torch"}}), "her", {{"k", 2}}},
                      LearnerSpec{"ioc", Small({{"backend", "torch"}}), "2her", {{"k", 1}}}),
    [](const ::testing::TestParamInfo<LearnerSpec>& info) {
      return info.param.algorithm + "_" + (info.param.wrapper.empty() ? "plain" : info.param.wrapper == "2her" ? "twoher" : info.param.wrapper) + "_" + std::to_string(info.index);
    });

// The largest difference between two runs' metrics, over every number they report:
// |fused − torch| / max(1, |fused|), absolute for numbers below 1 and relative above.
struct MetricDifference {
  double absolute = 0.0, scaled = 0.0;
  std::string where;  // of the largest scaled difference
};

void Compare(const Json& fused, const Json& torch, const std::string& where, MetricDifference* worst) {
  if (fused.is_number() && torch.is_number()) {
    const double a = fused.get<double>(), b = torch.get<double>();
    const double absolute = std::fabs(a - b), scaled = absolute / std::max(1.0, std::fabs(a));
    worst->absolute = std::max(worst->absolute, absolute);
    if (scaled > worst->scaled) {
      worst->scaled = scaled;
      worst->where = where;
    }
  } else if (fused.is_object() && torch.is_object()) {
    EXPECT_EQ(fused.size(), torch.size()) << where;
    for (const auto& [key, value] : fused.items()) {
      ASSERT_TRUE(torch.contains(key)) << where << key;
      Compare(value, torch[key], where + key, worst);
    }
  } else if (fused.is_array() && torch.is_array()) {
    ASSERT_EQ(fused.size(), torch.size()) << where;
    for (size_t i = 0; i < fused.size(); ++i) {
      Compare(fused[i], torch[i], where + "[" + std::to_string(i) + "]", worst);
    }
  } else {
    EXPECT_EQ(fused, torch) << where;
  }
}

class BackendTest : public ::testing::TestWithParam<LearnerSpec> {};

// The fused kernels and LibTorch autograd compute the same update but round differently: float32
// throughout, sums in another order, so each quantity differs in its last bits (ε = 1.2e−7 of
// the values it is formed from: a log-ratio of log-probabilities near −10 by ~1e−6), and Adam and
// the rollout carry those differences forward. Over four iterations they stay below 5e−7 of
// max(1, |value|) (docs/LEARNER_BACKENDS.md has the observed values); kMetricTolerance leaves a
// factor of twenty for another machine's libm and BLAS, and is still far below what a changed
// loss would move. Counts and coin flips agree exactly.
TEST_P(BackendTest, TorchGivesTheFusedMetrics) {
  constexpr double kMetricTolerance = 1e-5;  // on |fused − torch| / max(1, |fused|)
  LearnerSpec fused = GetParam(), torch = GetParam();
  fused.params["backend"] = "fused";
  torch.params["backend"] = "torch";
  auto a = Build(fused), b = Build(torch);
  MetricDifference worst;
  for (int i = 0; i < 4; ++i) {
    const Json ma = WithoutTimings(a->Iterate()), mb = WithoutTimings(b->Iterate());
    for (const char* exact : {"episodes", "rows", "her_rows", "ppo_steps", "eta_coin"}) {
      EXPECT_EQ(ma.value(exact, -1), mb.value(exact, -1)) << exact << " at iteration " << i;
    }
    Compare(ma, mb, "iteration " + std::to_string(i) + " ", &worst);
  }
  std::cout << "largest fused/torch difference: " << worst.absolute << " absolute, " << worst.scaled
            << " scaled (" << worst.where << ")\n";
  EXPECT_LE(worst.scaled, kMetricTolerance) << worst.where;
  EXPECT_GT(worst.absolute, 0.0) << "the torch backend was not used";
}

INSTANTIATE_TEST_SUITE_P(
    Learners, BackendTest,
    ::testing::Values(LearnerSpec{"moc", Small(), ""}, LearnerSpec{"moc", Small({{"eta", 1.0}}), "her", {{"k", 2}}},
                      LearnerSpec{"moc", Small(), "2her", {{"k", 1}}}, LearnerSpec{"ioc", Small(), ""},
                      LearnerSpec{"ioc", Small({{"min_batch", 40}}), "her", {{"k", 1}}}),
    [](const ::testing::TestParamInfo<LearnerSpec>& info) {
      const std::string& w = info.param.wrapper;
      return info.param.algorithm + "_" + (w.empty() ? "plain" : w == "2her" ? "twoher" : w);
    });

TEST(Learner, ReportsTheDocumentedMetrics) {
  auto learner = Build({"ioc", Small({{"min_batch", 10}}), "her", {{"k", 2}}});
  learner->Iterate();
  const Json m = learner->Iterate();  // iteration 2: an evaluation iteration
  for (const char* key : {"success_paper", "success_env", "episode_return", "episodes", "option_usage",
                          "loss_policy", "loss_value", "loss_entropy", "loss_termination", "loss_interest",
                          "loss_policy_over_options", "her_rows", "her_k", "time_rollout", "time_relabel",
                          "time_update", "eval_success_paper", "eval_success_env"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  EXPECT_EQ(m["her_k"], 2);
  EXPECT_EQ(m["option_usage"].size(), 2u);
  double usage = 0;
  for (double u : m["option_usage"]) usage += u;
  EXPECT_NEAR(usage, 1.0, 1e-12);
  // Interest is off for MOC: no interest loss.
  auto moc = Build({"moc", Small(), ""});
  EXPECT_FALSE(moc->Iterate().contains("loss_interest"));
}

TEST(Learner, SameSeedSameRunDifferentSeedDifferentRun) {
  auto a = Build({"moc", Small(), "her", {{"k", 1}}}, 5), b = Build({"moc", Small(), "her", {{"k", 1}}}, 5);
  auto c = Build({"moc", Small(), "her", {{"k", 1}}}, 6);
  const Json ma = WithoutTimings(a->Iterate()), mb = WithoutTimings(b->Iterate()), mc = WithoutTimings(c->Iterate());
  EXPECT_EQ(ma, mb);
  EXPECT_NE(ma, mc);
}

// The first value-head weight of the learner, overwritten to poison its state (net_ is not const;
// the learner exposes it read-only).
void PoisonValueHead(Algorithm& learner, float value) {
  auto& oc = dynamic_cast<OptionCriticLearner&>(learner);
  const_cast<float*>(oc.network().params())[oc.network().layout().value_w()] = value;
}

// The value of a divergence's reading `key`, if it has one.
std::optional<double> Reading(const DivergenceError& e, const std::string& key) {
  for (const DivergenceReading& r : e.readings()) {
    if (r.key == key) return r.value;
  }
  return std::nullopt;
}

DivergenceError IterateUntilDivergence(Algorithm& learner) {
  try {
    learner.Iterate();
  } catch (const DivergenceError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a DivergenceError";
  return DivergenceError(-1, "", {}, "");
}

TEST(Learner, ANonFiniteParameterStopsTheIterationWithADivergenceError) {
  auto moc = Build({"moc", Small({{"eta", 1.0}}), "her", {{"k", 1}}});
  moc->Iterate();
  PoisonValueHead(*moc, std::nanf(""));
  const DivergenceError e = IterateUntilDivergence(*moc);
  EXPECT_EQ(e.iteration(), 1);
  EXPECT_EQ(e.quantity(), "option values Q");
  EXPECT_EQ(e.advice(), "set algorithm.unbounded_importance_ratios=false and algorithm.ppo_dual_clip=3 and "
                        "algorithm.max_log_std=2 (see docs/FIDELITY.md)");
  EXPECT_EQ(moc->iterations_done(), 1);  // the broken iteration does not count
}

// The largest intra-option log-std of the learner's network.
float LargestLogStd(const Algorithm& learner) {
  const auto& net = dynamic_cast<const OptionCriticLearner&>(learner).network();
  const float* log_std = net.params() + net.layout().log_std();
  return *std::max_element(log_std, log_std + net.shape().options * net.shape().actions);
}

// A strong entropy bonus drives the log-stds up; the guard caps them after every step, and a cap
// the log-stds never reach leaves the run unchanged bit for bit.
TEST(Learner, MaxLogStdCapsTheLogStdsTheEntropyBonusDrivesUp) {
  for (const char* algorithm : {"moc", "ioc"}) {
    auto free = Build({algorithm, Small({{"entropy_coef", 10.0}, {"lr", 0.01}}), "", {}});
    auto capped = Build({algorithm, Small({{"entropy_coef", 10.0}, {"lr", 0.01}, {"max_log_std", 0.05}}), "", {}});
    for (int i = 0; i < 2; ++i) {
      free->Iterate();
      capped->Iterate();
    }
    EXPECT_GT(LargestLogStd(*free), 0.05f) << algorithm;
    EXPECT_LE(LargestLogStd(*capped), 0.05f) << algorithm;

    auto plain = Build({algorithm, Small(), "", {}});
    auto far_cap = Build({algorithm, Small({{"max_log_std", 40.0}}), "", {}});
    plain->Iterate();
    far_cap->Iterate();
    const auto& a = dynamic_cast<const OptionCriticLearner&>(*plain).network();
    const auto& b = dynamic_cast<const OptionCriticLearner&>(*far_cap).network();
    EXPECT_TRUE(std::equal(a.params(), a.params() + a.size(), b.params())) << algorithm;
  }
}

TEST(Learner, AnOverflowingLossNamesItsQuantityAndTheIterationsLargestLogRatio) {
  auto moc = Build({"moc",
                    Small({{"eta", 1.0}, {"unbounded_importance_ratios", false}, {"ppo_dual_clip", 3.0},
                           {"max_log_std", 2.0}}),
                    "her", {{"k", 1}}});
  moc->Iterate();
  PoisonValueHead(*moc, 1e30f);  // Q stays finite, (Q − G)² does not
  const DivergenceError e = IterateUntilDivergence(*moc);
  EXPECT_EQ(e.iteration(), 1);
  EXPECT_EQ(e.quantity().rfind("value loss of option ", 0), 0u) << e.quantity();
  // η = 1: the occupancy weights and ratios were used, so the message names the largest of them.
  EXPECT_GT(Reading(e, "max_log_ratio").value_or(-1.0), 0.0) << e.what();
  EXPECT_TRUE(Reading(e, "log_std_max").has_value()) << e.what();
  EXPECT_EQ(e.advice(), "");  // every guard already on
}

// The overflow of Push MOC-HER seed 1 at iteration 1188 (docs/FIDELITY.md): an option whose
// log-std the entropy bonus has raised far up acts again, and its actions overflow the other
// option's log-probabilities. The divergence names that log-std.
TEST(Learner, AWideIdleOptionNamesItsLogStdWhenItOverflows) {
  auto moc = Build({"moc", Small({{"eta", 1.0}}), "her", {{"k", 1}}});
  moc->Iterate();
  auto& oc = dynamic_cast<OptionCriticLearner&>(*moc);
  float* log_std = const_cast<float*>(oc.network().params()) + oc.network().layout().log_std();
  std::fill(log_std, log_std + oc.network().shape().actions, 60.0f);  // option 0: σ ≈ 10²⁶
  const DivergenceError e = IterateUntilDivergence(*moc);
  EXPECT_EQ(e.iteration(), 1);
  EXPECT_FLOAT_EQ(static_cast<float>(Reading(e, "log_std_max").value_or(0.0)), 60.0f) << e.what();
  EXPECT_NE(std::string(e.what()).find("largest intra-option log-std 60"), std::string::npos) << e.what();
}

// An η = 0 iteration uses no importance ratios: its divergence does not name one.
TEST(Learner, ADivergenceWithoutOccupancyWeightsNamesNoImportanceRatio) {
  auto moc = Build({"moc", Small({{"eta", 0.0}}), "her", {{"k", 1}}});
  moc->Iterate();
  PoisonValueHead(*moc, 1e30f);
  const DivergenceError e = IterateUntilDivergence(*moc);
  EXPECT_FALSE(Reading(e, "max_log_ratio").has_value()) << e.what();
  EXPECT_TRUE(Reading(e, "log_std_max").has_value()) << e.what();
}

TEST(Learner, ReportsTheDiagnosticsThatApply) {
  auto twoher = Build({"moc", Small(), "2her", {{"k", 2}, {"filter", false}}});
  const Json m = twoher->Iterate();
  for (const char* key : {"object_hit_rate", "gripper_object_distance", "object_displacement", "success_unmoved",
                          "filter_pass_rate", "her_reward_zero", "her_goal_reward_zero", "her_object_reward_zero",
                          "norm_desired_mean", "norm_desired_std", "norm_achieved_mean", "norm_achieved_std",
                          "max_loss_value", "max_grad_norm", "max_ppo_log_ratio", "max_log_ratio", "log_std_min",
                          "log_std_max"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  // One entry per option, read after the update: the largest is the network's largest log-std.
  ASSERT_EQ(m["log_std_max"].size(), 2u);
  const std::vector<double> high = m["log_std_max"], low = m["log_std_min"];
  EXPECT_FLOAT_EQ(static_cast<float>(std::max(high[0], high[1])), LargestLogStd(*twoher));
  EXPECT_LE(low[0], high[0]);
  EXPECT_EQ(m["norm_desired_std"].size(), 3u);
  EXPECT_EQ(m["filter_pass_rate"], 1.0);  // the filter is off: every piece is relabelled
  for (const char* key : {"object_hit_rate", "filter_pass_rate", "her_reward_zero", "success_unmoved"}) {
    EXPECT_GE(m[key].get<double>(), 0.0) << key;
    EXPECT_LE(m[key].get<double>(), 1.0) << key;
  }
  // Without hindsight there is nothing relabelled to describe.
  auto plain = Build({"ioc", Small(), ""});
  const Json p = plain->Iterate();
  for (const char* key : {"filter_pass_rate", "her_reward_zero", "her_goal_reward_zero"}) {
    EXPECT_FALSE(p.contains(key)) << key;
  }
}

std::string LoadError(Algorithm& learner, const std::string& dir) {
  try {
    learner.Load(dir);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Learner, LoadRefusesCorruptAndMismatchedCheckpoints) {
  const std::string dir = TempDir("bad");
  auto learner = Build({"moc", Small(), ""});
  learner->Iterate();
  learner->Save(dir);

  auto other_shape = Build({"moc", Small({{"options", 3}}), ""});
  EXPECT_NE(LoadError(*other_shape, dir).find("different learner configuration"), std::string::npos);
  auto other_algorithm = Build({"ioc", Small(), ""});
  EXPECT_NE(LoadError(*other_algorithm, dir).find("\"algorithm\":\"moc\""), std::string::npos);

  const std::string file = dir + "/learner.ckpt";
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  auto fresh = Build({"moc", Small(), ""});
  EXPECT_NE(LoadError(*fresh, dir).find("truncated"), std::string::npos);
  std::filesystem::remove(file);
  EXPECT_NE(LoadError(*fresh, dir).find("missing"), std::string::npos);
}

// LoadPolicy takes the acting part of a checkpoint into a learner built for another env setup
// (what `optionher evaluate --on` does): the same network and normaliser act the same, and
// nothing else of the run comes with them.
TEST(Learner, LoadPolicyActsAsTheSavedLearnerDid) {
  const std::string dir = TempDir("policy");
  auto trained = Build({"moc", Small(), "her", Json::object()});
  for (int i = 0; i < 2; ++i) trained->Iterate();
  trained->Save(dir);

  Json manifest = {{"name", "learner_test"},
                   {"env", {{"name", "ToyPush"}, {"max_episode_steps", 7}}},
                   {"algorithm", Small({{"name", "moc"}})},
                   {"wrappers", Json::array({"her"})},
                   {"relabel", "future_paper"}};
  auto elsewhere = BuildAlgorithm(manifest, 8);
  auto& source = dynamic_cast<OptionCriticLearner&>(*trained);
  auto& target = dynamic_cast<OptionCriticLearner&>(*elsewhere);
  target.LoadPolicy(dir);
  EXPECT_EQ(target.iterations_done(), 0);
  ASSERT_EQ(target.network().size(), source.network().size());
  EXPECT_TRUE(std::equal(source.network().params(), source.network().params() + source.network().size(),
                         target.network().params()));
  optionher::testing::ToyPushEnv a(optionher::testing::ToyPushSettings{true, 7, 0.15}),
      b(optionher::testing::ToyPushSettings{true, 7, 0.15});
  const auto expected = ProbePolicy(a, source.policy(), 4, 1, false);
  const auto got = ProbePolicy(b, target.policy(), 4, 1, false);
  for (size_t e = 0; e < expected.size(); ++e) {
    EXPECT_EQ(got[e].grip_end, expected[e].grip_end) << e;
    EXPECT_EQ(got[e].option_steps, expected[e].option_steps) << e;
  }

  auto other_shape = BuildAlgorithm(Json{{"name", "t"}, {"env", "ToyPush"}, {"algorithm", Small({{"name", "moc"}, {"options", 3}})}}, 0);
  try {
    dynamic_cast<OptionCriticLearner&>(*other_shape).LoadPolicy(dir);
    ADD_FAILURE() << "a checkpoint of two options loaded into a three-option learner";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("different learner configuration"), std::string::npos) << e.what();
  }
}

// LoadLearnerState continues a run's learning in a learner built for another env setup (what
// run.init_from does): counters, network and optimiser come with it, the episode does not, and
// two learners that start from the same checkpoint in the same env learn the same.
TEST(Learner, LoadLearnerStateContinuesTheLearningInAFreshEnv) {
  const std::string dir = TempDir("learner_state");
  auto trained = Build({"moc", Small(), "her", Json::object()});
  for (int i = 0; i < 2; ++i) trained->Iterate();
  trained->Save(dir);

  const Json manifest = {{"name", "learner_test"},
                         {"env", {{"name", "ToyPush"}, {"max_episode_steps", 7}}},
                         {"algorithm", Small({{"name", "moc"}})},
                         {"wrappers", Json::array({"her"})},
                         {"relabel", "future_paper"}};
  auto first = BuildAlgorithm(manifest, 3), second = BuildAlgorithm(manifest, 3);
  ASSERT_TRUE(first->LoadLearnerState(dir));
  ASSERT_TRUE(second->LoadLearnerState(dir));
  EXPECT_EQ(first->iterations_done(), 2);
  EXPECT_EQ(first->env_steps(), trained->env_steps());
  const auto& source = dynamic_cast<OptionCriticLearner&>(*trained).network();
  const auto& target = dynamic_cast<OptionCriticLearner&>(*first).network();
  EXPECT_TRUE(std::equal(source.params(), source.params() + source.size(), target.params()));

  const Json next = WithoutTimings(first->Iterate());
  EXPECT_EQ(next, WithoutTimings(second->Iterate()));
  EXPECT_EQ(first->iterations_done(), 3);
  // Episodes of 7 steps, not the trained env's 10: the new env is the one stepped.
  EXPECT_GE(next["episodes"].get<double>(), 7.0) << next.dump();  // 5 in 53 steps of 10-step episodes

  auto other_shape = BuildAlgorithm(Json{{"name", "t"}, {"env", "ToyPush"}, {"algorithm", Small({{"name", "moc"}, {"options", 3}})}}, 0);
  EXPECT_NE(LoadError(*other_shape, dir).find("different learner configuration"), std::string::npos);
  try {
    other_shape->LoadLearnerState(dir);
    ADD_FAILURE() << "a checkpoint of two options was taken over by a three-option learner";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("different learner configuration"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace optionher::oc
