#include "analysis/report/early_fork_table.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

using testing::RunSpec;
using testing::WriteRun;

// `iterations` metrics lines with filter_pass_rate = filter(i); object_displacement when asked.
std::string MetricsFile(int iterations, double (*filter)(int), bool object) {
  const std::string path = optionher::testing::FreshTestDir() + "/metrics.jsonl";
  std::string text;
  for (int i = 0; i < iterations; ++i) {
    text += "{\"iteration\": " + std::to_string(i) + ", \"filter_pass_rate\": " + std::to_string(filter(i)) +
            (object ? ", \"object_displacement\": 0.01" : "") + "}\n";
  }
  WriteFileAtomic(path, text);
  return path;
}

double StepAt75(int i) { return i < 75 ? 0.2 : 0.8; }

TEST(EarlyFork, MeanFilterPassOverIterations50To99) {
  const auto fork = ReadEarlyFork(MetricsFile(120, StepAt75, true));
  ASSERT_TRUE(fork.has_value());
  EXPECT_NEAR(fork->filter_pass, 0.5, 1e-9);  // 25 × 0.2 and 25 × 0.8; iterations 100+ do not count
  EXPECT_TRUE(fork->kept_block());            // the threshold itself keeps it
}

TEST(EarlyFork, NothingForARunWithoutAnObjectOrShortOfTheWindow) {
  EXPECT_FALSE(ReadEarlyFork(MetricsFile(120, StepAt75, false)).has_value());  // Reach: no object
  EXPECT_FALSE(ReadEarlyFork(MetricsFile(99, StepAt75, true)).has_value());    // iteration 99 missing
}

RunSpec PushRun(long long seed, int iterations, double success, double filter) {
  RunSpec spec{"FetchPush", "moc", 2, {"2her"}, seed, std::vector<double>(iterations, success)};
  spec.extra_metrics = {{"filter_pass_rate", filter}, {"object_displacement", 0.02}};
  return spec;
}

// Kept and lost seeds are counted per row; a run is judged learned only when it went on to 300
// iterations, and the 2HER rows are summed above the table.
TEST(EarlyForkTable, CountsKeptSeedsAndWhatBecameOfThem) {
  const std::string root = optionher::testing::FreshTestDir();
  WriteRun(root, PushRun(0, 300, 0.5, 0.9));  // kept, learned
  WriteRun(root, PushRun(1, 300, 0.1, 0.1));  // lost, stayed at chance
  WriteRun(root, PushRun(2, 300, 0.1, 0.7));  // kept, stayed at chance
  WriteRun(root, PushRun(3, 100, 0.1, 0.7));  // kept, too short to judge (its own row: another run.iterations)
  WriteRun(root, {"FetchReach", "moc", 2, {"her"}, 0, std::vector<double>(120, 1.0)});  // no object: not listed
  const std::string page = RenderEarlyForkTable(root, SelectRuns(root, "success_paper", false), "success_paper", 2);
  EXPECT_NE(page.find("| 2 | default | 3 | 2 of 3 | 0.567 (0.340) | 1 of 2 | 0 of 1 | s0 0.900, s1 0.100, s2 0.700 |"), std::string::npos)
      << page;
  EXPECT_NE(page.find("| 2 | default | 1 | 1 of 1 | 0.700 (0.000) | – | – | s3 0.700 |"), std::string::npos) << page;
  EXPECT_NE(page.find("Over every 2HER row: 3 of 4 runs kept the block; of the runs that went on to 300 iterations, "
                      "1 of 2 of those that kept it learned and 0 of 1 of those that lost it."),
            std::string::npos)
      << page;
  EXPECT_EQ(page.find("| Reach |"), std::string::npos) << page;
}

TEST(EarlyForkTable, EmptyWithoutARunThatHasAnObject) {
  const std::string root = optionher::testing::FreshTestDir();
  WriteRun(root, {"FetchReach", "moc", 2, {"her"}, 0, std::vector<double>(120, 1.0)});
  EXPECT_EQ(RenderEarlyForkTable(root, SelectRuns(root, "success_paper", false), "success_paper", 2), "");
}

}  // namespace
}  // namespace optionher::report
