// Every manifest shipped in experiments/ validates, sweep cells included: the manifests behind
// the paper's numbers must never rot when a plugin's parameters change.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/command.h"

namespace {

TEST(Experiments, EveryShippedManifestValidates) {
  // validate builds every cell's env, and the MuJoCo cells need Gymnasium-Robotics' model files:
  // use the build's test copy when there is one. Without it, such a manifest must fail saying
  // what to set.
  const std::filesystem::path assets = OPTIONHER_FETCH_TEST_ASSETS;
  std::error_code ec;
  const bool have_assets = std::filesystem::is_regular_file(assets / "fetch" / "push.xml", ec);
  if (have_assets) ::setenv("OPTIONHER_FETCH_ASSETS", assets.c_str(), 1);
  int count = 0;
  const auto root = std::filesystem::path(OPTIONHER_SOURCE_DIR) / "experiments";
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".json") continue;
    const auto r = optionher::testing::RunOptionher("validate " + e.path().string());
    ++count;
    if (!have_assets && r.code == 2 && r.output.find("OPTIONHER_FETCH_ASSETS") != std::string::npos) continue;
    EXPECT_EQ(r.code, 0) << e.path() << ": " << r.output;
  }
  // quickstart, four paper tasks, four ablations.
  EXPECT_GE(count, 9);
}

}  // namespace
