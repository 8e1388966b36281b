// The two update backends against each other — the hand-written kernels (fused) and LibTorch
// autograd (torch) — on random networks and inputs, and each backend's losses against values
// computed by hand on a network whose trunks output zero.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "plugins/option_critic/update_backend.h"

namespace optionher::oc {
namespace {

constexpr int kRows = 37;

// A network with every parameter perturbed, so no head is near its tiny initial values.
OptionCriticNetwork RandomNetwork(const NetworkShape& shape, uint64_t seed) {
  OptionCriticNetwork net(shape);
  Rng rng(seed);
  net.Initialise(rng, true);
  for (const ParamBlock& b : net.layout().blocks()) {
    for (std::size_t i = 0; i < b.size; ++i) net.params()[b.offset + i] += static_cast<float>(0.3 * rng.Normal());
  }
  return net;
}

std::vector<float> RandomVector(std::size_t n, Rng& rng, double scale = 1.0) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(scale * rng.Normal());
  return v;
}

void ExpectClose(const std::vector<float>& got, const std::vector<float>& want, double tolerance,
                 const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  double scale = 1e-3;
  for (float w : want) scale = std::max(scale, double(std::fabs(w)));
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_NEAR(got[i], want[i], tolerance * scale) << what << " at " << i;
  }
}

// Parameter: the number of options.
class KernelsTest : public ::testing::TestWithParam<int> {
 protected:
  NetworkShape Shape() const { return NetworkShape{11, 16, GetParam(), 3}; }
  std::unique_ptr<UpdateBackend> fused_ = MakeFusedBackend(), torch_ = MakeTorchBackend();
};

TEST_P(KernelsTest, StateValuesMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 1);
  Rng rng(2);
  const std::vector<float> z = RandomVector(static_cast<size_t>(kRows) * Shape().input, rng);
  for (bool interest : {false, true}) {
    StateValues v, r;
    fused_->EvaluateStates(net, z.data(), kRows, interest, &v);
    torch_->EvaluateStates(net, z.data(), kRows, interest, &r);
    EXPECT_EQ(v.count, r.count);
    EXPECT_EQ(v.options, r.options);
    ExpectClose(v.q, r.q, 1e-5, "q");
    ExpectClose(v.beta, r.beta, 1e-5, "beta");
    ExpectClose(v.omega, r.omega, 1e-5, "omega");
    ExpectClose(v.interest, r.interest, 1e-5, "interest");
    ExpectClose(v.pi_i, r.pi_i, 1e-5, "pi_i");
    ExpectClose(v.value, r.value, 1e-5, "value");
  }
}

TEST_P(KernelsTest, ActionLogProbsMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 3);
  Rng rng(4);
  const int options = Shape().options;
  const std::vector<float> z = RandomVector(static_cast<size_t>(kRows) * Shape().input, rng);
  const std::vector<float> a = RandomVector(static_cast<size_t>(kRows) * Shape().actions, rng);
  for (UpdateBackend* backend : {fused_.get(), torch_.get()}) {
    std::vector<float> all(static_cast<size_t>(kRows) * options), one(kRows), want(kRows);
    backend->ActionLogProbs(net, z.data(), a.data(), kRows, all.data());
    for (int o = 0; o < options; ++o) {
      backend->ActionLogProbs(net, z.data(), a.data(), kRows, o, one.data());
      torch_->ActionLogProbs(net, z.data(), a.data(), kRows, o, want.data());
      ExpectClose(one, want, 1e-5, "logp");
      for (int j = 0; j < kRows; ++j) EXPECT_EQ(all[static_cast<size_t>(j) * options + o], one[j]) << backend->name();
    }
  }
}

