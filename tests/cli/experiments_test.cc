// Every manifest shipped in experiments/ validates, sweep cells included: the manifests behind
// the paper's numbers must never rot when a plugin's parameters change.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/command.h"

namespace {

TEST(Experiments, EveryShippedManifestValidates) {
  int count = 0;
  const auto root = std::filesystem::path(OPTIONHER_SOURCE_DIR) / "experiments";
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".json") continue;
    const auto r = optionher::testing::RunOptionher("validate " + e.path().string());
    EXPECT_EQ(r.code, 0) << e.path() << ": " << r.output;
    ++count;
  }
  // quickstart, four paper tasks, four ablations.
  EXPECT_GE(count, 9);
}

}  // namespace
