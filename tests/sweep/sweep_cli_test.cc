// `optionher sweep` end to end with the local executor: grid expansion, cell folders, skipping
// and resuming, failure isolation, refusals, dry runs.
#include <signal.h>
#include <sys/file.h>

#include <regex>

#include "core/atomic_file.h"
#include "tests/core/test_dir.h"
#include "tests/sweep/sweep_test_support.h"

namespace optionher::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 2 configurations × 2 seeds of a cheap env and the random policy.
constexpr const char* kTiny = R"({"name": "tiny", "env": {"name": "BitFlipping"},
  "algorithm": {"name": "random", "horizon": 64}, "run": {"iterations": 3, "seeds": [0, 1]},
  "sweep": {"grid": {"algorithm.horizon": [64, 128]}}})";

const std::vector<std::string> kCells = {"horizon=64/seed_0", "horizon=64/seed_1", "horizon=128/seed_0",
                                         "horizon=128/seed_1"};

struct SweepTest : public ::testing::Test {
  void SetUp() override {
    root = FreshTestDir();
    manifest = Write(root + "/tiny.json", kTiny);
    out = root + "/out";
  }
  Result Sweep(const std::string& extra = "") { return Optionher("sweep " + manifest + " --out " + out + " " + extra); }

  std::string root, manifest, out;
};

TEST_F(SweepTest, HelpAndListingShowTheExecutors) {
  const Result help = Optionher("sweep --help");
  EXPECT_EQ(help.code, 0);
  for (const char* flag : {"--out", "--jobs", "--executor", "--executor-param", "--set", "--dry-run"}) {
    EXPECT_TRUE(Contains(help.output, flag)) << flag;
  }
  const Result list = Optionher("list --kind executor");
  EXPECT_EQ(list.code, 0);
  for (const char* word : {"local", "slurm", "jobs", "time", "partition", "signal_seconds"}) {
    EXPECT_TRUE(Contains(list.output, word)) << word;
  }
}

