#include "plugins/option_critic/advantages.h"

#include <cstdint>
#include <stdexcept>

#include "plugins/option_critic/gae.h"

namespace optionher::oc {

Advantages ComputeAdvantages(const Batch& batch, const StateValues& values, double gamma, double lambda,
                             bool cut_at_sequence_starts) {
  const RowBuffer& rows = batch.rows;
  const int n = rows.size();
  if (values.count != n + 1) throw std::logic_error("ComputeAdvantages: values must cover the rows and bootstrap");

  // Options per state: executing o_t and arriving o_{t−1}, with the bootstrap's at index N.
  std::vector<int> executing(rows.option), arriving(rows.prev_option);
  executing.push_back(batch.bootstrap.option);
  arriving.push_back(batch.bootstrap.prev_option);

  std::vector<uint8_t> cut(n + 1);
  for (int t = 0; t < n; ++t) cut[t] = rows.episode_start[t] || (cut_at_sequence_starts && rows.sequence_start[t]);
  // A bootstrap state that starts an episode contributes no value (time-limit truncation is
  // terminal, as in the reference).
  cut[n] = batch.bootstrap.episode_start ? 1 : 0;

  std::vector<double> q_exec(n + 1), u_arrival(n + 1);
  for (int t = 0; t <= n; ++t) {
    q_exec[t] = values.at(values.q, t, executing[t]);
    const int o = arriving[t];
    const double beta = values.at(values.beta, t, o);
    u_arrival[t] = (1.0 - beta) * values.at(values.q, t, o) + beta * values.value[t];
  }

  Advantages adv;
  const std::vector<double> raw = Gae(rows.reward, q_exec, cut, gamma, lambda);
  adv.target.resize(n);
  for (int t = 0; t < n; ++t) adv.target[t] = raw[t] + q_exec[t];
  adv.option = Standardise(raw);
  adv.omega = Gae(rows.reward, u_arrival, cut, gamma, lambda);
  adv.termination.resize(n);
  adv.beta_prev.resize(n);
  for (int t = 0; t < n; ++t) {
    const int o = arriving[t];
    adv.termination[t] = values.at(values.q, t, o) - values.value[t];
    adv.beta_prev[t] = values.at(values.beta, t, o);
  }
  return adv;
}

}  // namespace optionher::oc
