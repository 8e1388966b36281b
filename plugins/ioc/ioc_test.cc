#include "plugins/ioc/ioc.h"

#include <gtest/gtest.h>

#include "core/runner.h"

namespace optionher::ioc {
namespace {

std::unique_ptr<Algorithm> MakeIoc(Json params) {
  params["name"] = "ioc";
  return BuildAlgorithm(Json{{"name", "ioc_test"}, {"env", "ToyPush"}, {"algorithm", params}}, 2);
}

TEST(Ioc, TrainsEachOptionOnlyOnItsOwnRows) {
  // One option: its dataset is every row, so the step count is epochs × floor(N / minibatch).
  auto single = MakeIoc({{"options", 1}, {"horizon", 100}, {"epochs", 3}, {"minibatch", 16}, {"min_batch", 10}});
  EXPECT_EQ(single->Iterate()["ppo_steps"], 3 * (100 / 16));
  // Several options share the rows, so fewer minibatches fit than options × floor(N / minibatch).
  auto multi = MakeIoc({{"options", 3}, {"horizon", 100}, {"epochs", 1}, {"minibatch", 16}, {"min_batch", 10}});
  const Json m = multi->Iterate();
  EXPECT_LE(m["ppo_steps"].get<int>(), 100 / 16);
  EXPECT_TRUE(m.contains("loss_interest"));
}

TEST(Ioc, DefaultsAreTheReferences) {
  const Params p(ResolveParams(IocLearner::MakeSchema(), Json::object(), "algorithm"));
  EXPECT_TRUE(p.Bool("interest"));
  EXPECT_EQ(p.Int("min_batch"), 160);
  EXPECT_TRUE(p.Bool("reuse_dataset_at_exact_min_batch"));
  EXPECT_DOUBLE_EQ(p.Double("lr"), 1e-4);
  EXPECT_DOUBLE_EQ(p.Double("lambda"), 0.95);
}

}  // namespace
}  // namespace optionher::ioc
