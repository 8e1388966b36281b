// The binary's exit codes and messages: 0 on success, 2 on bad input (nothing written).
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/command.h"

namespace {

using optionher::testing::CommandResult;

CommandResult Invoke(const std::string& args) { return optionher::testing::RunOptionher(args); }

std::string TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("optionher_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kTiny = R"({"name": "tiny", "env": {"name": "BitFlipping"}, "algorithm": {"name": "random", "horizon": 64},
                        "run": {"iterations": 2, "seeds": [0]}})";

TEST(Cli, HelpAndUnknownCommand) {
  EXPECT_EQ(Invoke("--help").code, 0);
  EXPECT_EQ(Invoke("").code, 2);
  const CommandResult r = Invoke("lsit");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("Did you mean 'list'?"), std::string::npos) << r.output;
  for (const char* cmd : {"list", "validate", "run"}) EXPECT_EQ(Invoke(std::string(cmd) + " --help").code, 0) << cmd;
}

TEST(Cli, RunsOnOpenBlas) {
  // scripts/setup installs OpenBLAS; without it LibTorch falls back to the reference BLAS and
  // the binary warns at start-up.
  const CommandResult r = Invoke("list --kind env");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output.find("reference BLAS"), std::string::npos) << r.output;
}

TEST(Cli, ListShowsPluginsWithParameters) {
  const CommandResult r = Invoke("list --kind algorithm");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("random"), std::string::npos);
  EXPECT_NE(r.output.find("horizon"), std::string::npos);
  EXPECT_NE(r.output.find("(0, 1]"), std::string::npos) << "an open bound, e.g. of a learning rate";
  EXPECT_EQ(Invoke("list --kind algorithms").code, 2);
  EXPECT_EQ(Invoke("list --bogus").code, 2);
  EXPECT_NE(Invoke("list --json").output.find("\"parameters\""), std::string::npos);
}

