#include "plugins/option_critic/divergence.h"

#include <cmath>

#include <Eigen/Core>

#include "core/errors.h"

namespace optionher::oc {

// Eight independent sums let the compiler vectorise the loop: a single running sum is a serial
// chain of additions, five times slower on the PPO update's gradients.
bool AllFinite(const float* values, std::size_t count) {
  // x − x is 0 for a finite x and NaN for NaN and ±inf; one comparison of the sums answers for all.
  float lanes[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 8 <= count; i += 8) {
    for (int j = 0; j < 8; ++j) lanes[j] += values[i + j] - values[i + j];
  }
  float sum = 0.0f;
  for (; i < count; ++i) sum += values[i] - values[i];
  for (float lane : lanes) sum += lane;
  return sum == 0.0f;
}

double GradientNorm(const float* grad, std::size_t count) {
  // In float32, as the shared Adam squares the gradient: a gradient whose squares overflow float32
  // would make Adam's second moment ∞, so its norm is ∞ too. Eigen's reduction is vectorised.
  const Eigen::Map<const Eigen::VectorXf> g(grad, static_cast<Eigen::Index>(count));
  return std::sqrt(static_cast<double>(g.squaredNorm()));
}

namespace {

[[noreturn]] void Throw(const DivergenceContext& context, const std::string& quantity) {
  throw DivergenceError(context.iteration, quantity, context.readings, context.advice);
}

bool NumberFinite(const nlohmann::json& v) { return !v.is_number_float() || std::isfinite(v.get<double>()); }

}  // namespace

void DivergenceContext::Note(const std::string& key, const std::string& label, double value) {
  for (DivergenceReading& r : readings) {
    if (r.key == key) {
      r.value = value;
      return;
    }
  }
  readings.push_back({key, label, value});
}

void CheckFinite(const DivergenceContext& context, double value, const std::string& quantity) {
  if (!std::isfinite(value)) Throw(context, quantity);
}

void CheckFinite(const DivergenceContext& context, const float* values, std::size_t count,
                 const std::string& quantity) {
  if (!AllFinite(values, count)) Throw(context, quantity);
}

void CheckMetricsFinite(const DivergenceContext& context, const nlohmann::json& metrics) {
  for (const auto& [key, value] : metrics.items()) {
    bool finite = NumberFinite(value);
    if (value.is_array()) {
      for (const auto& entry : value) finite = finite && NumberFinite(entry);
    }
    if (!finite) Throw(context, "metric \"" + key + "\"");
  }
}

}  // namespace optionher::oc
