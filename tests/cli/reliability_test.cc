// What `optionher` does with hostile input and learners that diverge, through the binary: exit
// code 2 with a message for bad input (never a crash or "internal error"), exit code 3 for a run
// that diverged, and the checks plugins make when built running in `validate`.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/command.h"

namespace {

using optionher::testing::CommandResult;
using optionher::testing::RunCommand;
using optionher::testing::RunOptionher;

std::string TempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("optionher_reliability_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The test build of the binary: the same commands and plugins plus `test_diverging`.
CommandResult TestBinary(const std::string& args) {
  return RunCommand(std::string(OPTIONHER_TEST_BINARY) + " " + args + " 2>&1");
}

const char* kTiny = R"({"name": "tiny", "env": {"name": "BitFlipping"}, "algorithm": {"name": "random", "horizon": 64},
                        "run": {"iterations": 2, "seeds": [0]}})";

TEST(Reliability, MalformedManifestsExitWithTwoAndAMessage) {
  const std::string dir = TempDir();
  const std::string ok = Write(dir, "ok.json", kTiny);
  const std::string body = std::string(kTiny).substr(1);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"validate " + Write(dir, "grid.json", "{\"sweep\": {\"grid\": {\"\": [1]}}," + body), "empty parameter path"},
      {"sweep --dry-run " + dir + "/grid.json --out " + dir + "/s", "empty parameter path"},
      {"validate " + ok + " --set 'sweep.grid={\"\": [1]}'", "empty parameter path"},
      {"validate " + Write(dir, "big.json", std::string(kTiny).replace(std::string(kTiny).find("\"iterations\": 2"), 15,
                                                                        "\"iterations\": 1e309")),
       "number 1e309 is too large"},
      {"validate " + ok + " --set run.iterations=1e999", "number 1e999 is too large"},
      {"validate " + Write(dir, "dup.json", "{\"env\": {\"name\": \"FetchPush\"}," + body), "'env' is given twice"},
      {"validate " + Write(dir, "nul.json", std::string(kTiny) + std::string(1, '\0') + "x"), "NUL byte"},
      {"validate " + ok + " --set algorithm.horizon.=4", "empty component"},
      {"validate " + Write(dir, "list.json", "[]"), "a manifest is a JSON object"},
      {"validate " + dir, "it is a folder"},
      {"validate " + ok + " --set name=" + std::string(300, 'x'), "characters long"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = RunOptionher(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_TRUE(Contains(r.output, "error: ")) << args << "\n" << r.output;
    EXPECT_TRUE(Contains(r.output, message)) << args << "\n" << r.output;
    EXPECT_FALSE(Contains(r.output, "internal error")) << args;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/s"));
}

TEST(Reliability, ValidateRunsThePluginsOwnChecks) {
  const std::string dir = TempDir();
  const std::string reach = Write(dir, "reach.json", R"({"name": "reach", "env": {"name": "FetchReach"},
      "algorithm": {"name": "random", "horizon": 64}, "run": {"iterations": 1}})");
  EXPECT_EQ(RunOptionher("validate " + reach).code, 0);
  const CommandResult bad = RunOptionher("validate " + reach + " --set env.dt=0.001");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_TRUE(Contains(bad.output, "substeps × dt")) << bad.output;
  // In a sweep, the bad cell is refused before any other runs.
  const CommandResult sweep = RunOptionher("sweep " + reach + " --out " + dir + "/out --set 'sweep.grid={\"env.dt\": "
                                           "[0.004, 0.001]}'");
  EXPECT_EQ(sweep.code, 2) << sweep.output;
  EXPECT_TRUE(Contains(sweep.output, "sweep cell 'dt=0.001'")) << sweep.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(Reliability, DivergedRunExitsWithThreeAndResumesWithADeliberateChange) {
  const std::string dir = TempDir();
  const std::string manifest = Write(dir, "d.json", R"({"name": "d", "env": {"name": "BitFlipping"},
      "algorithm": {"name": "test_diverging", "diverge_at": 2}, "run": {"iterations": 4, "checkpoint_every": 1}})");
  const std::string out = dir + "/out";
  const CommandResult r = TestBinary("run " + manifest + " --out " + out + " --no-progress");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_TRUE(Contains(r.output, "error: diverged at iteration 2: value loss is not finite (largest log importance "
                                 "ratio 87.5); set algorithm.diverge_at=-1 to avoid it"))
      << r.output;
  EXPECT_TRUE(Contains(r.output, "the last finite checkpoint is at iteration 2: continue from it with a changed switch: "
                                 "optionher run " + manifest + " --out " + out + " --seed 0 --resume --set "
                                 "algorithm.<switch>=..."))
      << r.output;
  EXPECT_TRUE(Contains(r.output, "results: " + out + "/seed_0 (diverged at iteration 2)")) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(Read(out + "/seed_0/summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  EXPECT_EQ(TestBinary("run " + manifest + " --out " + out + " --resume --no-progress").code, 3) << "still diverged";

  const CommandResult resumed =
      TestBinary("run " + manifest + " --out " + out + " --resume --no-progress --set algorithm.diverge_at=-1");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
  const nlohmann::json after = nlohmann::json::parse(Read(out + "/seed_0/summary.json"));
  EXPECT_EQ(after["status"], "completed");
  EXPECT_EQ(after["iterations"], 4);
  EXPECT_EQ(after["changes"][0]["path"], "algorithm.diverge_at");
  EXPECT_EQ(after["changes"][0]["iteration"], 2);
}

}  // namespace
