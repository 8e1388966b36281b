// What produced a run: code version and library versions, written next to every result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace optionher {

// `git describe --always --dirty` of the source tree at build time, or "unknown".
std::string CodeVersion();

// {"code_version": ..., "libraries": {"libtorch": ..., "bullet": ..., ...}, "blas": ..., "host": ...}
nlohmann::json Provenance();

// A library that only a plugin links (the Fetch envs' MuJoCo) adds its version to "libraries"
// with one static registrar in its own source, so core never links it:
//   const ProvenanceLibrary kMujoco("mujoco", [] { return std::string(mj_versionString()); });
struct ProvenanceLibrary {
  ProvenanceLibrary(std::string name, std::string (*version)());
};

}  // namespace optionher
