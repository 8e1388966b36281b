// The env contract (tests/conformance/env_conformance.h) over the whole catalogue: every rule on
// every registered env with its default parameters, once per physics engine an env offers (its
// `engine` parameter); the MuJoCo cases skip when the model files are missing. A new env is
// checked as soon as it registers; its other parameters are its own test's business.
#include <cctype>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/goal_env.h"
#include "core/registry.h"
#include "envs/fetch/mujoco_test_support.h"
#include "tests/conformance/env_conformance.h"
#include "tests/conformance/gtest_names.h"

namespace optionher {
namespace {

// One rule on one registered env on one of its engines.
struct EnvCase {
  std::string name;
  std::string engine;  // "" = the env has no engine choice
  const conformance::EnvRule* rule = nullptr;
  std::string test_name;
};

void PrintTo(const EnvCase& c, std::ostream* os) { *os << c.name << " " << c.engine << " " << c.rule->id; }

class EnvConformance : public ::testing::TestWithParam<EnvCase> {};

TEST_P(EnvConformance, KeepsTheRule) {
  const EnvCase& c = GetParam();
  if (c.engine == "mujoco" && fetch::testing::MujocoTestAssets().empty()) GTEST_SKIP() << fetch::testing::kNoMujocoAssets;
  const nlohmann::json params = c.engine == "mujoco" ? fetch::testing::MujocoParams()
                                : c.engine.empty()   ? nlohmann::json::object()
                                                     : nlohmann::json{{"engine", c.engine}};
  conformance::CheckEnvRule(*c.rule, c.name, params);
}

std::vector<std::string> RegisteredEnvs() { return Registry<GoalEnv>::Get().Names(); }

// Every rule × every registered env, once per value of its `engine` parameter if it has one.
std::vector<EnvCase> EnvCases() {
  std::vector<EnvCase> cases;
  std::vector<std::string> labels;
  for (const std::string& name : RegisteredEnvs()) {
    std::vector<std::string> engines;
    for (const ParamSpec& spec : Registry<GoalEnv>::Get().Find(name).info.schema) {
      if (spec.name == "engine") engines = spec.choices;
    }
    if (engines.empty()) engines = {""};
    for (const std::string& engine : engines) {
      for (const auto& rule : conformance::EnvRules()) {
        cases.push_back({name, engine, &rule, ""});
        labels.push_back(name + (engine.empty() ? "" : "_" + engine) + "__" + rule.id);
      }
    }
  }
  const std::vector<std::string> names = conformance::GtestNames(labels);
  for (size_t i = 0; i < cases.size(); ++i) cases[i].test_name = names[i];
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, EnvConformance, ::testing::ValuesIn(EnvCases()),
                         [](const auto& info) { return info.param.test_name; });

TEST(EnvCatalogue, HasEnvs) { EXPECT_FALSE(RegisteredEnvs().empty()); }

// Plugin names need not be GoogleTest identifiers: the suite's case names are made valid and
// distinct, so an env called "Point-Mass" cannot abort the test binary.
TEST(GtestNames, MakesAnyLabelAValidDistinctName) {
  const std::vector<std::string> names =
      conformance::GtestNames({"Point-Mass", "Point_Mass", "FetchPush-v2.mujoco", "", "Point-Mass", "a b"});
  EXPECT_EQ(names, (std::vector<std::string>{"Point_Mass", "Point_Mass_2", "FetchPush_v2_mujoco", "_",
                                             "Point_Mass_3", "a_b"}));
  for (const std::string& name : names) {
    for (char c : name) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_') << name;
  }
}

}  // namespace
}  // namespace optionher
