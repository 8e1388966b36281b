#include "plugins/sweep/sweep_results.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/run_folder.h"
#include "tests/core/test_dir.h"

namespace optionher {
namespace {

CellJob Job(const std::string& dir, const std::string& id, long long seed) {
  CellJob job;
  job.cell_id = id;
  job.seed = seed;
  job.run_dir = dir + "/" + id + "/seed_" + std::to_string(seed);
  job.stderr_path = dir + "/" + id + "/logs/seed_" + std::to_string(seed) + ".err";
  return job;
}

TEST(SweepResults, TailKeepsTheLastLines) {
  const std::string dir = testing::FreshTestDir();
  WriteFileAtomic(dir + "/f", "1\n2\n3\n4\n");
  EXPECT_EQ(TailLines(dir + "/f", 2), "3\n4\n");
  EXPECT_EQ(TailLines(dir + "/f", 10), "1\n2\n3\n4\n");
  EXPECT_EQ(TailLines(dir + "/missing", 3), "");
}

// A finished run folder as the runner leaves it: summary, metrics, then a DONE that vouches for them.
void Finish(const std::string& run_dir, const std::string& status) {
  WriteFileAtomic(run_dir + "/metrics.jsonl", "{\"iteration\": 0}\n");
  WriteFileAtomic(run_dir + "/summary.json", Json{{"status", status}}.dump());
  WriteDone(run_dir, status);
}

TEST(SweepResults, UnfinishedMeansNoDoneMarkerThatMatchesItsRun) {
  const std::string dir = testing::FreshTestDir();
  const std::vector<CellJob> jobs = {Job(dir, "a", 0), Job(dir, "a", 1), Job(dir, "b", 0), Job(dir, "b", 1)};
  for (const auto& j : jobs) MakeDirs(j.run_dir);
  Finish(jobs[1].run_dir, "completed");
  Finish(jobs[3].run_dir, "diverged");
  WriteFileAtomic(jobs[2].run_dir + "/DONE", "");  // a hand-made marker
  const auto unfinished = UnfinishedJobs(jobs);
  ASSERT_EQ(unfinished.size(), 2u);
  EXPECT_EQ(unfinished[0].run_dir, jobs[0].run_dir);
  EXPECT_EQ(unfinished[1].run_dir, jobs[2].run_dir);
  const auto diverged = DivergedJobs(jobs);
  ASSERT_EQ(diverged.size(), 1u);
  EXPECT_EQ(diverged[0].run_dir, jobs[3].run_dir);
  EXPECT_EQ(DivergedReport(jobs, diverged), "  b: n = 2, 1 diverged (seed 1)\n");
}

TEST(SweepResults, ReportKeepsHowAProcessEndedWhenItsLogIsMissing) {
  const std::string dir = testing::FreshTestDir();
  const CellJob job = Job(dir, "a", 0);
  const std::string report =
      UnfinishedReport({job}, {{job.run_dir, "exited with code 2 (its log could not be written: No space left on device)"}}, 3);
  EXPECT_NE(report.find("    ended: exited with code 2 (its log could not be written: No space left on device)\n"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("(nothing on stderr: " + job.stderr_path + ")"), std::string::npos) << report;
}

TEST(SweepResults, ReportShowsEachCellWithItsStderrTail) {
  const std::string dir = testing::FreshTestDir();
  const CellJob failed = Job(dir, "horizon=64", 1), silent = Job(dir, "horizon=128", 0);
  std::string stderr_text;
  for (int i = 1; i <= 12; ++i) stderr_text += "line " + std::to_string(i) + "\n";
  WriteFileAtomic(failed.stderr_path, stderr_text + "error: corrupt checkpoint\n");
  const std::string report = UnfinishedReport({failed, silent}, {}, 3);
  EXPECT_NE(report.find("horizon=64 seed 1: " + failed.run_dir), std::string::npos) << report;
  EXPECT_NE(report.find("    | line 11\n    | line 12\n    | error: corrupt checkpoint\n"), std::string::npos)
      << report;
  EXPECT_EQ(report.find("line 10"), std::string::npos) << report;
  EXPECT_NE(report.find("horizon=128 seed 0"), std::string::npos) << report;
  EXPECT_NE(report.find("(nothing on stderr: " + silent.stderr_path + ")"), std::string::npos) << report;
}

}  // namespace
}  // namespace optionher
