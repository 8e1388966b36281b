// Reading results trees: discovery, which runs are used, and the errors a person gets for a tree
// that cannot be reported.
#include "analysis/report/run_selection.h"

#include <filesystem>
#include <map>
#include <fstream>

#include <gtest/gtest.h>

#include "analysis/report/formats.h"
#include "analysis/report/reproduction.h"
#include "analysis/report/report_model.h"
#include "analysis/report/smoothing.h"
#include "analysis/report/testing/synthetic_tree.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/registry.h"
#include "core/runner.h"
#include "tests/core/test_dir.h"

namespace optionher::report {
namespace {

using testing::RunSpec;
using testing::WriteRun;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no UserError)";
}

// A run whose summary says "diverged" is counted in its cell, never averaged; a summary without
// a status is a completed run.
TEST(RunSelection, DivergedRunsAreCountedPerCellNotAveraged) {
  const std::string root = optionher::testing::FreshTestDir();
  WriteRun(root, {"FetchReach", "moc", 2, {"her"}, 0, {1.0, 1.0}});
  RunSpec finished{"FetchReach", "moc", 2, {"her"}, 1, {0.5, 0.5}};
  finished.status = "completed";
  WriteRun(root, finished);
  RunSpec diverged{"FetchReach", "moc", 2, {"her"}, 2, {0.8, 0.8}};
  diverged.done = false;  // the runner writes no DONE for a diverged run
  diverged.status = "diverged";
  WriteRun(root, diverged);
  RunSpec lone{"FetchReach", "moc", 4, {"her"}, 0, {0.2, 0.2}};
  lone.status = "diverged";
  WriteRun(root, lone);
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 2u);
  ASSERT_EQ(s.diverged.size(), 2u);
  EXPECT_TRUE(s.left_out.empty());
  ReportSettings settings;
  settings.window = 2;
  settings.bootstrap_reps = 10;
  const Report r = BuildReport(s, settings);
  ASSERT_EQ(r.rows.size(), 1u);
  const Cell& cell = r.rows[0].cells.at("Reach");
  EXPECT_EQ(cell.stats.n, 2);
  EXPECT_DOUBLE_EQ(cell.stats.mean, 0.75);  // the diverged seed's 0.8 is not in it
  EXPECT_EQ(cell.diverged_seeds, (std::vector<long long>{2}));
  EXPECT_EQ(r.runs_diverged, 2u);
  bool noted = false;
  for (const std::string& note : r.notes) noted = noted || note.find("MOC-HER on Reach, 4 options: every run diverged") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_NE(Render(r, Format::kMarkdown).find("n=3, 1 diverged"), std::string::npos);
}

TEST(RunSelection, FindsRunsRecursivelyAndSortsThemInThePaperOrder) {
  const std::string root = optionher::testing::FreshTestDir();
  WriteRun(root + "/sweep_push", {"FetchPush", "moc", 2, {"her"}, 1, {0.5}});
  WriteRun(root + "/sweep_push", {"FetchPush", "moc", 2, {"her"}, 0, {0.5}});
  WriteRun(root + "/deeper/sweep_reach", {"FetchReach", "ioc", 4, {}, 0, {0.5}});
  // A checkpoint below a run folder that looks like a run is not searched.
  const std::string run = WriteRun(root, {"FetchSlide", "moc", 2, {}, 0, {0.5}});
  WriteRun(run + "/checkpoints", {"FetchSlide", "moc", 2, {}, 9, {0.5}});
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs[0].task, "Reach");
  EXPECT_EQ(s.runs[0].row.Label(), "IOC");
  EXPECT_EQ(s.runs[0].info.path, "deeper/sweep_reach/FetchReach/ioc_o4/seed_0");
  EXPECT_EQ(s.runs[1].task, "Push");
  EXPECT_EQ(s.runs[1].info.seed, 0);
  EXPECT_EQ(s.runs[2].info.seed, 1);
  EXPECT_EQ(s.runs[3].task, "Slide");
  EXPECT_TRUE(s.left_out.empty());
}

