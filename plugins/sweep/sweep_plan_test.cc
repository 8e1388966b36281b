#include "plugins/sweep/sweep_plan.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/run_folder.h"
#include "tests/core/test_dir.h"

namespace optionher {
namespace {

Json Tiny() {
  return Json::parse(R"({"name": "tiny", "env": {"name": "BitFlipping"}, "algorithm": {"name": "random", "horizon": 64},
                         "run": {"iterations": 3, "seeds": [0, 1]},
                         "sweep": {"grid": {"algorithm.horizon": [64, 128]}}})");
}

void ExpectThrowsWith(const std::function<void()>& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one containing: " << text;
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, CellsAreConfigurationsTimesSeedsInReadableFolders) {
  const std::string dir = testing::FreshTestDir() + "/sweep";
  const Sweep sweep = PlanSweep(Tiny(), dir, "/bin/optionher");
  EXPECT_EQ(sweep.dir, dir);
  ASSERT_EQ(sweep.configs.size(), 2u);
  EXPECT_EQ(sweep.configs[0].id, "horizon=64");
  EXPECT_EQ(sweep.configs[1].id, "horizon=128");
  EXPECT_EQ(sweep.configs[1].manifest["algorithm"]["horizon"], 128);
  EXPECT_EQ(sweep.configs[1].manifest["run"]["output"], dir + "/horizon=128");
  EXPECT_FALSE(sweep.configs[1].manifest.contains("sweep"));
  ASSERT_EQ(sweep.cells.size(), 4u);
  const CellJob& job = sweep.cells[3];
  EXPECT_EQ(job.cell_id, "horizon=128");
  EXPECT_EQ(job.seed, 1);
  EXPECT_EQ(job.run_dir, dir + "/horizon=128/seed_1");
  EXPECT_EQ(job.manifest_path, dir + "/horizon=128/cell.json");
  EXPECT_EQ(job.stdout_path, dir + "/horizon=128/logs/seed_1.out");
  EXPECT_EQ(job.stderr_path, dir + "/horizon=128/logs/seed_1.err");
  EXPECT_EQ(job.command, (std::vector<std::string>{"/bin/optionher", "run", dir + "/horizon=128/cell.json", "--out",
                                                   dir + "/horizon=128", "--seed", "1", "--resume", "--no-progress"}));
  for (const CellState s : sweep.states) EXPECT_EQ(s, CellState::kStart);
  EXPECT_EQ(sweep.manifest["sweep"]["grid"]["algorithm.horizon"], Json::parse("[64, 128]"));
  EXPECT_EQ(sweep.manifest["run"]["output"], dir);
  EXPECT_FALSE(std::filesystem::exists(dir)) << "planning writes nothing";
}

TEST(SweepPlan, DefaultFolderIsTheManifestsOutputAndRelativeFoldersBecomeAbsolute) {
  Json raw = Tiny();
  raw["run"]["output"] = "results/x/";
  EXPECT_EQ(PlanSweep(raw, "", "b").dir, (std::filesystem::current_path() / "results/x").string());
  raw.erase("sweep");
  const Sweep plain = PlanSweep(raw, "", "b");
  ASSERT_EQ(plain.configs.size(), 1u);
  EXPECT_EQ(plain.configs[0].id, "default");
}

TEST(SweepPlan, InvalidManifestNamesTheCell) {
  Json raw = Tiny();
  raw["sweep"]["grid"]["algorithm.horizon"] = Json::parse("[64, -1]");
  ExpectThrowsWith([&] { PlanSweep(raw, testing::FreshTestDir() + "/s", "b"); }, "sweep cell 'horizon=-1'");
}

TEST(SweepPlan, FilesAreWrittenOnlyOnRequestAndTheRecordIsKept) {
  const std::string dir = testing::FreshTestDir() + "/sweep";
  WriteSweepFiles(PlanSweep(Tiny(), dir, "b"));
  for (const char* f : {"sweep.json", "horizon=64/cell.json", "horizon=128/cell.json"}) {
    EXPECT_TRUE(FileExists(dir + "/" + f)) << f;
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/horizon=64/logs"));
  const Json cell = Json::parse(ReadFile(dir + "/horizon=64/cell.json"));
  EXPECT_EQ(cell["algorithm"]["horizon"], 64);
  EXPECT_EQ(cell["env"]["n"], 8) << "defaults are filled in";
  const std::string record = ReadFile(dir + "/sweep.json");
  // A setting that changes no number is accepted; sweep.json keeps what the folder was made from.
  Json changed = Tiny();
  changed["run"]["checkpoint_every"] = 1;
  WriteSweepFiles(PlanSweep(changed, dir, "b"));
  EXPECT_EQ(ReadFile(dir + "/sweep.json"), record);
  EXPECT_EQ(Json::parse(ReadFile(dir + "/horizon=64/cell.json"))["run"]["checkpoint_every"], 1);
}

TEST(SweepPlan, FolderFromAnotherManifestIsRefused) {
  const std::string dir = testing::FreshTestDir() + "/sweep";
  WriteSweepFiles(PlanSweep(Tiny(), dir, "b"));
  Json other = Tiny();
  other["run"]["iterations"] = 4;
  ExpectThrowsWith([&] { PlanSweep(other, dir, "b"); },
                   "was made by a different manifest (first difference at 'run.iterations')");
  other = Tiny();
  other["run"]["seeds"] = Json::parse("[0, 1, 2]");
  other["run"]["iterations"] = 4;  // other seeds do not hide another difference
  ExpectThrowsWith([&] { PlanSweep(other, dir, "b"); }, "first difference at 'run.iterations'");
  other = Tiny();
  other["sweep"]["grid"]["algorithm.horizon"] = Json::parse("[64]");
  ExpectThrowsWith([&] { PlanSweep(other, dir, "b"); }, "first difference at 'sweep.grid.algorithm.horizon'");
}

// A sweep folder made before a parameter existed (FetchPush's object_joint_damping, whose Bullet
// runs before it had none) records no value for it: the folder is the same sweep for a manifest
// that asks for the value its runs ran with, at the top or in the variants, and only for one.
TEST(SweepPlan, AFolderFromBeforeAParameterIsTheSameSweepForTheValueItRanWith) {
  const Json made = Json::parse(R"({"name": "old", "env": {"name": "FetchPush"},
                                    "algorithm": {"name": "random", "horizon": 64},
                                    "run": {"iterations": 2, "seeds": [0]},
                                    "sweep": {"variants": [{"label": "a", "set": {"algorithm.horizon": 64}},
                                                           {"label": "b", "set": {"algorithm.horizon": 128}}]}})");
  const std::string dir = testing::FreshTestDir() + "/sweep";
  WriteSweepFiles(PlanSweep(made, dir, "b"));
  for (const char* f : {"sweep.json", "a/cell.json", "b/cell.json"}) {  // as the folder was before the parameter
    Json record = LoadJsonFile(dir + "/" + f);
    ASSERT_TRUE(record["env"].contains("object_joint_damping")) << f;
    record["env"].erase("object_joint_damping");
    WriteFileAtomic(dir + "/" + f, record.dump(2));
  }
  ExpectThrowsWith([&] { PlanSweep(made, dir, "b"); },
                   "first difference at 'env.object_joint_damping'; its runs predate that parameter and ran with 0.0");
  Json at_the_top = made;
  at_the_top["env"]["object_joint_damping"] = 0.0;
  EXPECT_NO_THROW(PlanSweep(at_the_top, dir, "b"));
  Json in_the_variants = made;
  for (Json& variant : in_the_variants["sweep"]["variants"]) variant["set"]["env.object_joint_damping"] = 0.0;
  EXPECT_NO_THROW(PlanSweep(in_the_variants, dir, "b"));
  Json in_one_variant = made;
  in_one_variant["sweep"]["variants"][1]["set"]["env.object_joint_damping"] = 0.0;
  ExpectThrowsWith([&] { PlanSweep(in_one_variant, dir, "b"); }, "was made by a different manifest");
}

TEST(SweepPlan, FolderThatIsNoSweepIsRefused) {
  const std::string dir = testing::FreshTestDir();
  WriteFileAtomic(dir + "/seed_0/manifest.json", "{}");
  ExpectThrowsWith([&] { PlanSweep(Tiny(), dir, "b"); }, "is not an OptionHER sweep folder");
  WriteFileAtomic(dir + "/file", "");
  ExpectThrowsWith([&] { PlanSweep(Tiny(), dir + "/file", "b"); }, "is not an OptionHER sweep folder");
}

// A finished run folder as the runner leaves it: summary, metrics, then a DONE that vouches for them.
void Finish(const std::string& run_dir, const std::string& status) {
  WriteFileAtomic(run_dir + "/metrics.jsonl", "{\"iteration\": 0}\n");
  WriteFileAtomic(run_dir + "/summary.json", Json{{"status", status}}.dump());
  WriteDone(run_dir, status);
}

TEST(SweepPlan, MoreSeedsGrowTheSameSweep) {
  const std::string dir = testing::FreshTestDir() + "/sweep";
  WriteSweepFiles(PlanSweep(Tiny(), dir, "b"));  // seeds 0, 1
  Finish(dir + "/horizon=64/seed_0", "completed");
  Json more = Tiny();
  more["run"]["seeds"] = Json::parse("[2, 0]");
  const Sweep grown = PlanSweep(more, dir, "b");
  ASSERT_EQ(grown.cells.size(), 4u);
  EXPECT_EQ(grown.cells[0].run_dir, dir + "/horizon=64/seed_2");
  EXPECT_EQ(grown.states[1], CellState::kDone) << "seed 0's run is the one already there";
  WriteSweepFiles(grown);
  EXPECT_EQ(Json::parse(ReadFile(dir + "/sweep.json"))["run"]["seeds"], Json::parse("[0, 1, 2]"))
      << "the record lists every seed the folder was asked for";
  EXPECT_EQ(Json::parse(ReadFile(dir + "/horizon=64/cell.json"))["run"]["seeds"], Json::parse("[2, 0]"));
  EXPECT_EQ(PendingPlan(grown).jobs.size(), 3u);
}

TEST(SweepPlan, StatesComeFromTheRunFoldersAndFinishedCellsAreNotPlanned) {
  const std::string dir = testing::FreshTestDir() + "/sweep";
  WriteSweepFiles(PlanSweep(Tiny(), dir, "b"));
  Finish(dir + "/horizon=64/seed_0", "completed");
  Finish(dir + "/horizon=64/seed_1", "diverged");
  WriteFileAtomic(dir + "/horizon=128/seed_0/DONE", "");  // hand-made: not trusted
  WriteFileAtomic(dir + "/horizon=128/seed_1/checkpoints/LATEST", "iter_000002\n");
  const Sweep sweep = PlanSweep(Tiny(), dir, "b");
  EXPECT_EQ(sweep.states, (std::vector<CellState>{CellState::kDone, CellState::kDiverged, CellState::kDamaged,
                                                  CellState::kResume}));
  const SweepPlan plan = PendingPlan(sweep);
  EXPECT_EQ(plan.name, "tiny");
  EXPECT_EQ(plan.sweep_dir, dir);
  ASSERT_EQ(plan.jobs.size(), 2u);
  EXPECT_EQ(plan.jobs[0].run_dir, dir + "/horizon=128/seed_0");
}

}  // namespace
}  // namespace optionher
