// The contract every env keeps (GoalEnv in core/goal_env.h), as checks a test can call.
//
// The catalogue suite (env_conformance_test.cc) runs every rule on every registered env with its
// default parameters (once per `engine` choice). An env whose other parameters change what it
// does calls the checks from its own test with those parameters:
//
//   TEST(BitFlipping, KeepsTheEnvContractWithOtherSizes) {
//     conformance::CheckEnvConformance("BitFlipping", {{"n", 3}, {"max_episode_steps", 5}});
//   }
//
// Failures are GoogleTest failures of the calling test, each traced with the rule it breaks.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace optionher::conformance {

struct EnvRule {
  std::string id;         // a GoogleTest-safe name, e.g. "RewardsAreZeroOrMinusOne"
  std::string statement;  // the rule, as docs/ADDING_A_PLUGIN.md states it
  void (*check)(const std::string& name, const nlohmann::json& params);
};

// Every rule, in the order the doc lists them.
const std::vector<EnvRule>& EnvRules();

// Runs every rule on the env registered as `name`, built with `params`.
void CheckEnvConformance(const std::string& name, const nlohmann::json& params = nlohmann::json::object());

// Runs one rule, tracing each of its failures with the rule's statement.
void CheckEnvRule(const EnvRule& rule, const std::string& name, const nlohmann::json& params);

}  // namespace optionher::conformance
