// `optionher bench env` times every engine of an env in one run and says why one was skipped.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "envs/fetch/mujoco_test_support.h"
#include "tests/support/command.h"

namespace optionher {
namespace {

using testing::CommandResult;

// `optionher bench env ARGS --json` with $OPTIONHER_FETCH_ASSETS set to `assets` ("" = unset).
CommandResult Bench(const std::string& args, const std::string& assets) {
  const std::string environment =
      assets.empty() ? "env -u OPTIONHER_FETCH_ASSETS " : "env OPTIONHER_FETCH_ASSETS='" + assets + "' ";
  return testing::RunCommand(environment + OPTIONHER_BINARY + " bench env " + args + " 2>&1");
}

TEST(BenchEnv, TimesBothFetchEnginesAndTheirRatio) {
  const std::string assets = fetch::testing::MujocoTestAssets();
  if (assets.empty()) GTEST_SKIP() << fetch::testing::kNoMujocoAssets;
  const CommandResult r = Bench("--env FetchReach --steps 60 --json", assets);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto out = nlohmann::json::parse(r.output);
  ASSERT_EQ(out["engines"].size(), 2u) << r.output;
  EXPECT_EQ(out["engines"][0]["engine"], "bullet");
  EXPECT_EQ(out["engines"][1]["engine"], "mujoco");
  for (const auto& run : out["engines"]) EXPECT_GT(run["steps_per_second"].get<double>(), 0.0) << run.dump();
  EXPECT_GT(out["engines"][1]["first_engine_speedup_cpu"].get<double>(), 0.0);
  EXPECT_EQ(out["steps_per_second"], out["engines"][0]["steps_per_second"]);

  const CommandResult text = Bench("--env FetchReach --steps 60", assets);
  EXPECT_NE(text.output.find("bullet / mujoco:"), std::string::npos) << text.output;
}

TEST(BenchEnv, WithoutModelFilesTimesBulletAndSaysWhy) {
  const CommandResult r = Bench("--env FetchPush --steps 60 --json", "");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto out = nlohmann::json::parse(r.output);
  ASSERT_EQ(out["engines"].size(), 2u);
  EXPECT_GT(out["engines"][0]["steps_per_second"].get<double>(), 0.0);
  EXPECT_NE(out["engines"][1]["skipped"].get<std::string>().find("OPTIONHER_FETCH_ASSETS"), std::string::npos);
}

TEST(BenchEnv, AnEngineAskedForByNameMustBuild) {
  const CommandResult r =
      Bench("--env FetchPush --steps 60 --params '{\"engine\": \"mujoco\", \"model_dir\": \"/nonexistent\"}'", "");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("OPTIONHER_FETCH_ASSETS"), std::string::npos) << r.output;
}

TEST(BenchEnv, AnEnvWithoutEnginesIsTimedOnce) {
  const CommandResult r = Bench("--env BitFlipping --steps 60 --json", "");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto out = nlohmann::json::parse(r.output);
  ASSERT_EQ(out["engines"].size(), 1u);
  EXPECT_GT(out["steps_per_second"].get<double>(), 0.0);
}

}  // namespace
}  // namespace optionher
