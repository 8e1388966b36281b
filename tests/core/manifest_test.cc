#include "core/manifest.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher {
namespace {

Json Base() {
  return Json::parse(R"({
    "name": "demo",
    "env": {"name": "test_line", "steps": 10},
    "algorithm": {"name": "test_walker", "options": 2},
    "run": {"iterations": 3, "seeds": [0, 1]}
  })");
}

TEST(Manifest, ResolvesDefaultsEverywhere) {
  const Manifest m = ResolveManifest(Base());
  EXPECT_EQ(m.env.params["steps"], 10);
  EXPECT_EQ(m.algorithm.params["horizon"], 100);
  EXPECT_EQ(m.run.output, "results/demo");
  EXPECT_EQ(m.run.checkpoint_every, 10);
  EXPECT_FALSE(m.relabel.has_value());
}

TEST(Manifest, PluginShorthandAndDefaultRelabel) {
  Json raw = Base();
  raw["env"] = "test_line";
  raw["wrappers"] = Json::array({{{"name", "test_her"}, {"k", 2}}});
  const Manifest m = ResolveManifest(raw);
  EXPECT_EQ(m.env.params["steps"], 20);
  ASSERT_TRUE(m.relabel.has_value());
  EXPECT_EQ(m.relabel->name, "future_paper");
}

TEST(Manifest, ResolvedManifestRoundTrips) {
  Json raw = Base();
  raw["wrappers"] = Json::array({"test_her"});
  const Json resolved = ResolveManifest(raw).ToJson();
  const Json again = ResolveManifest(resolved).ToJson();
  EXPECT_EQ(resolved, again);
  EXPECT_EQ(resolved["wrappers"][0]["k"], 4);
  EXPECT_EQ(resolved["relabel"]["name"], "future_paper");
}

TEST(Manifest, SetOverridesAnyPath) {
  Json raw = Base();
  raw["wrappers"] = Json::array({"test_her"});
  ApplySet(raw, "algorithm.options=8");
  ApplySet(raw, "run.iterations=7");
  ApplySet(raw, "wrappers.test_her.k=3");
  ApplySet(raw, "wrappers.0.k=5");
  ApplySet(raw, "env.name=test_line");  // bare word: a string
  ApplySet(raw, "run.seeds=[4,5,6]");
  ApplySet(raw, "algorithm.lr=1e-3");
  const Manifest m = ResolveManifest(raw);
  EXPECT_EQ(m.algorithm.params["options"], 8);
  EXPECT_EQ(m.run.iterations, 7);
  EXPECT_EQ(m.wrappers[0].params["k"], 5);
  EXPECT_EQ(m.run.seeds, (std::vector<long long>{4, 5, 6}));
  EXPECT_DOUBLE_EQ(m.algorithm.params["lr"].get<double>(), 1e-3);
}

TEST(Manifest, SetRejectsMalformedAssignments) {
  Json raw = Base();
  EXPECT_THROW(ApplySet(raw, "algorithm.options"), UserError);
  EXPECT_THROW(ApplySet(raw, "=3"), UserError);
  Json no_list = raw;
  ApplySet(no_list, "wrappers.her.k=3");  // creates an object where a list belongs: validation says so
  EXPECT_THROW(ResolveManifest(no_list), ValidationError);
  raw["wrappers"] = Json::array({"test_her"});
  EXPECT_THROW(ApplySet(raw, "wrappers.3.k=1"), UserError);
  EXPECT_THROW(ApplySet(raw, "run.iterations.x=1"), UserError);
  // An override that names an unknown parameter is caught by validation, with a suggestion.
  ApplySet(raw, "algorithm.optoins=4");
  EXPECT_THROW(ResolveManifest(raw), ValidationError);
}

TEST(Sweep, ExpandsVariantsTimesGridWithReadableIds) {
  Json raw = Base();
  raw["sweep"] = Json::parse(R"({
    "variants": [{"label": "A", "set": {"algorithm.lr": 0.001}},
                 {"label": "B", "set": {"wrappers": [{"name": "test_her", "k": 2}]}}],
    "grid": {"algorithm.options": [2, 4, 8]}
  })");
  const auto cells = ExpandSweep(raw);
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].id, "A__options=2");
  EXPECT_EQ(cells[5].id, "B__options=8");
  EXPECT_FALSE(cells[0].raw.contains("sweep"));
  EXPECT_EQ(ResolveManifest(cells[4].raw).algorithm.params["options"], 4);
  EXPECT_EQ(ResolveManifest(cells[4].raw).wrappers[0].params["k"], 2);
  EXPECT_DOUBLE_EQ(ResolveManifest(cells[1].raw).algorithm.params["lr"].get<double>(), 0.001);
}

TEST(Sweep, GridOnlyAndNoSweep) {
  Json raw = Base();
  EXPECT_EQ(ExpandSweep(raw).size(), 1u);
  EXPECT_EQ(ExpandSweep(raw)[0].id, "default");
  raw["sweep"] = {{"grid", {{"algorithm.lr", {0.1, 0.01}}, {"algorithm.options", {1, 2}}}}};
  const auto cells = ExpandSweep(raw);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].id, "lr=0.1__options=1");
}

TEST(Sweep, EveryCellIsValidated) {
  Json raw = Base();
  raw["sweep"] = {{"grid", {{"algorithm.options", {2, 0}}}}};
  try {
    ExpandSweep(raw);
    FAIL();
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "sweep cell 'options=0': algorithm.options: 0 is out of range: allowed [1, 64]");
  }
}

}  // namespace
}  // namespace optionher
