#include "plugins/executor_local/process_pool.h"

#include <signal.h>

#include <chrono>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "tests/core/test_dir.h"

namespace optionher {
namespace {

ChildSpec Shell(const std::string& dir, const std::string& name, const std::string& script) {
  return {{"/bin/sh", "-c", script}, dir + "/" + name + ".out", dir + "/" + name + ".err"};
}

TEST(ProcessPool, CapturesOutputExitCodesAndSignals) {
  const std::string dir = testing::FreshTestDir();
  WriteFileAtomic(dir + "/ok.out", "earlier attempt\n");
  const std::vector<ChildSpec> specs = {Shell(dir, "ok", "echo out; echo err >&2"),
                                        Shell(dir, "fails", "echo broken >&2; exit 3"),
                                        Shell(dir, "killed", "kill -KILL $$")};
  const auto exits = RunChildren(specs, PoolOptions{2, {}, nullptr, nullptr});
  ASSERT_EQ(exits.size(), 3u);
  EXPECT_TRUE(exits[0].ok());
  EXPECT_EQ(ReadFile(dir + "/ok.out"), "earlier attempt\nout\n") << "logs are appended to";
  EXPECT_EQ(ReadFile(dir + "/ok.err"), "err\n") << "a successful child gets no note";
  EXPECT_EQ(exits[1].code, 3);
  EXPECT_EQ(ReadFile(dir + "/fails.err"), "broken\noptionher sweep: exited with code 3\n");
  EXPECT_EQ(exits[2].signal, SIGKILL);
  EXPECT_NE(ReadFile(dir + "/killed.err").find("killed by signal 9"), std::string::npos);
}

TEST(ProcessPool, SuccessCodesAreNotFailures) {
  const std::string dir = testing::FreshTestDir();
  PoolOptions options{1, {}, nullptr, nullptr};
  options.success_codes = {0, 3};
  PoolCounts last;
  options.report = [&last](const PoolCounts& c, bool) { last = c; };
  const auto exits = RunChildren({Shell(dir, "diverged", "exit 3"), Shell(dir, "failed", "exit 4")}, options);
  EXPECT_EQ(exits[0].code, 3);
  EXPECT_EQ(last.failed, 1u);
  EXPECT_EQ(ReadFile(dir + "/diverged.err"), "") << "no failure note for a success code";
  EXPECT_EQ(ReadFile(dir + "/failed.err"), "optionher sweep: exited with code 4\n");
}

TEST(ProcessPool, ALogThatCannotBeWrittenIsReportedInTheExit) {
  const std::string dir = testing::FreshTestDir();
  // The child removes its own log folder, so the note on how it ended has nowhere to go.
  MakeDirs(dir + "/logs");
  const auto exits = RunChildren({Shell(dir + "/logs", "x", "rm -rf " + dir + "/logs; exit 2")},
                                 PoolOptions{1, {}, nullptr, nullptr});
  EXPECT_EQ(exits[0].code, 2);
  EXPECT_EQ(DescribeExit(exits[0]), "exited with code 2");
  EXPECT_NE(exits[0].log_error.find("No such file or directory"), std::string::npos) << exits[0].log_error;
}

TEST(ProcessPool, ProgramThatCannotStartIsReportedInItsStderr) {
  const std::string dir = testing::FreshTestDir();
  const auto exits = RunChildren({{{dir + "/no-such-program"}, dir + "/x.out", dir + "/x.err"}},
                                 PoolOptions{1, {}, nullptr, nullptr});
  EXPECT_FALSE(exits[0].ok());
  EXPECT_FALSE(exits[0].started);
  EXPECT_NE(ReadFile(dir + "/x.err").find("could not start '" + dir + "/no-such-program'"), std::string::npos);
}

TEST(ProcessPool, ChildrenGetTheExtraEnvironment) {
  const std::string dir = testing::FreshTestDir();
  ::setenv("OMP_NUM_THREADS", "8", 1);
  RunChildren({Shell(dir, "env", "echo $OMP_NUM_THREADS $HOME")},
              PoolOptions{1, {{"OMP_NUM_THREADS", "1"}}, nullptr, nullptr});
  EXPECT_EQ(ReadFile(dir + "/env.out"), std::string("1 ") + std::getenv("HOME") + "\n");
}

TEST(ProcessPool, NeverRunsMoreThanItsSlots) {
  const std::string dir = testing::FreshTestDir();
  std::vector<ChildSpec> specs;
  for (int i = 0; i < 6; ++i) specs.push_back(Shell(dir, std::to_string(i), "sleep 0.3"));
  size_t most = 0;
  PoolCounts last;
  PoolOptions options{2, {}, nullptr, [&](const PoolCounts& c, bool) {
                        most = std::max(most, c.running);
                        last = c;
                      }};
  const auto start = std::chrono::steady_clock::now();
  const auto exits = RunChildren(specs, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& e : exits) EXPECT_TRUE(e.ok());
  EXPECT_EQ(most, 2u);
  EXPECT_GE(seconds, 0.85) << "six 0.3 s children, two at a time, take three rounds";
  EXPECT_EQ(last.finished, 6u);
  EXPECT_EQ(last.failed, 0u);
  EXPECT_EQ(last.running, 0u);
}

TEST(ProcessPool, StopTerminatesRunningChildrenAndStartsNoMore) {
  const std::string dir = testing::FreshTestDir();
  // Each child exits 7 on SIGTERM, as `optionher run` exits 130 after its checkpoint.
  std::vector<ChildSpec> specs;
  for (int i = 0; i < 4; ++i) {
    specs.push_back(Shell(dir, std::to_string(i), "trap 'kill $!; exit 7' TERM; touch " + dir + "/started" +
                                                      std::to_string(i) + "; sleep 30 & wait"));
  }
  PoolOptions options{2, {}, [&] { return FileExists(dir + "/started0") && FileExists(dir + "/started1"); }, nullptr};
  const auto start = std::chrono::steady_clock::now();
  const auto exits = RunChildren(specs, options);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_EQ(exits[0].code, 7);
  EXPECT_EQ(exits[1].code, 7);
  EXPECT_FALSE(exits[2].started);
  EXPECT_FALSE(exits[3].started);
  EXPECT_FALSE(FileExists(dir + "/2.out"));
}

}  // namespace
}  // namespace optionher
