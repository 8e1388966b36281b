#include "core/runner.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/run_folder.h"
#include "tests/core/test_dir.h"
#include "tests/support/diverging_learner.h"
#include "tests/support/run_metrics.h"

namespace optionher {
namespace {

namespace fs = std::filesystem;

Manifest Demo(int iterations, int checkpoint_every = 2) {
  Json raw = Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 10},
                             "algorithm": {"name": "test_walker", "horizon": 25}})");
  raw["run"] = {{"iterations", iterations}, {"checkpoint_every", checkpoint_every}};
  return ResolveManifest(raw);
}

RunOptions Options(const std::string& out, bool resume = false) {
  RunOptions o;
  o.out_dir = out;
  o.seed = 3;
  o.resume = resume;
  o.show_progress = false;
  return o;
}

std::vector<Json> Metrics(const std::string& dir) { return testing::MetricsWithoutTiming(dir); }

TEST(Runner, WritesTheRunFolderContract) {
  const std::string out = testing::FreshTestDir() + "/run";
  const RunOutcome outcome = RunExperiment(Demo(4), Options(out));
  EXPECT_FALSE(outcome.already_done);
  for (const char* f : {"manifest.json", "provenance.json", "metrics.jsonl", "summary.json", "DONE",
                        "checkpoints/LATEST", "checkpoints/iter_000004/walker.json"}) {
    EXPECT_TRUE(FileExists(out + "/" + f)) << f;
  }
  EXPECT_EQ(Metrics(out).size(), 4u);
  const Json manifest = Json::parse(ReadFile(out + "/manifest.json"));
  EXPECT_EQ(manifest["run"]["seeds"], Json::array({3}));
  EXPECT_EQ(manifest["algorithm"]["options"], 2);  // defaults recorded
  const Json provenance = Json::parse(ReadFile(out + "/provenance.json"));
  EXPECT_FALSE(provenance["code_version"].get<std::string>().empty());
  for (const auto& [library, version] : provenance["libraries"].items()) {
    EXPECT_FALSE(version.get<std::string>().empty()) << library << " has no recorded version";
  }
  EXPECT_TRUE(RunExperiment(Demo(4), Options(out)).already_done);
}

TEST(Runner, SameSeedSameMetrics) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(Demo(3), Options(dir + "/a"));
  RunExperiment(Demo(3), Options(dir + "/b"));
  EXPECT_EQ(Metrics(dir + "/a"), Metrics(dir + "/b"));
}

TEST(Runner, InterruptedRunResumesToTheSameNumbers) {
  const std::string dir = testing::FreshTestDir();
  Json raw = Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 10},
                             "algorithm": {"name": "test_diverging", "horizon": 25},
                             "run": {"iterations": 6, "checkpoint_every": 2}})");
  const Manifest manifest = ResolveManifest(raw);
  RunExperiment(manifest, Options(dir + "/full"));
  // A crash during iteration 5: checkpoint at 4, metrics holding a 5th line, then a
  // half-written 6th one.
  testing::CrashTestLearnersAt(5);
  EXPECT_THROW(RunExperiment(manifest, Options(dir + "/cut")), std::runtime_error);
  testing::CrashTestLearnersAt(-1);
  WriteFileAtomic(dir + "/cut/metrics.jsonl", ReadFile(dir + "/cut/metrics.jsonl") + "{\"iterat");
  EXPECT_EQ(ReadCompleteLines(dir + "/cut/metrics.jsonl").size(), 5u);
  EXPECT_THROW(RunExperiment(manifest, Options(dir + "/cut")), UserError);  // needs --resume
  RunExperiment(manifest, Options(dir + "/cut", true));
  EXPECT_EQ(Metrics(dir + "/full"), Metrics(dir + "/cut"));
}

