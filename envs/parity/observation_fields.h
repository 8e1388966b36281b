// Where the parity probes read each quantity in a Fetch observation (FETCH_ENVS §1.10): the
// probes see an engine only through its observations, so they work for any engine in the
// registry that keeps the layout.
//
//   object tasks (25): grip_pos 0–2, object_pos 3–5, object_rel_pos 6–8, fingers 9–10,
//                      object_rot 11–13, object_velp 14–16, object_velr 17–19, grip_velp 20–22,
//                      finger_vel 23–24
//   Reach (10):        grip_pos 0–2, fingers 3–4, grip_velp 5–7, finger_vel 8–9
#pragma once

#include <string>
#include <vector>

#include "core/goal_env.h"
#include "envs/fetch/vec3.h"

namespace optionher::parity {

using fetch::Vec3;

class ObservationFields {
 public:
  // Throws UserError for an env whose observation is not a Fetch layout (10 or 25 values).
  explicit ObservationFields(const EnvSpec& spec);

  bool has_object() const { return has_object_; }
  int size() const { return has_object_ ? 25 : 10; }
  Vec3 Grip(const std::vector<double>& obs) const { return At(obs, 0); }
  Vec3 GripVelocityTimesDt(const std::vector<double>& obs) const { return At(obs, has_object_ ? 20 : 5); }
  double Finger(const std::vector<double>& obs, int i) const { return obs[(has_object_ ? 9 : 3) + i]; }
  double FingerOpening(const std::vector<double>& obs) const { return 0.5 * (Finger(obs, 0) + Finger(obs, 1)); }
  // Object fields: the caller checks has_object().
  Vec3 Object(const std::vector<double>& obs) const { return At(obs, 3); }
  Vec3 ObjectRelative(const std::vector<double>& obs) const { return At(obs, 6); }
  double ObjectYaw(const std::vector<double>& obs) const { return obs[13]; }
  // Names of the components, e.g. "grip_pos.x", "object_velp.z", "finger_vel.l".
  std::vector<std::string> ComponentNames() const;

 private:
  static Vec3 At(const std::vector<double>& obs, int offset) { return {obs[offset], obs[offset + 1], obs[offset + 2]}; }
  bool has_object_;
};

}  // namespace optionher::parity
