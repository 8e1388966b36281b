#include "plugins/option_critic/gae.h"

#include <cmath>
#include <stdexcept>

namespace optionher::oc {

std::vector<double> Gae(const std::vector<double>& reward, const std::vector<double>& value,
                        const std::vector<uint8_t>& cut, double gamma, double lambda) {
  const size_t n = reward.size();
  if (value.size() != n + 1 || cut.size() != n + 1) {
    throw std::invalid_argument("Gae: value and cut need one entry more than reward (the bootstrap)");
  }
  std::vector<double> advantage(n);
  double running = 0.0;
  for (size_t t = n; t-- > 0;) {
    const double nonterminal = cut[t + 1] ? 0.0 : 1.0;
    const double delta = reward[t] + gamma * value[t + 1] * nonterminal - value[t];
    advantage[t] = running = delta + gamma * lambda * nonterminal * running;
  }
  return advantage;
}

std::vector<double> Standardise(const std::vector<double>& x) {
  if (x.empty()) return {};
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - mean) * (v - mean);
  const double std = std::sqrt(var / static_cast<double>(x.size()));
  std::vector<double> out(x.size());
  for (size_t i = 0; i < x.size(); ++i) out[i] = (x[i] - mean) / std;
  return out;
}

}  // namespace optionher::oc