// A run folder made before a parameter existed lacks it in manifest.json: asking for the value such
// runs ran with continues the run; the new default is refused, saying what to set.
TEST(Runner, ARunFromBeforeAParameterResumesWithTheValueItRanWith) {
  const std::string dir = testing::FreshTestDir();
  Json raw = Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 10},
                             "algorithm": {"name": "test_diverging", "horizon": 25},
                             "run": {"iterations": 6, "checkpoint_every": 2}})");
  testing::CrashTestLearnersAt(5);
  EXPECT_THROW(RunExperiment(ResolveManifest(raw), Options(dir + "/old")), std::runtime_error);
  testing::CrashTestLearnersAt(-1);
  Json recorded = Json::parse(ReadFile(dir + "/old/manifest.json"));
  recorded["algorithm"].erase("added_later");  // as a build before the parameter wrote it
  WriteFileAtomic(dir + "/old/manifest.json", recorded.dump(2));
  for (const auto& checkpoint : std::filesystem::directory_iterator(dir + "/old/checkpoints")) {
    if (!checkpoint.is_directory()) continue;
    const std::string record = checkpoint.path().string() + "/" + kCheckpointRecordFile;
    Json fields = Json::parse(ReadFile(record));
    fields["manifest_hash"] = ManifestHash(recorded);
    WriteFileAtomic(record, fields.dump(2));
  }
  const std::string before = ReadFile(dir + "/old/metrics.jsonl");
  try {
    RunExperiment(ResolveManifest(raw), Options(dir + "/old", true));
    FAIL() << "the new default was accepted";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("first difference at 'algorithm.added_later' (the run predates that "
                                         "parameter and ran with 0.5: set it to 0.5 in the manifest"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ReadFile(dir + "/old/metrics.jsonl"), before);
  raw["algorithm"]["added_later"] = 0.5;
  const RunOutcome outcome = RunExperiment(ResolveManifest(raw), Options(dir + "/old", true));
  EXPECT_FALSE(outcome.already_done);
  EXPECT_EQ(Metrics(dir + "/old").size(), 6u);
  // The folder keeps its record, so its checkpoints stay its own: a later resume works too.
  EXPECT_EQ(Json::parse(ReadFile(dir + "/old/manifest.json")), recorded);
  EXPECT_TRUE(RunExperiment(ResolveManifest(raw), Options(dir + "/old", true)).already_done);
}

TEST(Runner, RefusesAFolderFromAnotherManifestAndTouchesNothing) {
  const std::string out = testing::FreshTestDir() + "/run";
  RunExperiment(Demo(2), Options(out));
  const std::string before = ReadFile(out + "/metrics.jsonl");
  Json raw = Demo(2).ToJson();
  raw["algorithm"]["lr"] = 0.5;
  try {
    RunExperiment(ResolveManifest(raw), Options(out, true));
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("different manifest (first difference at 'algorithm.lr')"),
              std::string::npos);
  }
  EXPECT_EQ(ReadFile(out + "/metrics.jsonl"), before);
}

TEST(Runner, RefusesAForeignFolder) {
  const std::string out = testing::FreshTestDir();
  WriteFileAtomic(out + "/notes.txt", "mine");
  EXPECT_THROW(RunExperiment(Demo(1), Options(out)), UserError);
}

TEST(Runner, CorruptCheckpointIndexIsAClearError) {
  const std::string out = testing::FreshTestDir() + "/run";
  RunExperiment(Demo(2), Options(out));
  std::filesystem::remove(out + "/DONE");
  WriteFileAtomic(out + "/checkpoints/LATEST", "iter_999999\n");
  EXPECT_THROW(RunExperiment(Demo(2), Options(out, true)), UserError);
}

// run.init_from: a run that starts from another run's learner state, in its own env.
Json RandomRun(int iterations, int steps) {
  return Json{{"name", "demo"},
              {"env", {{"name", "test_line"}, {"steps", steps}}},
              {"algorithm", {{"name", "test_diverging"}, {"horizon", 25}}},
              {"run", {{"iterations", iterations}, {"checkpoint_every", 2}}}};
}

Manifest StartingFrom(Json raw, const std::string& init_from) {
  raw["run"]["init_from"] = init_from;
  return ResolveManifest(raw);
}

TEST(Runner, ARunStartsFromAnotherRunsLearnerState) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(ResolveManifest(RandomRun(4, 10)), Options(dir + "/source"));
  const Manifest next = StartingFrom(RandomRun(7, 12), dir + "/source");
  RunExperiment(next, Options(dir + "/next"));

  // The source's metrics lines up to its checkpoint, byte for byte, then the new run's own.
  const auto source_lines = ReadCompleteLines(dir + "/source/metrics.jsonl");
  const auto lines = ReadCompleteLines(dir + "/next/metrics.jsonl");
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(std::vector<std::string>(lines.begin(), lines.begin() + 4), source_lines);
  EXPECT_EQ(Json::parse(lines[4])["iteration"], 4);
  EXPECT_EQ(Json::parse(lines[4])["env_steps"], 125);  // the source's 100 steps, then 25 more

  const Json provenance = Json::parse(ReadFile(dir + "/next/provenance.json"));
  const Json& from = provenance["init_from"];
  EXPECT_EQ(from["iteration"], 4);
  EXPECT_EQ(from["run"], fs::absolute(dir + "/source").lexically_normal().string());
  EXPECT_EQ(from["differences"], Json::array({"env.steps", "run.iterations"})) << from.dump();
  EXPECT_EQ(Json::parse(ReadFile(dir + "/next/summary.json"))["init_from"], from);

  // The same again gives the same numbers, and so does the folder holding the source's seed folder.
  RunExperiment(next, Options(dir + "/again"));
  EXPECT_EQ(Metrics(dir + "/next"), Metrics(dir + "/again"));
  RunExperiment(ResolveManifest(RandomRun(4, 10)), Options(dir + "/cell/seed_3"));
  RunExperiment(StartingFrom(RandomRun(7, 12), dir + "/cell"), Options(dir + "/via_cell"));
  EXPECT_EQ(Metrics(dir + "/next"), Metrics(dir + "/via_cell"));
  // A finished run is recognised as such.
  EXPECT_TRUE(RunExperiment(next, Options(dir + "/next")).already_done);
}

