// `optionher report` end to end: the binary's output equals the goldens, and bad input exits 2
// with a message.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/command.h"

#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

struct Result {
  int code = -1;
  std::string out;  // stdout; stderr too when `with_stderr`
};

Result RunReport(const std::string& args, bool with_stderr = true) {
  const auto r = optionher::testing::RunCommand(std::string(OPTIONHER_BINARY) + " report " + args +
                                     (with_stderr ? " 2>&1" : " 2>/dev/null"));
  return {r.code, r.output};
}

std::string Golden(const std::string& name) {
  return ReadFile(std::string(OPTIONHER_SOURCE_DIR) + "/analysis/report/testdata/" + name);
}

constexpr const char* kGoldenFlags = " --window 2 --bootstrap-reps 2000 --seed 0";

TEST(ReportCli, OutputEqualsTheGoldens) {
  const std::string root = optionher::testing::FreshTestDir();
  testing::WriteGoldenTree(root + "/tree");
  const Result md = RunReport(root + "/tree" + kGoldenFlags, /*with_stderr=*/false);
  EXPECT_EQ(md.code, 0);
  EXPECT_EQ(md.out, Golden("golden.md"));
  // --out picks the format from the extension and writes the file.
  const Result tex = RunReport(root + "/tree" + kGoldenFlags + " --out " + root + "/table.tex");
  EXPECT_EQ(tex.code, 0) << tex.out;
  EXPECT_NE(tex.out.find("wrote " + root + "/table.tex"), std::string::npos) << tex.out;
  EXPECT_EQ(ReadFile(root + "/table.tex"), Golden("golden.tex"));
  const Result json = RunReport(root + "/tree" + kGoldenFlags + " --format json", false);
  EXPECT_EQ(json.out, Golden("golden.json"));
  const Result csv = RunReport(root + "/tree" + kGoldenFlags + " --format csv --out " + root + "/table.txt");
  EXPECT_EQ(ReadFile(root + "/table.txt"), Golden("golden.csv"));
}

// The reproduction page, from a small tree: the paper's value next to ours, n and the diverged
// count, the paper manifest's cell, and "not run" for every cell without runs.
// With --include-incomplete a run still going is in its cell, and its per-seed value says so.
TEST(ReportCli, ReproductionPageMarksUnfinishedRuns) {
  const std::string root = optionher::testing::FreshTestDir();
  testing::WriteRun(root + "/tree", {"FetchReach", "moc", 2, {"her"}, 0, {0.9, 1.0}});
  testing::RunSpec running{"FetchReach", "moc", 2, {"her"}, 1, {0.2, 0.4}};
  running.done = false;
  testing::WriteRun(root + "/tree", running);
  const std::string page = root + "/REPRODUCTION.md";
  const Result r = RunReport(root + "/tree --window 2 --include-incomplete --reproduction " + page);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string md = ReadFile(page);
  EXPECT_NE(md.find("| s0 0.95, s1 0.30 (unfinished, at iteration 1) |"), std::string::npos) << md;
}

// A tree whose every run diverged has no cell to average: the report says so and counts the run.
TEST(ReportCli, ATreeWhoseEveryRunDivergedSaysSo) {
  const std::string root = optionher::testing::FreshTestDir();
  testing::RunSpec diverged{"FetchPush", "moc", 2, {"her"}, 1, {0.1, 0.1}};
  diverged.done = false;
  diverged.status = "diverged";
  testing::WriteRun(root + "/tree", diverged);
  const Result r = RunReport(root + "/tree --window 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("- seeds per cell: none (no cell has a run)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("every run diverged (1 run(s), seeds 1)"), std::string::npos) << r.out;
}

