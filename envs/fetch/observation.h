// The observation vector, laid out exactly as the reference's _get_obs (float64):
//
//   object tasks (25): grip_pos(3) object_pos(3) object_rel_pos(3) gripper_state(2)
//                      object_rot(3) object_velp(3) object_velr(3) grip_velp(3) gripper_vel(2)
//   Reach (10):        grip_pos(3) gripper_state(2) grip_velp(3) gripper_vel(2)
//
// Velocities are multiplied by the 0.04 s control period; object_velp is relative to the grip
// site's velocity; gripper_state is the (right, left) finger opening.
#pragma once

#include <vector>

#include "envs/fetch/fetch_physics.h"

namespace optionher::fetch {

inline constexpr int kObservationSizeWithObject = 25;
inline constexpr int kObservationSizeWithoutObject = 10;
// Offsets of 3-value slices (EnvSpec fields).
inline constexpr int kGripPosOffset = 0;
inline constexpr int kObjectPosOffset = 3;
inline constexpr int kObjectRelPosOffset = 6;

std::vector<double> BuildObservation(const FetchPhysics& world);

}  // namespace optionher::fetch