TEST_F(SweepTest, RunsEveryCellInItsOwnFolder) {
  const Result r = Sweep("--jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Contains(r.output, "sweep 'tiny': 2 configurations, 4 cells -> " + out)) << r.output;
  EXPECT_TRUE(Contains(r.output, "results: " + out + " (4 cells done)")) << r.output;
  const json record = json::parse(Read(out + "/sweep.json"));
  EXPECT_EQ(record["sweep"]["grid"]["algorithm.horizon"], json::parse("[64, 128]"));
  EXPECT_EQ(record["env"]["n"], 8) << "the record is resolved";
  for (const std::string& cell : kCells) {
    const std::string run = out + "/" + cell;
    for (const char* f : {"manifest.json", "provenance.json", "metrics.jsonl", "summary.json", "DONE"}) {
      EXPECT_TRUE(fs::exists(run + "/" + f)) << run << "/" << f;
    }
    const long long horizon = Contains(cell, "horizon=64") ? 64 : 128;
    const long long seed = cell.back() - '0';
    const json m = json::parse(Read(run + "/manifest.json"));
    EXPECT_EQ(m["algorithm"]["horizon"], horizon) << cell;
    EXPECT_EQ(m["run"]["seeds"], json::array({seed})) << cell;
    EXPECT_EQ(json::parse(Read(run + "/summary.json"))["env_steps"], 3 * horizon) << cell;
    EXPECT_EQ(Metrics(run).size(), 3u);
    const std::string log = out + "/" + cell.substr(0, cell.find('/')) + "/logs/seed_" + std::to_string(seed);
    EXPECT_TRUE(Contains(Read(log + ".err"), "tiny: random on BitFlipping, seed " + std::to_string(seed))) << log;
    EXPECT_TRUE(Contains(Read(log + ".out"), "results: " + run)) << log;
  }
  EXPECT_EQ(json::parse(Read(out + "/horizon=128/cell.json"))["algorithm"]["horizon"], 128);
  // Seeds differ, so cells with the same configuration do not repeat each other.
  EXPECT_NE(Metrics(out + "/horizon=64/seed_0"), Metrics(out + "/horizon=64/seed_1"));
}

TEST_F(SweepTest, SecondSweepSkipsDoneCellsAndTouchesNothing) {
  ASSERT_EQ(Sweep().code, 0);
  const auto before = Snapshot(out);
  const Result again = Sweep();
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(Contains(again.output, "4 done already (skipped), 0 to resume from a checkpoint, 0 to start"))
      << again.output;
  EXPECT_EQ(Snapshot(out), before);
}

TEST_F(SweepTest, RemovedDoneMarkerResumesFromTheCheckpointToTheSameNumbers) {
  ASSERT_EQ(Sweep().code, 0);
  const std::string run = out + "/horizon=128/seed_1";
  const auto metrics = Metrics(run);
  fs::remove(run + "/DONE");
  fs::remove(run + "/summary.json");
  const Result again = Sweep();
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_TRUE(Contains(again.output, "3 done already (skipped), 1 to resume from a checkpoint, 0 to start"))
      << again.output;
  EXPECT_TRUE(fs::exists(run + "/DONE"));
  EXPECT_EQ(Metrics(run), metrics);
}

TEST_F(SweepTest, InterruptedSweepStopsAtCheckpointsAndResumesToTheSameNumbers) {
  // Cells long enough (40 iterations, a checkpoint after each) to be caught running.
  const std::string slow = Write(root + "/slow.json", R"({"name": "slow", "env": {"name": "BitFlipping"},
    "algorithm": {"name": "random", "horizon": 100000},
    "run": {"iterations": 40, "seeds": [0, 1], "checkpoint_every": 1},
    "sweep": {"grid": {"algorithm.horizon": [100000, 120000]}}})");
  const std::vector<std::string> cells = {"horizon=100000/seed_0", "horizon=100000/seed_1", "horizon=120000/seed_0",
                                          "horizon=120000/seed_1"};
  ASSERT_EQ(Optionher("sweep " + slow + " --out " + root + "/reference --jobs 4").code, 0);

  const std::string interrupted = root + "/interrupted";
  const pid_t sweep = StartOptionher({"sweep", slow, "--out", interrupted, "--jobs", "4"}, root + "/sweep.log");
  const auto started = [&] {
    for (const auto& c : cells) {
      if (ReadCompleteLines(interrupted + "/" + c + "/metrics.jsonl").size() >= 2) return true;
    }
    return false;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!started() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(started()) << Read(root + "/sweep.log");
  ::kill(sweep, SIGTERM);
  EXPECT_EQ(WaitForExit(sweep, std::chrono::seconds(60)), 130) << Read(root + "/sweep.log");
  EXPECT_TRUE(Contains(Read(root + "/sweep.log"), "Run the same command again to resume them"));
  int stopped = 0;
  for (const auto& c : cells) stopped += !fs::exists(interrupted + "/" + c + "/DONE");
  ASSERT_GT(stopped, 0) << "every cell finished before the stop";

  const Result resumed = Optionher("sweep " + slow + " --out " + interrupted + " --jobs 4");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  std::smatch resuming;
  ASSERT_TRUE(std::regex_search(resumed.output, resuming, std::regex(R"((\d+) to resume from a checkpoint)")));
  EXPECT_GT(std::stoi(resuming[1].str()), 0) << resumed.output;
  for (const auto& c : cells) {
    EXPECT_EQ(Metrics(interrupted + "/" + c), Metrics(root + "/reference/" + c)) << c;
    EXPECT_EQ(Metrics(interrupted + "/" + c).size(), 40u) << c;
  }
}

TEST_F(SweepTest, FailingCellDoesNotStopTheOthers) {
  ASSERT_EQ(Sweep().code, 0);
  // horizon=64 seed 1 now fails at run time (a corrupt checkpoint index); horizon=128 seed 0,
  // which comes after it, has to run again from scratch.
  const std::string broken = out + "/horizon=64/seed_1";
  fs::remove(broken + "/DONE");
  Write(broken + "/checkpoints/LATEST", "iter_999999\n");
  const auto expected = Metrics(out + "/horizon=128/seed_0");
  fs::remove_all(out + "/horizon=128/seed_0");

  const Result r = Sweep("--jobs 1");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(Contains(r.output, "sweep 'tiny': 1 of 4 cells failed:")) << r.output;
  EXPECT_TRUE(Contains(r.output, "horizon=64 seed 1: " + broken)) << r.output;
  EXPECT_TRUE(Contains(r.output, "last lines of " + out + "/horizon=64/logs/seed_1.err")) << r.output;
  EXPECT_TRUE(Contains(r.output, "| error: corrupt checkpoint index")) << r.output;
  EXPECT_TRUE(Contains(r.output, "| optionher sweep: exited with code 2")) << r.output;
  EXPECT_TRUE(Contains(r.output, "results: " + out + " (3 cells done, 1 failed)")) << r.output;
  EXPECT_TRUE(fs::exists(out + "/horizon=128/seed_0/DONE"));
  EXPECT_EQ(Metrics(out + "/horizon=128/seed_0"), expected);
}

TEST_F(SweepTest, FolderFromAnotherManifestIsRefusedUntouched) {
  ASSERT_EQ(Sweep().code, 0);
  fs::remove(out + "/horizon=64/seed_0/DONE");  // work left to do, so a refusal is the only reason to stop
  const auto before = Snapshot(out);
  const Result r = Sweep("--set run.iterations=4");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, "error: sweep folder '" + out +
                                     "' was made by a different manifest (first difference at 'run.iterations')"))
      << r.output;
  EXPECT_EQ(Snapshot(out), before);

  Write(root + "/plain/seed_0/DONE", "");
  const Result plain = Optionher("sweep " + manifest + " --out " + root + "/plain");
  EXPECT_EQ(plain.code, 2);
  EXPECT_TRUE(Contains(plain.output, "is not an OptionHER sweep folder")) << plain.output;
}

