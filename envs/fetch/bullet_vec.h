// Conversions between the project's double-precision Vec3 and Bullet's (single-precision) vector.
#pragma once

#include <LinearMath/btVector3.h>

#include "envs/fetch/vec3.h"

namespace optionher::fetch {

inline btVector3 ToBt(const Vec3& v) {
  return btVector3(static_cast<btScalar>(v[0]), static_cast<btScalar>(v[1]), static_cast<btScalar>(v[2]));
}

inline Vec3 FromBt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace optionher::fetch
