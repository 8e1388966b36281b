#include "envs/commands/params_option.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher {

nlohmann::json ParseParamsOption(const std::string& text) {
  nlohmann::json params;
  try {
    params = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw UserError(fmt::format("--params is not valid JSON ({}): {}", e.what(), text));
  }
  if (!params.is_object()) throw UserError("--params must be a JSON object, e.g. '{\"substeps\": 20, \"dt\": 0.002}'");
  return params;
}

}  // namespace optionher
