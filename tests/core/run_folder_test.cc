// Corrupted-run-folder test: a run folder as a crash leaves it, damaged in every way a disk, a
// person or a stray copy can damage it. `--resume` must refuse (a UserError, metrics untouched)
// or recover exactly (the metrics of an uninterrupted run) — never continue from state the run
// did not write. A finished folder's DONE must match what it vouches for.
#include "core/run_folder.h"

#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/runner.h"
#include "tests/core/test_dir.h"
#include "tests/support/diverging_learner.h"
#include "tests/support/run_metrics.h"

namespace optionher {
namespace {

namespace fs = std::filesystem;

Manifest Demo(long long horizon = 30) {
  Json raw = Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 7},
                             "algorithm": {"name": "test_diverging"},
                             "run": {"iterations": 6, "checkpoint_every": 2}})");
  raw["algorithm"]["horizon"] = horizon;
  return ResolveManifest(raw);
}

RunOptions Options(const std::string& out, long long seed = 3) {
  RunOptions o;
  o.out_dir = out;
  o.seed = seed;
  o.resume = true;
  o.show_progress = false;
  return o;
}

std::vector<Json> Metrics(const std::string& dir) { return testing::MetricsWithoutTiming(dir); }

// A run killed during iteration 5: checkpoint at 4, metrics lines 0..4 (line 4 is past it).
void Crash(const Manifest& manifest, const RunOptions& options) {
  testing::CrashTestLearnersAt(5);
  EXPECT_THROW(RunExperiment(manifest, options), std::runtime_error);
  testing::CrashTestLearnersAt(-1);
}

std::vector<std::string> Lines(const std::string& path) { return ReadCompleteLines(path); }
std::string Join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

class RunFolderDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    root = testing::FreshTestDir();
    RunExperiment(Demo(), Options(root + "/full"));
    full = Metrics(root + "/full");
    Crash(Demo(), Options(root + "/crashed"));
    ASSERT_EQ(Lines(root + "/crashed/metrics.jsonl").size(), 5u);
    ASSERT_EQ(ReadFile(root + "/crashed/checkpoints/LATEST"), "iter_000004\n");
    Crash(Demo(), Options(root + "/other_seed", 4));
    Crash(Demo(40), Options(root + "/other_cell"));
  }

  // A fresh copy of the crashed folder, damaged by `damage`.
  std::string Damaged(const std::function<void(const std::string&)>& damage) {
    const std::string dir = root + "/case_" + std::to_string(++cases);
    fs::copy(root + "/crashed", dir, fs::copy_options::recursive);
    damage(dir);
    return dir;
  }

  void ExpectRefused(const std::string& label, const std::function<void(const std::string&)>& damage,
                     const std::string& message) {
    const std::string dir = Damaged(damage);
    const std::string metrics_before = FileExists(dir + "/metrics.jsonl") && fs::is_regular_file(dir + "/metrics.jsonl")
                                           ? ReadFile(dir + "/metrics.jsonl")
                                           : "";
    try {
      RunExperiment(Demo(), Options(dir));
      ADD_FAILURE() << label << ": resumed from a damaged folder";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << label << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": not a UserError: " << e.what();
    }
    if (fs::is_regular_file(dir + "/metrics.jsonl")) {
      EXPECT_EQ(ReadFile(dir + "/metrics.jsonl"), metrics_before) << label << ": a refusal changed the metrics";
    }
    EXPECT_FALSE(FileExists(dir + "/DONE") && message.find("DONE") == std::string::npos) << label;
  }

  void ExpectRecovered(const std::string& label, const std::function<void(const std::string&)>& damage) {
    const std::string dir = Damaged(damage);
    try {
      RunExperiment(Demo(), Options(dir));
    } catch (const std::exception& e) {
      ADD_FAILURE() << label << ": " << e.what();
      return;
    }
    EXPECT_EQ(Metrics(dir), full) << label;
    EXPECT_EQ(InspectRunFolder(dir).status, RunStatus::kCompleted) << label;
  }

  std::string root;
  std::vector<Json> full;
  int cases = 0;
};

