// The conformance checks fail a broken plugin, and each failure names the rule it breaks. The
// broken env lives only in this binary, which runs no catalogue suite.
#include <cctype>
#include <optional>
#include <string>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "core/goal_env.h"
#include "core/registry.h"
#include "tests/conformance/env_conformance.h"

namespace optionher {
namespace {

// A 1-D env with the mistakes a new author makes: a spec name other than its registered name, a
// reward of 0.5 and no error when stepped after the end of an episode.
class BrokenEnv : public GoalEnv {
 public:
  BrokenEnv() {
    spec_.name = "broken";
    spec_.obs_dim = spec_.goal_dim = spec_.action_dim = 1;
    spec_.max_episode_steps = 3;
    spec_.distance_threshold = 0.05;
  }
  const EnvSpec& spec() const override { return spec_; }
  GoalObs Reset(std::optional<uint64_t>) override {
    steps_ = 0;
    return {{0.0}, {0.0}, {1.0}};
  }
  StepResult Step(const std::vector<double>& action) override {
    CheckAction(action, 1, spec_.name);
    ++steps_;
    StepResult r;
    r.obs = {{0.0}, {0.0}, {1.0}};
    r.reward = 0.5;
    r.truncated = steps_ >= spec_.max_episode_steps;
    return r;
  }
  nlohmann::json Snapshot() const override { return {{"steps", steps_}}; }
  void Restore(const nlohmann::json& s) override { steps_ = s.at("steps"); }
  int elapsed_steps() const override { return steps_; }

 private:
  EnvSpec spec_;
  int steps_ = 0;
};

OPTIONHER_REGISTER(GoalEnv, PluginInfo{"env", "Broken-Env", "breaks three conformance rules (tests only)", {}},
                   [](const Params&) { return std::make_unique<BrokenEnv>(); });

const conformance::EnvRule& Rule(const std::string& id) {
  for (const auto& rule : conformance::EnvRules()) {
    if (rule.id == id) return rule;
  }
  throw std::logic_error("no rule " + id);
}

// Every failure message of one rule on the broken env, one per line.
std::string Failures(const char* id) {
  ::testing::TestPartResultArray results;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    conformance::CheckEnvRule(Rule(id), "Broken-Env", nlohmann::json::object());
  }
  std::string all;
  for (int i = 0; i < results.size(); ++i) all += std::string(results.GetTestPartResult(i).message()) + "\n";
  return all;
}

bool Says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ConformanceMessages, TheSpecNameMustBeTheRegisteredName) {
  const std::string failures = Failures("SpecIsConsistent");
  EXPECT_TRUE(Says(failures, "spec().name must be the name the env is registered under")) << failures;
  EXPECT_TRUE(Says(failures, "env conformance rule SpecIsConsistent (docs/ADDING_A_PLUGIN.md): spec().name is the "
                             "registered name"))
      << failures;
  EXPECT_TRUE(Says(failures, "[env 'Broken-Env', parameters {}]")) << failures;
}

TEST(ConformanceMessages, RewardsMustBeZeroOrMinusOne) {
  const std::string failures = Failures("StepsAreWellFormedAndRewardsZeroOrMinusOne");
  EXPECT_TRUE(Says(failures, "reward 0.5 is neither 0 nor -1")) << failures;
  EXPECT_TRUE(Says(failures, "every reward is exactly 0 or -1")) << failures;
}

TEST(ConformanceMessages, SteppingAfterTheEndMustThrowUserError) {
  const std::string failures = Failures("EpisodesEndAndSteppingAfterTheEndThrows");
  EXPECT_TRUE(Says(failures, "Step() on a finished episode (before Reset) must throw UserError")) << failures;
}

TEST(ConformanceMessages, TheRulesItKeepsPass) {
  for (const char* id : {"ComputeRewardIsBatched", "BadActionsAreRejectedAndChangeNothing", "SameSeedSameObservations",
                         "RestoreContinuesBitForBit"}) {
    EXPECT_EQ(Failures(id), "") << id;
  }
}

TEST(ConformanceMessages, EveryRuleHasAValidTestNameAndAStatement) {
  for (const auto& rule : conformance::EnvRules()) {
    EXPECT_FALSE(rule.statement.empty()) << rule.id;
    for (char c : rule.id) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c))) << rule.id;
  }
}

}  // namespace
}  // namespace optionher
