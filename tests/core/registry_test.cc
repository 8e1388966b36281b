#include "core/registry.h"

#include <gtest/gtest.h>

#include "core/goal_env.h"

namespace optionher {
namespace {

// A kind of its own, so these tests never touch the real registries.
struct Gadget {
  static constexpr const char* kKind = "gadget";
  using Factory = std::function<std::unique_ptr<Gadget>(const Params&)>;
  virtual ~Gadget() = default;
  int size = 0;
};

std::unique_ptr<Gadget> MakeGadget(const Params& p) {
  auto g = std::make_unique<Gadget>();
  g->size = static_cast<int>(p.Int("size"));
  return g;
}

OPTIONHER_REGISTER(Gadget, PluginInfo{"gadget", "spring", "a test gadget", {IntParam("size", 3, "how big")}},
                   MakeGadget);

TEST(Registry, RegistersFindsAndBuilds) {
  const auto& entry = Registry<Gadget>::Get().Find("spring");
  EXPECT_EQ(entry.info.description, "a test gadget");
  const auto g = entry.factory(Params(ResolveParams(entry.info.schema, Json{{"size", 7}}, "")));
  EXPECT_EQ(g->size, 7);
}

TEST(Registry, ListsThroughTheCatalogue) {
  const auto names = Catalogue::Get().Names("gadget");
  EXPECT_EQ(names, std::vector<std::string>{"spring"});
  const auto kinds = Catalogue::Get().Kinds();
  EXPECT_NE(std::find(kinds.begin(), kinds.end(), "env"), kinds.end());  // the test env
}

TEST(Registry, UnknownNameSuggestsNearest) {
  try {
    Registry<Gadget>::Get().Find("sprign");
    FAIL() << "expected UserError";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "unknown gadget 'sprign'. Did you mean 'spring'? Known gadget plugins: spring.");
  }
}

TEST(Registry, DuplicateNameIsAProgrammingError) {
  EXPECT_THROW(Registry<Gadget>::Get().Add(PluginInfo{"gadget", "spring", "again", {}}, MakeGadget),
               std::logic_error);
  EXPECT_THROW(Registry<Gadget>::Get().Add(PluginInfo{"env", "wrong_kind", "", {}}, MakeGadget), std::logic_error);
  EXPECT_THROW(Registry<Gadget>::Get().Add(PluginInfo{"gadget", "bad", "", {Range(IntParam("x", 0, ""), 1, 2)}},
                                           MakeGadget),
               std::logic_error);
}

TEST(Registry, TestParamsMustSatisfyTheSchema) {
  const auto add = [](Json test_params) {
    Registry<Gadget>::Get().Add(
        PluginInfo{"gadget", "tiny_" + test_params.dump(), "", {Range(IntParam("size", 3, ""), 1, 9)}}.WithTestParams(
            test_params),
        MakeGadget);
  };
  EXPECT_NO_THROW(add({{"size", 1}}));
  EXPECT_THROW(add({{"size", 0}}), std::logic_error);
  EXPECT_THROW(add({{"sise", 1}}), std::logic_error);
  EXPECT_THROW(add(Json::array()), std::logic_error);
}

TEST(ConflictReason, IsSymmetricAndNamesTheGroup) {
  const PluginInfo a{"wrapper", "a", "", {}, {"b"}};
  const PluginInfo b{"wrapper", "b", "", {}};
  const PluginInfo c = PluginInfo{"wrapper", "c", "", {}}.WithConflictGroups({"g", "h"});
  const PluginInfo d = PluginInfo{"wrapper", "d", "", {}}.WithConflictGroups({"h"});
  EXPECT_EQ(ConflictReason(a, b), "'a' declares a conflict with 'b'");
  EXPECT_EQ(ConflictReason(b, a), "'a' declares a conflict with 'b'");
  EXPECT_EQ(ConflictReason(c, d), "'c' and 'd' are both in the conflict group 'h'");
  EXPECT_EQ(ConflictReason(d, c), "'d' and 'c' are both in the conflict group 'h'");
  EXPECT_EQ(ConflictReason(b, b), "'b' is listed twice");
  EXPECT_EQ(ConflictReason(a, c), "");
  EXPECT_EQ(ConflictReason(b, d), "");
}

}  // namespace
}  // namespace optionher
