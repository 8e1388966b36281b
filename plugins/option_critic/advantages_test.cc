#include "plugins/option_critic/advantages.h"

#include <cmath>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

// Three rows and a bootstrap state with two options and hand-set network values.
struct Fixture {
  Batch batch;
  StateValues values;

  Fixture() {
    batch.rows = RowBuffer(1, 1);
    const double s = 0.0;
    // (option, prev option, episode start, reward)
    const int options[3] = {0, 1, 1}, prev[3] = {0, 0, 1};
    const bool start[3] = {true, false, false};
    const double reward[3] = {-1, 0, -1};
    for (int t = 0; t < 3; ++t) batch.rows.Append(&s, RowMeta{{0.0f}, options[t], prev[t], start[t]}, false, reward[t]);
    batch.bootstrap = BootstrapState{{0.0}, 0, 1, false};
    values.count = 4;
    values.options = 2;
    values.q = {1.0f, 2.0f, 0.5f, -1.0f, 3.0f, 1.5f, -2.0f, 0.0f};
    values.beta = {0.5f, 0.25f, 0.1f, 0.9f, 0.4f, 0.6f, 0.2f, 0.8f};
    values.pi_i = {0.5f, 0.5f, 0.25f, 0.75f, 0.5f, 0.5f, 0.1f, 0.9f};
    values.value.resize(4);
    for (int j = 0; j < 4; ++j) values.value[j] = values.pi_i[2 * j] * values.q[2 * j] + values.pi_i[2 * j + 1] * values.q[2 * j + 1];
  }
  double Q(int j, int o) const { return values.q[2 * j + o]; }
  double B(int j, int o) const { return values.beta[2 * j + o]; }
  double V(int j) const { return values.value[j]; }
  double U(int j, int o) const { return (1 - B(j, o)) * Q(j, o) + B(j, o) * V(j); }
};

TEST(Advantages, OptionValueGaeFollowsTheExecutedOptions) {
  Fixture f;
  const double g = 0.99, l = 0.95;
  const Advantages a = ComputeAdvantages(f.batch, f.values, g, l, false);
  // Executed options 0, 1, 1 and the bootstrap's option 0: Q(s_t, o_t) = 1.0, −1.0, 1.5, −2.0.
  const double d2 = -1 + g * f.Q(3, 0) - f.Q(2, 1);
  const double d1 = 0 + g * f.Q(2, 1) - f.Q(1, 1);
  const double d0 = -1 + g * f.Q(1, 1) - f.Q(0, 0);
  const double a2 = d2, a1 = d1 + g * l * a2, a0 = d0 + g * l * a1;
  EXPECT_NEAR(a.target[0], a0 + f.Q(0, 0), 1e-6);
  EXPECT_NEAR(a.target[1], a1 + f.Q(1, 1), 1e-6);
  EXPECT_NEAR(a.target[2], a2 + f.Q(2, 1), 1e-6);
  const double mean = (a0 + a1 + a2) / 3;
  const double sd = std::sqrt(((a0 - mean) * (a0 - mean) + (a1 - mean) * (a1 - mean) + (a2 - mean) * (a2 - mean)) / 3);
  EXPECT_NEAR(a.option[0], (a0 - mean) / sd, 1e-6);
  EXPECT_NEAR(a.option[2], (a2 - mean) / sd, 1e-6);
}

TEST(Advantages, OptionPolicyGaeUsesUOfTheArrivingOption) {
  Fixture f;
  const double g = 0.9, l = 0.5;
  const Advantages a = ComputeAdvantages(f.batch, f.values, g, l, false);
  // Arriving options 0, 0, 1 and the bootstrap's 1.
  const double d2 = -1 + g * f.U(3, 1) - f.U(2, 1);
  const double d1 = 0 + g * f.U(2, 1) - f.U(1, 0);
  const double d0 = -1 + g * f.U(1, 0) - f.U(0, 0);
  EXPECT_NEAR(a.omega[2], d2, 1e-6);
  EXPECT_NEAR(a.omega[1], d1 + g * l * d2, 1e-6);
  EXPECT_NEAR(a.omega[0], d0 + g * l * (d1 + g * l * d2), 1e-6);
}

TEST(Advantages, TerminationAdvantageIsQMinusVOfTheArrivingOption) {
  Fixture f;
  const Advantages a = ComputeAdvantages(f.batch, f.values, 0.99, 0.95, false);
  EXPECT_NEAR(a.termination[0], f.Q(0, 0) - f.V(0), 1e-6);
  EXPECT_NEAR(a.termination[1], f.Q(1, 0) - f.V(1), 1e-6);
  EXPECT_NEAR(a.termination[2], f.Q(2, 1) - f.V(2), 1e-6);
  EXPECT_NEAR(a.beta_prev[1], f.B(1, 0), 1e-7);
  EXPECT_NEAR(a.beta_prev[2], f.B(2, 1), 1e-7);
}

TEST(Advantages, ABootstrapThatStartsAnEpisodeAddsNoValue) {
  Fixture f;
  f.batch.bootstrap.episode_start = true;
  const Advantages a = ComputeAdvantages(f.batch, f.values, 0.99, 0.95, false);
  EXPECT_NEAR(a.target[2], -1.0, 1e-6);  // A2 = r − Q(s2, o2), G = A + Q = r
  EXPECT_NEAR(a.omega[2], -1.0 - f.U(2, 1), 1e-6);
}

TEST(Advantages, SequenceStartsCutTheTraceOnlyWhenAsked) {
  Fixture f;
  f.batch.rows.sequence_start[2] = 1;
  const Advantages across = ComputeAdvantages(f.batch, f.values, 0.99, 0.95, false);
  const Advantages cut = ComputeAdvantages(f.batch, f.values, 0.99, 0.95, true);
  EXPECT_NEAR(cut.target[1], 0.0, 1e-6);  // row 1 no longer bootstraps from row 2: G = r
  EXPECT_NE(across.target[1], cut.target[1]);
  EXPECT_EQ(across.target[2], cut.target[2]);
}

}  // namespace
}  // namespace optionher::oc
