// A 3-vector of doubles and the few operations the Fetch code needs, kept free of Bullet so
// task descriptions, controllers and tests do not depend on the physics engine's types.
#pragma once

#include <array>
#include <cmath>

namespace optionher::fetch {

using Vec3 = std::array<double, 3>;

inline Vec3 Add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 Sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 Scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double Dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double Norm(const Vec3& a) { return std::sqrt(Dot(a, a)); }
inline double NormXY(const Vec3& a) { return std::hypot(a[0], a[1]); }

}  // namespace optionher::fetch
