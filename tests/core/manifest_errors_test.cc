// Malformed manifests, each with the exact message a person sees. The message must name the
// JSON path and say what is allowed there.
#include <gtest/gtest.h>

#include "core/errors.h"
#include "core/manifest.h"

namespace optionher {
namespace {

struct Case {
  const char* label;
  const char* text;
  const char* expected;
};

const Case kCases[] = {
    {"bad_json", "{\"name\": \"x\",\n  \"env\": }",
     "test.json:2:10: invalid JSON: syntax error while parsing value - unexpected '}'; expected '[', '{', or a "
     "literal"},
    {"not_an_object", "[1, 2]", "a manifest is a JSON object, got a list"},
    {"missing_name", R"({"env": "test_line", "algorithm": "test_walker"})", "name: missing experiment name (a string)"},
    {"bad_name", R"({"name": "my run", "env": "test_line", "algorithm": "test_walker"})",
     "name: 'my run' is not a valid name: use letters, digits, '_', '.', '-' (no spaces), starting with a letter or "
     "digit"},
    {"unknown_top_key", R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrapper": []})",
     "wrapper: unknown key. Did you mean 'wrappers'? Known keys: name, description, env, algorithm, wrappers, "
     "relabel, run, sweep."},
    {"missing_env", R"({"name": "x", "algorithm": "test_walker"})", "env: missing; known env plugins: test_line."},
    {"unknown_env", R"({"name": "x", "env": "test_lin", "algorithm": "test_walker"})",
     "env.name: unknown env 'test_lin'. Did you mean 'test_line'? Known env plugins: test_line."},
    {"unknown_algorithm", R"({"name": "x", "env": "test_line", "algorithm": {"name": "test_walkr"}})",
     "algorithm.name: unknown algorithm 'test_walkr'. Did you mean 'test_walker'? Known algorithm plugins: "
     "test_diverging, test_walker."},
    {"plugin_without_name", R"({"name": "x", "env": {"steps": 3}, "algorithm": "test_walker"})",
     "env.name: missing plugin name (a string). Known env plugins: test_line."},
    {"plugin_wrong_type", R"({"name": "x", "env": 3, "algorithm": "test_walker"})",
     "env: expected a plugin object {\"name\": ..., <parameters>} or a name, got a number"},
    {"unknown_param", R"({"name": "x", "env": "test_line", "algorithm": {"name": "test_walker", "option": 2}})",
     "algorithm.option: unknown parameter. Did you mean 'options'? Known parameters: horizon, options, lr."},
    {"param_out_of_range", R"({"name": "x", "env": {"name": "test_line", "steps": 0}, "algorithm": "test_walker"})",
     "env.steps: 0 is out of range: allowed [1, 1000]"},
    {"param_wrong_type", R"({"name": "x", "env": "test_line", "algorithm": {"name": "test_walker", "lr": "fast"}})",
     "algorithm.lr: expected double, got \"fast\""},
    {"wrappers_not_list", R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": "test_her"})",
     "wrappers: expected a list of wrapper plugins, got a string"},
    {"unknown_wrapper", R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_hr"]})",
     "wrappers[0].name: unknown wrapper 'test_hr'. Did you mean 'test_her'? Known wrapper plugins: test_2her, "
     "test_her, test_her_variant."},
    // test_2her declares the conflict; either order is refused.
    {"conflicting_wrappers",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_her", "test_2her"]})",
     "wrappers[1]: 'test_2her' cannot be combined with 'test_her' (wrappers[0]): 'test_2her' declares a conflict "
     "with 'test_her'; use one of them"},
    {"conflicting_wrappers_other_order",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_2her", "test_her"]})",
     "wrappers[1]: 'test_her' cannot be combined with 'test_2her' (wrappers[0]): 'test_2her' declares a conflict "
     "with 'test_her'; use one of them"},
    // test_her_variant names neither test_her nor anything else: it joins test_her's group.
    {"wrappers_in_one_conflict_group",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_her_variant", "test_her"]})",
     "wrappers[1]: 'test_her' cannot be combined with 'test_her_variant' (wrappers[0]): 'test_her_variant' and "
     "'test_her' are both in the conflict group 'goal_relabelling'; use one of them"},
    {"wrappers_in_one_conflict_group_other_order",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_her", "test_her_variant"]})",
     "wrappers[1]: 'test_her_variant' cannot be combined with 'test_her' (wrappers[0]): 'test_her' and "
     "'test_her_variant' are both in the conflict group 'goal_relabelling'; use one of them"},
    {"duplicate_wrapper",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_2her", "test_2her"]})",
     "wrappers[1]: 'test_2her' cannot be combined with 'test_2her' (wrappers[0]): 'test_2her' is listed twice; use "
     "one of them"},
    {"relabel_without_wrapper",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "relabel": "future_paper"})",
     "relabel: a relabel strategy has no effect without a hindsight wrapper (add \"wrappers\": [{\"name\": "
     "\"her\"}] or remove \"relabel\")"},
    {"unknown_relabel",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_her"], "relabel": "futur"})",
     "relabel.name: unknown relabel 'futur'. Known relabel plugins: future_paper."},
    {"run_unknown_key", R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"iteration": 5}})",
     "run.iteration: unknown parameter. Did you mean 'iterations'? Known parameters: iterations, seeds, output, "
     "checkpoint_every, eval_every, eval_episodes, log_every, init_from."},
    {"run_zero_iterations",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"iterations": 0}})",
     "run.iterations: 0 is out of range: allowed [1, 1000000000]"},
    {"run_seeds_not_ints",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"seeds": [1, 2.5]}})",
     "run.seeds[1]: expected int, got 2.5"},
    {"run_no_seeds", R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"seeds": []}})",
     "run.seeds: needs at least one seed"},
    {"run_duplicate_seed",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"seeds": [3, 3]}})",
     "run.seeds[1]: seed 3 is listed twice"},
    {"run_negative_seed",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "run": {"seeds": [-1]}})",
     "run.seeds[0]: seeds must be >= 0"},
    {"sweep_unknown_key",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "sweep": {"grids": {}}})",
     "sweep.grids: unknown key. Did you mean 'grid'? Known keys: grid, variants."},
    {"sweep_grid_empty_values",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "sweep": {"grid": {"algorithm.lr": []}}})",
     "sweep.grid.algorithm.lr: expected a non-empty list of values"},
    {"sweep_variant_without_label",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "sweep": {"variants": [{"set": {}}]}})",
     "sweep.variants[0].label: missing variant label"},
    {"sweep_duplicate_label",
     R"({"name": "x", "env": "test_line", "algorithm": "test_walker",
         "sweep": {"variants": [{"label": "A", "set": {}}, {"label": "A", "set": {}}]}})",
     "sweep.variants[1].label: duplicate variant label 'A' (labels name folders, so they must differ in more than "
     "case)"},
    {"description_not_string", R"({"name": "x", "description": 3, "env": "test_line", "algorithm": "test_walker"})",
     "description: expected a string"},
};

