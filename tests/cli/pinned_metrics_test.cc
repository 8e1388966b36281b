// Pins the metrics of short runs through every hindsight path the option-critic learners take
// (2HER with its cut-off and k decay, HER with per-option updates, boundary pieces kept until
// their episode ends). A refactor of the rollout or the hindsight pipeline must leave every number
// as it was: the goldens in tests/data/pinned/ were written by the build they pin, and a change
// that is meant to alter them rewrites them with OPTIONHER_UPDATE_PINNED=1 (then say why in the
// commit).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "tests/core/test_dir.h"
#include "tests/support/command.h"
#include "tests/support/run_metrics.h"

namespace {

namespace fs = std::filesystem;

// Same machine, same build options: the numbers agree exactly. The relative slack only absorbs a
// libm or CPU that rounds a last bit differently elsewhere.
constexpr double kRelativeSlack = 1e-9;

void ExpectClose(const nlohmann::json& want, const nlohmann::json& got, const std::string& where) {
  if (want.is_number() && got.is_number()) {
    const double a = want.get<double>(), b = got.get<double>();
    EXPECT_LE(std::abs(a - b), kRelativeSlack * std::max(1.0, std::abs(a))) << where << ": pinned " << a << ", now " << b;
  } else if (want.is_array() && got.is_array() && want.size() == got.size()) {
    for (size_t i = 0; i < want.size(); ++i) ExpectClose(want[i], got[i], where + "[" + std::to_string(i) + "]");
  } else {
    EXPECT_EQ(want, got) << where;
  }
}

class PinnedMetrics : public ::testing::TestWithParam<std::string> {};

TEST_P(PinnedMetrics, MatchThePinnedRun) {
  const fs::path data = fs::path(OPTIONHER_SOURCE_DIR) / "tests" / "data" / "pinned";
  const fs::path manifest = data / (GetParam() + ".json");
  const fs::path golden = data / (GetParam() + ".metrics.jsonl");
  const std::string dir = optionher::testing::FreshTestDir();
  const auto r = optionher::testing::RunOptionher("run " + manifest.string() + " --out " + dir + " --no-progress");
  ASSERT_EQ(r.code, 0) << r.output;
  fs::path seed_dir;
  for (const auto& e : fs::directory_iterator(dir)) seed_dir = e.path();
  const std::vector<nlohmann::json> now = optionher::testing::MetricsWithoutTiming(seed_dir.string());

  if (std::getenv("OPTIONHER_UPDATE_PINNED") != nullptr) {
    std::string text;
    for (const auto& m : now) text += m.dump() + "\n";
    optionher::WriteFileAtomic(golden.string(), text);
    GTEST_SKIP() << "rewrote " << golden;
  }
  std::vector<nlohmann::json> pinned;
  for (const auto& line : optionher::ReadCompleteLines(golden.string())) pinned.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(pinned.size(), now.size()) << "iterations";
  for (size_t i = 0; i < pinned.size(); ++i) {
    for (const auto& [key, value] : pinned[i].items()) {
      ASSERT_TRUE(now[i].contains(key)) << "iteration " << i << " lost metric " << key;
      ExpectClose(value, now[i][key], "iteration " + std::to_string(i) + " " + key);
    }
    for (const auto& [key, value] : now[i].items()) EXPECT_TRUE(pinned[i].contains(key)) << "new metric " << key;
  }
}

INSTANTIATE_TEST_SUITE_P(Runs, PinnedMetrics,
                         ::testing::Values("moc_2her_push", "ioc_her_reach", "moc_her_kept_pieces_bitflip"));

}  // namespace
