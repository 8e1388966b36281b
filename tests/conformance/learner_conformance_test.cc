// Every registered algorithm × (no wrapper, each wrapper) × relabel strategy builds on a tiny
// goal env, runs two iterations, checkpoints, and continues from the checkpoint exactly as it
// would have without one. The combinations come from the Catalogue, so a new plugin is covered
// as soon as it registers.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/algorithm.h"
#include "core/registry.h"
#include "core/runner.h"
#include "plugins/option_critic/testing/toy_push_env.h"

namespace optionher {
namespace {

struct Combination {
  std::string algorithm, wrapper, relabel;  // wrapper and relabel "" for none
  std::string Name() const {
    std::string s = algorithm + "__" + (wrapper.empty() ? "none" : wrapper) + "__" + (relabel.empty() ? "none" : relabel);
    for (char& c : s) {
      if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    }
    return s;
  }
};

void PrintTo(const Combination& c, std::ostream* os) { *os << c.Name(); }

std::vector<Combination> AllCombinations() {
  const Catalogue& catalogue = Catalogue::Get();
  std::vector<Combination> out;
  for (const std::string& algorithm : catalogue.Names("algorithm")) {
    out.push_back({algorithm, "", ""});
    // A learner that declares it drives no wrapper is never given one (validate rejects that).
    if (catalogue.Find("algorithm", algorithm).max_wrappers == 0) continue;
    for (const std::string& wrapper : catalogue.Names("wrapper")) {
      for (const std::string& relabel : catalogue.Names("relabel")) out.push_back({algorithm, wrapper, relabel});
    }
  }
  return out;
}

// The values of `tiny` for the parameters `schema` declares.
Json Only(const Schema& schema, const Json& tiny) {
  Json out = Json::object();
  for (const ParamSpec& p : schema) {
    if (tiny.contains(p.name)) out[p.name] = tiny[p.name];
  }
  return out;
}

// Forwards to a real wrapper and counts the rows it was asked for, so the suite can tell a learner
// that drives its wrappers from one that silently ignores them.
class CountingRows : public Wrapper {
 public:
  CountingRows(std::unique_ptr<Wrapper> inner, int* rows) : inner_(std::move(inner)), rows_(rows) {}
  double OnPolicyReward(const HindsightContext& ctx, const StepResult& step) const override {
    return inner_->OnPolicyReward(ctx, step);
  }
  int CopiesPerTransition(int iteration) const override { return inner_->CopiesPerTransition(iteration); }
  bool RelabelBoundaryPieces() const override { return inner_->RelabelBoundaryPieces(); }
  bool Accepts(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece) const override {
    return inner_->Accepts(ctx, piece);
  }
  void MakeRows(const HindsightContext& ctx, const std::vector<HindsightTransition>& piece,
                const std::vector<PlannedRow>& plan, std::vector<RelabelledRow>* out) const override {
    *rows_ += static_cast<int>(plan.size());
    inner_->MakeRows(ctx, piece, plan, out);
  }

 private:
  std::unique_ptr<Wrapper> inner_;
  int* rows_;
};

std::unique_ptr<Algorithm> Build(const Combination& c, int* wrapper_rows = nullptr) {
  AlgorithmContext ctx;
  ctx.make_env = [] { return std::make_unique<testing::ToyPushEnv>(testing::ToyPushSettings{true, 7, 0.15}); };
  ctx.env_spec = ctx.make_env()->spec();
  if (!c.wrapper.empty()) {
    const auto& w = Registry<Wrapper>::Get().Find(c.wrapper);
    // One copy per transition, and no trajectory filter so the toy env's pieces are relabelled.
    const Json params = Only(w.info.schema, {{"k", 1}, {"filter", false}});
    auto wrapper = w.factory(Params(ResolveParams(w.info.schema, params, "wrapper")), ctx.env_spec);
    if (wrapper_rows != nullptr) wrapper = std::make_unique<CountingRows>(std::move(wrapper), wrapper_rows);
    ctx.wrappers.push_back(std::move(wrapper));
    const auto& r = Registry<RelabelStrategy>::Get().Find(c.relabel);
    ctx.relabel = r.factory(Params(ResolveParams(r.info.schema, Json::object(), "relabel")));
  }
  ctx.seed = 11;
  ctx.eval_every = 2;
  ctx.eval_episodes = 2;
  const auto& a = Registry<Algorithm>::Get().Find(c.algorithm);
  // Small values for the common learner knobs, where the algorithm has them.
  const Json params = Only(a.info.schema, {{"horizon", 23}, {"epochs", 1}, {"minibatch", 8}, {"hidden", 8}, {"min_batch", 4}});
  return a.factory(Params(ResolveParams(a.info.schema, params, "algorithm")), std::move(ctx));
}

Json WithoutTimings(Json m) {
  for (auto it = m.begin(); it != m.end();) it = IsTimingMetric(it.key()) ? m.erase(it) : std::next(it);
  return m;
}

class LearnerConformance : public ::testing::TestWithParam<Combination> {};

TEST_P(LearnerConformance, RunsTwoIterationsAndResumesFromItsCheckpoint) {
  const Combination c = GetParam();
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("learner_conformance_" + c.Name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);

  int wrapper_rows = 0;
  auto learner = Build(c, &wrapper_rows);
  for (int i = 0; i < 2; ++i) {
    const Json m = learner->Iterate();
    ASSERT_TRUE(m.is_object());
    for (const auto& [key, value] : m.items()) {
      EXPECT_TRUE(value.is_number() || value.is_array()) << key << " is not a number or array";
    }
  }
  if (!c.wrapper.empty()) {
    EXPECT_GT(wrapper_rows, 0) << "algorithm '" << c.algorithm << "' was given wrapper '" << c.wrapper
                               << "' but never asked it for a relabelled row in two iterations: drive hindsight "
                                  "through core/hindsight_pipeline.h, or declare PluginInfo::max_wrappers = 0 so "
                                  "validate rejects the combination";
  }
  EXPECT_EQ(learner->iterations_done(), 2);
  EXPECT_GT(learner->env_steps(), 0);
  learner->Save(dir.string());

  auto resumed = Build(c);
  resumed->Load(dir.string());
  EXPECT_EQ(resumed->iterations_done(), 2);
  EXPECT_EQ(resumed->env_steps(), learner->env_steps());
  EXPECT_EQ(WithoutTimings(resumed->Iterate()), WithoutTimings(learner->Iterate()));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, LearnerConformance, ::testing::ValuesIn(AllCombinations()),
                         [](const ::testing::TestParamInfo<Combination>& info) { return info.param.Name(); });

}  // namespace
}  // namespace optionher
