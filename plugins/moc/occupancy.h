// MOC's off-policy corrections, computed once per iteration with the
// pre-update network and normaliser. For row t and option o:
//   occupancy weight  w_t^o = P(o | s_t, o_{t−1}) = β(s_t, o_{t−1})·π_I(o|s_t) + (1 − β(s_t, o_{t−1}))·1[o = o_{t−1}]
//   importance ratio  log ρ_t^o = log π_o(a_t|s_t) − log π_{o_t}(a_t|s_t)
//                               + log P(o_{t+1} | s_{t+1}, prev = o) − log P(o_{t+1} | s_{t+1}, prev = o_t)
// with P(o' | s, prev = o) = β(s, o)·π_I(o'|s) + (1 − β(s, o))·1[o' = o]; the "next row" of the
// last row is the bootstrap state, and episode boundaries are not special (as in the reference).
#pragma once

#include <vector>

#include "plugins/option_critic/batch.h"
#include "plugins/option_critic/networks.h"

namespace optionher::moc {

struct OccupancyCorrection {
  int rows = 0;
  int options = 0;
  std::vector<float> weight;     // [t * options + o]
  std::vector<float> log_ratio;  // [t * options + o]
};

// `values` covers the rows and the bootstrap state; `logp` is log π_o(a_t|s_t), rows × options.
// When the iteration's η coin comes up 0 (`use_occupancy` false) the weight is 1[o = o_t]:
// only the executed option learns from a row, while log ρ is unchanged.
OccupancyCorrection ComputeOccupancyCorrection(const oc::Batch& batch, const oc::StateValues& values,
                                               const float* logp, bool use_occupancy);

// Option `option`'s column of log ρ and w, with log ρ truncated at 0 (ρ ≤ 1) when `truncate`.
void OptionColumn(const OccupancyCorrection& correction, int option, bool truncate, std::vector<float>* log_ratio,
                  std::vector<float>* weight);

}  // namespace optionher::moc