TEST_P(KernelsTest, PpoLossAndGradientMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 5);
  Rng rng(6);
  const int n = kRows;
  const std::vector<float> z = RandomVector(static_cast<size_t>(n) * Shape().input, rng);
  const std::vector<float> actions = RandomVector(static_cast<size_t>(n) * Shape().actions, rng);
  const std::vector<float> advantage = RandomVector(n, rng), target = RandomVector(n, rng);
  const std::vector<float> log_ratio = RandomVector(n, rng, 0.3);
  std::vector<float> weight(n), logp_old(n);
  for (float& w : weight) w = static_cast<float>(rng.Uniform());
  weight[3] = 0.0f;  // another option's row when MOC's η coin is 0
  for (int option = 0; option < Shape().options; ++option) {
    // Old log-probs spread the ratios well outside the clip range on both sides.
    torch_->ActionLogProbs(net, z.data(), actions.data(), n, option, logp_old.data());
    for (float& l : logp_old) l += static_cast<float>(0.6 * rng.Normal());
    const PpoMinibatch batch{n, z.data(), actions.data(), advantage.data(), target.data(),
                             logp_old.data(), log_ratio.data(), weight.data()};
    for (float dual_clip : {0.0f, 1.5f}) {
      std::vector<float> got_grad(net.size(), 0.0f), want_grad(net.size(), 0.0f);
      const PpoLosses got = fused_->PpoLossAndGradient(net, batch, option, 0.2f, 0.01f, got_grad.data(), dual_clip);
      const PpoLosses want = torch_->PpoLossAndGradient(net, batch, option, 0.2f, 0.01f, want_grad.data(), dual_clip);
      EXPECT_NEAR(got.policy, want.policy, 1e-5 * std::max(1.0, std::fabs(want.policy)));
      EXPECT_NEAR(got.value, want.value, 1e-5 * std::max(1.0, std::fabs(want.value)));
      EXPECT_NEAR(got.entropy, want.entropy, 1e-6);
      EXPECT_NEAR(got.mean_entropy, want.mean_entropy, 1e-5);
      EXPECT_NEAR(got.max_log_ratio, want.max_log_ratio, 1e-5 * std::max(1.0, std::fabs(want.max_log_ratio)));
      ExpectClose(got_grad, want_grad, 2e-5, "ppo gradient");
    }
  }
}

TEST_P(KernelsTest, TerminationLossAndGradientMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 7);
  Rng rng(8);
  const std::vector<float> z = RandomVector(static_cast<size_t>(kRows) * Shape().input, rng);
  const std::vector<float> adv = RandomVector(kRows, rng);
  std::vector<int> prev(kRows);
  for (int& o : prev) o = static_cast<int>(rng.UniformInt(0, Shape().options));
  std::vector<float> got_grad(net.size(), 0.0f), want_grad(net.size(), 0.0f);
  const double got = fused_->TerminationLossAndGradient(net, z.data(), kRows, prev.data(), adv.data(), got_grad.data());
  const double want =
      torch_->TerminationLossAndGradient(net, z.data(), kRows, prev.data(), adv.data(), want_grad.data());
  EXPECT_NEAR(got, want, 1e-6);
  ExpectClose(got_grad, want_grad, 2e-5, "termination gradient");
}

// The interest / policy-over-options inputs; `fixed` is the recorded π_Ω or I (rows sum to 1).
struct OptionPolicyInputs {
  std::vector<float> z, beta_prev, advantage, fixed;
  std::vector<int> option;
  OptionPolicyBatch batch;
};

OptionPolicyInputs RandomOptionPolicyInputs(const NetworkShape& shape, Rng& rng, float scale) {
  OptionPolicyInputs in;
  in.z = RandomVector(static_cast<size_t>(kRows) * shape.input, rng);
  in.advantage = RandomVector(kRows, rng);
  in.beta_prev.resize(kRows);
  for (float& b : in.beta_prev) b = static_cast<float>(rng.Uniform());
  in.option.resize(kRows);
  for (int& o : in.option) o = static_cast<int>(rng.UniformInt(0, shape.options));
  in.fixed.resize(static_cast<size_t>(kRows) * shape.options);
  for (int j = 0; j < kRows; ++j) {
    double total = 0.0;
    for (int o = 0; o < shape.options; ++o) total += in.fixed[j * shape.options + o] = 0.05f + static_cast<float>(rng.Uniform());
    for (int o = 0; o < shape.options; ++o) in.fixed[j * shape.options + o] /= static_cast<float>(total);
  }
  in.batch = OptionPolicyBatch{kRows, in.z.data(), in.option.data(), in.beta_prev.data(), in.advantage.data(), scale};
  return in;
}