class MalformedManifest : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedManifest, GivesTheExpectedMessage) {
  const Case& c = GetParam();
  try {
    ResolveManifest(ParseJsonText(c.text, "test.json"));
    FAIL() << "accepted a malformed manifest: " << c.label;
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), c.expected);
  }
}

INSTANTIATE_TEST_SUITE_P(All, MalformedManifest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.label); });

TEST(MalformedManifest, ThereAreAtLeastTwentyCases) { EXPECT_GE(std::size(kCases), 20u); }

TEST(ConflictingWrappers, APluginOutsideEveryGroupCombinesWithTheGroup) {
  const Json raw = ParseJsonText(
      R"({"name": "x", "env": "test_line", "algorithm": "test_walker", "wrappers": ["test_2her", "test_her_variant"]})",
      "test.json");
  EXPECT_EQ(ResolveManifest(raw).wrappers.size(), 2u);
}

// Every problem of a manifest at once, sorted by path (list indices as numbers), each with the
// message it has alone.
TEST(ManifestErrors, AreAllReportedSortedByPath) {
  const Json raw = ParseJsonText(R"({
    "name": "my run",
    "colour": "blue",
    "env": {"name": "test_line", "steps": 0, "stepz": 2},
    "algorithm": {"name": "test_walker", "lr": "fast", "option": 2},
    "wrappers": ["test_her", "test_hr", "test_2her", "test_her", "test_her", "test_her", "test_her", "test_her",
                 "test_her", "test_her", "test_hr"],
    "run": {"iterations": 0, "seeds": [1, 1]},
    "sweep": {"grids": {}}
  })", "test.json");
  try {
    ResolveManifest(raw);
    FAIL() << "accepted a manifest with many problems";
  } catch (const ValidationErrors& e) {
    std::vector<std::string> paths;
    for (const ValidationError& error : e.errors()) paths.push_back(error.path());
    const std::vector<std::string> expected = {
        "algorithm.lr", "algorithm.option", "colour", "env.steps", "env.stepz", "name", "run.iterations",
        "run.seeds[1]", "sweep.grids", "wrappers[1].name", "wrappers[2]", "wrappers[3]", "wrappers[4]",
        "wrappers[5]", "wrappers[6]", "wrappers[7]", "wrappers[8]", "wrappers[9]", "wrappers[10].name"};
    EXPECT_EQ(paths, expected);
    const std::string text = e.what();
    EXPECT_EQ(text.substr(0, text.find('\n')), "19 problems:");
    EXPECT_NE(text.find("\n  env.steps: 0 is out of range: allowed [1, 1000]\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n  algorithm.option: unknown parameter. Did you mean 'options'?"), std::string::npos);
    EXPECT_NE(text.find("\n  wrappers[1].name: unknown wrapper 'test_hr'. Did you mean 'test_her'?"),
              std::string::npos);
  }
}

TEST(ManifestErrors, ASingleProblemKeepsItsOwnMessage) {
  const Json raw = ParseJsonText(R"({"name": "x", "env": "test_line", "algorithm": {"name": "test_walker", "lr": -1},
                                     "run": {"iterations": 0}})",
                                 "test.json");
  try {
    ResolveManifest(raw);
    FAIL();
  } catch (const ValidationErrors& e) {
    ASSERT_EQ(e.errors().size(), 2u);
    EXPECT_STREQ(e.errors()[0].what(), "algorithm.lr: -1 is out of range: allowed > 0");
    EXPECT_STREQ(e.errors()[1].what(), "run.iterations: 0 is out of range: allowed [1, 1000000000]");
  }
}

}  // namespace
}  // namespace optionher
