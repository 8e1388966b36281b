#include "plugins/hindsight_common/pick_range.h"

#include <stdexcept>
#include <string>

namespace optionher {

void CheckPickArgs(int t, int length) {
  if (t < 0 || t >= length) {
    throw std::logic_error("relabel strategy asked about transition " + std::to_string(t) + " of a piece of " +
                           std::to_string(length));
  }
}

}  // namespace optionher
