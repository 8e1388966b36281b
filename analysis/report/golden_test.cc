// The golden tree (testing/synthetic_tree.cc) rendered in every format must equal the files in
// testdata/ byte for byte. The numbers in them, by hand (window 2: a run's final value is the
// mean of its last two values; std divides by n):
//
//   Reach  MOC/2       finals 0.375, 0.5      mean 0.4375  std 0.0625   CI [0.375, 0.5]
//          MOC/4       finals 0.75, 0.25      mean 0.5     std 0.25
//          MOC-HER/2   finals 1, 0.75         mean 0.875   std 0.125
//          IOC/2       finals 0, 0.25         mean 0.125   std 0.125
//   Push   MOC/2       finals 0.125, 0.125, 0.25   mean 1/6  std 0.0589
//          MOC-HER/2   finals 0.5, 0.75 (seed 2 is incomplete: left out)
//          MOC-2HER/2  finals 1, 0.875
//          IOC/2       finals 0.125, 0.125
//   MOC/2 Mean column: (0.4375 + 1/6) / 2 = 0.3021, pooled std sqrt((2·0.0625² + 3·0.0589²) / 5) = 0.0604
//   MOC/2 IQM: pooled {0.125, 0.125, 0.25, 0.375, 0.5}, cut 1 -> mean(0.125, 0.25, 0.375) = 0.25
//   P(MOC-2HER > MOC-HER), 2 options, Push only: 1
//   P(MOC > IOC), 2 options: Reach 1, Push 4/6 (four ties) -> 0.8333
// With two or three runs a cell's 95 % interval is [min, max]: each extreme is drawn for every
// resampled run in at least 1/27 > 2.5 % of the replicates.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "analysis/report/formats.h"
#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

Report GoldenReport(const std::string& root, ReportSettings settings = {}) {
  testing::WriteGoldenTree(root);
  settings.window = 2;
  settings.bootstrap_reps = 2000;
  settings.seed = 0;
  return BuildReport(SelectRuns(root, settings.metric, false), settings);
}

// On a mismatch the actual output is left next to the test's tree for inspection.
void ExpectGolden(const std::string& actual, const std::string& golden_name, const std::string& root) {
  const std::string expected = ReadFile(std::string(OPTIONHER_SOURCE_DIR) + "/analysis/report/testdata/" + golden_name);
  if (actual != expected) {
    const std::string path = root + "/actual_" + golden_name;
    std::ofstream(path) << actual;
    ADD_FAILURE() << golden_name << " differs from the golden file; the output is in " << path;
  }
}

TEST(Golden, Markdown) {
  const std::string root = optionher::testing::FreshTestDir();
  ExpectGolden(RenderMarkdown(GoldenReport(root)), "golden.md", root);
}

TEST(Golden, Csv) {
  const std::string root = optionher::testing::FreshTestDir();
  ExpectGolden(RenderCsv(GoldenReport(root)), "golden.csv", root);
}

TEST(Golden, Latex) {
  const std::string root = optionher::testing::FreshTestDir();
  ExpectGolden(RenderLatex(GoldenReport(root)), "golden.tex", root);
}

TEST(Golden, Json) {
  const std::string root = optionher::testing::FreshTestDir();
  ExpectGolden(RenderJson(GoldenReport(root)), "golden.json", root);
}

TEST(Golden, HandComputedNumbers) {
  // The same numbers as the goldens, asserted one by one so a golden cannot drift silently.
  const Report r = GoldenReport(optionher::testing::FreshTestDir());
  EXPECT_EQ(r.tasks, (std::vector<std::string>{"Reach", "Push"}));
  std::vector<std::string> rows;
  for (const Row& row : r.rows) rows.push_back(row.key.Label() + "/" + std::to_string(*row.key.options));
  EXPECT_EQ(rows, (std::vector<std::string>{"IOC/2", "MOC/2", "MOC/4", "MOC-HER/2", "MOC-2HER/2"}));
  const Row& moc = r.rows[1];
  const SeedStats& reach = moc.cells.at("Reach").stats;
  EXPECT_EQ(reach.n, 2);
  EXPECT_DOUBLE_EQ(reach.mean, 0.4375);
  EXPECT_DOUBLE_EQ(reach.std, 0.0625);
  EXPECT_EQ(reach.ci.low, 0.375);
  EXPECT_EQ(reach.ci.high, 0.5);
  const SeedStats& push = moc.cells.at("Push").stats;
  EXPECT_EQ(push.n, 3);
  EXPECT_DOUBLE_EQ(push.mean, 1.0 / 6.0);
  EXPECT_NEAR(push.std, 0.0589256, 1e-7);
  EXPECT_EQ(push.ci.low, 0.125);
  EXPECT_EQ(push.ci.high, 0.25);
  EXPECT_EQ(moc.mean.n, 5);
  EXPECT_DOUBLE_EQ(moc.mean.mean, (0.4375 + 1.0 / 6.0) / 2);
  EXPECT_NEAR(moc.mean.std, 0.0603807, 1e-7);
  EXPECT_DOUBLE_EQ(moc.iqm, 0.25);
  EXPECT_EQ(r.rows[3].cells.at("Push").stats.n, 2);  // the incomplete seed is left out
  ASSERT_EQ(r.left_out.size(), 1u);
  EXPECT_EQ(r.left_out[0].path, "FetchPush/moc-her_o2/seed_2");
  ASSERT_EQ(r.comparisons.size(), 2u);
  EXPECT_EQ(r.comparisons[0].x, "MOC-2HER");
  EXPECT_EQ(r.comparisons[0].tasks, std::vector<std::string>{"Push"});
  EXPECT_DOUBLE_EQ(r.comparisons[0].probability, 1.0);
  EXPECT_EQ(r.comparisons[1].x, "MOC");
  EXPECT_DOUBLE_EQ(r.comparisons[1].probability, (1.0 + 4.0 / 6.0) / 2);
  // Option usage: MOC/2 on Reach, seed 0 even (0.5), seed 1 last two (0.75, 0.625) -> 0.6875.
  const UsageRow& usage = r.usage[0];
  EXPECT_EQ(usage.key.Label(), "MOC");
  EXPECT_EQ(usage.task, "Reach");
  EXPECT_DOUBLE_EQ(usage.mean[0], (0.5 + 0.6875) / 2);
  EXPECT_EQ(r.max_options, 4u);
}

TEST(Golden, ExplicitComparisonsAndUnknownLabels) {
  const std::string root = optionher::testing::FreshTestDir();
  ReportSettings settings;
  settings.comparisons = {{"MOC-HER", "IOC"}};
  const Report r = GoldenReport(root, settings);
  ASSERT_EQ(r.comparisons.size(), 1u);
  EXPECT_EQ(r.comparisons[0].tasks, (std::vector<std::string>{"Reach", "Push"}));
  EXPECT_DOUBLE_EQ(r.comparisons[0].probability, 1.0);

  settings.comparisons = {{"MOC-HER", "IOC-HER"}};
  try {
    GoldenReport(optionher::testing::FreshTestDir() + "_unknown", settings);
    ADD_FAILURE() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("--compare: no row is labelled 'IOC-HER'"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(optionher::testing::FreshTestDir() + "_unknown");
}

}  // namespace
}  // namespace optionher::report
