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

}  // namespace
}  // namespace optionher
