// Loading a manifest from the command line: file, then every --set override, then validation.
#pragma once

#include <string>
#include <vector>

#include "core/manifest.h"

namespace optionher {

// Reads MANIFEST, applies each "path=value" in order and returns the raw (unresolved) JSON.
Json LoadManifestWithOverrides(const std::string& path, const std::vector<std::string>& sets);

}  // namespace optionher
