// Rotation matrix → Euler angles exactly as the reference observation computes them
// (gymnasium_robotics.utils.rotations.mat2euler, "xyz" convention with negated angles).
#pragma once

#include <array>

#include "envs/fetch/vec3.h"

namespace optionher::fetch {

// `m` is row-major. Returns (ex, ey, ez).
Vec3 MatToEuler(const std::array<double, 9>& m);

}  // namespace optionher::fetch