TEST(ReportCli, ReproductionPageComesFromTheRuns) {
  const std::string root = optionher::testing::FreshTestDir();
  for (long long seed : {0, 1}) testing::WriteRun(root + "/tree", {"FetchReach", "moc", 2, {"her"}, seed, {0.9, 1.0}});
  testing::RunSpec diverged{"FetchReach", "moc", 2, {"her"}, 2, {0.5, 0.5}};
  diverged.done = false;
  diverged.status = "diverged";
  testing::WriteRun(root + "/tree", diverged);
  // A learner outside the paper's table, 60k env steps long (the synthetic runs log 2,000 per iteration).
  testing::WriteRun(root + "/tree", {"FetchReach", "ddpg", std::nullopt, {"her"}, 0, std::vector<double>(30, 0.5)});
  const std::string page = root + "/docs/REPRODUCTION.md";
  const Result r = RunReport(root + "/tree --window 2 --reproduction " + page);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string md = ReadFile(page);
  // Each seed's own final value next to the cell's mean, the diverged one marked.
  EXPECT_NE(md.find("| Reach | MOC-HER | 2 | 1.00 | 0.95 (0.00) | 3 | 1 | yes | s0 0.95, s1 0.95, s2 0.50 (diverged) | "
                    "default |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("`experiments/paper/reach.json` (MOC-HER__options=2)"), std::string::npos) << md;
  EXPECT_NE(md.find("| Push | MOC-2HER | 2 | 0.88 (0.06) | not run |"), std::string::npos) << md;
  EXPECT_NE(md.find("1 of the paper's 30 cells have runs; 1 of those are within the paper's band."), std::string::npos)
      << md;
  EXPECT_NE(md.find("optionher report " + root + "/tree --window 2 --reproduction " + page), std::string::npos) << md;
  // Every row on one env-step axis: the baseline reaches 50k steps, the 2-iteration MOC runs not even 5k.
  EXPECT_NE(md.find("## Success against env steps"), std::string::npos) << md;
  EXPECT_NE(md.find("| Reach | DDPG-HER | – | default | 1 | 0.50 | 0.50 | 0.50 | 0.50 | – |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| Reach | MOC-HER | 2 | default | 2 | 0"), std::string::npos) << md;
  // A malformed paper table is a UserError that names the file.
  WriteFileAtomic(root + "/bad.json", "{\"cells\": [{\"task\": \"Reach\"}]}");
  const Result bad = RunReport(root + "/tree --reproduction " + page + " --paper-table " + root + "/bad.json");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("bad.json: cells[0] needs task"), std::string::npos) << bad.out;
}

TEST(ReportCli, BadInputExitsTwoWithAMessage) {
  const std::string root = optionher::testing::FreshTestDir();
  EXPECT_EQ(RunReport("--help").code, 0);
  const Result empty = RunReport(root);
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.out.find("error: no runs under '" + root + "'"), std::string::npos) << empty.out;
  EXPECT_EQ(RunReport("").code, 2);  // DIR is required

  testing::WriteGoldenTree(root + "/tree");
  const std::string tree = root + "/tree";
  const Result format = RunReport(tree + " --format xml");
  EXPECT_EQ(format.code, 2);
  EXPECT_NE(format.out.find("unknown format 'xml'"), std::string::npos) << format.out;
  EXPECT_EQ(RunReport(tree + " --window 0").code, 2);
  EXPECT_EQ(RunReport(tree + " --bootstrap-reps 0").code, 2);
  EXPECT_EQ(RunReport(tree + " --seed -1").code, 2);
  const Result compare = RunReport(tree + " --compare MOC");
  EXPECT_EQ(compare.code, 2);
  EXPECT_NE(compare.out.find("expected X:Y"), std::string::npos) << compare.out;
  const Result unknown = RunReport(tree + " --compare MOC-HER:MOC-HRE --bootstrap-reps 10");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.out.find("Did you mean 'MOC-HER'?"), std::string::npos) << unknown.out;
  const Result python = RunReport(tree + " --plots " + root + "/plots --python /nonexistent/python3");
  EXPECT_EQ(python.code, 2);
  EXPECT_FALSE(std::filesystem::exists(root + "/plots"));
}

}  // namespace
}  // namespace optionher::report