TEST(Runner, AnInterruptedRunFromAnotherRunResumesToTheSameNumbers) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(ResolveManifest(RandomRun(2, 10)), Options(dir + "/source"));
  const Manifest next = StartingFrom(RandomRun(7, 12), dir + "/source");
  RunExperiment(next, Options(dir + "/full"));
  for (const int crash : {2, 5}) {  // before its first periodic checkpoint, and after one
    const std::string cut = dir + "/cut" + std::to_string(crash);
    testing::CrashTestLearnersAt(crash);
    EXPECT_THROW(RunExperiment(next, Options(cut)), std::runtime_error);
    testing::CrashTestLearnersAt(-1);
    RunExperiment(next, Options(cut, true));
    EXPECT_EQ(Metrics(dir + "/full"), Metrics(cut)) << crash;
  }
}

std::string InitError(const Manifest& manifest, const RunOptions& options) {
  try {
    RunExperiment(manifest, options);
  } catch (const UserError& e) {
    EXPECT_FALSE(fs::exists(options.out_dir)) << "a refused run left " << options.out_dir;
    return e.what();
  }
  ADD_FAILURE() << "the run started";
  return "";
}

TEST(Runner, RefusesARunToStartFromThatIsNotOneAndWritesNothing) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(ResolveManifest(RandomRun(4, 10)), Options(dir + "/source"));
  const std::string source_metrics = ReadFile(dir + "/source/metrics.jsonl");
  const auto error = [&](const Manifest& m, long long seed = 3) {
    RunOptions o = Options(dir + "/next");
    o.seed = seed;
    return InitError(m, o);
  };
  EXPECT_NE(error(StartingFrom(RandomRun(7, 10), dir + "/nowhere")).find("no such folder"), std::string::npos);
  EXPECT_NE(error(StartingFrom(RandomRun(7, 10), dir)).find("nor a folder holding seed_3"), std::string::npos);
  EXPECT_NE(error(StartingFrom(RandomRun(7, 10), dir + "/source"), 4).find("a run of seed 3, not of this run's seed 4"),
            std::string::npos);
  EXPECT_NE(error(StartingFrom(RandomRun(4, 10), dir + "/source")).find("nothing is left to run"), std::string::npos);
  Json walker = RandomRun(7, 10);
  walker["algorithm"] = {{"name", "test_walker"}, {"horizon", 25}};
  EXPECT_NE(error(StartingFrom(walker, dir + "/source")).find("'test_walker' learner cannot start from another run"),
            std::string::npos);

  // A source whose metrics were changed before its checkpoint is refused and left as it is.
  std::string changed = source_metrics;
  changed[changed.find("\"episodes\":") + 11] = '9';
  WriteFileAtomic(dir + "/source/metrics.jsonl", changed);
  EXPECT_NE(error(StartingFrom(RandomRun(7, 10), dir + "/source")).find("was changed in its first 4 lines"),
            std::string::npos);
  EXPECT_EQ(ReadFile(dir + "/source/metrics.jsonl"), changed);
  WriteFileAtomic(dir + "/source/metrics.jsonl", source_metrics);
  fs::remove_all(dir + "/source/checkpoints");
  EXPECT_NE(error(StartingFrom(RandomRun(7, 10), dir + "/source")).find("has no checkpoint yet"), std::string::npos);
}

TEST(Runner, FinalMovingAverage) {
  const std::string path = testing::FreshTestDir() + "/m.jsonl";
  std::string text;
  for (int i = 0; i < 30; ++i) text += Json{{"success_paper", i < 10 ? 0.0 : 1.0}}.dump() + "\n";
  WriteFileAtomic(path, text);
  EXPECT_DOUBLE_EQ(FinalMovingAverage(path, "success_paper", 20), 1.0);
  EXPECT_DOUBLE_EQ(FinalMovingAverage(path, "success_paper", 25), 20.0 / 25.0);
}

}  // namespace
}  // namespace optionher