TEST(RunSelection, IncompleteRunsAreLeftOutUnlessIncluded) {
  const std::string root = optionher::testing::FreshTestDir();
  WriteRun(root, {"FetchPush", "moc", 2, {}, 0, {0.5, 0.5}});
  RunSpec unfinished{"FetchPush", "moc", 2, {}, 1, {0.25, 0.5, 0.75}};
  unfinished.done = false;
  WriteRun(root, unfinished);
  const RunSelection excluded = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(excluded.runs.size(), 1u);
  ASSERT_EQ(excluded.left_out.size(), 1u);
  EXPECT_EQ(excluded.left_out[0].path, "FetchPush/moc_o2/seed_1");
  EXPECT_EQ(excluded.left_out[0].reason, "incomplete (no DONE, 3 iterations logged)");
  const RunSelection included = SelectRuns(root, "success_paper", true);
  EXPECT_EQ(included.runs.size(), 2u);
  EXPECT_TRUE(included.left_out.empty());
  EXPECT_EQ(included.incomplete_included, std::vector<std::string>{"FetchPush/moc_o2/seed_1"});
}

TEST(RunSelection, SameLabelDifferentConfigurationBecomesSeparateRows) {
  const std::string root = optionher::testing::FreshTestDir();
  for (double cr : {0.2, 1.0}) {
    for (long long seed : {0, 1}) {
      RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
      spec.extra_wrapper_params = {{"cr", cr}};
      WriteRun(root + "/cr" + std::to_string(cr), spec);
    }
  }
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 4u);
  EXPECT_EQ(s.runs[0].row.Label(), "MOC-2HER [wrappers.2her.cr=0.2]");
  EXPECT_EQ(s.runs[1].row.Label(), "MOC-2HER [wrappers.2her.cr=0.2]");
  EXPECT_EQ(s.runs[2].row.Label(), "MOC-2HER [wrappers.2her.cr=1.0]");
}

// Four MOC-2HER runs, seeds 0–3: seeds 0 and 1 made before the wrapper parameter `param`
// existed, seeds 2 and 3 recording it as `value`.
RunSelection RunsWithAParameterAddedLater(const std::string& param, const Json& value) {
  const std::string root = optionher::testing::FreshTestDir();
  for (long long seed : {0, 1, 2, 3}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    if (seed >= 2) spec.extra_wrapper_params = {{param, value}};
    WriteRun(root + "/s" + std::to_string(seed), spec);
  }
  return SelectRuns(root, "success_paper", false);
}

// How many runs land in each row label.
std::map<std::string, int> RowCounts(const RunSelection& s) {
  std::map<std::string, int> rows;
  for (const auto& run : s.runs) ++rows[run.row.Label()];
  return rows;
}

// Runs made before a parameter existed do not record it; the later runs record its default. They
// are one configuration.
TEST(RunSelection, AParameterOnlyLaterRunsRecordDoesNotSplitTheRow) {
  const RunSelection s = RunsWithAParameterAddedLater("added_later", 0);
  ASSERT_EQ(s.runs.size(), 4u);
  for (const auto& run : s.runs) EXPECT_EQ(run.row.Label(), "MOC-2HER");
}

// A stand-in for the real 2her wrapper (this test binary links no plugins): only its schema
// matters to the report, which reads what the runs that do not record a parameter ran with: its
// default, or the legacy value of a parameter that came with a change of behaviour.
struct SchemaOnlyWrapper {
  static constexpr const char* kKind = "wrapper";
  using Factory = std::function<std::unique_ptr<SchemaOnlyWrapper>(const Params&)>;
};
OPTIONHER_REGISTER(SchemaOnlyWrapper,
                   PluginInfo{"wrapper", "2her", "schema only",
                              {DoubleParam("switch_added_later", 0.0, "a switch"),
                               Legacy(DoubleParam("limit_widened", 1.6, "a limit widened when it became a parameter"),
                                      0.95),
                               ChoiceParam("mode", "a", {"a", "b"}, "a mode"),
                               Legacy(DoubleParam("limit_of_a", 1.6, "a limit that mode a alone widened"), 0.95,
                                      "mode", "a")}},
                   [](const Params&) { return std::make_unique<SchemaOnlyWrapper>(); });