TEST_F(SweepTest, BadInputExitsWithTwoAndWritesNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set env.n=0", "env.n"},
      {"--set 'sweep.grid={\"algorithm.horizon\": [64, -5]}'", "sweep cell 'horizon=-5': algorithm.horizon"},
      {"--executor slrum", "Did you mean 'slurm'?"},
      {"--executor slurm --executor-param time=soon", "executor.time: 'soon' is not a Slurm time limit"},
      {"--executor-param workers=2", "executor.workers: unknown parameter"},
      {"--jobs 2 --executor-param jobs=3", "not both"},
      {"--jobs -1", "executor.jobs"},
  };
  for (const auto& [args, message] : cases) {
    const Result r = Sweep(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(Contains(r.output, message)) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

TEST_F(SweepTest, DryRunPrintsWhatWouldRunAndWritesNothing) {
  const Result local = Sweep("--dry-run --jobs 3");
  EXPECT_EQ(local.code, 0) << local.output;
  EXPECT_TRUE(Contains(local.output, "# local executor: 4 cells, 3 at a time")) << local.output;
  EXPECT_TRUE(Contains(local.output, std::string(OPTIONHER_BINARY) + " run " + out +
                                         "/horizon=128/cell.json --out " + out +
                                         "/horizon=128 --seed 1 --resume --no-progress >>" + out +
                                         "/horizon=128/logs/seed_1.out 2>>" + out + "/horizon=128/logs/seed_1.err"))
      << local.output;
  const Result slurm = Sweep("--dry-run --executor slurm --jobs 2 --executor-param time=2:00:00");
  EXPECT_EQ(slurm.code, 0) << slurm.output;
  for (const char* line : {"#!/bin/bash\n", "#SBATCH --array=0-3%2\n", "#SBATCH --time=2:00:00\n", "  3) exec "}) {
    EXPECT_TRUE(Contains(slurm.output, line)) << line << "\n" << slurm.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(SweepTest, BusyFolderIsRefused) {
  ASSERT_EQ(Sweep().code, 0);
  fs::remove(out + "/horizon=64/seed_0/DONE");
  const int fd = ::open((out + "/sweep.lock").c_str(), O_RDWR);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const Result r = Sweep();
  ::close(fd);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, "sweep folder '" + out + "' is in use by ")) << r.output;
  EXPECT_FALSE(fs::exists(out + "/horizon=64/seed_0/DONE"));
}

TEST_F(SweepTest, DivergedCellsAreFinishedWithThatOutcomeAndCountedPerCell) {
  const std::string diverging = Write(root + "/diverging.json", R"({"name": "div", "env": {"name": "BitFlipping"},
    "algorithm": {"name": "test_diverging", "horizon": 64}, "run": {"iterations": 3, "seeds": [0, 1]},
    "sweep": {"grid": {"algorithm.diverge_at": [-1, 1]}}})");
  const std::string sweep = std::string(OPTIONHER_TEST_BINARY) + " sweep " + diverging + " --out " + out;
  const Result r = Shell(sweep + " --jobs 2");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(Contains(r.output, "sweep 'div': 2 of 4 cells diverged")) << r.output;
  EXPECT_TRUE(Contains(r.output, "  diverge_at=1: n = 2, 2 diverged (seeds 0, 1)\n")) << r.output;
  EXPECT_TRUE(Contains(r.output, "results: " + out + " (4 cells done, 2 diverged)")) << r.output;
  EXPECT_FALSE(Contains(Read(out + "/diverge_at=1/logs/seed_0.err"), "optionher sweep: exited with code"))
      << "a diverged run is not a failed one";
  EXPECT_EQ(json::parse(Read(out + "/diverge_at=1/seed_0/summary.json"))["status"], "diverged");

  // Not retried: the next sweep and its dry run count them and run nothing.
  const auto before = Snapshot(out);
  for (const std::string extra : {"", " --dry-run"}) {
    const Result again = Shell(sweep + extra);
    EXPECT_EQ(again.code, 0) << again.output;
    EXPECT_TRUE(Contains(again.output, "2 done already (skipped), 0 to resume from a checkpoint, 0 to start"))
        << again.output;
    EXPECT_TRUE(Contains(again.output, "2 diverged already (finished with that outcome; skipped)")) << again.output;
    EXPECT_TRUE(Contains(again.output, "(every cell is done; 2 diverged)")) << again.output;
  }
  EXPECT_EQ(Snapshot(out), before);
}

TEST_F(SweepTest, HandMadeDoneIsNotTrusted) {
  ASSERT_EQ(Sweep().code, 0);
  const std::string run = out + "/horizon=64/seed_0";
  Write(run + "/DONE", "");
  const Result r = Sweep();
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(Contains(r.output, "1 with a DONE marker that does not match the run's files")) << r.output;
  EXPECT_TRUE(Contains(r.output, "its DONE cannot be trusted: DONE was not written by a finished run")) << r.output;
}

// A run that never ends by itself within a test (it is stopped by a signal), with a metrics line
// every few milliseconds.
constexpr const char* kEndless = R"({"name": "endless", "env": {"name": "BitFlipping"},
    "algorithm": {"name": "random", "horizon": 2000}, "run": {"iterations": 1000000000, "seeds": [0],
    "checkpoint_every": 0}})";