TEST(ManifestDifferences, TheDescriptionIsNoSetting) {
  const Json recorded = Demo().ToJson();
  Json wanted = recorded;
  wanted["description"] = "reworded";
  EXPECT_TRUE(ManifestDifferences(recorded, wanted).empty());
  wanted["name"] = "renamed";
  EXPECT_EQ(ManifestDifference(recorded, wanted), "name");

  // A finished run is the same run under a reworded description, and keeps its own record.
  const std::string dir = testing::FreshTestDir() + "/run";
  RunExperiment(Demo(), Options(dir));
  const std::string record = ReadFile(dir + "/manifest.json");
  Json raw = Demo().ToJson();
  raw["description"] = "reworded";
  EXPECT_TRUE(RunExperiment(ResolveManifest(raw), Options(dir)).already_done);
  EXPECT_EQ(ReadFile(dir + "/manifest.json"), record);
}

TEST_F(RunFolderDamage, IntactCrashedFolderResumesToTheUninterruptedNumbers) {
  ExpectRecovered("no damage", [](const std::string&) {});
}

TEST_F(RunFolderDamage, MetricsDamagePastTheCheckpointIsCutAway) {
  ExpectRecovered("half-written last line", [](const std::string& d) {
    WriteFileAtomic(d + "/metrics.jsonl", ReadFile(d + "/metrics.jsonl") + "{\"iterat");
  });
  ExpectRecovered("last line truncated", [](const std::string& d) {
    const std::string text = ReadFile(d + "/metrics.jsonl");
    WriteFileAtomic(d + "/metrics.jsonl", text.substr(0, text.size() - 10));
  });
  ExpectRecovered("lines a dead writer added", [](const std::string& d) {
    WriteFileAtomic(d + "/metrics.jsonl", ReadFile(d + "/metrics.jsonl") + "{\"iteration\": 5}\n{\"iteration\": 9}\n");
  });
  ExpectRecovered("stale temporaries of killed writers", [](const std::string& d) {
    WriteFileAtomic(d + "/checkpoints/LATEST.tmp.99999", "iter_000006\n");
    WriteFileAtomic(d + "/metrics.jsonl.tmp.12345", "junk");
    MakeDirs(d + "/checkpoints/.tmp_iter_000006");
  });
}

TEST_F(RunFolderDamage, StaleTemporariesAreRemoved) {
  const std::string dir = Damaged([](const std::string& d) {
    WriteFileAtomic(d + "/checkpoints/LATEST.tmp.99999", "iter_000006\n");
    MakeDirs(d + "/checkpoints/.tmp_iter_000006");
  });
  RunExperiment(Demo(), Options(dir));
  EXPECT_FALSE(FileExists(dir + "/checkpoints/LATEST.tmp.99999"));
  EXPECT_FALSE(FileExists(dir + "/checkpoints/.tmp_iter_000006"));
}

