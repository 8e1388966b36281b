#include "plugins/moc/moc.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/runner.h"
#include "plugins/moc/occupancy.h"
#include "tests/conformance/learner_conformance.h"

namespace optionher::moc {
namespace {

// Two rows and a bootstrap state, two options, hand-set β and π_I.
struct Fixture {
  oc::Batch batch;
  oc::StateValues values;
  std::vector<float> logp = {-1.0f, -2.5f, 0.5f, -0.25f};  // [t * 2 + o]

  Fixture() {
    batch.rows = oc::RowBuffer(1, 1);
    const double s = 0.0;
    batch.rows.Append(&s, oc::RowMeta{{0.0f}, 1, 0, false}, false, 0.0);  // o_0 = 1, o_{−1} = 0
    batch.rows.Append(&s, oc::RowMeta{{0.0f}, 1, 1, false}, false, 0.0);  // o_1 = 1, o_0 = 1
    batch.bootstrap = oc::BootstrapState{{0.0}, 0, 1, false};            // o_2 = 0
    values.count = 3;
    values.options = 2;
    values.beta = {0.2f, 0.7f, 0.4f, 0.1f, 0.5f, 0.9f};
    values.pi_i = {0.3f, 0.7f, 0.6f, 0.4f, 0.8f, 0.2f};
  }
  double B(int j, int o) const { return values.beta[2 * j + o]; }
  double Pi(int j, int o) const { return values.pi_i[2 * j + o]; }
  // P(next | s_j, prev = o)
  double P(int j, int o, int next) const { return B(j, o) * Pi(j, next) + (1 - B(j, o)) * (next == o); }
};

TEST(Occupancy, WeightsAreTheProbabilityOfEachOptionGivenThePreviousOne) {
  Fixture f;
  const OccupancyCorrection c = ComputeOccupancyCorrection(f.batch, f.values, f.logp.data(), true);
  // Row 0 arrived with option 0: w = β(s0,0)·π_I(o|s0) + (1 − β(s0,0))·1[o = 0].
  EXPECT_NEAR(c.weight[0], 0.2 * 0.3 + 0.8, 1e-6);
  EXPECT_NEAR(c.weight[1], 0.2 * 0.7, 1e-6);
  // Row 1 arrived with option 1.
  EXPECT_NEAR(c.weight[2], 0.1 * 0.6, 1e-6);
  EXPECT_NEAR(c.weight[3], 0.1 * 0.4 + 0.9, 1e-6);
  for (int t = 0; t < 2; ++t) EXPECT_NEAR(c.weight[2 * t] + c.weight[2 * t + 1], 1.0, 1e-6);
}

TEST(Occupancy, ImportanceRatiosCombineActionAndTerminationTerms) {
  Fixture f;
  const OccupancyCorrection c = ComputeOccupancyCorrection(f.batch, f.values, f.logp.data(), true);
  // Row 0 (o_0 = 1; next row's option 1 at s1): option 0's log ratio.
  const double r00 = (-1.0 - -2.5) + std::log(f.P(1, 0, 1)) - std::log(f.P(1, 1, 1));
  EXPECT_NEAR(c.log_ratio[0], r00, 1e-6);
  // Row 1 (o_1 = 1): its "next row" is the bootstrap state with option 0.
  const double r10 = (0.5 - -0.25) + std::log(f.P(2, 0, 0)) - std::log(f.P(2, 1, 0));
  EXPECT_NEAR(c.log_ratio[2], r10, 1e-6);
  // Both terms vanish for the executed option.
  EXPECT_EQ(c.log_ratio[1], 0.0f);
  EXPECT_EQ(c.log_ratio[3], 0.0f);
}

// A saturated termination (β = 0 in float32) gives P(o_{t+1} | prev = o_t) = 0 after a switch:
// the executed option's ratio stays exactly 1, not log 0 − log 0 = NaN.
TEST(Occupancy, TheExecutedOptionsRatioIsOneEvenWhenItsSwitchProbabilityUnderflows) {
  Fixture f;
  f.values.beta = {0.2f, 0.7f, 0.0f, 0.0f, 0.5f, 0.9f};  // β(s1, ·) = 0
  f.batch.rows.option[0] = 0;  // o_0 = 0, o_1 = 1: a switch at s1 that β(s1, 0) = 0 rules out
  const OccupancyCorrection c = ComputeOccupancyCorrection(f.batch, f.values, f.logp.data(), true);
  EXPECT_EQ(c.log_ratio[0], 0.0f);
  for (float r : c.log_ratio) EXPECT_FALSE(std::isnan(r));
}

TEST(Occupancy, WhenTheEtaCoinIsZeroOnlyTheExecutedOptionIsWeighted) {
  Fixture f;
  const OccupancyCorrection on = ComputeOccupancyCorrection(f.batch, f.values, f.logp.data(), true);
  const OccupancyCorrection off = ComputeOccupancyCorrection(f.batch, f.values, f.logp.data(), false);
  EXPECT_EQ(off.weight, (std::vector<float>{0, 1, 0, 1}));
  EXPECT_EQ(off.log_ratio, on.log_ratio);
}

TEST(Occupancy, OptionColumnsTruncateRatiosOnlyWhenAsked) {
  OccupancyCorrection c;
  c.rows = 2;
  c.options = 2;
  c.log_ratio = {0.0f, 90.0f, -3.0f, 0.0f};
  c.weight = {0.6f, 0.4f, 0.1f, 0.9f};
  std::vector<float> log_ratio, weight;
  OptionColumn(c, 1, false, &log_ratio, &weight);
  EXPECT_EQ(log_ratio, (std::vector<float>{90.0f, 0.0f}));
  EXPECT_EQ(weight, (std::vector<float>{0.4f, 0.9f}));
  OptionColumn(c, 1, true, &log_ratio, &weight);
  EXPECT_EQ(log_ratio, (std::vector<float>{0.0f, 0.0f}));
  OptionColumn(c, 0, true, &log_ratio, &weight);
  EXPECT_EQ(log_ratio, (std::vector<float>{0.0f, -3.0f}));  // ratios below 1 are kept
}

// A MOC iteration on the toy env trains every option on every row.
TEST(Moc, TrainsEveryOptionOnEveryRow) {
  const Json manifest = {{"name", "moc_test"},
                         {"env", "ToyPush"},
                         {"algorithm", {{"name", "moc"}, {"options", 3}, {"horizon", 130}, {"epochs", 2}, {"minibatch", 32}}}};
  auto moc = BuildAlgorithm(manifest, 1);
  const Json m = moc->Iterate();
  EXPECT_EQ(m["ppo_steps"], 3 * 2 * (130 / 32));  // options × epochs × floor(N / minibatch)
  EXPECT_TRUE(m.contains("eta_coin"));
}

// The learner contract beyond the catalogue suite's configuration: three options, a decaying k,
// 2HER's virtual goal and the paper's relabel strategy on the object task.
TEST(Moc, KeepsTheLearnerContractWithThreeOptionsAnd2Her) {
  conformance::CheckLearnerConformance(
      {{"name", "moc_three_options"},
       {"env", {{"name", "ToyPush"}, {"max_episode_steps", 9}}},
       {"algorithm", {{"name", "moc"}, {"options", 3}, {"horizon", 31}, {"epochs", 1}, {"minibatch", 8},
                      {"hidden", 8}, {"eta", 0.5}}},
       {"wrappers", {{{"name", "2her"}, {"k", 2}, {"k_decay", 1}, {"filter", false}, {"cr", 0.8}}}},
       {"relabel", "future_paper"},
       {"run", {{"eval_every", 1}, {"eval_episodes", 1}}}},
      /*seed=*/4);
}

TEST(Moc, DefaultsAreTheReferences) {
  const Params p(ResolveParams(MocLearner::MakeSchema(), Json::object(), "algorithm"));
  EXPECT_EQ(p.Int("options"), 2);
  EXPECT_EQ(p.Int("horizon"), 2001);
  EXPECT_EQ(p.Int("epochs"), 10);
  EXPECT_EQ(p.Int("minibatch"), 64);
  EXPECT_DOUBLE_EQ(p.Double("eta"), 0.1);
  EXPECT_DOUBLE_EQ(p.Double("clip"), 0.2);
  EXPECT_FALSE(p.Bool("interest"));
}

}  // namespace
}  // namespace optionher::moc