TEST(RunSelection, RunsWithoutARecordedParameterJoinTheRowOfItsDefault) {
  const std::string root = optionher::testing::FreshTestDir();
  for (long long seed : {0, 1, 2, 3, 4, 5}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    if (seed >= 2) spec.extra_wrapper_params = {{"switch_added_later", seed >= 4 ? 1.0 : 0.0}};
    WriteRun(root + "/s" + std::to_string(seed), spec);
  }
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 6u);
  int at_default = 0, switched = 0;
  for (const auto& run : s.runs) {
    at_default += run.row.Label() == "MOC-2HER [wrappers.2her.switch_added_later=0.0]";
    switched += run.row.Label() == "MOC-2HER [wrappers.2her.switch_added_later=1.0]";
  }
  EXPECT_EQ(at_default, 4);  // seeds 0, 1 (not recorded) and 2, 3 (the default spelt out)
  EXPECT_EQ(switched, 2);

  // Recorded only where it is switched on: the unrecorded runs still ran with the default.
  const std::string later = optionher::testing::FreshTestDir() + "/later";
  for (long long seed : {0, 1, 2, 3}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    if (seed >= 2) spec.extra_wrapper_params = {{"switch_added_later", 1.0}};
    WriteRun(later + "/s" + std::to_string(seed), spec);
  }
  const RunSelection split = SelectRuns(later, "success_paper", false);
  ASSERT_EQ(split.runs.size(), 4u);
  EXPECT_EQ(split.runs[0].row.Label(), "MOC-2HER [wrappers.2her.switch_added_later=0.0]");
  EXPECT_EQ(split.runs[3].row.Label(), "MOC-2HER [wrappers.2her.switch_added_later=1.0]");
}

// A parameter whose introduction changed the default (a legacy value): the runs from before it
// ran with the legacy value, so they are a configuration of their own.
TEST(RunSelection, RunsFromBeforeADefaultChangedAreASeparateConfiguration) {
  const RunSelection s = RunsWithAParameterAddedLater("limit_widened", 1.6);
  ASSERT_EQ(s.runs.size(), 4u);
  const auto rows = RowCounts(s);
  EXPECT_EQ(rows.at("MOC-2HER [wrappers.2her.limit_widened=0.95]"), 2);
  EXPECT_EQ(rows.at("MOC-2HER [wrappers.2her.limit_widened=1.6]"), 2);
}

// The --set lines of the reproduction page: a run that predates a parameter needs one where what
// it ran with (here the legacy value) is not the paper manifest's value.
TEST(SetLines, ARunThatPredatesAParameterNamesWhatItRanWith) {
  const std::map<std::string, Json> paper = {{"wrappers.2her.cr", 0.8}, {"wrappers.2her.limit_widened", 1.6},
                                             {"wrappers.2her.switch_added_later", 0.0}};
  EXPECT_EQ(SetLines(paper, {{"wrappers.2her.cr", 0.8}}),
            std::vector<std::string>{"--set wrappers.2her.limit_widened=0.95"});
  EXPECT_EQ(SetLines(paper, {{"wrappers.2her.cr", 0.5}, {"wrappers.2her.limit_widened", 1.6}}),
            std::vector<std::string>{"--set wrappers.2her.cr=0.5"});
}

// A legacy value that held for one mode only: the other mode's runs from before the parameter ran
// with its default, so they join the later runs of that mode.
TEST(RunSelection, AConditionalLegacyValueSplitsOnlyTheModeItNames) {
  const std::string root = optionher::testing::FreshTestDir();
  for (long long seed : {0, 1, 2, 3, 4, 5, 6, 7}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    const bool later = seed % 2 == 1;
    spec.extra_wrapper_params = {{"mode", seed < 4 ? "a" : "b"}};
    if (later) spec.extra_wrapper_params["limit_of_a"] = 1.6;
    WriteRun(root + "/s" + std::to_string(seed), spec);
  }
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 8u);
  auto rows = RowCounts(s);
  EXPECT_EQ(rows["MOC-2HER [wrappers.2her.limit_of_a=0.95, wrappers.2her.mode=a]"], 2);  // a, before
  EXPECT_EQ(rows["MOC-2HER [wrappers.2her.limit_of_a=1.6, wrappers.2her.mode=a]"], 2);   // a, later
  EXPECT_EQ(rows["MOC-2HER [wrappers.2her.limit_of_a=1.6, wrappers.2her.mode=b]"], 4);   // b: one row
}

