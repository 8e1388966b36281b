// `--plots`: the curve data is exact; the PNGs exist and are real images (skipped, with the
// reason, where no Python with matplotlib is installed).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "analysis/report/curves.h"
#include "analysis/report/diagnostics.h"
#include "analysis/report/plotting.h"
#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

RunSelection GoldenSelection(const std::string& root) {
  testing::WriteGoldenTree(root);
  return SelectRuns(root, "success_paper", false);
}

bool HasLine(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos;
}

TEST(Curves, TidyValuesAndBandsOverSeeds) {
  const std::string root = optionher::testing::FreshTestDir();
  const CurveFiles files = WriteCurves(GoldenSelection(root), "success_paper", 2, root + "/plots");
  const std::string tidy = ReadFile(files.tidy);
  EXPECT_EQ(tidy.substr(0, tidy.find('\n')), "task,algorithm,options,seed,iteration,metric,option,value,smoothed");
  // Reach MOC/2 seed 0 logs 0, 0.25, 0.5: smoothed over 2 values at iteration 2 -> 0.375.
  EXPECT_TRUE(HasLine(tidy, "Reach,MOC,2,0,2,success_paper,,0.5,0.375"));
  const std::string bands = ReadFile(files.bands);
  // Seeds 0 and 1 at iteration 2: smoothed 0.375 and 0.5 -> mean 0.4375, std 0.0625.
  EXPECT_TRUE(HasLine(bands, "Reach,MOC,2,success_paper,,2,0.4375,0.0625,2"));
  // Option o0 of MOC/2 on Reach at iteration 1: seed 0 (0.5 + 0.5) / 2, seed 1 (0.5 + 0.75) / 2.
  EXPECT_TRUE(HasLine(bands, "Reach,MOC,2,option_usage,0,1,0.5625,0.0625,2"));
  // IOC logs no option usage.
  EXPECT_EQ(bands.find("IOC,2,option_usage"), std::string::npos);
}

// A row whose variant names many parameters still gets a file name the file system takes, and two
// such rows that differ only at the end get different files.
TEST(Plots, ALongVariantGetsAShortDistinctFileName) {
  std::string variant;
  for (int i = 0; i < 12; ++i) variant += "env.some_long_parameter_name_" + std::to_string(i) + "=0.0, ";
  const RowKey a{"MOC-2HER", variant + "run.iterations=400", 2};
  const RowKey b{"MOC-2HER", variant + "run.iterations=1500", 2};
  const std::string name_a = DiagnosticsPngName("Push", a), name_b = DiagnosticsPngName("Push", b);
  EXPECT_LE(name_a.size(), 200u) << name_a;
  EXPECT_NE(name_a, name_b);
  EXPECT_EQ(DiagnosticsPngName("Push", RowKey{"MOC-2HER", "", 2}), "diagnostics_Push_MOC-2HER_2.png");
}

TEST(Plots, MissingInterpreterIsAUserError) {
  try {
    FindPlottingPython("/nonexistent/python3");
    ADD_FAILURE() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install python3-matplotlib"), std::string::npos) << e.what();
  }
}

std::string PythonOrSkipReason(std::string* reason) {
  try {
    return FindPlottingPython("");
  } catch (const UserError& e) {
    *reason = e.what();
    return "";
  }
}

TEST(Plots, WritesOnePngPerTaskAndFigure) {
  std::string reason;
  const std::string python = PythonOrSkipReason(&reason);
  if (python.empty()) GTEST_SKIP() << "no Python with matplotlib here: " << reason;
  const std::string root = optionher::testing::FreshTestDir();
  const RunSelection selection = GoldenSelection(root);
  const std::string dir = root + "/plots";
  const auto pngs = WritePlots(selection, PlotSettings{dir, root, "success_paper", 2, DefaultPlotScript(), ""});
  EXPECT_EQ(pngs, (std::vector<std::string>{dir + "/success_Push.png", dir + "/success_Reach.png",
                                            dir + "/option_usage_Push.png", dir + "/option_usage_Reach.png"}));
  for (const std::string& png : pngs) {
    const std::string bytes = ReadFile(png);
    EXPECT_GT(bytes.size(), 5000u) << png;
    EXPECT_EQ(bytes.substr(0, 8), "\x89PNG\r\n\x1a\n") << png;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "left behind: " << entry.path();
  }
}