TEST_F(RunFolderDamage, EditedMetricsAreRefused) {
  const std::string changed = "was changed in its first 4 lines";
  ExpectRefused("a value changed", [](const std::string& d) {
    auto lines = Lines(d + "/metrics.jsonl");
    const size_t at = lines[1].find("\"success_paper\":") + 16;
    lines[1].replace(at, 1, lines[1][at] == '0' ? "1" : "0");
    WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
  }, changed);
  ExpectRefused("a duplicated line", [](const std::string& d) {
    auto lines = Lines(d + "/metrics.jsonl");
    lines.insert(lines.begin() + 1, lines[0]);
    WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
  }, changed);
  ExpectRefused("swapped lines", [](const std::string& d) {
    auto lines = Lines(d + "/metrics.jsonl");
    std::swap(lines[1], lines[2]);
    WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
  }, changed);
  for (const char* iteration : {"2.5", "1e300", "\"2\"", "null"}) {
    ExpectRefused(std::string("iteration ") + iteration, [iteration](const std::string& d) {
      auto lines = Lines(d + "/metrics.jsonl");
      Json m = Json::parse(lines[2]);
      m["iteration"] = Json::parse(iteration);
      lines[2] = m.dump();
      WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
    }, "metrics.jsonl");
  }
  ExpectRefused("cut inside the checkpointed prefix", [](const std::string& d) {
    auto lines = Lines(d + "/metrics.jsonl");
    lines.resize(3);
    WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
  }, "where the checkpoint recorded");
  ExpectRefused("metrics removed", [](const std::string& d) { fs::remove(d + "/metrics.jsonl"); },
                "where the checkpoint recorded");
  ExpectRefused("metrics replaced by a folder", [](const std::string& d) {
    fs::remove(d + "/metrics.jsonl");
    MakeDirs(d + "/metrics.jsonl");
  }, "metrics.jsonl");
}

TEST_F(RunFolderDamage, EveryBitFlipInTheCheckpointedMetricsIsRefused) {
  const size_t prefix = static_cast<size_t>(Json::parse(ReadFile(root + "/crashed/checkpoints/iter_000004/run.json"))["metrics_bytes"]);
  for (size_t at = 0; at < prefix; at += 37) {
    ExpectRefused("bit flip at byte " + std::to_string(at), [at](const std::string& d) {
      std::string text = ReadFile(d + "/metrics.jsonl");
      text[at] = static_cast<char>(text[at] ^ 0x04);
      WriteFileAtomic(d + "/metrics.jsonl", text);
    }, "metrics.jsonl");
  }
}

TEST_F(RunFolderDamage, DamagedOrForeignCheckpointsAreRefused) {
  const std::string ckpt = "/checkpoints/iter_000004";
  ExpectRefused("a bit flipped in the learner state", [&](const std::string& d) {
    std::string state = ReadFile(d + ckpt + "/test_diverging.json");
    state[state.size() / 2] = static_cast<char>(state[state.size() / 2] ^ 0x01);
    WriteFileAtomic(d + ckpt + "/test_diverging.json", state);
  }, "was changed after it was written");
  ExpectRefused("a checkpoint of another seed copied in", [&](const std::string& d) {
    fs::remove_all(d + "/checkpoints");
    fs::copy(root + "/other_seed/checkpoints", d + "/checkpoints", fs::copy_options::recursive);
  }, "belongs to seed 4, not to this run's seed 3");
  ExpectRefused("a checkpoint of another cell copied in", [&](const std::string& d) {
    fs::remove_all(d + "/checkpoints");
    fs::copy(root + "/other_cell/checkpoints", d + "/checkpoints", fs::copy_options::recursive);
  }, "belongs to another manifest");
  ExpectRefused("its record removed", [&](const std::string& d) { fs::remove(d + ckpt + "/run.json"); },
                "records no run it belongs to");
  ExpectRefused("its record not JSON", [&](const std::string& d) { WriteFileAtomic(d + ckpt + "/run.json", "{"); },
                "invalid JSON");
  ExpectRefused("its record edited", [&](const std::string& d) {
    Json r = Json::parse(ReadFile(d + ckpt + "/run.json"));
    r["seed"] = "3";
    WriteFileAtomic(d + ckpt + "/run.json", r.dump());
  }, "is damaged ('seed' is not a whole number");
  ExpectRefused("LATEST naming a folder elsewhere", [&](const std::string& d) {
    WriteFileAtomic(d + "/checkpoints/LATEST", "../../other_seed/checkpoints/iter_000004\n");
  }, "not a checkpoint of this folder");
  ExpectRefused("LATEST empty", [&](const std::string& d) { WriteFileAtomic(d + "/checkpoints/LATEST", ""); },
                "corrupt checkpoint index");
  ExpectRefused("LATEST a folder", [&](const std::string& d) {
    fs::remove(d + "/checkpoints/LATEST");
    MakeDirs(d + "/checkpoints/LATEST");
  }, "is not a file");
  ExpectRefused("the checkpoint a file", [&](const std::string& d) {
    fs::remove_all(d + ckpt);
    WriteFileAtomic(d + ckpt, "x");
  }, "which is missing");
  ExpectRefused("checkpoints a file", [&](const std::string& d) {
    fs::remove_all(d + "/checkpoints");
    WriteFileAtomic(d + "/checkpoints", "x");
  }, "is not a folder");
}