TEST_P(KernelsTest, InterestLossAndGradientMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 9);
  Rng rng(10);
  for (float scale : {1.0f, 1.0f / kRows}) {
    const OptionPolicyInputs in = RandomOptionPolicyInputs(Shape(), rng, scale);
    std::vector<float> got_grad(net.size(), 0.0f), want_grad(net.size(), 0.0f);
    const double got = fused_->InterestLossAndGradient(net, in.batch, in.fixed.data(), got_grad.data());
    const double want = torch_->InterestLossAndGradient(net, in.batch, in.fixed.data(), want_grad.data());
    EXPECT_NEAR(got, want, 1e-5 * std::max(1.0, std::fabs(want)));
    ExpectClose(got_grad, want_grad, 2e-5, "interest gradient");
  }
}

TEST_P(KernelsTest, PolicyOverOptionsLossAndGradientMatchAutograd) {
  const OptionCriticNetwork net = RandomNetwork(Shape(), 11);
  Rng rng(12);
  for (float scale : {1.0f, 1.0f / kRows}) {
    const OptionPolicyInputs in = RandomOptionPolicyInputs(Shape(), rng, scale);
    std::vector<float> got_grad(net.size(), 0.0f), want_grad(net.size(), 0.0f);
    const double got =
        fused_->PolicyOverOptionsLossAndGradient(net, in.batch, in.fixed.data(), 0.01f, got_grad.data());
    const double want =
        torch_->PolicyOverOptionsLossAndGradient(net, in.batch, in.fixed.data(), 0.01f, want_grad.data());
    EXPECT_NEAR(got, want, 1e-5 * std::max(1.0, std::fabs(want)));
    ExpectClose(got_grad, want_grad, 2e-5, "policy-over-options gradient");
  }
}

INSTANTIATE_TEST_SUITE_P(Options, KernelsTest, ::testing::Values(1, 2, 4));

// --- Hand-computed losses: with every trunk weight at zero, tanh(0) = 0 and every head outputs
// its bias, so each loss is a closed-form function of the biases. Parameter: the backend.

class HandComputedLosses : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<UpdateBackend> backend_ = MakeUpdateBackend(GetParam());
};

OptionCriticNetwork BiasOnlyNetwork(const std::vector<float>& termination_b, const std::vector<float>& interest_b,
                                    const std::vector<float>& omega_b) {
  OptionCriticNetwork net(NetworkShape{2, 4, 2, 1});
  std::copy(termination_b.begin(), termination_b.end(), net.params() + net.layout().termination_b());
  std::copy(interest_b.begin(), interest_b.end(), net.params() + net.layout().interest_b());
  std::copy(omega_b.begin(), omega_b.end(), net.params() + net.layout().omega_b());
  return net;
}

TEST_P(HandComputedLosses, TerminationLossIsTheMeanOfBetaTimesAdvantage) {
  const OptionCriticNetwork net = BiasOnlyNetwork({0.0f, std::log(3.0f)}, {0, 0}, {0, 0});  // β = 0.5, 0.75
  const std::vector<float> z(4, 0.3f), adv = {2.0f, -1.0f};
  const std::vector<int> prev = {0, 1};
  std::vector<float> grad(net.size(), 0.0f);
  const double loss = backend_->TerminationLossAndGradient(net, z.data(), 2, prev.data(), adv.data(), grad.data());
  EXPECT_NEAR(loss, (0.5 * 2.0 + 0.75 * -1.0) / 2, 1e-6);
  // ∂/∂b_o = mean over rows with prev = o of A·β(1 − β).
  EXPECT_NEAR(grad[net.layout().termination_b()], 2.0 * 0.25 / 2, 1e-6);
  EXPECT_NEAR(grad[net.layout().termination_b() + 1], -1.0 * 0.75 * 0.25 / 2, 1e-6);
}

TEST_P(HandComputedLosses, InterestLossIsMinusTheSumOfBetaTimesPiITimesAdvantage) {
  // I = σ(0) = 0.5 and σ(ln 3) = 0.75; fixed π_Ω = (0.4, 0.6) → π_I(1) = 0.45/(0.2 + 0.45) = 9/13.
  const OptionCriticNetwork net = BiasOnlyNetwork({0, 0}, {0.0f, std::log(3.0f)}, {0, 0});
  const std::vector<float> z(4, -0.2f), omega = {0.4f, 0.6f, 0.4f, 0.6f}, beta = {0.5f, 0.2f}, adv = {1.0f, 3.0f};
  const std::vector<int> option = {1, 0};
  OptionPolicyBatch b{2, z.data(), option.data(), beta.data(), adv.data(), 1.0f};
  std::vector<float> grad(net.size(), 0.0f);
  const double loss = backend_->InterestLossAndGradient(net, b, omega.data(), grad.data());
  EXPECT_NEAR(loss, -(0.5 * 9.0 / 13 * 1.0 + 0.2 * 4.0 / 13 * 3.0), 1e-6);
  b.scale = 0.5f;
  std::fill(grad.begin(), grad.end(), 0.0f);
  EXPECT_NEAR(backend_->InterestLossAndGradient(net, b, omega.data(), grad.data()), loss / 2, 1e-6);
}

