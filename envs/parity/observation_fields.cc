#include "envs/parity/observation_fields.h"

#include <fmt/format.h>

#include "core/errors.h"

namespace optionher::parity {

ObservationFields::ObservationFields(const EnvSpec& spec) : has_object_(spec.has_object) {
  if (spec.obs_dim != size() || spec.action_dim != 4) {
    throw UserError(fmt::format("parity: {} has a {}-value observation and {} actions; the parity probes read the "
                                "Fetch layout (10 values for Reach, 25 with an object; 4 actions)",
                                spec.name, spec.obs_dim, spec.action_dim));
  }
}

std::vector<std::string> ObservationFields::ComponentNames() const {
  const auto xyz = [](const std::string& base) {
    return std::vector<std::string>{base + ".x", base + ".y", base + ".z"};
  };
  std::vector<std::vector<std::string>> parts;
  if (has_object_) {
    parts = {xyz("grip_pos"),    xyz("object_pos"),  xyz("object_rel_pos"), {"fingers.r", "fingers.l"},
             xyz("object_rot"),  xyz("object_velp"), xyz("object_velr"),    xyz("grip_velp"),
             {"finger_vel.r", "finger_vel.l"}};
  } else {
    parts = {xyz("grip_pos"), {"fingers.r", "fingers.l"}, xyz("grip_velp"), {"finger_vel.r", "finger_vel.l"}};
  }
  std::vector<std::string> names;
  for (const auto& part : parts) names.insert(names.end(), part.begin(), part.end());
  return names;
}

}  // namespace optionher::parity
