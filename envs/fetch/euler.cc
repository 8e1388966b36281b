#include "envs/fetch/euler.h"

#include <cmath>
#include <limits>

namespace optionher::fetch {

Vec3 MatToEuler(const std::array<double, 9>& m) {
  const auto at = [&m](int r, int c) { return m[r * 3 + c]; };
  const double cy = std::sqrt(at(2, 2) * at(2, 2) + at(1, 2) * at(1, 2));
  const double ey = -std::atan2(-at(0, 2), cy);
  // Near gimbal lock (cy ≈ 0) x and z rotate about the same axis; the reference then reports
  // the whole rotation in z.
  if (cy > 4.0 * std::numeric_limits<double>::epsilon()) {
    return {-std::atan2(at(1, 2), at(2, 2)), ey, -std::atan2(at(0, 1), at(0, 0))};
  }
  return {0.0, ey, -std::atan2(-at(1, 0), at(1, 1))};
}

}  // namespace optionher::fetch
