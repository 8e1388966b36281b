// What produced a run: code version and library versions, written next to every result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace optionher {

// `git describe --always --dirty` of the source tree at build time, or "unknown".
std::string CodeVersion();

// {"code_version": ..., "libraries": {"libtorch": ..., "bullet": ..., ...}, "blas": ..., "host": ...}
nlohmann::json Provenance();

}  // namespace optionher
