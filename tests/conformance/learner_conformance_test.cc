// The learner contract (tests/conformance/learner_conformance.h) over the whole catalogue: every
// registered algorithm × (no wrapper, each wrapper) × relabel strategy, each plugin with the small
// configuration it declares in PluginInfo::test_params, on a tiny goal env. A new plugin is
// covered as soon as it registers.
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/registry.h"
#include "tests/conformance/gtest_names.h"
#include "tests/conformance/learner_conformance.h"

namespace optionher {
namespace {

// A learner that cannot drive a hindsight wrapper says so with PluginInfo::max_wrappers (-1 any,
// 0 none); combinations it refuses are not its contract. Until that field exists every learner
// counts as taking any number.
template <class Info, class = void>
struct DeclaresMaxWrappers : std::false_type {};
template <class Info>
struct DeclaresMaxWrappers<Info, std::void_t<decltype(std::declval<Info>().max_wrappers)>> : std::true_type {};

template <class Info>
bool LearnerTakesWrappers(const Info& info, int count) {
  if constexpr (DeclaresMaxWrappers<Info>::value) {
    return info.max_wrappers < 0 || count <= info.max_wrappers;
  } else {
    return true;
  }
}

struct Combination {
  std::string algorithm, wrapper, relabel;  // wrapper and relabel "" for none
  std::string test_name;
  std::string Label() const {
    return algorithm + "__" + (wrapper.empty() ? "none" : wrapper) + "__" + (relabel.empty() ? "none" : relabel);
  }
};

void PrintTo(const Combination& c, std::ostream* os) { *os << c.Label(); }

std::vector<Combination> AllCombinations() {
  const Catalogue& catalogue = Catalogue::Get();
  std::vector<Combination> out;
  for (const std::string& algorithm : catalogue.Names("algorithm")) {
    out.push_back({algorithm, "", "", ""});
    if (!LearnerTakesWrappers(catalogue.Find("algorithm", algorithm), 1)) continue;
    for (const std::string& wrapper : catalogue.Names("wrapper")) {
      for (const std::string& relabel : catalogue.Names("relabel")) out.push_back({algorithm, wrapper, relabel, ""});
    }
  }
  std::vector<std::string> labels;
  for (const auto& c : out) labels.push_back(c.Label());
  const std::vector<std::string> names = conformance::GtestNames(labels);
  for (size_t i = 0; i < out.size(); ++i) out[i].test_name = names[i];
  return out;
}

// A plugin block: the plugin's declared test configuration and its name.
Json TestBlock(const std::string& kind, const std::string& name) {
  Json block = Catalogue::Get().Find(kind, name).test_params;
  block["name"] = name;
  return block;
}

Json TestManifest(const Combination& c) {
  Json m = {{"name", "conformance"},
            {"env", {{"name", "ToyPush"}, {"max_episode_steps", 7}}},
            {"algorithm", TestBlock("algorithm", c.algorithm)},
            {"run", {{"eval_every", 2}, {"eval_episodes", 2}}}};
  if (!c.wrapper.empty()) {
    m["wrappers"] = Json::array({TestBlock("wrapper", c.wrapper)});
    m["relabel"] = TestBlock("relabel", c.relabel);
  }
  return m;
}

class LearnerConformance : public ::testing::TestWithParam<Combination> {};

TEST_P(LearnerConformance, RunsTwoIterationsAndResumesFromItsCheckpoint) {
  conformance::CheckLearnerConformance(TestManifest(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, LearnerConformance, ::testing::ValuesIn(AllCombinations()),
                         [](const ::testing::TestParamInfo<Combination>& info) { return info.param.test_name; });

}  // namespace
}  // namespace optionher
