// The schema is the only source of the option-critic defaults: every config field follows its
// parameter, at the default and at any other value.
#include "plugins/option_critic/config.h"

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace optionher::oc {
namespace {

using Field = std::function<Json(const OptionCriticConfig&)>;

// One entry per parameter of OptionCriticSchema: a new parameter must be added here too.
const std::vector<std::pair<std::string, Field>>& Fields() {
  static const std::vector<std::pair<std::string, Field>> fields = {
      {"options", [](const OptionCriticConfig& c) { return Json(c.options); }},
      {"hidden", [](const OptionCriticConfig& c) { return Json(c.hidden); }},
      {"lr", [](const OptionCriticConfig& c) { return Json(c.lr); }},
      {"termination_lr", [](const OptionCriticConfig& c) { return Json(c.termination_lr); }},
      {"interest_lr", [](const OptionCriticConfig& c) { return Json(c.interest_lr); }},
      {"entropy_coef", [](const OptionCriticConfig& c) { return Json(c.entropy_coef); }},
      {"option_entropy_coef", [](const OptionCriticConfig& c) { return Json(c.option_entropy_coef); }},
      {"epochs", [](const OptionCriticConfig& c) { return Json(c.epochs); }},
      {"minibatch", [](const OptionCriticConfig& c) { return Json(c.minibatch); }},
      {"clip", [](const OptionCriticConfig& c) { return Json(c.clip); }},
      {"gamma", [](const OptionCriticConfig& c) { return Json(c.gamma); }},
      {"lambda", [](const OptionCriticConfig& c) { return Json(c.lambda); }},
      {"horizon", [](const OptionCriticConfig& c) { return Json(c.horizon); }},
      {"interest", [](const OptionCriticConfig& c) { return Json(c.interest); }},
      {"adam_epsilon", [](const OptionCriticConfig& c) { return Json(c.adam_epsilon); }},
      {"backend", [](const OptionCriticConfig& c) { return Json(c.backend); }},
      {"normc_over_option_axis", [](const OptionCriticConfig& c) { return Json(c.normc_over_option_axis); }},
      {"shared_adam", [](const OptionCriticConfig& c) { return Json(c.shared_adam); }},
      {"normalise_relabelled_rows", [](const OptionCriticConfig& c) { return Json(c.normalise_relabelled_rows); }},
      {"option_losses_are_sums", [](const OptionCriticConfig& c) { return Json(c.option_losses_are_sums); }},
      {"omega_loss_uses_untrained_interest",
       [](const OptionCriticConfig& c) { return Json(c.omega_loss_uses_untrained_interest); }},
      {"stale_boundary_action", [](const OptionCriticConfig& c) { return Json(c.stale_boundary_action); }},
      {"gae_across_sequences", [](const OptionCriticConfig& c) { return Json(c.gae_across_sequences); }},
      {"ppo_dual_clip", [](const OptionCriticConfig& c) { return Json(c.ppo_dual_clip); }},
      {"max_log_std", [](const OptionCriticConfig& c) { return Json(c.max_log_std); }},
  };
  return fields;
}

// A valid value other than the spec's default.
Json OtherValue(const ParamSpec& spec) {
  const Json& d = spec.default_value;
  switch (spec.type) {
    case ParamType::kBool: return !d.get<bool>();
    case ParamType::kInt: return d.get<long long>() + 1;
    case ParamType::kDouble: return d.get<double>() == 0.0 ? 2.0 : d.get<double>() / 2;  // 2 > 1 + clip for the dual clip
    case ParamType::kString:
      for (const auto& choice : spec.choices) {
        if (choice != d.get<std::string>()) return choice;
      }
      return d.get<std::string>() + "_other";
    default: ADD_FAILURE() << spec.name << ": no other value for this type"; return d;
  }
}

TEST(OptionCriticConfig, EveryFieldFollowsItsParameterAtTheDefaultAndOtherwise) {
  for (const bool interest_default : {false, true}) {
    const Schema schema = OptionCriticSchema(interest_default);
    ASSERT_EQ(schema.size(), Fields().size()) << "a parameter of OptionCriticSchema is missing from Fields()";
    const Json defaults = ResolveParams(schema, Json::object(), "algorithm");
    const OptionCriticConfig at_defaults = OptionCriticConfig::FromParams(Params(defaults));
    EXPECT_EQ(at_defaults.interest, interest_default);
    for (const auto& [name, field] : Fields()) {
      const auto spec = std::find_if(schema.begin(), schema.end(), [&](const ParamSpec& s) { return s.name == name; });
      ASSERT_NE(spec, schema.end()) << name << " is not a parameter of OptionCriticSchema";
      EXPECT_EQ(field(at_defaults), spec->default_value) << name;
      // A value other than the default reaches the field too.
      Json given = Json::object();
      given[name] = OtherValue(*spec);
      const OptionCriticConfig changed =
          OptionCriticConfig::FromParams(Params(ResolveParams(schema, given, "algorithm")));
      EXPECT_EQ(field(changed), given[name]) << name << " does not reach its config field";
    }
  }
}

}  // namespace
}  // namespace optionher::oc
