#include "analysis/report/unrecorded_value.h"

#include "core/registry.h"

namespace optionher::report {

namespace {

using Config = std::map<std::string, Json>;

// The schema entry of the plugin parameter at `path` ("env.dt", "algorithm.lr", "wrappers.2her.cr",
// "relabel.x"), when the plugin is registered in this binary.
const ParamSpec* FindSpec(const Config& config, const std::string& path) {
  const size_t dot = path.find('.');
  if (dot == std::string::npos) return nullptr;
  const std::string block = path.substr(0, dot);
  std::string kind, name, key = path.substr(dot + 1);
  if (block == "wrappers") {
    const size_t second = key.find('.');
    if (second == std::string::npos) return nullptr;
    kind = "wrapper";
    name = key.substr(0, second);
    key = key.substr(second + 1);
  } else if (block == "env" || block == "algorithm" || block == "relabel") {
    kind = block;
    const auto named = config.find(block + ".name");
    if (named == config.end() || !named->second.is_string()) return nullptr;
    name = named->second.get<std::string>();
  } else {
    return nullptr;
  }
  for (const PluginInfo* info : Catalogue::Get().List(kind)) {
    if (info->name != name) continue;
    for (const ParamSpec& spec : info->schema) {
      if (spec.name == key) return &spec;
    }
  }
  return nullptr;
}

}  // namespace

// A conditional legacy value reads the run's value of the parameter it names (recorded, else that
// parameter's own unconditional fallback).
std::optional<Json> UnrecordedValue(const Config& config, const std::string& path) {
  const ParamSpec* spec = FindSpec(config, path);
  if (spec == nullptr) return std::nullopt;
  std::optional<Json> sibling;
  if (!spec->legacy_when.empty()) {
    const std::string sibling_path = path.substr(0, path.rfind('.') + 1) + spec->legacy_when;
    if (const auto recorded = config.find(sibling_path); recorded != config.end()) {
      sibling = recorded->second;
    } else if (const ParamSpec* named = FindSpec(config, sibling_path)) {
      sibling = ValueWhenUnrecorded(*named);
    }
  }
  return ValueWhenUnrecorded(*spec, sibling);
}

}  // namespace optionher::report