TEST(Plots, DrawsTheDiagnosticsOfEverySeedDivergedOnesIncluded) {
  std::string reason;
  if (PythonOrSkipReason(&reason).empty()) GTEST_SKIP() << "no Python with matplotlib here: " << reason;
  const std::string root = optionher::testing::FreshTestDir();
  const nlohmann::json diagnostics = {{"object_hit_rate", 0.25}, {"filter_pass_rate", 0.5},
                                      {"norm_desired_std", {0.1, 0.2, 0.05}}, {"max_log_ratio", 3.0}};
  testing::RunSpec a{"FetchPush", "moc", 2, {"2her"}, 0, {0.1, 0.2, 0.3}, {{0.5, 0.5}, {0.6, 0.4}, {0.7, 0.3}}};
  a.extra_metrics = diagnostics;
  testing::RunSpec b{"FetchPush", "moc", 2, {"2her"}, 1, {0.1, 0.0, 0.0}, {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}}};
  b.extra_metrics = diagnostics;
  b.done = false;
  b.status = "diverged";
  testing::WriteRun(root + "/tree", a);
  testing::WriteRun(root + "/tree", b);
  const RunSelection selection = SelectRuns(root + "/tree", "success_paper", false);
  const std::string dir = root + "/plots";
  const auto pngs = WritePlots(selection, PlotSettings{dir, root + "/tree", "success_paper", 2, DefaultPlotScript(), ""});
  ASSERT_EQ(pngs.back(), dir + "/diagnostics_Push_MOC-2HER_2.png");
  EXPECT_EQ(ReadFile(pngs.back()).substr(0, 8), "\x89PNG\r\n\x1a\n");
  const std::string csv = ReadFile(dir + "/diagnostics.csv");
  EXPECT_NE(csv.find("Push,MOC-2HER,2,1,1,norm_desired_std[2],1,"), std::string::npos) << csv;  // seed 1, diverged
  EXPECT_NE(csv.find("Push,MOC-2HER,2,0,0,object_hit_rate,2,"), std::string::npos) << csv;
}

// Every run diverged: no curve to draw, but the diagnostics say why they stopped.
TEST(Plots, ATreeWhoseEveryRunDivergedStillGetsItsDiagnostics) {
  std::string reason;
  if (PythonOrSkipReason(&reason).empty()) GTEST_SKIP() << "no Python with matplotlib here: " << reason;
  const std::string root = optionher::testing::FreshTestDir();
  testing::RunSpec a{"FetchPush", "moc", 2, {"her"}, 1, {0.1, 0.1, 0.1}, {{0.5, 0.5}, {0.6, 0.4}, {0.7, 0.3}}};
  a.extra_metrics = {{"log_std_max", {40.0, -0.3}}, {"max_ppo_log_ratio", 0.3}};
  a.done = false;
  a.status = "diverged";
  testing::WriteRun(root + "/tree", a);
  const RunSelection selection = SelectRuns(root + "/tree", "success_paper", false);
  ASSERT_TRUE(selection.runs.empty());
  const std::string dir = root + "/plots";
  const auto pngs = WritePlots(selection, PlotSettings{dir, root + "/tree", "success_paper", 2, DefaultPlotScript(), ""});
  ASSERT_EQ(pngs, std::vector<std::string>{dir + "/diagnostics_Push_MOC-HER_2.png"});
  EXPECT_EQ(ReadFile(pngs.back()).substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_NE(ReadFile(dir + "/diagnostics.csv").find("Push,MOC-HER,2,1,1,log_std_max[0],1,40,"), std::string::npos);
}

TEST(Plots, AFailingScriptIsReported) {
  std::string reason;
  if (PythonOrSkipReason(&reason).empty()) GTEST_SKIP() << "no Python with matplotlib here: " << reason;
  const std::string root = optionher::testing::FreshTestDir();
  const RunSelection selection = GoldenSelection(root);
  std::ofstream(root + "/broken.py") << "import sys\nsys.exit(3)\n";
  try {
    WritePlots(selection, PlotSettings{root + "/plots", root, "success_paper", 2, root + "/broken.py", ""});
    ADD_FAILURE() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("failed (exit code 3)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WritePlots(selection, PlotSettings{root + "/plots", root, "success_paper", 2, root + "/none.py", ""}),
               UserError);
}

}  // namespace
}  // namespace optionher::report
