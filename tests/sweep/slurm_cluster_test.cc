// A tiny sweep through the slurm executor on a real single-node cluster, started from Debian's
// slurm-wlm and munge packages by scripts/slurm_test_cluster and stopped again afterwards.
// Skipped, with a message saying what to install, only where those packages are missing.
#include <cstdlib>
#include <sstream>

#include "tests/core/test_dir.h"
#include "tests/sweep/sweep_test_support.h"

namespace optionher::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTiny = R"({"name": "tiny", "env": {"name": "BitFlipping"},
  "algorithm": {"name": "random", "horizon": 64}, "run": {"iterations": 3, "seeds": [0, 1]},
  "sweep": {"grid": {"algorithm.horizon": [64, 128]}}})";

// On PATH, or in the sbin folders the daemons live in (scripts/slurm_test_cluster adds them).
bool Installed(const std::string& program) {
  std::stringstream dirs(std::string(std::getenv("PATH") ? std::getenv("PATH") : "") + ":/usr/sbin:/sbin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class SlurmCluster : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string missing;
    for (const char* program : {"munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"}) {
      if (!Installed(program)) missing += std::string(" ") + program;
    }
    if (!missing.empty()) {
      GTEST_SKIP() << "Slurm is not installed (missing:" << missing
                   << "); install it with 'apt-get install -y slurm-wlm munge' or 'scripts/setup --tests'";
    }
    root_ = FreshTestDir();
    // Slurm and munge put unix sockets (at most 108 bytes of path) in the cluster's folder.
    char cluster[] = "/tmp/ohslurm.XXXXXX";
    ASSERT_NE(::mkdtemp(cluster), nullptr);
    cluster_ = cluster;
    const Result started = Shell(Script() + " start " + cluster_, 90);
    started_ = true;  // stop whatever part of it came up, even when the start failed
    ASSERT_EQ(started.code, 0) << started.output;
  }

  void TearDown() override {
    if (!started_) return;
    const Result stopped = Shell(Script() + " stop " + cluster_, 60);
    EXPECT_EQ(stopped.code, 0) << stopped.output;
    if (!HasFailure()) fs::remove_all(cluster_);  // kept, logs and all, when something went wrong
  }

  static std::string Script() { return std::string(OPTIONHER_SOURCE_DIR) + "/scripts/slurm_test_cluster"; }

  Result SlurmSweep(const std::string& manifest, const std::string& out) const {
    return Shell("env SLURM_CONF=" + cluster_ + "/slurm.conf " + OPTIONHER_BINARY + " sweep " + manifest + " --out " +
                     out + " --executor slurm --jobs 2 --executor-param poll_seconds=1 --executor-param time=10",
                 120);
  }

  std::string ClusterLogs() const {
    return "\n--- slurmctld.log\n" + Shell("tail -n 30 " + cluster_ + "/log/slurmctld.log").output +
           "\n--- slurmd.log\n" + Shell("tail -n 30 " + cluster_ + "/log/slurmd.log").output;
  }

  std::string root_, cluster_;
  bool started_ = false;
};

TEST_F(SlurmCluster, TinySweepRunsAsAJobArrayAndFailuresAreReported) {
  const std::string manifest = Write(root_ + "/tiny.json", kTiny);
  const std::string out = root_ + "/out";
  const Result r = SlurmSweep(manifest, out);
  ASSERT_EQ(r.code, 0) << r.output << ClusterLogs();
  EXPECT_TRUE(Contains(r.output, "results: " + out + " (4 cells done)")) << r.output;
  for (const char* cell : {"horizon=64/seed_0", "horizon=64/seed_1", "horizon=128/seed_0", "horizon=128/seed_1"}) {
    EXPECT_TRUE(fs::exists(out + "/" + cell + "/DONE")) << cell;
    EXPECT_EQ(Metrics(out + "/" + cell).size(), 3u) << cell;
  }
  const std::vector<std::string> jobs = Lines(Read(out + "/_slurm/job_ids"));
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_TRUE(Contains(Read(out + "/_slurm/array.sbatch"), "#SBATCH --array=0-3%2\n"));
  for (int task = 0; task < 4; ++task) {
    EXPECT_TRUE(fs::exists(out + "/_slurm/logs/" + jobs[0] + "_" + std::to_string(task) + ".out")) << task;
  }

  // A cell that fails on the cluster is reported like a local one, and only it is submitted again.
  const std::string broken = out + "/horizon=64/seed_1";
  fs::remove(broken + "/DONE");
  Write(broken + "/checkpoints/LATEST", "iter_999999\n");
  const Result failed = SlurmSweep(manifest, out);
  EXPECT_EQ(failed.code, 1) << failed.output << ClusterLogs();
  EXPECT_TRUE(Contains(failed.output, "sweep 'tiny': 1 of 4 cells failed:")) << failed.output;
  EXPECT_TRUE(Contains(failed.output, "horizon=64 seed 1: " + broken)) << failed.output;
  EXPECT_TRUE(Contains(failed.output, "| error: corrupt checkpoint index")) << failed.output;
  EXPECT_EQ(Lines(Read(out + "/_slurm/job_ids")).size(), 2u);
  EXPECT_TRUE(Contains(Read(out + "/_slurm/array.sbatch"), "#SBATCH --array=0-0%2\n"));
}

}  // namespace
}  // namespace optionher::testing
