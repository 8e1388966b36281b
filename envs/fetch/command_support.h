// Helpers shared by the Fetch commands (oracle, rollout).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "envs/fetch/fetch_env.h"

namespace optionher::fetch {

// Builds a Fetch env by name; throws UserError for envs that are not Fetch tasks.
std::unique_ptr<FetchEnv> MakeFetchEnv(const std::string& env_name, const nlohmann::json& params,
                                       const std::string& command);

}  // namespace optionher::fetch
