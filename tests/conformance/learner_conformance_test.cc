// The learner contract (tests/conformance/learner_conformance.h) over the whole catalogue: every
// registered algorithm × (no wrapper, each wrapper) × relabel strategy, each plugin with the small
// configuration it declares in PluginInfo::test_params, on a tiny goal env. A new plugin is
// covered as soon as it registers.
#include <atomic>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/hindsight.h"
#include "core/registry.h"
#include "core/runner.h"
#include "plugins/hindsight_common/hindsight_wrapper.h"
#include "tests/conformance/gtest_names.h"
#include "tests/conformance/learner_conformance.h"

namespace optionher {
namespace {

// The name of the counting wrapper below; it stands in for `her`, so it is left out of the combinations.
constexpr const char* kCountingWrapper = "conformance_counting_her";
std::atomic<long> counted_rows{0};

// `her` that counts the relabelled rows a learner asks it for, so the suite can tell a learner that
// drives its wrappers from one that silently ignores them.
class CountingHer : public Wrapper {
 public:
  explicit CountingHer(std::unique_ptr<Wrapper> her) : her_(std::move(her)) {}
  double OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const override {
    return her_->OnPolicyReward(ctx, step);
  }
  int CopiesPerTransition(int iteration) const override { return her_->CopiesPerTransition(iteration); }
  bool RelabelBoundaryPieces() const override { return her_->RelabelBoundaryPieces(); }
  bool Accepts(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece) const override {
    return her_->Accepts(ctx, piece);
  }
  void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override {
    counted_rows += static_cast<long>(plan.size());
    her_->MakeRows(ctx, piece, plan, out);
  }

 private:
  std::unique_ptr<Wrapper> her_;
};

OPTIONHER_REGISTER(Wrapper,
                   PluginInfo{"wrapper", kCountingWrapper, "her, counting the rows it makes (conformance suite only)",
                              HindsightSchema()},
                   [](const Params& params, const EnvSpec& spec) -> std::unique_ptr<Wrapper> {
                     return std::make_unique<CountingHer>(Registry<Wrapper>::Get().Find("her").factory(params, spec));
                   });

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
    // A learner that declares it drives no wrapper is never given one (validate rejects that).
    if (catalogue.Find("algorithm", algorithm).max_wrappers == 0) continue;
    for (const std::string& wrapper : catalogue.Names("wrapper")) {
      if (wrapper == kCountingWrapper) continue;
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

// A learner that may be given a wrapper must ask it for rows: otherwise `random` + `her` would pass
// the suite above while relabelling nothing.
TEST_P(LearnerConformance, AsksTheWrapperItIsGivenForRows) {
  const Combination c = GetParam();
  if (c.wrapper != "her") GTEST_SKIP() << "checked once per learner and relabel strategy, with her";
  Json m = TestManifest(c);
  m["wrappers"] = Json::array({{{"name", kCountingWrapper}, {"k", 1}, {"filter", false}}});
  counted_rows = 0;
  auto learner = BuildAlgorithm(m, 11);
  learner->Iterate();
  learner->Iterate();
  EXPECT_GT(counted_rows.load(), 0) << "algorithm '" << c.algorithm << "' was given a her wrapper but never asked it "
                                    << "for a relabelled row in two iterations: drive hindsight through "
                                       "core/hindsight_pipeline.h, or declare PluginInfo::max_wrappers = 0 so "
                                       "validate rejects the combination";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, LearnerConformance, ::testing::ValuesIn(AllCombinations()),
                         [](const ::testing::TestParamInfo<Combination>& info) { return info.param.test_name; });

}  // namespace
}  // namespace optionher
