// optionher list [--kind K] [--json]: every registered plugin with its parameters and defaults.
#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "core/cli/command.h"
#include "core/cli/options.h"
#include "core/registry.h"
#include "core/suggest.h"

namespace optionher {
namespace {

std::string Constraint(const ParamSpec& p) {
  if (!p.choices.empty()) return "{" + JoinNames(p.choices) + "}";
  return RangeText(p);
}

int RunList(const std::vector<std::string>& args) {
  po::options_description options("options");
  std::string kind;
  options.add_options()("kind", po::value(&kind), "only this kind (env, algorithm, wrapper, relabel, executor)")(
      "json", "print JSON");
  po::variables_map vm;
  if (!ParseCommandLine(args, "optionher list [--kind K] [--json]", options, vm)) return 0;
  const auto& catalogue = Catalogue::Get();
  if (!kind.empty()) {
    const auto kinds = catalogue.Kinds();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
      throw UserError("unknown plugin kind '" + kind + "'." + DidYouMean(kind, kinds) + " Kinds: " + JoinNames(kinds) +
                      ".");
    }
  }
  const auto entries = catalogue.List(kind);
  if (vm.count("json")) {
    Json out = Json::array();
    for (const auto* e : entries) {
      out.push_back({{"kind", e->kind},
                     {"name", e->name},
                     {"description", e->description},
                     {"parameters", SchemaToJson(e->schema)},
                     {"conflicts", e->conflicts},
                     {"conflict_groups", e->conflict_groups},
                     {"test_params", e->test_params}});
    }
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::string current;
  for (const auto* e : entries) {
    if (e->kind != current) {
      current = e->kind;
      std::cout << (current == entries.front()->kind ? "" : "\n") << current << "\n";
    }
    std::cout << fmt::format("  {:<20} {}\n", e->name, e->description);
    if (!e->conflicts.empty() || !e->conflict_groups.empty()) {
      std::cout << fmt::format("      not with: {}{}{}\n", JoinNames(e->conflicts),
                               e->conflicts.empty() || e->conflict_groups.empty() ? "" : "; ",
                               e->conflict_groups.empty() ? "" : "any plugin in group " + JoinNames(e->conflict_groups));
    }
    size_t width = 0;
    for (const auto& p : e->schema) width = std::max(width, p.name.size());
    for (const auto& p : e->schema) {
      std::cout << fmt::format("      {:<{}} {:<11} {:<12} {:<22} {}\n", p.name, width, ParamTypeName(p.type),
                               p.default_value.dump(), Constraint(p), p.doc);
    }
  }
  return 0;
}

}  // namespace

OPTIONHER_REGISTER_COMMAND("list", "list every registered plugin with its parameters and defaults", RunList);

}  // namespace optionher