TEST_P(HandComputedLosses, PolicyOverOptionsLossAddsTheEntropyDividedByTheOptionCount) {
  // π_Ω = softmax(0, ln 2) = (1/3, 2/3); fixed interest (1, 1) → π_I = π_Ω.
  const OptionCriticNetwork net = BiasOnlyNetwork({0, 0}, {0, 0}, {0.0f, std::log(2.0f)});
  const std::vector<float> z(2, 0.0f), interest = {1.0f, 1.0f}, beta = {0.5f}, adv = {2.0f};
  const std::vector<int> option = {1};
  const OptionPolicyBatch b{1, z.data(), option.data(), beta.data(), adv.data(), 1.0f};
  std::vector<float> grad(net.size(), 0.0f);
  const double loss = backend_->PolicyOverOptionsLossAndGradient(net, b, interest.data(), 0.01f, grad.data());
  const double h = -(1.0 / 3 * std::log(1.0 / 3) + 2.0 / 3 * std::log(2.0 / 3)) / 2;
  EXPECT_NEAR(loss, -0.5 * (2.0 / 3) * 2.0 - 0.01 * h, 1e-6);
}

TEST_P(HandComputedLosses, PpoLossOfAnUnclippedRowIsMinusWeightTimesRatioTimesAdvantage) {
  OptionCriticNetwork net(NetworkShape{2, 4, 2, 1});  // mean 0, log-std 0: π = N(0, 1)
  const std::vector<float> z(2, 0.0f), a = {0.5f};
  const float logp = static_cast<float>(-0.5 * 0.25 - 0.5 * std::log(2 * M_PI));
  const std::vector<float> adv = {2.0f}, ret = {1.5f}, logp_old = {logp - 0.1f}, log_ratio = {0.05f}, w = {0.5f};
  const PpoMinibatch b{1, z.data(), a.data(), adv.data(), ret.data(), logp_old.data(), log_ratio.data(), w.data()};
  std::vector<float> grad(net.size(), 0.0f);
  const PpoLosses l = backend_->PpoLossAndGradient(net, b, 1, 0.2f, 0.1f, grad.data(), 0.0f);
  const double r = std::exp(0.15);  // inside [0.8, 1.2]
  EXPECT_NEAR(l.policy, -0.5 * r * 2.0, 1e-5);
  EXPECT_NEAR(l.value, 1.5 * 1.5 * std::exp(0.05) * 0.5, 1e-5);  // Q = 0
  EXPECT_NEAR(l.entropy, -0.1 * 0.5 * std::log(2 * M_PI * std::exp(1.0)), 1e-6);
  // A clipped row (r = e^0.5 > 1.2 with Â > 0) contributes no policy gradient.
  const std::vector<float> far_old = {logp - 0.45f};
  const PpoMinibatch clipped{1, z.data(), a.data(), adv.data(), ret.data(), far_old.data(), log_ratio.data(), w.data()};
  std::vector<float> g2(net.size(), 0.0f);
  const PpoLosses l2 = backend_->PpoLossAndGradient(net, clipped, 1, 0.2f, 0.0f, g2.data(), 0.0f);
  EXPECT_NEAR(l2.policy, -0.5 * 1.2 * 2.0, 1e-5);
  EXPECT_EQ(g2[net.layout().mean_b() + 1], 0.0f);
  EXPECT_EQ(g2[net.layout().log_std() + 1], 0.0f);
  EXPECT_NE(grad[net.layout().mean_b() + 1], 0.0f);
}

