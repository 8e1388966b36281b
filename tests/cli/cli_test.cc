// The binary's exit codes and messages: 0 on success, 2 on bad input (nothing written).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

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

}  // namespace
