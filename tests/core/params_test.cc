#include "core/params.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher {
namespace {

const Schema& TestSchema() {
  static const Schema schema = {
      Range(IntParam("options", 2, "number of options"), 1, 64),
      Range(DoubleParam("lr", 1e-4, "learning rate"), 0.0, 1.0),
      BoolParam("multi", true, "multi-updates"),
      ChoiceParam("placement", "fixed", {"fixed", "per_run", "per_episode"}, "object start"),
      IntListParam("seeds", {0, 1}, "seeds"),
  };
  return schema;
}

std::string ErrorOf(const Json& given) {
  try {
    ResolveParams(TestSchema(), given, "algorithm");
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

TEST(ResolveParams, FillsDefaults) {
  const Json out = ResolveParams(TestSchema(), Json{{"options", 4}}, "algorithm");
  EXPECT_EQ(out["options"], 4);
  EXPECT_DOUBLE_EQ(out["lr"].get<double>(), 1e-4);
  EXPECT_EQ(out["multi"], true);
  EXPECT_EQ(out["placement"], "fixed");
  EXPECT_EQ(out["seeds"], Json::array({0, 1}));
}

TEST(ResolveParams, AcceptsIntegralDoublesForInts) {
  EXPECT_EQ(ResolveParams(TestSchema(), Json{{"options", 4.0}}, "a")["options"], 4);
  EXPECT_EQ(ResolveParams(TestSchema(), Json{{"lr", 0}}, "a")["lr"], 0.0);
}

TEST(ResolveParams, RejectsWithPathAndWhatIsAllowed) {
  EXPECT_EQ(ErrorOf({{"optons", 2}}),
            "algorithm.optons: unknown parameter. Did you mean 'options'? Known parameters: options, lr, multi, "
            "placement, seeds.");
  EXPECT_EQ(ErrorOf({{"options", 0}}), "algorithm.options: 0 is out of range: allowed [1, 64]");
  EXPECT_EQ(ErrorOf({{"options", 2.5}}), "algorithm.options: expected int, got 2.5");
  EXPECT_EQ(ErrorOf({{"options", "2"}}), "algorithm.options: expected int, got \"2\"");
  EXPECT_EQ(ErrorOf({{"multi", 1}}), "algorithm.multi: expected bool, got 1");
  EXPECT_EQ(ErrorOf({{"placement", "per-run"}}),
            "algorithm.placement: 'per-run' is not allowed; choose one of: fixed, per_run, per_episode. Did you "
            "mean 'per_run'?");
  EXPECT_EQ(ErrorOf({{"seeds", {0, "a"}}}), "algorithm.seeds[1]: expected int, got \"a\"");
  EXPECT_EQ(ErrorOf(Json::array()), "algorithm: expected an object, got []");
}

TEST(ResolveParams, RejectsNonFiniteNumbers) {
  // JSON has no NaN literal, but values built in code (e.g. --set through a program) can carry one.
  EXPECT_NE(ErrorOf({{"lr", std::numeric_limits<double>::quiet_NaN()}}).find("finite"), std::string::npos);
  EXPECT_NE(ErrorOf({{"lr", std::numeric_limits<double>::infinity()}}).find("finite"), std::string::npos);
}

TEST(CheckSchema, RejectsDuplicatesAndBadDefaults) {
  EXPECT_THROW(CheckSchema({IntParam("a", 1, ""), IntParam("a", 2, "")}, "x"), std::logic_error);
  EXPECT_THROW(CheckSchema({Range(IntParam("a", 0, ""), 1, 2)}, "x"), std::logic_error);
  EXPECT_NO_THROW(CheckSchema(TestSchema(), "x"));
}

TEST(Params, TypedAccessorsAndUndeclaredNames) {
  const Params p(ResolveParams(TestSchema(), Json::object(), "a"));
  EXPECT_EQ(p.Int("options"), 2);
  EXPECT_EQ(p.String("placement"), "fixed");
  EXPECT_EQ(p.IntList("seeds"), (std::vector<long long>{0, 1}));
  EXPECT_THROW(p.Int("nope"), std::logic_error);
}

}  // namespace
}  // namespace optionher
