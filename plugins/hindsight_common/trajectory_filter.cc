#include "plugins/hindsight_common/trajectory_filter.h"

#include <cmath>
#include <stdexcept>

namespace optionher {

bool AllClose(const double* a, const double* b, int n, double atol, double rtol) {
  for (int i = 0; i < n; ++i) {
    // Written so that a NaN on either side makes the comparison false.
    if (!(std::fabs(a[i] - b[i]) <= atol + rtol * std::fabs(b[i]))) return false;
  }
  return true;
}

namespace {

// The tracked position inside one state, as a pointer into `observation` or `achieved`.
const double* Tracked(const std::vector<double>& observation, const std::vector<double>& achieved,
                      const EnvSpec& spec) {
  if (spec.object_pos_offset < 0) {
    if (static_cast<int>(achieved.size()) != spec.goal_dim) {
      throw std::logic_error("trajectory filter: achieved goal does not have goal_dim entries");
    }
    return achieved.data();
  }
  if (spec.object_pos_offset + 3 > static_cast<int>(observation.size())) {
    throw std::logic_error("trajectory filter: observation shorter than the object position offset");
  }
  return observation.data() + spec.object_pos_offset;
}

}  // namespace

bool PieceMoved(const std::vector<HindsightTransition>& piece, const EnvSpec& spec, bool last_pre_action) {
  if (piece.empty()) return false;
  const int dim = spec.object_pos_offset >= 0 ? 3 : spec.goal_dim;
  const HindsightTransition& first = piece.front();
  const HindsightTransition& last = piece.back();
  const double* a = Tracked(first.obs, first.achieved, spec);
  const double* b = last_pre_action ? Tracked(last.obs, last.achieved, spec)
                                    : Tracked(last.next_obs, last.next_achieved, spec);
  return !AllClose(a, b, dim, spec.object_moved_tolerance);
}

}  // namespace optionher
