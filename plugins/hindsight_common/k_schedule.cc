#include "plugins/hindsight_common/k_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace optionher {

int EffectiveK(int k, int k_decay, int iteration) {
  if (iteration < 0) throw std::logic_error("EffectiveK: negative iteration");
  if (k_decay <= 0) return std::max(k, 0);
  // Integer division is floor here because both operands are non-negative.
  return std::max(k - iteration / k_decay, 0);
}

}  // namespace optionher