// A run resumed with a parameter it started without ("from": null) belongs with the runs that never
// recorded it.
TEST(RunSelection, AChangeFromAnUnrecordedParameterKeepsTheRunWithThoseWithoutIt) {
  const std::string root = optionher::testing::FreshTestDir();
  std::string resumed;
  for (long long seed : {0, 1, 2, 3}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    if (seed == 3) spec.extra_wrapper_params = {{"switch_added_later", 1.0}};
    const std::string dir = WriteRun(root, spec);
    if (seed == 3) resumed = dir;
  }
  WriteFileAtomic(resumed + "/provenance.json",
                  R"({"code_version": "x", "changes": [{"path": "wrappers.2her.switch_added_later", "from": null,
                      "to": 1.0, "iteration": 7}]})");
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 4u);
  for (const auto& run : s.runs) EXPECT_EQ(run.row.Label(), "MOC-2HER") << run.info.path;
  EXPECT_EQ(s.runs[3].info.resumed_with, std::vector<std::string>{"wrappers.2her.switch_added_later=1.0 from iteration 7"});
}

// A run that diverged and was resumed with a deliberate change (provenance.json "changes") stays in
// the configuration it started with, and says what changed from when.
TEST(RunSelection, ARunResumedWithAChangeStaysInItsStartingConfiguration) {
  const std::string root = optionher::testing::FreshTestDir();
  std::string resumed;
  for (long long seed : {0, 1}) {
    RunSpec spec{"FetchPush", "moc", 4, {"2her"}, seed, {0.5}};
    spec.extra_wrapper_params = {{"cr", seed == 1 ? 0.5 : 0.8}};
    const std::string dir = WriteRun(root, spec);
    if (seed == 1) resumed = dir;
  }
  WriteFileAtomic(resumed + "/provenance.json",
                  R"({"code_version": "x", "changes": [{"path": "wrappers.2her.cr", "from": 0.8, "to": 0.5, "iteration": 7}]})");
  const RunSelection s = SelectRuns(root, "success_paper", false);
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].row.Label(), "MOC-2HER");
  EXPECT_EQ(s.runs[1].row.Label(), "MOC-2HER");
  EXPECT_EQ(s.runs[1].info.resumed_with, std::vector<std::string>{"wrappers.2her.cr=0.5 from iteration 7"});
  // A provenance file whose changes are not what the runner writes is an error naming it.
  WriteFileAtomic(resumed + "/provenance.json", R"({"changes": [{"path": "wrappers.2her.cr"}]})");
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("provenance.json"), std::string::npos);
}

TEST(RunSelection, FinalValueEqualsTheRunnersSummary) {
  // The runner's summary.json holds FinalMovingAverage(metrics, key, 20); the report must agree.
  const std::string root = optionher::testing::FreshTestDir();
  std::vector<double> values;
  for (int i = 0; i < 57; ++i) values.push_back(0.5 + 0.5 * std::sin(0.37 * i));
  const std::string dir = WriteRun(root, {"FetchPush", "moc", 2, {}, 0, values});
  const RunSelection s = SelectRuns(root, "success_paper", false);
  EXPECT_EQ(FinalValue(s.runs[0].metrics.metric.values, 20), FinalMovingAverage(dir + "/metrics.jsonl", "success_paper", 20));
}