bool WaitForLines(const std::string& metrics, size_t lines) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (ReadCompleteLines(metrics).size() < lines && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ReadCompleteLines(metrics).size() >= lines;
}

TEST_F(SweepTest, TwoRunsNeverShareARunFolder) {
  const std::string slow = Write(root + "/endless.json", kEndless);
  const pid_t first = StartOptionher({"run", slow, "--out", out, "--no-progress"}, root + "/first.log");
  ASSERT_TRUE(WaitForLines(out + "/seed_0/metrics.jsonl", 1)) << Read(root + "/first.log");
  const Result second = Optionher("run " + slow + " --out " + out + " --resume --no-progress");
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_TRUE(Contains(second.output, "run folder '" + out + "/seed_0' is in use by process " + std::to_string(first) +
                                          " on host "))
      << second.output;
  ::kill(first, SIGKILL);
  EXPECT_EQ(WaitForExit(first, std::chrono::seconds(60)), -1);
  // Once it is gone, however it ended, the folder is free: the next run gets past the lock to the
  // manifest check (a different manifest here, so it is refused after taking the lock).
  const Result next = Optionher("run " + slow + " --out " + out + " --resume --no-progress --set run.iterations=5");
  EXPECT_EQ(next.code, 2) << next.output;
  EXPECT_TRUE(Contains(next.output, "was made by a different manifest (first difference at 'run.iterations')"))
      << next.output;
}

TEST_F(SweepTest, RunIntoACellOfARunningSweepIsRefused) {
  const std::string slow = Write(root + "/endless.json", std::string(kEndless).insert(std::string(kEndless).size() - 1,
                                                                                   R"(, "sweep": {"grid": {"algorithm.horizon": [2000]}})"));
  const pid_t sweep = StartOptionher({"sweep", slow, "--out", out, "--jobs", "1"}, root + "/sweep.log");
  const std::string cell = out + "/horizon=2000";
  ASSERT_TRUE(WaitForLines(cell + "/seed_0/metrics.jsonl", 1)) << Read(root + "/sweep.log");
  const Result r = Optionher("run " + cell + "/cell.json --out " + cell + " --seed 0 --resume --no-progress");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(Contains(r.output, "the sweep folder '" + out + "' of this run is in use by process " +
                                     std::to_string(sweep)))
      << r.output;
  ::kill(sweep, SIGTERM);
  EXPECT_EQ(WaitForExit(sweep, std::chrono::seconds(60)), 130) << Read(root + "/sweep.log");
}

}  // namespace
}  // namespace optionher::testing
