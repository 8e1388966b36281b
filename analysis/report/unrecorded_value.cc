#include "analysis/report/unrecorded_value.h"

#include "core/registry.h"

namespace optionher::report {

std::optional<Json> UnrecordedValue(const std::map<std::string, Json>& config, const std::string& path) {
  // "env.dt" → (env, the run's env.name, dt); "wrappers.2her.cr" → (wrapper, 2her, cr).
  const size_t dot = path.find('.');
  if (dot == std::string::npos) return std::nullopt;
  const std::string block = path.substr(0, dot);
  std::string kind, name, key = path.substr(dot + 1);
  if (block == "wrappers") {
    const size_t second = key.find('.');
    if (second == std::string::npos) return std::nullopt;
    kind = "wrapper";
    name = key.substr(0, second);
    key = key.substr(second + 1);
  } else if (block == "env" || block == "algorithm" || block == "relabel") {
    kind = block;
    const auto named = config.find(block + ".name");
    if (named == config.end() || !named->second.is_string()) return std::nullopt;
    name = named->second.get<std::string>();
  } else {
    return std::nullopt;
  }
  const std::string prefix = path.substr(0, path.rfind('.') + 1);
  return Catalogue::Get().UnrecordedValue(kind, name, key, [&](const std::string& param) -> std::optional<Json> {
    const auto it = config.find(prefix + param);
    if (it == config.end()) return std::nullopt;
    return it->second;
  });
}

}  // namespace optionher::report
