#include "analysis/report/labels.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace optionher::report {
namespace {

TEST(Labels, RowLabelIsAlgorithmPlusWrappers) {
  EXPECT_EQ(AlgorithmLabel(Json::parse(R"({"algorithm": {"name": "moc"}, "wrappers": []})")), "MOC");
  EXPECT_EQ(AlgorithmLabel(Json::parse(R"({"algorithm": {"name": "moc"}, "wrappers": [{"name": "her"}]})")), "MOC-HER");
  EXPECT_EQ(AlgorithmLabel(Json::parse(R"({"algorithm": {"name": "ioc"}, "wrappers": [{"name": "2her", "k": 8}]})")),
            "IOC-2HER");
  EXPECT_EQ(AlgorithmLabel(Json::parse(R"({"algorithm": "moc", "wrappers": ["her"]})")), "MOC-HER");
  EXPECT_EQ(OptionsCount(Json::parse(R"({"algorithm": {"name": "moc", "options": 4}})")), 4);
  EXPECT_EQ(OptionsCount(Json::parse(R"({"algorithm": {"name": "random"}})")), std::nullopt);
}

TEST(Labels, TasksDropTheFetchPrefixAndFollowThePaperOrder) {
  EXPECT_EQ(TaskLabel("FetchPickAndPlace"), "PickAndPlace");
  EXPECT_EQ(TaskLabel("BitFlipping"), "BitFlipping");
  EXPECT_EQ(TaskLabel("Fetch"), "Fetch");
  std::vector<std::string> tasks = {"BitFlipping", "PickAndPlace", "Slide", "Reach", "Push", "Ant"};
  std::sort(tasks.begin(), tasks.end(), TaskLess);
  EXPECT_EQ(tasks, (std::vector<std::string>{"Reach", "Push", "Slide", "PickAndPlace", "Ant", "BitFlipping"}));
}

TEST(Labels, RowsFollowThePaperOrder) {
  std::vector<RowKey> rows = {{"MOC-2HER", "", 2}, {"MOC", "", 8},     {"IOC-HER", "", 2}, {"MOC", "", 2},
                              {"IOC", "", 4},      {"MOC-HER", "", 2}, {"IOC", "", 2},     {"MOC-X", "", 2}};
  std::sort(rows.begin(), rows.end(), RowLess);
  std::vector<std::string> order;
  for (const RowKey& r : rows) order.push_back(r.algorithm + "/" + std::to_string(*r.options));
  EXPECT_EQ(order, (std::vector<std::string>{"IOC/2", "IOC/4", "IOC-HER/2", "MOC/2", "MOC/8", "MOC-HER/2",
                                             "MOC-2HER/2", "MOC-X/2"}));
}

TEST(Labels, VariantsSortNumbersAsNumbers) {
  EXPECT_TRUE(NaturalLess("k=4", "k=12"));
  EXPECT_FALSE(NaturalLess("k=12", "k=4"));
  EXPECT_TRUE(NaturalLess("cr=0.2", "cr=1"));
  EXPECT_TRUE(NaturalLess("a", "ab"));
  EXPECT_FALSE(NaturalLess("k=4", "k=4"));
  EXPECT_EQ((RowKey{"MOC-2HER", "wrappers.2her.cr=0.2", 4}.Label()), "MOC-2HER [wrappers.2her.cr=0.2]");
}

TEST(Labels, ComparableConfigIgnoresWhatDiffersBetweenSeedsAndKeysWrappersByName) {
  const auto config = ComparableConfig(Json::parse(R"({
    "name": "push", "description": "d", "env": {"name": "FetchPush", "model_dir": "/opt/assets"},
    "algorithm": {"name": "moc", "options": 2}, "wrappers": [{"name": "2her", "cr": 0.8}],
    "run": {"iterations": 10, "seeds": [3], "output": "results/push"}})"));
  EXPECT_EQ(config.count("name"), 0u);
  EXPECT_EQ(config.count("description"), 0u);
  EXPECT_EQ(config.count("run.seeds"), 0u);
  EXPECT_EQ(config.count("run.output"), 0u);
  EXPECT_EQ(config.count("env.model_dir"), 0u);
  EXPECT_EQ(config.at("wrappers.2her.cr"), 0.8);
  EXPECT_EQ(config.at("algorithm.options"), 2);
  EXPECT_EQ(config.at("run.iterations"), 10);
}

}  // namespace
}  // namespace optionher::report
