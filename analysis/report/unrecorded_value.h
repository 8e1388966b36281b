// What a run ran with at a parameter its manifest does not record: the run was made before the
// parameter existed, and the plugin's schema says what such runs used (its legacy value where the
// parameter came with a change of behaviour, else its default).
#pragma once

#include <map>
#include <optional>
#include <string>

#include "core/params.h"

namespace optionher::report {

// `config` maps flattened manifest paths ("env.name", "wrappers.2her.cr") to values; `path` is a
// plugin parameter's path. nullopt when the plugin or parameter is not registered in this binary.
std::optional<Json> UnrecordedValue(const std::map<std::string, Json>& config, const std::string& path);

}  // namespace optionher::report