TEST(RunSelection, BadTreesGiveErrorsAPersonCanActOn) {
  const std::string root = optionher::testing::FreshTestDir();
  EXPECT_NE(ErrorOf([&] { SelectRuns(root + "/nope", "success_paper", false); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("no runs under"), std::string::npos);

  RunSpec unfinished{"FetchPush", "moc", 2, {}, 0, {0.5}};
  unfinished.done = false;
  WriteRun(root, unfinished);
  const std::string none_complete = ErrorOf([&] { SelectRuns(root, "success_paper", false); });
  EXPECT_NE(none_complete.find("no completed runs under"), std::string::npos) << none_complete;
  EXPECT_NE(none_complete.find("--include-incomplete"), std::string::npos) << none_complete;

  const std::string other = optionher::testing::FreshTestDir() + "_metric";
  WriteRun(other, {"FetchPush", "moc", 2, {}, 0, {0.5}});
  const std::string no_metric = ErrorOf([&] { SelectRuns(other, "succes_paper", false); });
  EXPECT_NE(no_metric.find("logs the metric 'succes_paper'"), std::string::npos) << no_metric;
  EXPECT_NE(no_metric.find("Did you mean 'success_paper'?"), std::string::npos) << no_metric;
  std::filesystem::remove_all(other);
}

TEST(RunSelection, CorruptMetricsLineNamesFileAndLine) {
  const std::string root = optionher::testing::FreshTestDir();
  const std::string dir = WriteRun(root, {"FetchPush", "moc", 2, {}, 0, {0.5, 0.5}});
  std::ofstream(dir + "/metrics.jsonl", std::ios::app) << "{\"iteration\": 2, \"success_paper\": 0.\n";
  const std::string message = ErrorOf([&] { SelectRuns(root, "success_paper", false); });
  EXPECT_NE(message.find("metrics.jsonl:3: not a JSON object (corrupt metrics line)"), std::string::npos) << message;

  std::ofstream(dir + "/metrics.jsonl") << "{\"success_paper\": 0.5}\n";
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find(":1: no integer \"iteration\""),
            std::string::npos);
  std::ofstream(dir + "/metrics.jsonl") << "{\"iteration\": 0, \"success_paper\": \"high\"}\n";
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("is not a number"), std::string::npos);
  std::ofstream(dir + "/metrics.jsonl") << "{\"iteration\": 0, \"success_paper\": 1, \"option_usage\": [0.5, 0.5]}\n"
                                        << "{\"iteration\": 1, \"success_paper\": 1, \"option_usage\": [1]}\n";
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("earlier lines had 2"), std::string::npos);
}

TEST(RunSelection, BadManifestAndDuplicateSeedsAreErrors) {
  const std::string root = optionher::testing::FreshTestDir();
  const std::string dir = WriteRun(root, {"FetchPush", "moc", 2, {}, 0, {0.5}});
  std::ofstream(dir + "/manifest.json") << "{\"env\": {\"name\": \"FetchPush\"}, ";
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("manifest.json:1:"), std::string::npos);
  std::ofstream(dir + "/manifest.json") << R"({"env": {"name": "FetchPush"}, "algorithm": {"name": "moc"}})";
  EXPECT_NE(ErrorOf([&] { SelectRuns(root, "success_paper", false); }).find("run.seeds"), std::string::npos);

  const std::string twice = optionher::testing::FreshTestDir() + "_twice";
  WriteRun(twice + "/a", {"FetchPush", "moc", 2, {}, 0, {0.5}});
  WriteRun(twice + "/b", {"FetchPush", "moc", 2, {}, 0, {0.5}});
  const std::string message = ErrorOf([&] { SelectRuns(twice, "success_paper", false); });
  EXPECT_NE(message.find("have seed 0: 'a/FetchPush/moc_o2/seed_0' and 'b/FetchPush/moc_o2/seed_0'"),
            std::string::npos)
      << message;
  std::filesystem::remove_all(twice);
}

// One group per (task, row), in the selection's order; the engine a run names, or "default".
TEST(RunSelection, RowGroupsAndEngines) {
  const std::string root = optionher::testing::FreshTestDir();
  for (long long seed : {0, 1}) WriteRun(root, {"FetchPush", "moc", 2, {"2her"}, seed, {0.1, 0.1}});
  WriteRun(root, {"FetchReach", "moc", 2, {"her"}, 0, {1.0, 1.0}});
  const RunSelection s = SelectRuns(root, "success_paper", false);
  const auto groups = RowGroups(s.runs);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].second - groups[0].first + groups[1].second - groups[1].first, 3u);
  for (const auto& [begin, end] : groups) {
    for (size_t r = begin; r < end; ++r) EXPECT_EQ(s.runs[r].task, s.runs[begin].task);
  }
  EXPECT_EQ(RunEngine(s.runs.front()), "default");
  SelectedRun mujoco = s.runs.front();
  mujoco.info.config["env.engine"] = "mujoco";
  EXPECT_EQ(RunEngine(mujoco), "mujoco");
}

}  // namespace
}  // namespace optionher::report