TEST(Cli, ValidateExitCodes) {
  const std::string dir = TempDir();
  EXPECT_EQ(Invoke("validate " + Write(dir, "ok.json", kTiny)).code, 0);
  const CommandResult bad = Invoke("validate " + Write(dir, "bad.json", R"({"name": "x", "env": "BitFlipping", "algorithm": "rnd"})"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("algorithm.name: unknown algorithm 'rnd'"), std::string::npos) << bad.output;
  EXPECT_EQ(Invoke("validate " + dir + "/missing.json").code, 2);
  EXPECT_EQ(Invoke("validate " + Write(dir, "syntax.json", "{\"name\": ")).code, 2);
  EXPECT_EQ(Invoke("validate " + dir + "/ok.json --set run.iterations=0").code, 2);
  EXPECT_EQ(Invoke("validate " + dir + "/ok.json --set run.iterations=3").code, 0);
}

// `random` declares that it drives no hindsight wrapper: giving it one is an error, not a no-op.
TEST(Cli, ValidateRejectsAWrapperTheAlgorithmWouldIgnore) {
  const std::string dir = TempDir();
  const CommandResult r = Invoke("validate " + Write(dir, "ok.json", kTiny) + " --set 'wrappers=[\"her\"]'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("algorithm 'random' does not use hindsight wrappers"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("moc"), std::string::npos) << r.output;
}

// validate lists every problem, sorted by path, and exits 2; run refuses the same manifest with the
// same list and writes nothing.
TEST(Cli, ValidateReportsEveryProblemSortedByPath) {
  const std::string dir = TempDir();
  const std::string manifest = Write(dir, "bad.json", R"({"name": "x", "env": {"name": "BitFlipping", "n": 0},
      "algorithm": {"name": "moc", "lr": 0, "optoins": 2}, "wrappers": ["2her", "her"], "run": {"iterations": 0}})");
  const CommandResult r = Invoke("validate " + manifest);
  EXPECT_EQ(r.code, 2);
  const std::string expected =
      "error: 5 problems:\n"
      "  algorithm.lr: 0 is out of range: allowed (0, 1]\n"
      "  algorithm.optoins: unknown parameter. Did you mean 'options'?";
  EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  const size_t env = r.output.find("\n  env.n: 0 is out of range: allowed [1, 64]\n");
  const size_t run = r.output.find("\n  run.iterations: 0 is out of range: allowed [1, 1000000000]\n");
  const size_t wrappers = r.output.find(
      "\n  wrappers[1]: 'her' cannot be combined with '2her' (wrappers[0]): '2her' and 'her' are both in the conflict "
      "group 'goal_relabelling'; use one of them");
  EXPECT_NE(env, std::string::npos) << r.output;
  EXPECT_NE(run, std::string::npos) << r.output;
  EXPECT_NE(wrappers, std::string::npos) << r.output;
  EXPECT_LT(env, run);
  EXPECT_LT(run, wrappers);
  const CommandResult run_it = Invoke("run " + manifest + " --out " + dir + "/out");
  EXPECT_EQ(run_it.code, 2);
  EXPECT_NE(run_it.output.find(expected), std::string::npos) << run_it.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(Cli, RunWritesResultsAndBadInputWritesNothing) {
  const std::string dir = TempDir();
  const std::string manifest = Write(dir, "tiny.json", kTiny);
  const CommandResult bad = Invoke("run " + manifest + " --out " + dir + "/bad --set algorithm.horizon=-1");
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
  const CommandResult ok = Invoke("run " + manifest + " --out " + dir + "/out --no-progress");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/seed_0/DONE"));
  EXPECT_NE(ok.output.find("results: " + dir + "/out/seed_0"), std::string::npos) << ok.output;
  // Same folder, another manifest: refused with exit code 2.
  const CommandResult other = Invoke("run " + manifest + " --out " + dir + "/out --set algorithm.horizon=65 --resume");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.output.find("different manifest"), std::string::npos) << other.output;
}

// `evaluate` runs a checkpoint's policy on its own env and on a variant of it, one column each,
// and refuses what it cannot do with a message.
TEST(Cli, EvaluateRunsACheckpointOnVariantsOfItsEnv) {
  const std::string dir = TempDir();
  const std::string manifest = Write(dir, "push.json", R"({"name": "push", "env": "FetchPush",
      "algorithm": {"name": "moc", "horizon": 60, "epochs": 1, "minibatch": 30, "hidden": 8},
      "wrappers": [{"name": "2her", "k": 2}], "relabel": "future_paper", "run": {"iterations": 1, "seeds": [0]}})");
  ASSERT_EQ(Invoke("run " + manifest + " --out " + dir + "/out --no-progress").code, 0);
  const std::string run = dir + "/out/seed_0";
  std::filesystem::create_directories(dir + "/fresh");
  std::filesystem::copy_file(run + "/manifest.json", dir + "/fresh/manifest.json");
  ASSERT_EQ(Invoke("run " + Write(dir, "tiny.json", kTiny) + " --out " + dir + "/random --no-progress").code, 0);
  const CommandResult r = Invoke("evaluate " + run + R"( --on '{}' --on '{"substeps": 20, "dt": 0.002}' --episodes 2 --json)");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto out = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  ASSERT_EQ(out["columns"].size(), 2u);
  EXPECT_EQ(out["columns"][1]["env"]["substeps"], 20);
  EXPECT_EQ(out["checkpoint"], "iter_000001");
  for (const char* row : {"success_paper", "moved", "reached", "hit_rate", "displacement", "grip_end.x"}) {
    ASSERT_TRUE(out["rows"].contains(row)) << row;
    EXPECT_EQ(out["rows"][row].size(), 2u) << row;
  }
  const CommandResult table = Invoke("evaluate " + run + " --episodes 1 --greedy");
  EXPECT_EQ(table.code, 0) << table.output;
  EXPECT_NE(table.output.find("| as trained |"), std::string::npos) << table.output;

  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {run + R"( --on '{"name": "FetchReach"}')", "cannot change the env's name"},
           {run + " --on '[1]'", "takes a JSON object"},
           {run + R"( --on '{"substep": 20}')", "substeps"},
           {run + " --episodes 0", "at least 1"},
           {dir + "/out", "is not a run folder (it has no manifest.json); give one seed's folder (here: seed_0)"},
           {dir + "/fresh", "has no checkpoint yet"},
           {dir + "/random/seed_0", "option-critic learners"}}) {
    const CommandResult bad = Invoke("evaluate " + args);
    EXPECT_EQ(bad.code, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << args << "\n" << bad.output;
  }
}

}  // namespace
