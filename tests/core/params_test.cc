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

TEST(ResolveParams, ReportsEveryProblemOfABlockSortedByPath) {
  try {
    ResolveParams(TestSchema(), {{"seeds", {0, "a"}}, {"optons", 2}, {"multi", 1}, {"options", 0}}, "algorithm");
    FAIL() << "accepted four problems";
  } catch (const ValidationErrors& e) {
    EXPECT_STREQ(e.what(),
                 "4 problems:\n"
                 "  algorithm.multi: expected bool, got 1\n"
                 "  algorithm.options: 0 is out of range: allowed [1, 64]\n"
                 "  algorithm.optons: unknown parameter. Did you mean 'options'? Known parameters: options, lr, "
                 "multi, placement, seeds.\n"
                 "  algorithm.seeds[1]: expected int, got \"a\"");
    EXPECT_EQ(e.errors().size(), 4u);
  }
}

TEST(ResolveParams, CollectingKeepsDefaultsWhereAValueIsBad) {
  std::vector<ValidationError> errors;
  const Json out = ResolveParamsCollecting(TestSchema(), {{"options", 0}, {"lr", 0.5}}, "a", &errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path(), "a.options");
  EXPECT_EQ(out["options"], 2);
  EXPECT_EQ(out["lr"], 0.5);
}

TEST(PathLess, OrdersListIndicesAsNumbers) {
  EXPECT_TRUE(PathLess("wrappers[2]", "wrappers[10]"));
  EXPECT_FALSE(PathLess("wrappers[10]", "wrappers[2]"));
  EXPECT_TRUE(PathLess("wrappers[2]", "wrappers[2].k"));
  EXPECT_TRUE(PathLess("algorithm.x", "env"));
  EXPECT_FALSE(PathLess("run", "run"));
  EXPECT_TRUE(PathLess("a[007]", "a[8]"));
  EXPECT_TRUE(PathLess("a[99999999999999999999999]", "a[100000000000000000000000]"));  // no overflow
}

// Open bounds exclude their value; each form reads as a person writes it, in `list` and in the
// error message alike.
TEST(Range, OpenBoundsExcludeTheirValue) {
  const ParamSpec positive = Range(DoubleParam("lr", 1e-4, ""), 0, std::nullopt, Open::kMin);
  const ParamSpec unit = Range(DoubleParam("p", 0.5, ""), 0, 1, Open::kMin);
  const ParamSpec below_one = Range(DoubleParam("q", 0.5, ""), std::nullopt, 1, Open::kMax);
  const ParamSpec open = Range(IntParam("n", 1, ""), 0, 3, Open::kBoth);
  const Schema schema = {positive, unit, below_one, open};
  CheckSchema(schema, "test");
  const auto error = [&](const Json& given) {
    try {
      ResolveParams(schema, given, "x");
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"lr", 0}}), "x.lr: 0 is out of range: allowed > 0");
  EXPECT_EQ(error({{"lr", 1e-300}}), "");
  EXPECT_EQ(error({{"p", 0}}), "x.p: 0 is out of range: allowed (0, 1]");
  EXPECT_EQ(error({{"p", 1}}), "");
  EXPECT_EQ(error({{"q", 1}}), "x.q: 1 is out of range: allowed < 1");
  EXPECT_EQ(error({{"q", -5}}), "");
  EXPECT_EQ(error({{"n", 0}}), "x.n: 0 is out of range: allowed (0, 3)");
  EXPECT_EQ(error({{"n", 3}}), "x.n: 3 is out of range: allowed (0, 3)");
  EXPECT_EQ(error({{"n", 2}}), "");
  EXPECT_EQ(RangeText(Range(IntParam("m", 1, ""), 0, 3, Open::kMax)), "[0, 3)");
  EXPECT_EQ(RangeText(Range(IntParam("m", 1, ""), 0, 3)), "[0, 3]");
  EXPECT_EQ(RangeText(Range(IntParam("m", 1, ""), 0, std::nullopt)), ">= 0");
  EXPECT_EQ(RangeText(Range(IntParam("m", 1, ""), std::nullopt, 3)), "<= 3");
  EXPECT_EQ(RangeText(IntParam("m", 1, "")), "");
  const Json listed = SchemaToJson(schema);
  EXPECT_EQ(listed[0]["min_exclusive"], true);
  EXPECT_FALSE(listed[0].contains("max_exclusive"));
  EXPECT_EQ(listed[3]["max_exclusive"], true);
  // A default on an open bound is a schema bug.
  EXPECT_THROW(CheckSchema({Range(DoubleParam("lr", 0.0, ""), 0, 1, Open::kMin)}, "x"), std::logic_error);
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
  EXPECT_THROW(CheckSchema({Legacy(Range(DoubleParam("pan", 1.6, ""), 0.1, 3.2), 0.0)}, "x"), std::logic_error);
}

TEST(Legacy, NamesWhatUnrecordedRunsUsed) {
  const ParamSpec widened = Legacy(Range(DoubleParam("pan", 1.6, ""), 0.1, 3.2), 0.95);
  EXPECT_NO_THROW(CheckSchema({widened}, "x"));
  EXPECT_EQ(ValueWhenUnrecorded(widened), 0.95);
  EXPECT_EQ(ValueWhenUnrecorded(DoubleParam("lr", 0.1, "")), 0.1);  // no legacy value: the default
  const Json listed = SchemaToJson({widened});
  EXPECT_EQ(listed[0]["default"], 1.6);
  EXPECT_EQ(listed[0]["before_added"], 0.95);
  EXPECT_FALSE(SchemaToJson({DoubleParam("lr", 0.1, "")})[0].contains("before_added"));
}

TEST(Legacy, AConditionNamesTheModeTheChangeTouched) {
  const Schema schema = {ChoiceParam("engine", "bullet", {"bullet", "mujoco"}, ""),
                         Legacy(DoubleParam("pan", 1.6, ""), 0.95, "engine", "bullet")};
  EXPECT_NO_THROW(CheckSchema(schema, "x"));
  EXPECT_EQ(ValueWhenUnrecorded(schema[1], Json("bullet")), 0.95);
  EXPECT_EQ(ValueWhenUnrecorded(schema[1], Json("mujoco")), 1.6);
  EXPECT_EQ(ValueWhenUnrecorded(schema[1]), 0.95);  // the mode not known: the legacy value
  EXPECT_EQ(SchemaToJson(schema)[1]["before_added_when"], (Json{{"engine", "bullet"}}));
  // The condition must name a declared parameter and a value it can take.
  EXPECT_THROW(CheckSchema({Legacy(DoubleParam("pan", 1.6, ""), 0.95, "engine", "bullet")}, "x"), std::logic_error);
  EXPECT_THROW(CheckSchema({schema[0], Legacy(DoubleParam("pan", 1.6, ""), 0.95, "engine", "ode")}, "x"),
               std::logic_error);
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
