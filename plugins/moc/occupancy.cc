#include "plugins/moc/occupancy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace optionher::moc {

namespace {

// P(next | s, prev = o) for state j.
double SwitchProbability(const oc::StateValues& v, int j, int prev, int next) {
  const double beta = v.at(v.beta, j, prev);
  return beta * v.at(v.pi_i, j, next) + (1.0 - beta) * (next == prev ? 1.0 : 0.0);
}

}  // namespace

OccupancyCorrection ComputeOccupancyCorrection(const oc::Batch& batch, const oc::StateValues& values,
                                               const float* logp, bool use_occupancy) {
  const oc::RowBuffer& rows = batch.rows;
  const int n = rows.size(), options = values.options;
  if (values.count != n + 1) throw std::logic_error("ComputeOccupancyCorrection: values must include the bootstrap");
  OccupancyCorrection out;
  out.rows = n;
  out.options = options;
  out.weight.resize(static_cast<size_t>(n) * options);
  out.log_ratio.resize(static_cast<size_t>(n) * options);
  for (int t = 0; t < n; ++t) {
    const int executed = rows.option[t];
    const int next_option = t + 1 < n ? rows.option[t + 1] : batch.bootstrap.option;
    const double next_given_executed = SwitchProbability(values, t + 1, executed, next_option);
    for (int o = 0; o < options; ++o) {
      const size_t i = static_cast<size_t>(t) * options + o;
      // The executed option's ratio is 1 by definition; writing it as log P − log P would turn a
      // P that underflowed to 0 (a saturated β or π_I) into NaN.
      if (o == executed) {
        out.log_ratio[i] = 0.0f;
      } else {
        const double action_log_ratio = double(logp[i]) - logp[static_cast<size_t>(t) * options + executed];
        const double termination_log_ratio =
            std::log(SwitchProbability(values, t + 1, o, next_option)) - std::log(next_given_executed);
        out.log_ratio[i] = static_cast<float>(action_log_ratio + termination_log_ratio);
      }
      out.weight[i] = use_occupancy ? static_cast<float>(SwitchProbability(values, t, rows.prev_option[t], o))
                                    : (o == executed ? 1.0f : 0.0f);
    }
  }
  return out;
}

void OptionColumn(const OccupancyCorrection& correction, int option, bool truncate, std::vector<float>* log_ratio,
                  std::vector<float>* weight) {
  log_ratio->resize(correction.rows);
  weight->resize(correction.rows);
  for (int t = 0; t < correction.rows; ++t) {
    const size_t i = static_cast<size_t>(t) * correction.options + option;
    (*log_ratio)[t] = truncate ? std::min(correction.log_ratio[i], 0.0f) : correction.log_ratio[i];
    (*weight)[t] = correction.weight[i];
  }
}

}  // namespace optionher::moc
