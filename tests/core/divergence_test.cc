// A learner that diverges: the run stops at that iteration with status "diverged", writes no
// metrics line and no checkpoint for it, and can be continued from its last finite checkpoint
// with a deliberately changed algorithm parameter.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/runner.h"
#include "tests/core/test_dir.h"
#include "tests/support/run_metrics.h"

namespace optionher {
namespace {

Manifest Demo(int diverge_at, const std::string& how = "throw") {
  Json raw = Json::parse(R"({"name": "demo", "env": {"name": "test_line", "steps": 7},
                             "algorithm": {"name": "test_diverging", "horizon": 30},
                             "run": {"iterations": 6, "checkpoint_every": 2}})");
  raw["algorithm"]["diverge_at"] = diverge_at;
  raw["algorithm"]["how"] = how;
  return ResolveManifest(raw);
}

RunOptions Options(const std::string& out, bool resume = false, std::vector<std::string> changes = {}) {
  RunOptions o;
  o.out_dir = out;
  o.seed = 1;
  o.resume = resume;
  o.show_progress = false;
  o.requested_changes = std::move(changes);
  return o;
}

std::vector<Json> Metrics(const std::string& dir) { return testing::MetricsWithoutTiming(dir); }

std::string ErrorOf(const Manifest& m, const RunOptions& o) {
  try {
    RunExperiment(m, o);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(Divergence, ThrownDivergenceStopsTheRunWithoutItsLineOrACheckpoint) {
  const std::string out = testing::FreshTestDir() + "/run";
  const RunOutcome outcome = RunExperiment(Demo(3), Options(out));
  EXPECT_TRUE(outcome.diverged);
  EXPECT_EQ(outcome.iterations, 3);
  const Json summary = Json::parse(ReadFile(out + "/summary.json"));
  EXPECT_EQ(summary["status"], "diverged");
  EXPECT_EQ(summary["iterations"], 3);
  EXPECT_EQ(summary["iterations_planned"], 6);
  const Json& d = summary["divergence"];
  EXPECT_EQ(d["iteration"], 3);
  EXPECT_EQ(d["quantity"], "value loss");
  EXPECT_EQ(d["max_log_ratio"], 87.5);
  EXPECT_EQ(d["advice"], "set algorithm.diverge_at=-1 to avoid it");
  EXPECT_EQ(d["resume_from"], 2);
  EXPECT_EQ(d["message"], "diverged at iteration 3: value loss is not finite (largest log importance ratio 87.5); "
                          "set algorithm.diverge_at=-1 to avoid it");
  EXPECT_EQ(Metrics(out).size(), 3u) << "iterations 0..2; the diverged one has no line";
  EXPECT_EQ(ReadFile(out + "/checkpoints/LATEST"), "iter_000002\n") << "the last finite checkpoint stays";
  EXPECT_EQ(InspectRunFolder(out).status, RunStatus::kDiverged);
  // Running it again changes nothing: it is finished, with that outcome.
  const RunOutcome again = RunExperiment(Demo(3), Options(out, true));
  EXPECT_TRUE(again.already_done);
  EXPECT_TRUE(again.diverged);
}

TEST(Divergence, NonFiniteMetricIsADivergenceNeverANull) {
  const std::string out = testing::FreshTestDir() + "/run";
  const RunOutcome outcome = RunExperiment(Demo(4, "nan_metric"), Options(out));
  EXPECT_TRUE(outcome.diverged);
  EXPECT_EQ(ReadFile(out + "/metrics.jsonl").find("null"), std::string::npos);
  EXPECT_EQ(Metrics(out).size(), 4u);
  const Json d = Json::parse(ReadFile(out + "/summary.json"))["divergence"];
  EXPECT_EQ(d["quantity"], "metric 'loss_value'");
  EXPECT_EQ(d["max_log_ratio"], 1.5);
  EXPECT_EQ(d["resume_from"], 4);
}

TEST(Divergence, NormalRunsAreCompleted) {
  const std::string out = testing::FreshTestDir() + "/run";
  EXPECT_FALSE(RunExperiment(Demo(-1), Options(out)).diverged);
  EXPECT_EQ(Json::parse(ReadFile(out + "/summary.json"))["status"], "completed");
  EXPECT_FALSE(Json::parse(ReadFile(out + "/summary.json")).contains("divergence"));
}

TEST(Divergence, ResumeWithADeliberateChangeContinuesFromTheLastFiniteCheckpoint) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(Demo(-1), Options(dir + "/reference"));
  RunExperiment(Demo(3), Options(dir + "/run"));
  const RunOutcome outcome = RunExperiment(Demo(-1), Options(dir + "/run", true, {"algorithm.diverge_at"}));
  EXPECT_FALSE(outcome.diverged);
  EXPECT_FALSE(outcome.already_done);
  EXPECT_EQ(Metrics(dir + "/run"), Metrics(dir + "/reference")) << "continued from iteration 2, as if never diverged";
  const Json summary = Json::parse(ReadFile(dir + "/run/summary.json"));
  EXPECT_EQ(summary["status"], "completed");
  const Json change = {{"path", "algorithm.diverge_at"}, {"from", 3}, {"to", -1}, {"iteration", 2}};
  EXPECT_EQ(summary["changes"], Json::array({change}));
  EXPECT_EQ(Json::parse(ReadFile(dir + "/run/provenance.json"))["changes"], Json::array({change}));
  EXPECT_EQ(Json::parse(ReadFile(dir + "/run/manifest.json"))["algorithm"]["diverge_at"], -1);
  EXPECT_EQ(InspectRunFolder(dir + "/run").status, RunStatus::kCompleted);
}

TEST(Divergence, OnlyRequestedAlgorithmChangesAreAcceptedOnResume) {
  const std::string out = testing::FreshTestDir() + "/run";
  RunExperiment(Demo(3), Options(out));
  const std::string before = ReadFile(out + "/metrics.jsonl");
  EXPECT_NE(ErrorOf(Demo(-1), Options(out, true)).find("different manifest (first difference at "
                                                      "'algorithm.diverge_at'); choose another --out"),
            std::string::npos)
      << "not asked for";
  EXPECT_NE(ErrorOf(Demo(-1), Options(out, false, {"algorithm.diverge_at"})).find("add --resume"), std::string::npos);
  Json raw = Demo(-1).ToJson();
  raw["env"]["steps"] = 8;
  EXPECT_NE(ErrorOf(ResolveManifest(raw), Options(out, true, {"algorithm.diverge_at", "env.steps"}))
                .find("first difference at 'env.steps'"),
            std::string::npos)
      << "the env is not a switch";
  EXPECT_EQ(ReadFile(out + "/metrics.jsonl"), before);
  EXPECT_EQ(InspectRunFolder(out).status, RunStatus::kDiverged);

  const std::string done = testing::FreshTestDir() + "/done";
  RunExperiment(Demo(-1), Options(done));
  EXPECT_NE(ErrorOf(Demo(2), Options(done, true, {"algorithm.diverge_at"})).find("is complete"), std::string::npos);
}

TEST(Divergence, DivergenceBeforeTheFirstCheckpointRestartsWithTheChange) {
  const std::string dir = testing::FreshTestDir();
  RunExperiment(Demo(-1), Options(dir + "/reference"));
  EXPECT_TRUE(RunExperiment(Demo(1), Options(dir + "/run")).diverged);
  EXPECT_TRUE(Json::parse(ReadFile(dir + "/run/summary.json"))["divergence"]["resume_from"].is_null());
  RunExperiment(Demo(-1), Options(dir + "/run", true, {"algorithm"}));
  EXPECT_EQ(Metrics(dir + "/run"), Metrics(dir + "/reference"));
}

}  // namespace
}  // namespace optionher
