#include "core/cli/manifest_args.h"

#include "core/errors.h"

namespace optionher {

Json LoadManifestWithOverrides(const std::string& path, const std::vector<std::string>& sets) {
  Json raw = LoadJsonFile(path);
  if (!raw.is_object()) throw UserError(path + ": a manifest is a JSON object");
  for (const auto& s : sets) {
    try {
      ApplySet(raw, s);
    } catch (const UserError& e) {
      throw UserError(std::string("--set ") + e.what());
    }
  }
  return raw;
}

}  // namespace optionher