TEST_P(HandComputedLosses, RowsWithoutGradientCannotTurnAnOverflowedRatioIntoNaN) {
  OptionCriticNetwork net(NetworkShape{2, 4, 2, 1});
  const std::vector<float> z(4, 0.0f), a = {0.5f, -0.5f}, adv = {1.0f, 2.0f}, ret = {0.0f, 0.0f};
  // Row 0 has weight 0 and a ratio of e^200 (∞ in float32); row 1 is clipped with an ∞ ratio
  // and a positive advantage. Neither has a gradient.
  const std::vector<float> logp_old = {0.0f, -200.0f}, log_ratio = {200.0f, 0.0f}, w = {0.0f, 1.0f};
  const PpoMinibatch b{2, z.data(), a.data(), adv.data(), ret.data(), logp_old.data(), log_ratio.data(), w.data()};
  std::vector<float> grad(net.size(), 0.0f);
  const PpoLosses l = backend_->PpoLossAndGradient(net, b, 0, 0.2f, 0.0f, grad.data(), 0.0f);
  EXPECT_TRUE(std::isfinite(l.policy));
  EXPECT_TRUE(std::isfinite(l.value));
  for (float g : grad) ASSERT_TRUE(std::isfinite(g));
  EXPECT_EQ(grad[net.layout().mean_b()], 0.0f);
}

// The guard `ppo_dual_clip`: a row with Â < 0 and a ratio that overflows float32 (a relabelled
// action far in the tails of π_old) makes the plain objective −∞ and its gradient ∞; with a dual
// clip c the row contributes −w·c·Â and no gradient.
TEST_P(HandComputedLosses, DualClipBoundsNegativeAdvantageRowsWhoseRatioOverflows) {
  OptionCriticNetwork net(NetworkShape{2, 4, 2, 1});
  const std::vector<float> z(4, 0.0f), a = {0.5f, -0.5f}, adv = {-1.0f, 2.0f}, ret = {0.0f, 0.0f};
  const std::vector<float> logp_old = {-200.0f, -1.0f}, log_ratio = {0.0f, 0.0f}, w = {0.5f, 1.0f};
  const PpoMinibatch b{2, z.data(), a.data(), adv.data(), ret.data(), logp_old.data(), log_ratio.data(), w.data()};
  std::vector<float> plain(net.size(), 0.0f), guarded(net.size(), 0.0f);
  const PpoLosses lp = backend_->PpoLossAndGradient(net, b, 0, 0.2f, 0.0f, plain.data(), 0.0f);
  EXPECT_FALSE(std::isfinite(lp.policy));
  EXPECT_GT(lp.max_log_ratio, 88.0);  // exp of it is ∞ in float32
  const PpoLosses lg = backend_->PpoLossAndGradient(net, b, 0, 0.2f, 0.0f, guarded.data(), 3.0f);
  for (float g : guarded) ASSERT_TRUE(std::isfinite(g));
  // Row 0: −w·c·Â / n; row 1 (Â > 0, r = e^(log π + 1) inside the clip): −w·r·Â / n.
  const double logp = -0.5 * 0.25 - 0.5 * std::log(2 * M_PI);
  EXPECT_NEAR(lg.policy, -(0.5 * 3.0 * -1.0) / 2 - (1.0 * std::exp(logp + 1.0) * 2.0) / 2, 1e-5);
}

TEST_P(HandComputedLosses, DualClipChangesNothingForRowsWithinIt) {
  OptionCriticNetwork net(NetworkShape{2, 4, 2, 1});
  const std::vector<float> z(4, 0.0f), a = {0.5f, -0.5f}, adv = {-1.0f, 2.0f}, ret = {0.3f, 0.0f};
  const std::vector<float> logp_old = {-0.5f, -1.5f}, log_ratio = {-0.1f, 0.0f}, w = {0.5f, 1.0f};
  const PpoMinibatch b{2, z.data(), a.data(), adv.data(), ret.data(), logp_old.data(), log_ratio.data(), w.data()};
  std::vector<float> plain(net.size(), 0.0f), guarded(net.size(), 0.0f);
  const PpoLosses lp = backend_->PpoLossAndGradient(net, b, 0, 0.2f, 0.01f, plain.data(), 0.0f);
  const PpoLosses lg = backend_->PpoLossAndGradient(net, b, 0, 0.2f, 0.01f, guarded.data(), 3.0f);
  EXPECT_EQ(lp.policy, lg.policy);
  EXPECT_EQ(lp.value, lg.value);
  EXPECT_EQ(plain, guarded);
}

INSTANTIATE_TEST_SUITE_P(Backends, HandComputedLosses, ::testing::ValuesIn(UpdateBackendNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace optionher::oc