TEST_F(RunFolderDamage, DamagedManifestRecordIsRefused) {
  ExpectRefused("manifest.json is []", [](const std::string& d) { WriteFileAtomic(d + "/manifest.json", "[]"); },
                "manifest.json' is damaged");
  ExpectRefused("manifest.json truncated", [](const std::string& d) {
    WriteFileAtomic(d + "/manifest.json", ReadFile(d + "/manifest.json").substr(0, 40));
  }, "invalid JSON");
  ExpectRefused("manifest.json of another seed", [](const std::string& d) {
    Json m = Json::parse(ReadFile(d + "/manifest.json"));
    m["run"]["seeds"] = {4};
    WriteFileAtomic(d + "/manifest.json", m.dump());
  }, "first difference at 'run.seeds[0]'");
  ExpectRefused("manifest.json a folder", [](const std::string& d) {
    fs::remove(d + "/manifest.json");
    MakeDirs(d + "/manifest.json");
  }, "manifest.json");
}

TEST_F(RunFolderDamage, FakeDoneIsRefused) {
  ExpectRefused("an empty DONE", [](const std::string& d) { WriteFileAtomic(d + "/DONE", ""); },
                "DONE marker that cannot be trusted");
  ExpectRefused("a DONE copied from a finished run", [&](const std::string& d) {
    fs::copy(root + "/full/DONE", d + "/DONE");
    fs::copy(root + "/full/summary.json", d + "/summary.json");
  }, "DONE marker that cannot be trusted: metrics.jsonl was changed after the run finished");
}

TEST_F(RunFolderDamage, FinishedFolderIsCheckedAgainstItsDone) {
  const std::string full = root + "/full";
  EXPECT_EQ(InspectRunFolder(full).status, RunStatus::kCompleted);
  EXPECT_TRUE(RunExperiment(Demo(), Options(full)).already_done);
  const auto damaged = [&](const std::function<void(const std::string&)>& damage) {
    const std::string dir = root + "/finished_" + std::to_string(++cases);
    fs::copy(full, dir, fs::copy_options::recursive);
    damage(dir);
    return dir;
  };
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> cases_ = {
      {"summary.json was changed", [](const std::string& d) {
         Json s = Json::parse(ReadFile(d + "/summary.json"));
         s["success_paper_window20"] = 0.99;
         WriteFileAtomic(d + "/summary.json", s.dump(2) + "\n");
       }},
      {"metrics.jsonl was changed", [](const std::string& d) {
         auto lines = Lines(d + "/metrics.jsonl");
         lines.pop_back();
         WriteFileAtomic(d + "/metrics.jsonl", Join(lines));
       }},
      {"DONE was not written by a finished run", [](const std::string& d) { WriteFileAtomic(d + "/DONE", ""); }},
      {"summary.json, which is missing", [](const std::string& d) { fs::remove(d + "/summary.json"); }},
  };
  for (const auto& [problem, damage] : cases_) {
    const std::string dir = damaged(damage);
    const RunFolderState state = InspectRunFolder(dir);
    EXPECT_EQ(state.status, RunStatus::kDamaged) << problem;
    EXPECT_NE(state.problem.find(problem), std::string::npos) << state.problem;
    try {
      RunExperiment(Demo(), Options(dir));
      ADD_FAILURE() << problem << ": a damaged DONE was trusted";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find("cannot be trusted: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace optionher
