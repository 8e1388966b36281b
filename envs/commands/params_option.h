// The --params option of the env commands: env parameters as one JSON object.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace optionher {

// Throws UserError unless `text` is a JSON object.
nlohmann::json ParseParamsOption(const std::string& text);

}  // namespace optionher
