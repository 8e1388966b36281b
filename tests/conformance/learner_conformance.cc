#include "tests/conformance/learner_conformance.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/algorithm.h"
#include "core/runner.h"
#include "tests/conformance/gtest_names.h"
#include "tests/support/run_metrics.h"

namespace optionher::conformance {
namespace {

using optionher::testing::WithoutTimings;

using Json = nlohmann::json;

// A fresh folder per call, so tests that run side by side never share one.
std::filesystem::path CheckpointDir(const Json& manifest) {
  static std::atomic<int> calls{0};
  const std::string label = manifest.value("name", std::string("learner")) + "_" + std::to_string(calls++);
  const auto dir = std::filesystem::path(::testing::TempDir()) /
                   ("learner_conformance_" + std::to_string(::getpid()) + "_" + GtestNames({label}).front());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void Check(const Json& raw_manifest, long long seed) {
  std::unique_ptr<Algorithm> learner;
  ASSERT_NO_THROW(learner = BuildAlgorithm(raw_manifest, seed)) << "the learner does not build from the manifest";
  for (int i = 0; i < 2; ++i) {
    const Json m = learner->Iterate();
    ASSERT_TRUE(m.is_object()) << "Iterate() must return a JSON object, got " << m.dump();
    for (const auto& [key, value] : m.items()) {
      bool numeric = value.is_number();
      if (value.is_array()) {
        numeric = true;
        for (const Json& x : value) numeric = numeric && x.is_number();
      }
      EXPECT_TRUE(numeric) << "metric '" << key << "' is " << value.dump() << ", not a number or array of numbers";
    }
  }
  EXPECT_EQ(learner->iterations_done(), 2) << "iterations_done() after two Iterate() calls";
  EXPECT_GT(learner->env_steps(), 0) << "env_steps() after two iterations";
  const auto dir = CheckpointDir(raw_manifest);
  learner->Save(dir.string());

  auto resumed = BuildAlgorithm(raw_manifest, seed);
  resumed->Load(dir.string());
  EXPECT_EQ(resumed->iterations_done(), 2) << "iterations_done() after Load()";
  EXPECT_EQ(resumed->env_steps(), learner->env_steps()) << "env_steps() after Load()";
  EXPECT_EQ(WithoutTimings(resumed->Iterate()), WithoutTimings(learner->Iterate()))
      << "the iteration after Load() differs from the one the saved learner runs";
  std::filesystem::remove_all(dir);
}

}  // namespace

void CheckLearnerConformance(const Json& raw_manifest, long long seed) {
  SCOPED_TRACE(std::string("learner conformance (docs/ADDING_A_PLUGIN.md): ") + kLearnerRules + " [manifest " +
               raw_manifest.dump() + ", seed " + std::to_string(seed) + "]");
  Check(raw_manifest, seed);
}

}  // namespace optionher::conformance
